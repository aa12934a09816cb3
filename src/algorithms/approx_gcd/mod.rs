//! Approximate GCD of univariate polynomials with inexact coefficients, over any real field
//! (MPFR at any precision, f64, or exact rationals with the tolerance driving the decisions)
//! and over the complex fields (complex f64, complex MPFR at any precision).
//!
//! # The problem
//!
//! Given `f`, `g` and a tolerance `ε`, the **ε-GCD** is the GCD of highest degree `k` of a
//! pair `(f̃, g̃)` within relative distance `ε` of `(f, g)`:
//!
//! ```text
//!     β = ‖(W_f (f̃ − f), W_g (g̃ − g))‖₂ / ‖(W_f f, W_g g)‖₂ ≤ ε,    deg gcd(f̃, g̃) = k maximal,
//! ```
//!
//! where `‖·‖₂` is the Euclidean norm of the coefficient vectors and `W` a diagonal weight
//! chosen by [`Weights`]: by default none ([`Weights::Normwise`], a *relative 2-norm*
//! backward error of the pair). The answer is returned with the perturbed pair
//! `f̃ = u·v`, `g̃ = u·w`, its backward error `β` (also for each input separately) and a
//! condition estimate. The tolerance `ε` is the problem's (how inexact the data are); it is
//! kept separate from the field's unit roundoff `u`: a residual below the *rounding floor*
//! `8·√(deg f + deg g + 2)·u` counts as zero, and a tolerance below that floor is reported.
//!
//! # Method
//!
//! Zeng's uvGCD (Z. Zeng, "The numerical greatest common divisor of univariate polynomials",
//! Contemp. Math. 556, 2011; the approach of Corless–Gianni–Trager–Watt, ISSAC 1995):
//!
//! 1. **Rank revealing.** For `k = min(m, n), min(m, n) − 1, …, 1` the Sylvester subresultant
//!    matrix `S_k = [C_{n−k}(f) | C_{m−k}(g)]` (convolution matrices; `S_k·(w, −v) = f·w − g·v`)
//!    has a null vector exactly when `deg gcd ≥ k`. Its QR factorisation is *updated* from
//!    `S_{k+1}` (one row and two columns more), by modified Gram–Schmidt with
//!    re-orthogonalisation; the smallest singular value `σ_k` is estimated by inverse
//!    iteration on the triangular factor. If a pair within `ε` had a GCD of degree `k`, then
//!    `σ_k ≤ √(max(m, n) − k + 1)·ε_abs` (`ε_abs` the unweighted size of the allowed
//!    perturbation): degrees failing this *necessary* test are skipped.
//! 2. **Candidate.** The null vector gives the cofactors `v`, `w`; `u` solves the linear least
//!    squares problem `u·v ≈ f`, `u·w ≈ g`.
//! 3. **Gauss–Newton** on `(u, v, w) ↦ (u·v − f, u·w − g, rᵀu − 1)` (weighted), a few
//!    iterations to a local minimum of the residual. The residual is the backward error of
//!    the candidate: the degree is **accepted when `β ≤ ε`** (a *sufficient* test), otherwise
//!    the scan continues with `k − 1`. Degree 0 (`u = 1`) always succeeds.
//!
//! **Complex coefficients.** Every step is complex-linear least squares or a complex null
//! vector; it runs on the real form of the complex matrices ([`LsqQr`]: the same singular
//! values, the same solutions), the norms are `Σ |c_j|²` and the scaling row is
//! `r = conj(u₀)/‖u₀‖²`. A real input gives the same GCD either way.
//!
//! The linear algebra uses no square roots (Gram–Schmidt with unnormalised columns; norms
//! compared squared), so it runs unchanged over exact rationals: there the null vector of an
//! exactly singular `S_k` is exact, and the GCD of an exact common factor comes out exactly
//! (`β = 0`). Over Q the iterates of the inverse iteration and of Gauss–Newton are rounded to
//! `exact_bits`-bit dyadic rationals to keep their size bounded (they are approximations
//! anyway; the reported residuals are computed exactly).
//!
//! **Cost.** The scan costs O((m + n)³) field operations in the worst case (a GCD of degree 0
//! scans every `k`), O((m + n)²·(m + n − 2k)) when it stops at a high degree `k`; each
//! Gauss–Newton step O((m + n)·(m + n − k)²).

mod problem;
mod refine;
mod request;

