//! Gauss–Newton on Zeng's pejorative manifold: the nearest polynomial with a prescribed
//! multiplicity structure ([`refine_structure`]), its factors and roots.

#![allow(clippy::type_complexity)]

use super::Centre;
use crate::algorithms::approx_gcd::Weights;
use crate::algorithms::linalg::{LsqField, LsqQr, Snap, conv};
use crate::algorithms::roots::{RootOptions, roots_exact_complex_with};
use crate::domain::{Magnitude, NumericRing, RationalField, Ring};
use crate::error::{Error, Result};
use crate::poly::DensePoly;
use rug::Rational;

/// A polynomial with a prescribed multiplicity structure nearest to the data, from
/// [`refine_structure`].
#[derive(Clone, Debug)]
pub struct PejorativeFit<F: NumericRing> {
    /// The square-free factors `F_j` with multiplicity `j` (monic, in the variable of the
    /// polynomial refined), ascending `j`: the nearest polynomial is `∏ F_j^j`.
    pub factors: Vec<(DensePoly<F>, usize)>,
    /// `∏ F_j^j` (monic).
    pub nearest: DensePoly<F>,
    /// The relative backward error `‖W(∏F_j^j − P)‖₂ / ‖W P‖₂` (`P` monic, weights
    /// from its coefficients).
    pub backward_error: Magnitude,
    /// The structured condition number (Zeng): `‖J⁺‖₂·‖W P‖₂/‖F‖₂` with `J` the weighted
    /// Jacobian of `F ↦ ∏F_j^j` — the relative change of the factor coefficients `F` per
    /// relative change of the data, to first order.
    pub condition: Magnitude,
    /// The absolute version `‖J⁺‖₂`: a weighted data change `‖W δP‖₂` moves the factor
    /// coefficients by at most about `‖J⁺‖₂·‖W δP‖₂`.
    pub condition_absolute: Magnitude,
    /// Gauss–Newton iterations.
    pub iterations: usize,
}

impl<F: LsqField> PejorativeFit<F> {
    /// The distinct roots with multiplicity ≥ 2 (roots of the `F_j`, `j ≥ 2`), multiplicity
    /// descending.
    ///
    /// # Errors
    /// As [`crate::algorithms::roots::roots_exact_with`].
    pub fn multiple_roots(&self) -> Result<Vec<(Centre<F::Real>, usize)>> {
        roots_of_factors(&self.factors, 2)
    }

    /// All distinct roots with their multiplicities, multiplicity descending.
    ///
    /// # Errors
    /// As [`crate::algorithms::roots::roots_exact_with`].
    pub fn roots(&self) -> Result<Vec<(Centre<F::Real>, usize)>> {
        roots_of_factors(&self.factors, 1)
    }
}

/// The roots of the factors with multiplicity ≥ `min_mult`, multiplicity descending, then by
/// real part.
pub(super) fn roots_of_factors<F: LsqField>(
    factors: &[(DensePoly<F>, usize)],
    min_mult: usize,
) -> Result<Vec<(Centre<F::Real>, usize)>> {
    let mut out = Vec::new();
    for (f, j) in factors.iter().rev() {
        if *j < min_mult {
            continue;
        }
        for c in factor_roots(f)? {
            out.push((c, *j));
        }
    }
    Ok(out)
}

/// The exact real and imaginary parts of `p` as two polynomials over Q.
pub(super) fn exact_parts<F: LsqField>(
    p: &DensePoly<F>,
) -> Result<(DensePoly<RationalField>, DensePoly<RationalField>)> {
    let field = p.ring();
    let mut re = Vec::with_capacity(p.coeffs().len());
    let mut im = Vec::with_capacity(p.coeffs().len());
    for c in p.coeffs() {
        let (a, b) = field.to_rational_parts(c)?;
        re.push(a);
        im.push(b);
    }
    Ok((
        DensePoly::new(RationalField, re),
        DensePoly::new(RationalField, im),
    ))
}

