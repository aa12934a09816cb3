//! The generalized multivariate Hensel construction.
//!
//! Given `F(X, u1..ul)` and pairwise coprime `G1⁽⁰⁾, …, Gr⁽⁰⁾ ∈ K[X]` with
//! `F(X, 0) = G1⁽⁰⁾ ··· Gr⁽⁰⁾`, compute `Gi⁽ᵏ⁾ = Gi⁽⁰⁾ + (terms of total degree 1..k in u)` with
//! `F ≡ G1⁽ᵏ⁾ ··· Gr⁽ᵏ⁾ (mod (u)^(k+1))` — Wang's / Sasaki–Kako's construction with
//! Lagrange (Moses–Yun) interpolation polynomials. It runs over any field: Q, MPFR at any
//! precision, f64, complex.
//!
//! # Algorithm
//!
//! Interpolation polynomials `Wi` with `Σ Wi·∏_{j≠i} Gj⁽⁰⁾ = 1`, `deg Wi < deg Gi⁽⁰⁾`, are
//! computed once (`Wi = (∏_{j≠i} Gj⁽⁰⁾)⁻¹ mod Gi⁽⁰⁾` by the extended Euclidean algorithm). At
//! step k, `ΔF_k` is the part of total degree k in u of `F − ∏ Gj⁽ᵏ⁻¹⁾` (a polynomial in X for
//! each u-monomial), and `Gi⁽ᵏ⁾ = Gi⁽ᵏ⁻¹⁾ + rem(Wi·ΔF_k, Gi⁽⁰⁾)` coefficient by coefficient in u.
//! The leading coefficients stay those of `Gi⁽⁰⁾`, so F's leading coefficient in X must be a
//! constant (the paper's C is monic). Cost per step: one product of the r factors truncated at
//! degree k plus r remainders per u-monomial.
//!
//! Over Q with the exact zero test these steps run modulo word primes on dense arrays, and the
//! result is reconstructed over Q and proven ([`super::hensel_modular`]): the same factors and
//! step norms, without rational arithmetic. The construction on sparse polynomials below is
//! the one of every other field, and of the inputs that path declines.
//!
//! With a cluster "split at centre c with multiplicity m", X is shifted to X + c and the
//! initial factors are `X^m` and the quotient of `F(X + c, 0)` by `X^m`; the remainder of that
//! division (the approximate factorisation's defect) is reported, not lifted: this is the
//! paper's construction of the cluster factor (4.15)–(4.16).

use crate::domain::{Magnitude, NumericField, RationalField, Ring, ZeroTest};
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly, Vars, u_degree};
use std::any::Any;
use std::borrow::Cow;
use std::collections::BTreeMap;

/// `(g, s, t)` with `s·a + t·b = g`, g monic, by the extended Euclidean algorithm; remainders
/// that `test` finds negligible (relative to the larger input's max-norm) end the sequence.
///
/// # Errors
/// When both inputs are zero; [`Error::InsufficientPrecision`] over a ball field when a
/// remainder is neither certainly negligible nor certainly not, or a leading coefficient to
/// divide by contains zero.
pub fn extended_euclid<F: NumericField>(
    a: &DensePoly<F>,
    b: &DensePoly<F>,
    test: &ZeroTest,
) -> Result<(DensePoly<F>, DensePoly<F>, DensePoly<F>)> {
    let ring = a.ring().clone();
    if a.is_zero() && b.is_zero() {
        return Err(Error::invalid("gcd of two zero polynomials"));
    }
    let norm = a.norm_max().max(b.norm_max());
    let one = DensePoly::constant(ring.clone(), ring.one());
    let zero = DensePoly::zero(ring.clone());
    let (mut r0, mut r1) = (a.clone(), b.clone());
    let (mut s0, mut s1) = (one.clone(), zero.clone());
    let (mut t0, mut t1) = (zero, one);
    loop {
        // a ball remainder that may or may not be negligible stops the sequence with an
        // error: its degree (and so the gcd) is not decided at this precision
        if test.all_zero_checked(&ring, r1.coeffs(), norm, "a Euclidean remainder")? {
            break;
        }
        let (q, r) = r0.div_rem(&r1)?;
        let s2 = s0.sub(&q.mul(&s1));
        let t2 = t0.sub(&q.mul(&t1));
        r0 = std::mem::replace(&mut r1, r);
        s0 = std::mem::replace(&mut s1, s2);
        t0 = std::mem::replace(&mut t1, t2);
    }
    let lc = ring.try_inv(&r0.leading())?;
    Ok((r0.scale(&lc), s0.scale(&lc), t0.scale(&lc)))
}