use crate::algorithms::linalg::{LsqField, LsqQr, RealOf};
use crate::domain::{Field, Magnitude, NumericRing, RealField, Ring};
use crate::error::{Error, Result};
use crate::poly::DensePoly;
use problem::GcdProblem;
pub use request::{APPROX_GCD_FIELDS, approx_gcd_in_field, approx_gcd_json, approx_gcd_of_exact};

/// The diagonal weights of the coefficient norm in which backward errors are measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Weights {
    /// No weights: relative 2-norm `‖δ‖₂ / ‖c‖₂` of the coefficient vectors.
    #[default]
    Normwise,
    /// Zeng's MultRoot weights `w_j = min(1, 1/|c_j|)`: relative for coefficients above 1,
    /// absolute below. For a polynomial normalised by (4.13) (every |c_j| ≤ 1) this is the
    /// same as [`Weights::Normwise`].
    Hybrid,
    /// Coefficient-wise relative: `w_j = 1/|c_j|`; an exactly zero coefficient gets the
    /// weight `1/‖c‖∞` (it may move by `β‖c‖∞` rather than not at all).
    Coefficientwise,
}

impl Weights {
    /// The weight vector of `c` in the field of `c`.
    pub(crate) fn of<K: LsqField>(&self, field: &K, c: &[K::Element]) -> Vec<K::Element> {
        let real = field.real_field();
        let moduli: Vec<RealOf<K>> = c.iter().map(|x| field.modulus(x)).collect();
        let norm_inf = moduli
            .iter()
            .cloned()
            .fold(real.zero(), |a, b| if real.lt(&a, &b) { b } else { a });
        moduli
            .into_iter()
            .map(|a| {
                let w = match self {
                    Weights::Normwise => real.one(),
                    Weights::Hybrid => {
                        if real.lt(&real.one(), &a) {
                            real.try_inv(&a).unwrap_or_else(|_| real.one())
                        } else {
                            real.one()
                        }
                    }
                    Weights::Coefficientwise => {
                        let d = if real.is_zero(&a) {
                            norm_inf.clone()
                        } else {
                            a
                        };
                        real.try_inv(&d).unwrap_or_else(|_| real.one())
                    }
                };
                field.from_real(&w)
            })
            .collect()
    }

    /// Reads a weight name: `normwise`, `hybrid` (or `zeng`), `coefficientwise` (or
    /// `relative`); `what` names the argument in the error (`--weights`, `weights`).
    ///
    /// ```
    /// use hensel_lab::algorithms::approx_gcd::Weights;
    /// assert_eq!(Weights::parse("zeng", "--weights").unwrap(), Weights::Hybrid);
    /// assert!(Weights::parse("l1", "weights").unwrap_err().to_string().contains("weights: 'l1'"));
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for an unknown name.
    pub fn parse(text: &str, what: &str) -> Result<Weights> {
        match text {
            "normwise" => Ok(Weights::Normwise),
            "hybrid" | "zeng" => Ok(Weights::Hybrid),
            "coefficientwise" | "relative" => Ok(Weights::Coefficientwise),
            _ => Err(Error::invalid(format!(
                "{what}: '{text}' (expected normwise, hybrid or coefficientwise)"
            ))),
        }
    }

    /// The short name ([`Weights::parse`] reads it back): `normwise`, `hybrid`,
    /// `coefficientwise`.
    pub fn short_name(&self) -> &'static str {
        match self {
            Weights::Normwise => "normwise",
            Weights::Hybrid => "hybrid",
            Weights::Coefficientwise => "coefficientwise",
        }
    }

    /// The name used in reports.
    pub fn name(&self) -> &'static str {
        match self {
            Weights::Normwise => "normwise relative 2-norm of the coefficient vector",
            Weights::Hybrid => "2-norm with Zeng's weights min(1, 1/|c_j|), relative",
            Weights::Coefficientwise => "coefficient-wise relative 2-norm (weights 1/|c_j|)",
        }
    }
}

/// Options of [`approx_gcd`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ApproxGcdOptions {
    /// The tolerance `ε`: the largest accepted relative backward error (in the norm of
    /// `weights`).
    pub tolerance: Magnitude,
    /// The weights of the norm.
    pub weights: Weights,
    /// Gauss–Newton iterations per candidate degree (at most).
    pub max_iterations: usize,
    /// For exact fields: the bits to which iterates are rounded (see the module docs).
    pub exact_bits: u32,
    /// The scan gives up (reporting degree 0 and `exhausted`) after this many candidate
    /// degrees passed the Sylvester test but failed the Gauss–Newton test. Bounds the work on
    /// inputs whose Sylvester matrices are nearly singular at every degree.
    pub max_candidates: usize,
}

