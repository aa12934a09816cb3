//! Greatest common divisors of polynomials.