/// The Lagrange (Moses–Yun) interpolation polynomials of pairwise coprime factors:
/// `Σ Wi·∏_{j≠i} Gj = 1`, `deg Wi < deg Gi`.
///
/// ```
/// use hensel_lab::algorithms::hensel::interpolation_polynomials;
/// use hensel_lab::domain::{RationalField, Ring, ZeroTest};
/// use hensel_lab::poly::DensePoly;
/// let q = RationalField;
/// let g1 = DensePoly::new(q, vec![q.from_i64(-1), q.one()]); // x − 1
/// let g2 = DensePoly::new(q, vec![q.from_i64(1), q.one()]);  // x + 1
/// let w = interpolation_polynomials(&[g1.clone(), g2.clone()], &ZeroTest::EXACT).unwrap();
/// let one = w[0].mul(&g2).add(&w[1].mul(&g1));
/// assert_eq!(one.to_string(), "1");
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] when two factors have a common root (under `test`) or a factor is
/// constant.
pub fn interpolation_polynomials<F: NumericField>(
    factors: &[DensePoly<F>],
    test: &ZeroTest,
) -> Result<Vec<DensePoly<F>>> {
    let ring = factors
        .first()
        .ok_or_else(|| Error::invalid("no factors"))?
        .ring()
        .clone();
    let mut out = Vec::with_capacity(factors.len());
    for (i, gi) in factors.iter().enumerate() {
        if gi.degree().unwrap_or(0) == 0 {
            return Err(Error::invalid(format!("factor {} is a constant", i + 1)));
        }
        let mut h = DensePoly::constant(ring.clone(), ring.one());
        for (j, gj) in factors.iter().enumerate() {
            if j != i {
                h = h.mul(gj).div_rem(gi)?.1;
            }
        }
        let (g, s, _) = extended_euclid(&h, gi, test)?;
        if g.degree().unwrap_or(0) > 0 {
            return Err(Error::invalid(format!(
                "the initial factors are not coprime: factor {} shares a root with the others",
                i + 1
            )));
        }
        out.push(s.div_rem(gi)?.1);
    }
    Ok(out)
}

/// The result of a Hensel construction.
#[derive(Clone, Debug)]
pub struct HenselLift<F: NumericField> {
    /// The lifted factors, polynomials in `[X, params…]`.
    pub factors: Vec<MultiPoly<F>>,
    /// The order k reached (total degree in the parameters).
    pub order: u32,
    /// The max-norm of `F(X, 0) − ∏ Gi⁽⁰⁾` (zero for an exact factorisation; the dropped
    /// remainder for a cluster split).
    pub initial_defect: Magnitude,
    /// Max-norm of each step's correction `ΔF_k` (k = 1..order): the coefficient growth.
    pub step_norms: Vec<Magnitude>,
    /// The variables `[X, params…]`.
    pub vars: Vars,
}

impl<F: NumericField> HenselLift<F> {
    /// `F − ∏ Gi` truncated at total degree `order` in the parameters (zero up to rounding).
    pub fn residual(&self, f: &MultiPoly<F>) -> Result<MultiPoly<F>> {
        let f = f.with_vars(&self.vars)?;
        let order = self.order as u64;
        let prod = product_truncated(&self.factors, order, &self.vars);
        Ok(f.sub(&prod).filter_terms(|e| u_degree(e) <= order))
    }
}

/// F over the variable list `[x, params…]` (borrowed when it is over that list already).
pub(super) fn in_main_and_params<'a, R: Ring>(
    f: &'a MultiPoly<R>,
    x: &str,
    params: &[&str],
) -> Result<(Vars, Cow<'a, MultiPoly<R>>)> {
    let vars = Vars::new(std::iter::once(x).chain(params.iter().copied()))?;
    if *f.vars() == vars {
        return Ok((vars, Cow::Borrowed(f)));
    }
    let f = f.with_vars(&vars).map_err(|_| {
        Error::invalid(format!(
            "F contains variables other than {x} and the parameters {}; give their values first",
            params.join(", ")
        ))
    })?;
    Ok((vars, Cow::Owned(f)))
}

fn product_truncated<F: NumericField>(
    factors: &[MultiPoly<F>],
    order: u64,
    vars: &Vars,
) -> MultiPoly<F> {
    let ring = factors[0].ring().clone();
    let mut p = MultiPoly::constant(ring.clone(), vars.clone(), ring.one());
    for g in factors {
        p = p.mul_truncated(g, u_degree, order);
    }
    p
}