impl ApproxGcdOptions {
    /// Default options with tolerance `tol` (normwise, 30 iterations, 256 bits for Q).
    pub fn new(tol: f64) -> Self {
        ApproxGcdOptions {
            tolerance: Magnitude::from_f64(tol),
            weights: Weights::Normwise,
            max_iterations: 30,
            exact_bits: 256,
            max_candidates: 8,
        }
    }

    /// The same options with a tolerance given as a [`Magnitude`] (any exponent).
    pub fn with_tolerance(mut self, tol: Magnitude) -> Self {
        self.tolerance = tol;
        self
    }

    /// The same options with other weights.
    pub fn with_weights(mut self, weights: Weights) -> Self {
        self.weights = weights;
        self
    }
}

impl Default for ApproxGcdOptions {
    fn default() -> Self {
        ApproxGcdOptions::new(1e-10)
    }
}

/// One degree the scan tried.
#[derive(Clone, Debug, PartialEq)]
pub struct GcdAttempt {
    /// The candidate degree `k`.
    pub degree: usize,
    /// `σ_min(S_k) / ‖S_k‖_F`, the relative smallest singular value of the Sylvester matrix.
    pub sigma: Magnitude,
    /// The backward error reached by Gauss–Newton (`None` when the Sylvester test already
    /// excluded the degree).
    pub backward_error: Option<Magnitude>,
}

/// The result of [`approx_gcd`].
#[derive(Clone, Debug)]
pub struct ApproxGcd<F: NumericRing> {
    /// The ε-GCD `u`, monic (the constant 1 for degree 0).
    pub gcd: DensePoly<F>,
    /// The cofactors `(v, w)`: `f̃ = u·v`, `g̃ = u·w`.
    pub cofactors: (DensePoly<F>, DensePoly<F>),
    /// The perturbed inputs `(f̃, g̃) = (u·v, u·w)`, which have `u` as an exact common factor.
    pub perturbed: (DensePoly<F>, DensePoly<F>),
    /// The joint relative backward error `β` (see the [module docs](self)).
    pub backward_error: Magnitude,
    /// The relative backward errors of `f` and of `g` separately (same weights).
    pub backward_errors: (Magnitude, Magnitude),
    /// A relative condition estimate of the GCD problem at the solution:
    /// `‖J⁺‖₂·‖(W_f f, W_g g)‖₂ / ‖(u, v, w)‖₂` with `J` the weighted Gauss–Newton Jacobian
    /// (Zeng's sensitivity measure): a relative data change `δ` moves `(u, v, w)` by about
    /// `condition · δ` relatively. Infinite when `J` is numerically singular.
    pub condition: Magnitude,
    /// The degree of the GCD.
    pub degree: usize,
    /// The tolerance used.
    pub tolerance: Magnitude,
    /// Residuals at or below this count as zero (rounding level of the working field).
    pub rounding_floor: Magnitude,
    /// The degrees tried, highest first (the last one is the accepted degree unless it is 0).
    pub attempts: Vec<GcdAttempt>,
    /// Gauss–Newton iterations used for the accepted degree.
    pub iterations: usize,
    /// True when the scan stopped after `max_candidates` failed candidates (a lower degree
    /// was not tried; the reported degree 0 is then only "none found").
    pub exhausted: bool,
    /// Working precision in bits (`None` for exact arithmetic).
    pub precision_bits: Option<u32>,
}

