//! Algorithms over the generic domains: greatest common divisors, certified univariate roots,
//! Taylor series roots.

pub mod approx_gcd;
pub mod collisions;
pub mod extended_hensel;
pub mod factor;
pub mod gcd;
pub mod hensel;
pub mod hensel_factors;
pub mod hensel_modular;
pub mod hensel_request;
pub mod hensel_series_request;
pub mod linalg;
pub mod perturbation;
pub mod resultant;
pub mod roots;
pub mod series_request;
pub mod series_roots;
pub mod sqf;