fn univariate_to_multi<F: NumericField>(p: &DensePoly<F>, vars: &Vars) -> MultiPoly<F> {
    let n = vars.len();
    let terms = p
        .coeffs()
        .iter()
        .enumerate()
        .map(|(d, c)| {
            let mut e = vec![0u32; n];
            e[0] = d as u32;
            (e, c.clone())
        })
        .collect();
    MultiPoly::from_terms(p.ring().clone(), vars.clone(), terms)
}

/// Whether the lifted factors multiply to `F` exactly (asked over exact fields only, where
/// every later correction is then exactly zero), so that the lift is complete: the
/// cheap necessary condition first (the total degree in the parameters of a product is the
/// sum of the factors' — the top homogeneous parts multiply to a nonzero part — so it must
/// be `F`'s), then the product itself. A lift whose factors are series, not polynomials,
/// fails the first test at once; factors that are polynomials (an exact factorisation
/// lifted to full degree) stop the lift as soon as they are reached.
fn factors_are_complete<F: NumericField>(f: &MultiPoly<F>, g: &[MultiPoly<F>]) -> bool {
    let degree = |p: &MultiPoly<F>| p.terms().map(|(e, _)| u_degree(e)).max().unwrap_or(0);
    if g.iter().map(degree).sum::<u64>() != degree(f) {
        return false;
    }
    let mut prod = g[0].clone();
    for gi in &g[1..] {
        prod = prod.mul(gi);
    }
    f.sub(&prod).is_zero()
}

/// Lifts `F(X, 0) = G1⁽⁰⁾···Gr⁽⁰⁾` to `F ≡ G1⁽ᵏ⁾···Gr⁽ᵏ⁾ mod (u)^(k+1)`.
///
/// `f` may contain only `x` and the `params`; `factors` are univariate in X. `test` decides
/// coprimality and the consistency check `F(X, 0) = ∏ Gi⁽⁰⁾` (relative to ‖F(X, 0)‖∞).
///
/// ```
/// use hensel_lab::algorithms::hensel::hensel_lift;
/// use hensel_lab::domain::{RationalField, Ring, ZeroTest};
/// use hensel_lab::poly::{DensePoly, parse_exact};
/// let q = RationalField;
/// // F = (X − 1 − u)(X + 1 + u^2): F(X, 0) = (X − 1)(X + 1)
/// let f = parse_exact("(X - 1 - u)*(X + 1 + u^2)").unwrap();
/// let g1 = DensePoly::new(q, vec![q.from_i64(-1), q.one()]);
/// let g2 = DensePoly::new(q, vec![q.one(), q.one()]);
/// let lift = hensel_lift(&f, "X", &["u"], &[g1, g2], 3, &ZeroTest::EXACT).unwrap();
/// assert_eq!(lift.factors[0].to_string(), "X - u - 1");
/// assert_eq!(lift.factors[1].to_string(), "u^2 + X + 1");
/// ```
///
/// # Errors
/// When a variable is neither X nor a parameter, F's leading coefficient in X is not a
/// constant, the factors do not multiply to F(X, 0), or they are not coprime, or the order
/// or its estimated cost is above the limits ([`crate::limits::check_series_work`]);
/// [`Error::InsufficientPrecision`] over a ball field when these cannot be decided.
pub fn hensel_lift<F: NumericField>(
    f: &MultiPoly<F>,
    x: &str,
    params: &[&str],
    factors: &[DensePoly<F>],
    order: u32,
    test: &ZeroTest,
) -> Result<HenselLift<F>> {
    crate::limits::check_series_work(
        "the Hensel lift",
        order.into(),
        params.len() as u64,
        factors.len() as u64,
    )?;
    let ring = f.ring().clone();
    let (vars, f) = in_main_and_params(f, x, params)?;
    // F's degree in X, its leading coefficient's dependence on the parameters, and F(X, 0),
    // from its terms
    let n = f.terms().map(|(e, _)| e[0]).max().unwrap_or(0);
    if f.terms().any(|(e, _)| e[0] == n && u_degree(e) > 0) {
        return Err(Error::invalid(format!(
            "the leading coefficient of F in {x} depends on the parameters; the construction needs a constant one"
        )));
    }
    let mut f0 = vec![ring.zero(); n as usize + 1];
    for (e, c) in f.terms() {
        if u_degree(e) == 0 {
            f0[e[0] as usize] = c.clone();
        }
    }
    let f0 = DensePoly::new(ring.clone(), f0);
    let mut prod0 = DensePoly::constant(ring.clone(), ring.one());
    for g in factors {
        prod0 = prod0.mul(g);
    }
    let defect = f0.sub(&prod0);
    let norm0 = f0.norm_max();
    if prod0.degree() != f0.degree() {
        return Err(Error::invalid(format!(
            "the initial factors have total degree {:?}, F(X, 0) has degree {:?}",
            prod0.degree(),
            f0.degree()
        )));
    }
    if !test.all_zero_checked(&ring, defect.coeffs(), norm0, "the defect F(X, 0) − ∏ Gi")? {
        return Err(Error::invalid(format!(
            "the initial factors do not multiply to F(X, 0) (defect of max-norm {} relative to {})",
            defect.norm_max(),
            norm0
        )));
    }
    hensel_lift_unchecked(&f, &vars, factors, order, test, defect.norm_max())
}

