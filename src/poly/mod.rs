//! Polynomials and truncated power series, generic over the coefficient ring.
//!
//! * [`DensePoly`] — dense univariate, low degree first.
//! * [`MultiPoly`] — sparse multivariate with named [`Vars`], flat coefficient and exponent
//!   arrays in graded lexicographic order; [`MultiPolyRing`] makes them a [`crate::domain::Ring`].
//! * [`QPoly`] — `Q[x]` as one integer polynomial over one common denominator (FLINT's
//!   `fmpq_poly` layout), the fast representation of the exact univariate algorithms.
//! * [`Series`] — truncated multivariate power series (total or weighted degree).
//! * [`parse_assignments`] / [`substitute_values`] — `name=value` lists and their substitution.
//! * [`parse()`] and the `Display` impls — the infix text format shared with CAS systems.

mod assign;
mod dense;
mod display;
mod multi;
pub(crate) use multi::MonomialPacking;
mod parse;
mod qpoly;
mod series;

pub use assign::{parse_assignments, substitute_values};
pub use dense::DensePoly;
pub use display::monomial_string as display_monomial;
pub use multi::{
    DENSE_PRODUCT_FILL, DENSE_PRODUCT_MIN_TERMS, MAX_MONOMIAL_EXPONENT, MultiPoly, MultiPolyRing,
    Vars, cmp_grlex, u_degree,
};
pub use parse::{
    MAX_BITS, MAX_DEGREE, MAX_DEPTH, MAX_EXPONENT, MAX_TERMS, ParseOptions, parse, parse_exact,
    parse_with, reduce_imaginary_unit,
};
pub use qpoly::QPoly;
pub use series::Series;