/// The roots of one factor: exactly for degree 1, else certified roots of its exact value
/// (over Q, or over Q(i) for complex coefficients).
pub(super) fn factor_roots<F: LsqField>(f: &DensePoly<F>) -> Result<Vec<Centre<F::Real>>> {
    let field = f.ring().clone();
    let real = field.real_field();
    match f.degree() {
        None | Some(0) => Ok(Vec::new()),
        Some(1) => {
            let r = field.neg(&field.try_div(&f.coeff(0), &f.coeff(1))?);
            let (re, im) = field.parts(&r);
            Ok(vec![Centre { re, im }])
        }
        Some(_) => {
            let (re, im) = exact_parts(f)?;
            let bits = field.precision_bits().unwrap_or(256);
            let digits = ((bits as f64) * std::f64::consts::LOG10_2).ceil() as u32 + 2;
            let set = roots_exact_complex_with(&re, &im, &RootOptions::new(digits))?;
            let mut out = Vec::new();
            for r in &set.roots {
                let re = r.re.to_rational().unwrap_or_default();
                let im = r.im.to_rational().unwrap_or_default();
                for _ in 0..r.multiplicity {
                    out.push(Centre {
                        re: real.from_rational(&re),
                        im: real.from_rational(&im),
                    });
                }
            }
            Ok(out)
        }
    }
}

/// Refines an initial square-free decomposition `init = [(F_j, j)]` of `p` (any scale;
/// `Σ j·deg F_j = deg p`) to the nearest polynomial with exactly that structure.
///
/// # Algorithm
/// Zeng's MultRoot step II, parametrised by the square-free factors instead of the roots so
/// that it stays in the field of the coefficients (complex conjugate roots of a real
/// polynomial need no complex arithmetic; over a complex field the least squares run on the
/// real form, [`LsqQr`]):
/// minimise `‖W(∏F_j^j − P)‖₂` over the non-leading coefficients of the monic `F_j` by
/// damped Gauss–Newton. The Jacobian column of coefficient `i` of `F_j` is
/// `x^i · j·F_j^(j−1)·∏_{l≠j} F_l^l`; it has full rank exactly when the `F_j` are square-free
/// and pairwise coprime (the structure is locally a manifold). Least squares by modified
/// Gram–Schmidt; iteration stops when the residual stops decreasing. The structured
/// condition number is `1/σ_min(J)` by inverse iteration. Cost per step O(n·D²) with
/// `D = Σ deg F_j` the number of distinct roots, plus O(n²·J) for the products.
///
/// # Errors
/// [`Error::InvalidInput`] when the degrees do not add up, or `p` is constant.
///
/// ```
/// use hensel_lab::algorithms::sqf::refine_structure;
/// use hensel_lab::algorithms::approx_gcd::Weights;
/// use hensel_lab::domain::F64Field;
/// use hensel_lab::poly::DensePoly;
/// // (x - 1)^3 (x + 2) with the constant coefficient off by 1e-9
/// let p = DensePoly::new(F64Field, vec![-2.0 + 1e-9, 5.0, -3.0, -1.0, 1.0]);
/// let init = vec![
///     (DensePoly::new(F64Field, vec![1.9, 1.0]), 1),
///     (DensePoly::new(F64Field, vec![-1.01, 1.0]), 3),
/// ];
/// let fit = refine_structure(&p, &init, Weights::Normwise, 50, 256).unwrap();
/// let triple = &fit.factors.iter().find(|f| f.1 == 3).unwrap().0;
/// assert!((triple.coeff(0) + 1.0).abs() < 1e-8);
/// assert!(fit.backward_error.to_f64() < 2e-10);
/// ```
pub fn refine_structure<F: LsqField>(
    p: &DensePoly<F>,
    init: &[(DensePoly<F>, usize)],
    weights: Weights,
    max_iterations: usize,
    exact_bits: u32,
) -> Result<PejorativeFit<F>> {
    let field = p.ring().clone();
    let n = match p.degree() {
        Some(n) if n >= 1 => n,
        _ => {
            return Err(Error::invalid(
                "refining a structure of a constant polynomial",
            ));
        }
    };
    let target = p.monic()?;
    let snap = Snap::new(&field.real_field(), exact_bits);
    let mut factors: Vec<(Vec<F::Element>, usize)> = Vec::new();
    for (f, j) in init {
        if *j == 0 {
            return Err(Error::invalid("multiplicity 0 in a structure"));
        }
        match f.degree() {
            None => return Err(Error::invalid("a zero factor in a structure")),
            Some(0) => continue,
            Some(_) => factors.push((
                f.monic()?
                    .into_coeffs()
                    .into_iter()
                    .map(|c| field.snap(&snap, c))
                    .collect(),
                *j,
            )),
        }
    }
    factors.sort_by_key(|f| f.1);
    let total: usize = factors.iter().map(|(c, j)| (c.len() - 1) * j).sum();
    if total != n {
        return Err(Error::invalid(format!(
            "the structure has degree {total}, the polynomial {n}"
        )));
    }
    let w: Vec<F::Element> = weights
        .of(&field, target.coeffs())
        .into_iter()
        .map(|c| field.snap(&snap, c))
        .collect();
    let data2 = field.weighted_norm2(target.coeffs(), &w);
    let real = field.real_field();
    let pc = target.coeffs().to_vec();
    let residual = |fs: &[(Vec<F::Element>, usize)]| -> (Vec<F::Element>, Magnitude) {
        let g = product(&field, fs);
        let mut r = Vec::with_capacity(n);
        let mut acc = real.zero();
        for i in 0..n {
            let d = field.mul(&field.sub(&pc[i], &g[i]), &w[i]);
            field.add_abs2(&mut acc, &d);
            r.push(d);
        }
        (r, real.magnitude(&acc))
    };
    let (mut res, mut r2) = residual(&factors);
    let mut iterations = 0;
    let mut stalls = 0;
    let mut last_qr: Option<LsqQr<F>> = None;
    let half = field.from_rational(&Rational::from((1, 2)));
    while iterations < max_iterations && !r2.is_zero() {
        let qr = jacobian(&field, &factors, &w, n, exact_bits);
        let rhs: Vec<F::Element> = res.iter().map(|c| field.snap(&snap, c.clone())).collect();
        let (delta, _) = qr.solve(&rhs);
        last_qr = Some(qr);
        let mut step = field.one();
        let mut accepted = false;
        for _ in 0..6 {
            let mut trial = factors.clone();
            let mut pos = 0;
            for (c, _) in trial.iter_mut() {
                let d = c.len() - 1;
                for ci in c.iter_mut().take(d) {
                    let t = field.mul(&step, &delta[pos]);
                    *ci = field.snap(&snap, field.add(ci, &t));
                    pos += 1;
                }
            }
            let (nres, nr2) = residual(&trial);
            if nr2 < r2 {
                factors = trial;
                res = nres;
                let old = r2;
                r2 = nr2;
                accepted = true;
                if r2 > old * Magnitude::from_f64(0.25) {
                    stalls += 1;
                } else {
                    stalls = 0;
                }
                break;
            }
            step = field.mul(&step, &half);
        }
        iterations += 1;
        if !accepted || stalls >= 3 {
            break;
        }
    }
    let backward_error = r2.div(data2).sqrt();
    let qr = match last_qr {
        Some(q) => q,
        None => jacobian(&field, &factors, &w, n, exact_bits),
    };
    let (s2, _) = qr.sigma_min(&snap);
    let fnorm2 = factors
        .iter()
        .map(|(c, _)| field.norm2(c))
        .fold(Magnitude::ZERO, |a, b| a + b);
    let condition_absolute = Magnitude::ONE.div(s2).sqrt();
    let condition = (data2.div(s2.mul_up(fnorm2))).sqrt();
    let nearest = DensePoly::new(field.clone(), product(&field, &factors));
    Ok(PejorativeFit {
        factors: factors
            .into_iter()
            .map(|(c, j)| (DensePoly::new(field.clone(), c), j))
            .collect(),
        nearest,
        backward_error,
        condition,
        condition_absolute,
        iterations,
    })
}