/// Over Q with the exact zero test, the lift by word-size primes
/// ([`super::hensel_modular::hensel_lift_q_modular`], the same result, proven); `None` for
/// other fields and for the inputs that construction declines.
fn lift_over_q_by_primes<F: NumericField>(
    f: &MultiPoly<F>,
    vars: &Vars,
    factors: &[DensePoly<F>],
    order: u32,
    test: &ZeroTest,
    initial_defect: Magnitude,
) -> Result<Option<HenselLift<F>>> {
    if !test.is_exact() {
        return Ok(None);
    }
    let Some(fq) = (f as &dyn Any).downcast_ref::<MultiPoly<RationalField>>() else {
        return Ok(None);
    };
    let images: Option<Vec<DensePoly<RationalField>>> = factors
        .iter()
        .map(|g| {
            (g as &dyn Any)
                .downcast_ref::<DensePoly<RationalField>>()
                .cloned()
        })
        .collect();
    let Some(images) = images else {
        return Ok(None);
    };
    let Some(mut lift) = super::hensel_modular::hensel_lift_q_modular(fq, vars, &images, order)?
    else {
        return Ok(None);
    };
    lift.initial_defect = initial_defect;
    let lift: Box<dyn Any> = Box::new(lift);
    Ok(lift.downcast::<HenselLift<F>>().ok().map(|b| *b))
}

fn hensel_lift_unchecked<F: NumericField>(
    f: &MultiPoly<F>,
    vars: &Vars,
    factors: &[DensePoly<F>],
    order: u32,
    test: &ZeroTest,
    initial_defect: Magnitude,
) -> Result<HenselLift<F>> {
    if let Some(lift) = lift_over_q_by_primes(f, vars, factors, order, test, initial_defect)? {
        return Ok(lift);
    }
    hensel_lift_sparse(f, vars, factors, order, test, initial_defect)
}

