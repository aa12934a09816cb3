//! Algorithms over the generic domains: greatest common divisors, root finding.

pub mod gcd;
pub mod perturbation;
pub mod roots;
