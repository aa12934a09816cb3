//! Exact factorisation over Q into irreducible factors: univariate (Zassenhaus with
//! subset or lattice recombination) and multivariate (evaluation, univariate factorisation,
//! multivariate Hensel lifting).
//!
//! * [`factor_univariate_q`] — a polynomial over Q as a rational constant times primitive
//!   integer irreducible factors with multiplicities; [`factor_univariate_z`] the same for
//!   integer coefficients, [`factor_univariate_z_with`] with a chosen [`Recombination`].
//! * [`factor_q`] — a multivariate polynomial over Q in any number of variables.
//!
//! Both start with the square-free decomposition (`algorithms::gcd`), so a factor's
//! multiplicity comes from there and the factorisation proper works on square-free
//! polynomials. The pieces, one per file: factoring over Z/p (`cantor_zassenhaus`), the
//! p-adic lift (`hensel_p_adic`), the coefficient and root bounds (`bounds`), the subset
//! recombination (`recombination`), the knapsack lattice (`lattice_recombination`) with its
//! exact LLL (`lll`), the univariate driver (`univariate`), the multivariate method
//! (`multivariate`) and the integer-polynomial kernels (`integer_poly`).
//!
//! ```
//! use hensel_lab::algorithms::factor::factor_univariate_q;
//! use hensel_lab::poly::{parse_exact, DensePoly};
//! use hensel_lab::domain::RationalField;
//! let p = parse_exact("2*x^4 - 2").unwrap().univariate_at_zero(0);
//! let f = factor_univariate_q(&p).unwrap();
//! assert_eq!(f.constant, 2);
//! let printed: Vec<String> = f.factors.iter().map(|(g, m)| format!("({})^{m}", g.display("x"))).collect();
//! assert_eq!(printed, ["(x - 1)^1", "(x + 1)^1", "(x^2 + 1)^1"]);
//! ```

mod bezout;
mod bounds;
mod cantor_zassenhaus;
mod hensel_p_adic;
mod integer_poly;
mod lattice_recombination;
mod lll;
mod multivariate;
mod number_field;
mod recombination;
mod request;
mod univariate;

pub(crate) use bezout::bezout_if_coprime;
pub(crate) use cantor_zassenhaus::mul_x_mod;
pub use multivariate::factor_q;
pub use number_field::{factor_univariate_number_field, roots_in_number_field};
pub use request::{FactorOutcome, factor_request};
pub use univariate::{PRIMES_TRIED, Recombination, SUBSET_MAX_FACTORS};

use crate::algorithms::gcd::squarefree_q;
use crate::domain::RationalField;
use crate::error::{Error, Result};
use crate::limits::{self, Limit};
use crate::poly::DensePoly;
use integer_poly::ZPoly;
use rug::ops::Pow;
use rug::{Integer, Rational};

/// A factorisation `p = constant · ∏ f_i^{m_i}` into irreducible factors.
///
/// Every factor is a primitive polynomial with integer coefficients and a positive leading
/// coefficient (for a multivariate one: the coefficient of its largest monomial in the
/// graded lexicographic order), pairwise distinct, with multiplicity `m_i ≥ 1`; `constant`
/// is the rest (the content with its sign). A constant polynomial has no factors.
///
/// The factors are ordered by degree (total degree for a multivariate polynomial), then by
/// their coefficients (univariate: the coefficient list from the constant term up, compared
/// as integers; multivariate: the printed form), so the order does not depend on the
/// algorithm's choices of primes or points.
#[derive(Clone, Debug)]
pub struct Factorization<P> {
    /// The constant factor (an integer for [`factor_univariate_z`]).
    pub constant: Rational,
    /// The irreducible factors with their multiplicities, in the documented order.
    pub factors: Vec<(P, usize)>,
}

impl<P> Factorization<P> {
    /// The number of irreducible factors counted with multiplicity.
    pub fn count_with_multiplicity(&self) -> usize {
        self.factors.iter().map(|(_, m)| m).sum()
    }
}

/// The factorisation of a univariate polynomial over Q.
///
/// # Algorithm
/// The square-free decomposition ([`squarefree_q`]), then each square-free part as a
/// primitive integer polynomial by the Zassenhaus method with [`Recombination::Auto`]
/// (module `univariate`). The constant is `lc(p) / ∏ lc(f_i)^{m_i}`.
///
/// # Errors
/// [`Error::InvalidInput`] for the zero polynomial, a degree above the degree limit or work
/// above the cost limit (`crate::limits`).
pub fn factor_univariate_q(
    p: &DensePoly<RationalField>,
) -> Result<Factorization<DensePoly<RationalField>>> {
    let f = factor_univariate_q_with(p, Recombination::Auto)?;
    Ok(Factorization {
        constant: f.constant,
        factors: f
            .factors
            .into_iter()
            .map(|(g, m)| (integer_poly::to_q(&g), m))
            .collect(),
    })
}

/// The factorisation of a univariate polynomial with integer coefficients (given low degree
/// first): the constant is the content with the sign of the leading coefficient.
///
/// # Errors
/// As [`factor_univariate_q`].
pub fn factor_univariate_z(coeffs: &[Integer]) -> Result<Factorization<Vec<Integer>>> {
    factor_univariate_z_with(coeffs, Recombination::Auto)
}

/// [`factor_univariate_z`] with a chosen recombination method (all give the same result;
/// the tests compare them).
///
/// # Errors
/// As [`factor_univariate_q`].
pub fn factor_univariate_z_with(
    coeffs: &[Integer],
    method: Recombination,
) -> Result<Factorization<Vec<Integer>>> {
    factor_univariate_q_with(&integer_poly::to_q(coeffs), method)
}

fn factor_univariate_q_with(
    p: &DensePoly<RationalField>,
    method: Recombination,
) -> Result<Factorization<ZPoly>> {
    let Some(n) = p.degree() else {
        return Err(Error::invalid(
            "factor: the zero polynomial has no factorisation into irreducibles",
        ));
    };
    limits::check(
        Limit::Degree,
        "the degree of the polynomial to factor",
        n as u64,
    )?;
    limits::check_univariate_work("the factorisation", n as u64, 3, PRIMES_TRIED as u64)?;
    let mut factors: Vec<(ZPoly, usize)> = Vec::new();
    if n > 0 {
        for (g, mult) in squarefree_q(p)? {
            let (gz, _) = integer_poly::from_q(&g);
            for h in univariate::factor_squarefree_z(&gz, method)? {
                factors.push((h, mult));
            }
        }
    }
    factors.sort_by(|a, b| cmp_zpoly(&a.0, &b.0));
    let mut lc_prod = Rational::from(1);
    for (g, m) in &factors {
        let lc = g.last().cloned().unwrap_or_default();
        lc_prod *= Rational::from(lc.pow(*m as u32));
    }
    // the product of non-zero leading coefficients is not zero
    let constant = Rational::from(&p.leading() / &lc_prod);
    Ok(Factorization { constant, factors })
}

/// The order of univariate factors: degree, then coefficients from the constant term up.
fn cmp_zpoly(a: &[Integer], b: &[Integer]) -> std::cmp::Ordering {
    a.len().cmp(&b.len()).then_with(|| a.cmp(b))
}