/// `∏ F_j^j` as a coefficient vector.
fn product<F: LsqField>(field: &F, fs: &[(Vec<F::Element>, usize)]) -> Vec<F::Element> {
    let mut g = vec![field.one()];
    for (c, j) in fs {
        for _ in 0..*j {
            g = conv(field, &g, c);
        }
    }
    g
}

/// The QR of the weighted Jacobian of `F ↦ ∏F_j^j` (rows: coefficients 0..n−1).
fn jacobian<F: LsqField>(
    field: &F,
    fs: &[(Vec<F::Element>, usize)],
    w: &[F::Element],
    n: usize,
    exact_bits: u32,
) -> LsqQr<F> {
    let mut qr = LsqQr::new(field.clone(), exact_bits);
    for (idx, (c, j)) in fs.iter().enumerate() {
        // H_j = j·F_j^(j−1)·∏_{l≠j} F_l^l
        let mut h = vec![field.from_i64(*j as i64)];
        for (l, (cl, jl)) in fs.iter().enumerate() {
            let times = if l == idx { jl - 1 } else { *jl };
            for _ in 0..times {
                h = conv(field, &h, cl);
            }
        }
        let d = c.len() - 1;
        for i in 0..d {
            let mut col = vec![field.zero(); n];
            for (t, ht) in h.iter().enumerate() {
                if i + t < n {
                    col[i + t] = field.mul(ht, &w[i + t]);
                }
            }
            qr.push(col);
        }
    }
    qr
}