/// The ε-GCD of `a` and `b` (see the [module documentation](self) for the definition, the
/// norm and the method).
///
/// # Algorithm
/// Zeng's uvGCD: updated QR of the Sylvester subresultant matrices from the highest degree
/// down, inverse iteration for `σ_min`, a necessary test on `σ_min` and a sufficient test on
/// the Gauss–Newton residual. Cost O((m + n)³) field operations at most.
///
/// # Tolerance
/// `opts.tolerance` is the largest relative backward error accepted (in the weighted 2-norm
/// of `opts.weights`); the field's unit roundoff only sets the rounding floor.
///
/// # Errors
/// [`Error::InvalidInput`] when both inputs are zero; [`Error::NotRepresentable`] for a NaN
/// or infinite coefficient; [`Error::Interrupted`] when a progress sink stops it (it reports
/// each degree scanned, [`crate::progress`]).
///
/// ```
/// use hensel_lab::algorithms::approx_gcd::{approx_gcd, ApproxGcdOptions};
/// use hensel_lab::domain::F64Field;
/// use hensel_lab::poly::DensePoly;
/// // f = (x - 1)(x - 2) + 1e-9 x, g = (x - 1)(x + 3): an approximate common factor x - 1
/// let f = DensePoly::new(F64Field, vec![2.0, -3.0 + 1e-9, 1.0]);
/// let g = DensePoly::new(F64Field, vec![-3.0, 2.0, 1.0]);
/// let r = approx_gcd(&f, &g, &ApproxGcdOptions::new(1e-6)).unwrap();
/// assert_eq!(r.degree, 1);
/// assert!((r.gcd.coeff(0) + 1.0).abs() < 1e-8);
/// assert!(r.backward_error.to_f64() < 1e-9);
/// // below the perturbation the GCD is trivial
/// assert_eq!(approx_gcd(&f, &g, &ApproxGcdOptions::new(1e-13)).unwrap().degree, 0);
/// ```
pub fn approx_gcd<F: LsqField>(
    a: &DensePoly<F>,
    b: &DensePoly<F>,
    opts: &ApproxGcdOptions,
) -> Result<ApproxGcd<F>> {
    let field = a.ring().clone();
    check_finite(a)?;
    check_finite(b)?;
    if a.is_zero() && b.is_zero() {
        return Err(Error::invalid("approximate GCD of two zero polynomials"));
    }
    let wa = opts.weights.of(&field, a.coeffs());
    let wb = opts.weights.of(&field, b.coeffs());
    let problem = GcdProblem::new(a, b, wa, wb, opts);
    let mut result = problem.solve()?;
    if field.is_exact() && result.degree > 0 {
        exact_override(a, b, &mut result)?;
    }
    Ok(result)
}

/// Over an exact field: when the inputs have an exact common factor of the accepted degree,
/// report it exactly (`β = 0`) instead of the rounded iterate.
fn exact_override<F: LsqField>(
    a: &DensePoly<F>,
    b: &DensePoly<F>,
    result: &mut ApproxGcd<F>,
) -> Result<()> {
    let field = a.ring().clone();
    let qa = a.change_field(&crate::domain::RationalField)?;
    let qb = b.change_field(&crate::domain::RationalField)?;
    let g = crate::algorithms::gcd::gcd_modular(&qa, &qb);
    if g.degree() != Some(result.degree) {
        return Ok(());
    }
    let exact = crate::domain::ZeroTest::EXACT;
    let v = qa.exact_div(&g, &exact)?;
    let w = qb.exact_div(&g, &exact)?;
    let u = g.change_field(&field)?;
    let v = v.change_field(&field)?;
    let w = w.change_field(&field)?;
    result.perturbed = (a.clone(), b.clone());
    result.gcd = u;
    result.cofactors = (v, w);
    result.backward_error = Magnitude::ZERO;
    result.backward_errors = (Magnitude::ZERO, Magnitude::ZERO);
    Ok(())
}

/// The approximate GCD of a given degree `k` (no degree search): the Sylvester null vector
/// of `S_k` refined by Gauss–Newton, with its backward error whether or not it is below any
/// tolerance.
///
/// # Algorithm
/// Steps 2–3 of [`approx_gcd`] for the one degree; O((m + n)²·(m + n − 2k)) for the QR plus
/// O((m + n)·(m + n − k)²) per Gauss–Newton step.
///
/// # Errors
/// [`Error::InvalidInput`] when `k` exceeds `min(deg a, deg b)` or an input is zero;
/// [`Error::NotRepresentable`] for a NaN or infinite coefficient.
pub fn approx_gcd_of_degree<F: LsqField>(
    a: &DensePoly<F>,
    b: &DensePoly<F>,
    k: usize,
    opts: &ApproxGcdOptions,
) -> Result<ApproxGcd<F>> {
    let field = a.ring().clone();
    check_finite(a)?;
    check_finite(b)?;
    let (Some(m), Some(n)) = (a.degree(), b.degree()) else {
        return Err(Error::invalid(
            "approximate GCD of a given degree: zero input",
        ));
    };
    if k > m.min(n) {
        return Err(Error::invalid(format!(
            "a GCD of degree {k} cannot divide polynomials of degrees {m} and {n}"
        )));
    }
    let wa = opts.weights.of(&field, a.coeffs());
    let wb = opts.weights.of(&field, b.coeffs());
    let problem = GcdProblem::new(a, b, wa, wb, opts);
    if k == 0 {
        return Ok(problem.trivial(Vec::new()));
    }
    let mut sylv = LsqQr::new(field.clone(), opts.exact_bits);
    let mut columns = Vec::new();
    for kk in (k..=m.min(n)).rev() {
        problem.extend_sylvester(&mut sylv, &mut columns, kk);
    }
    let (sigma2, x) = sylv.sigma_min(&problem.snap);
    let cand = problem.candidate(k, &columns, &x)?;
    let sigma = (sigma2.div(problem.sylvester_frobenius2(k))).sqrt();
    let attempt = GcdAttempt {
        degree: k,
        sigma,
        backward_error: Some(cand.beta),
    };
    Ok(problem.finish(cand, vec![attempt]))
}