/// The construction on sparse polynomials over any field (module documentation).
fn hensel_lift_sparse<F: NumericField>(
    f: &MultiPoly<F>,
    vars: &Vars,
    factors: &[DensePoly<F>],
    order: u32,
    test: &ZeroTest,
    initial_defect: Magnitude,
) -> Result<HenselLift<F>> {
    let w = interpolation_polynomials(factors, test)?;
    let mut g: Vec<MultiPoly<F>> = factors
        .iter()
        .map(|p| univariate_to_multi(p, vars))
        .collect();
    let mut step_norms = Vec::with_capacity(order as usize);
    let ring = f.ring().clone();
    // Incremental product: parts[i][j] is the u-homogeneous part of degree j of g[i], and
    // partial[m][j] that of g[0]···g[m]. At step k only the degree-k part of the product is
    // needed: partial[m][k] = Σ_t partial[m−1][t]·parts[m][k−t], O(k) homogeneous products
    // per factor instead of the O(k²) of the whole truncated product.
    let r = g.len();
    let zero = MultiPoly::zero(ring.clone(), vars.clone());
    let mut parts: Vec<Vec<MultiPoly<F>>> = g.iter().map(|gi| vec![gi.clone()]).collect();
    let mut partial: Vec<Vec<MultiPoly<F>>> = vec![Vec::new(); r];
    let hom = |partial: &[Vec<MultiPoly<F>>], parts: &[Vec<MultiPoly<F>>], m: usize, j: usize| {
        if m == 0 {
            return parts[0].get(j).cloned().unwrap_or_else(|| zero.clone());
        }
        let mut acc = zero.clone();
        for (t, q) in partial[m - 1].iter().enumerate().take(j + 1) {
            if let Some(p) = parts[m].get(j - t) {
                acc.add_mul_assign(q, p);
            }
        }
        acc
    };
    for m in 0..r {
        let h = hom(&partial, &parts, m, 0);
        partial[m].push(h);
    }
    for k in 1..=order as u64 {
        crate::progress::report("Hensel lift: order", k - 1, u64::from(order))?;
        let kk = k as usize;
        if kk >= 2 {
            // the degree-(k−1) parts changed with the last corrections
            for m in 0..r {
                partial[m][kk - 1] = hom(&partial, &parts, m, kk - 1);
            }
        }
        for m in 0..r {
            let h = hom(&partial, &parts, m, kk);
            partial[m].push(h);
        }
        let delta = f
            .filter_terms(|e| u_degree(e) == k)
            .sub(&partial[r - 1][kk]);
        step_norms.push(delta.norm_max());
        if ring.is_exact() && delta.is_zero() && factors_are_complete(f, &g) {
            // F = ∏ Gi exactly: every later ΔF is zero and so is every later correction
            step_norms.resize(order as usize, Magnitude::ZERO);
            break;
        }
        // group by u-monomial
        let mut groups: BTreeMap<Vec<u32>, Vec<(usize, F::Element)>> = BTreeMap::new();
        for (e, c) in delta.terms() {
            groups
                .entry(e[1..].to_vec())
                .or_default()
                .push((e[0] as usize, c.clone()));
        }
        for (i, gi0) in factors.iter().enumerate() {
            let mut terms = Vec::new();
            for (m, xs) in &groups {
                let deg = xs.iter().map(|t| t.0).max().unwrap_or(0);
                let mut dense = vec![ring.zero(); deg + 1];
                for (d, c) in xs {
                    dense[*d] = c.clone();
                }
                let c = DensePoly::new(ring.clone(), dense);
                let corr = w[i].mul(&c).div_rem(gi0)?.1;
                for (d, a) in corr.coeffs().iter().enumerate() {
                    let mut e = Vec::with_capacity(vars.len());
                    e.push(d as u32);
                    e.extend_from_slice(m);
                    terms.push((e, a.clone()));
                }
            }
            let corr = MultiPoly::from_terms(ring.clone(), vars.clone(), terms);
            g[i] = g[i].add(&corr);
            parts[i].push(corr);
        }
    }
    Ok(HenselLift {
        factors: g,
        order,
        initial_defect,
        step_norms,
        vars: vars.clone(),
    })
}

/// The cluster split: shift X → X + c, take `G1⁽⁰⁾ = X^m` and `G2⁽⁰⁾ = Q` from
/// `F(X + c, 0) = X^m·Q(X) + R(X)` (deg R < m), and lift. The factors are returned in the
/// shifted variable (X stands for X − c); `initial_defect = ‖R‖∞` is the paper's tolerance of
/// the approximate decomposition. With `joint_truncation`, every term of the cluster factor
/// of total degree > k in (X, u) together is dropped at the end — the paper's
/// "modulo (X, τ)^(k+1)" (the leading term X^m is always kept).
///
/// # Errors
/// As [`hensel_lift`]; also when `m` is zero or exceeds the degree.
#[allow(clippy::too_many_arguments)]
pub fn split_cluster<F: NumericField>(
    f: &MultiPoly<F>,
    x: &str,
    params: &[&str],
    centre: &F::Element,
    multiplicity: usize,
    order: u32,
    joint_truncation: bool,
    test: &ZeroTest,
) -> Result<HenselLift<F>> {
    let ring = f.ring().clone();
    let (vars, f) = in_main_and_params(f, x, params)?;
    let shifted = f.substitute_linear(0, &ring.one(), centre);
    let u = shifted.to_univariate(0);
    let f0 = u.at_params_zero();
    let n = f0.degree().unwrap_or(0);
    if multiplicity == 0 || multiplicity >= n {
        return Err(Error::invalid(format!(
            "the cluster multiplicity must be between 1 and {}",
            n.saturating_sub(1)
        )));
    }
    let xm = DensePoly::monomial(ring.clone(), ring.one(), multiplicity);
    let (q, r) = f0.div_rem(&xm)?;
    let mut lift = hensel_lift_unchecked(&shifted, &vars, &[xm, q], order, test, r.norm_max())?;
    if joint_truncation {
        // the cluster factor modulo (X, u)^(k+1), keeping its leading term X^m
        let keep = (order as u64).max(multiplicity as u64);
        lift.factors[0] =
            lift.factors[0].filter_terms(|e| e.iter().map(|&d| d as u64).sum::<u64>() <= keep);
    }
    Ok(lift)
}