/// `σ_min(S_k(a, b))` for every `k = min(deg a, deg b), …, 1` (absolute, unweighted), by one
/// updated QR of the Sylvester matrices. Used for rigorous lower bounds: a pair within
/// unweighted distance `δ` of a pair with a GCD of degree `≥ k` has
/// `σ_min(S_k) ≤ √(max(m, n) − k + 1)·δ` (up to rounding).
pub(crate) fn sylvester_sigmas<F: LsqField>(
    a: &DensePoly<F>,
    b: &DensePoly<F>,
    exact_bits: u32,
) -> Vec<(usize, Magnitude)> {
    let field = a.ring().clone();
    let (Some(m), Some(n)) = (a.degree(), b.degree()) else {
        return Vec::new();
    };
    let ones_a = vec![field.one(); m + 1];
    let ones_b = vec![field.one(); n + 1];
    let mut opts = ApproxGcdOptions::new(1e-10);
    opts.exact_bits = exact_bits;
    let problem = GcdProblem::new(a, b, ones_a, ones_b, &opts);
    let mut qr = LsqQr::new(field.clone(), exact_bits);
    let mut columns = Vec::new();
    let mut out = Vec::new();
    for k in (1..=m.min(n)).rev() {
        problem.extend_sylvester(&mut qr, &mut columns, k);
        let (s2, _) = qr.sigma_min(&problem.snap);
        out.push((k, s2.sqrt()));
    }
    out
}

fn check_finite<F: NumericRing>(p: &DensePoly<F>) -> Result<()> {
    let r = p.ring();
    if let Some(c) = p.coeffs().iter().find(|c| r.magnitude(c).is_infinite()) {
        return Err(Error::NotRepresentable(format!(
            "the coefficient {} is not a finite number",
            r.to_string(c)
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{MpfrField, RationalField, Ring};
    use rug::Rational;

    #[test]
    fn exact_gcd_over_q_is_exact() {
        let q = RationalField;
        let p = |c: &[i64]| DensePoly::new(q, c.iter().map(|&k| Rational::from(k)).collect());
        let u = p(&[-2, 0, 1]); // x^2 - 2
        let a = u.mul(&p(&[1, 1]));
        let b = u.mul(&p(&[3, 0, 1]));
        let r = approx_gcd(&a, &b, &ApproxGcdOptions::new(1e-10)).unwrap();
        assert_eq!(r.degree, 2);
        assert!(
            r.gcd.eq_exact(&u),
            "{} {:?} {}",
            r.gcd,
            r.attempts,
            r.iterations
        );
        assert!(r.backward_error.is_zero());
    }

    #[test]
    fn mpfr_near_gcd() {
        let r = MpfrField::new(128);
        let c = |x: f64| r.from_f64(x).unwrap();
        // (x - 1/2)(x + 1) and (x - 1/2 - 1e-20)(x - 3)
        let a = DensePoly::new(r, vec![c(-0.5), c(0.5), c(1.0)]);
        let e = r.from_rational(&(Rational::from((1, 2)) + Rational::from((1, 10u64.pow(19)))));
        let lin = DensePoly::new(r, vec![r.neg(&e), r.one()]);
        let b = lin.mul(&DensePoly::new(r, vec![c(-3.0), c(1.0)]));
        let got = approx_gcd(&a, &b, &ApproxGcdOptions::new(1e-15)).unwrap();
        assert_eq!(got.degree, 1);
        assert!(got.backward_error.to_f64() < 1e-18);
        let tight = approx_gcd(&a, &b, &ApproxGcdOptions::new(1e-30)).unwrap();
        assert_eq!(tight.degree, 0);
    }
}
