//! Detection of a multiplicity structure at a tolerance: the residue method on one ε-GCD of
//! `(p, p')`, and Zeng's GCD chain ([`detect_structure`]).

#![allow(clippy::type_complexity)]

use super::mpfr_precision;
use super::refine::factor_roots;
use crate::algorithms::approx_gcd::{ApproxGcdOptions, Weights, approx_gcd, approx_gcd_of_degree};
use crate::algorithms::linalg::LsqField;
use crate::domain::{ConvertExact, Magnitude};
use crate::error::{Error, Result};
use crate::poly::DensePoly;
use rug::Complex;

/// An initial square-free decomposition of `p` at tolerance `tol` (not yet refined; see
/// [`refine_structure`](super::refine_structure)): factors `[(F_j, j)]`, `deg F_j > 0`, or `None` when no consistent
/// structure was found.
///
/// # Algorithm
/// First the **residue method**: one ε-GCD `u` of `(p, p')` ([`approx_gcd`] with the given
/// weights) with cofactors `p ≈ u·v`, `p' ≈ u·w`. Then `p'/p ≈ w/v = Σ m_i/(x − z_i)` over the
/// distinct roots `z_i` of `v`, so the multiplicity of `z_i` is the residue
/// `m_i = w(z_i)/v'(z_i)`; the `m_i` must round to positive integers adding up to `deg p`,
/// and `F_j = ∏_{m_i = j} (x − z_i)`. Only one GCD is needed, so an inaccurate GCD of a later
/// level cannot spoil the structure. If the residues are not consistent, the same with the
/// ε-GCDs of up to four lower degrees (the pair `(p, p')` can be close to pairs with a GCD of
/// a degree that no polynomial near `p` has), and finally **Zeng's GCD chain**
/// `u₀ = p`, `uᵢ = ε-gcd(uᵢ₋₁, uᵢ₋₁')`, `vᵢ = uᵢ₋₁/uᵢ` (`deg vᵢ` roots have multiplicity
/// `≥ i`), `F_i = vᵢ/vᵢ₊₁`. Cost: one (resp. at most `deg p`) approximate GCDs of O(n³) at
/// most, plus the certified roots of `v`.
///
/// # Errors
/// As [`approx_gcd`].
pub fn detect_structure<F: LsqField>(
    p: &DensePoly<F>,
    tol: Magnitude,
    weights: Weights,
    exact_bits: u32,
) -> Result<Option<Vec<(DensePoly<F>, usize)>>> {
    if p.degree().is_none_or(|d| d == 0) {
        return Ok(Some(Vec::new()));
    }
    let u = p.monic()?;
    let mut opts = ApproxGcdOptions::new(1e-10)
        .with_tolerance(tol)
        .with_weights(weights);
    opts.exact_bits = exact_bits;
    let g = approx_gcd(&u, &u.derivative(), &opts)?;
    if g.degree == 0 {
        return Ok(Some(vec![(u, 1)]));
    }
    if let Some(f) = residue_structure(&u, &g.cofactors.0, &g.cofactors.1)? {
        return Ok(Some(f));
    }
    // the pair (p, p') may be close to pairs with a GCD of too high a degree that no single
    // polynomial has: try a few lower degrees
    let du = u.derivative();
    for k in (g.degree.saturating_sub(4).max(1)..g.degree).rev() {
        let h = approx_gcd_of_degree(&u, &du, k, &opts)?;
        if h.backward_error > tol.max(h.rounding_floor) {
            continue;
        }
        if let Some(f) = residue_structure(&u, &h.cofactors.0, &h.cofactors.1)? {
            return Ok(Some(f));
        }
    }
    gcd_chain_structure(p, tol, weights, exact_bits)
}

/// The residue method of [`detect_structure`].
fn residue_structure<F: LsqField>(
    p: &DensePoly<F>,
    v: &DensePoly<F>,
    w: &DensePoly<F>,
) -> Result<Option<Vec<(DensePoly<F>, usize)>>> {
    let field = p.ring().clone();
    let n = p.degree().unwrap_or(0);
    let prec = mpfr_precision(&field, 256);
    let real = field.real_field();
    let to_c = |q: &DensePoly<F>| -> Result<Vec<Complex>> {
        q.coeffs()
            .iter()
            .map(|c| Ok(Complex::with_val(prec, field.to_rational_parts(c)?)))
            .collect()
    };
    let eval = |c: &[Complex], z: &Complex| -> Complex {
        let mut acc = Complex::new(prec);
        for a in c.iter().rev() {
            acc = Complex::with_val(prec, &acc * z) + a;
        }
        acc
    };
    let wc = to_c(w)?;
    let dv = to_c(&v.derivative())?;
    let roots = match factor_roots(&v.monic()?) {
        Ok(r) => r,
        Err(_) => return Ok(None),
    };
    let mut groups: std::collections::BTreeMap<usize, Vec<Complex>> = Default::default();
    let mut total = 0;
    for z in &roots {
        let zc = Complex::with_val(prec, (real.to_rational(&z.re)?, real.to_rational(&z.im)?));
        let d = eval(&dv, &zc);
        if d.is_zero() {
            return Ok(None);
        }
        let m = Complex::with_val(prec, eval(&wc, &zc) / &d);
        let re = m.real().to_f64();
        let im = m.imag().to_f64();
        let k = re.round();
        if !(k >= 1.0 && (re - k).abs() < 0.3 && im.abs() < 0.3) {
            return Ok(None);
        }
        let k = k as usize;
        total += k;
        groups.entry(k).or_default().push(zc);
    }
    if total != n || groups.keys().all(|&k| k == 1) {
        return Ok(None);
    }
    let mut out = Vec::new();
    for (k, zs) in groups {
        // over a real field conjugate roots share their residue, so the product is real
        out.push((factor_from_roots(&field, &zs)?, k));
    }
    Ok(Some(out))
}

/// `∏ (x − z)` over the roots `zs` (MPC, at least one), in `field`: over a real field the
/// real parts of the coefficients (the roots come in conjugate pairs, the imaginary parts are
/// rounding), over a complex field both parts, each rounded once.
pub(super) fn factor_from_roots<F: LsqField>(field: &F, zs: &[Complex]) -> Result<DensePoly<F>> {
    let prec = zs.first().map_or(64, |z| z.prec().0);
    let mut c = vec![Complex::with_val(prec, 1)];
    for z in zs {
        let mut next = vec![Complex::new(prec); c.len() + 1];
        for (i, a) in c.iter().enumerate() {
            next[i + 1] += a;
            next[i] -= Complex::with_val(prec, a * z);
        }
        c = next;
    }
    let coeffs = c
        .iter()
        .map(|a| match (a.real().to_rational(), a.imag().to_rational()) {
            (Some(re), Some(_)) if !field.is_complex() => Ok(field.from_rational(&re)),
            (Some(re), Some(im)) => field.from_rational_parts(&re, &im),
            _ => Err(Error::NotRepresentable("a non-finite root".into())),
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(DensePoly::new(field.clone(), coeffs))
}

/// Zeng's GCD chain of [`detect_structure`] (the tolerance the same at every level).
fn gcd_chain_structure<F: LsqField>(
    p: &DensePoly<F>,
    tol: Magnitude,
    weights: Weights,
    exact_bits: u32,
) -> Result<Option<Vec<(DensePoly<F>, usize)>>> {
    identify_multiplicities(p, tol, 1.0, weights, exact_bits)
}

/// Zeng's multiplicity identification at the noise level `noise`: an initial square-free
/// decomposition `[(F_j, j)]` of `p` (not yet refined), or `None` when the chain is not
/// consistent.
///
/// # Algorithm
/// The GCD chain `u₀ = p/lc(p)`, `uᵢ = θᵢ-gcd(uᵢ₋₁, uᵢ₋₁')` with `θᵢ = noise·growthⁱ⁻¹`
/// ([`approx_gcd`]: the numerical rank of the Sylvester matrices decided against `θᵢ`, the
/// GCD accepted when its Gauss–Newton backward error is at most `θᵢ`); `vᵢ = uᵢ₋₁/uᵢ` has
/// one root per distinct root of multiplicity `≥ i`, so `F_i = vᵢ/vᵢ₊₁`. The tolerance grows
/// along the chain because `uᵢ` is itself computed, not data (Zeng's MultRoot uses a growth
/// factor of 100). `weights` apply to the first GCD (of the data); the later levels are
/// decided normwise, since their inputs are computed (a coefficient that is zero in exact
/// arithmetic is a rounding residue there, which coefficientwise weights would pin). The
/// chain is inconsistent when a `vᵢ₊₁` has a higher degree than `vᵢ`.
/// Cost: at most `deg p` approximate GCDs, O(n³) each.
///
/// # Errors
/// As [`approx_gcd`]; [`Error::InvalidInput`] for a growth factor below 1.
///
/// ```
/// use hensel_lab::algorithms::sqf::identify_multiplicities;
/// use hensel_lab::algorithms::approx_gcd::Weights;
/// use hensel_lab::domain::{F64Field, Magnitude};
/// use hensel_lab::poly::DensePoly;
/// // (x - 1)^3 (x + 2)^2 = x^5 + x^4 - 5x^3 - x^2 + 8x - 4, the constant term off by 1e-12
/// let p = DensePoly::new(F64Field, vec![-4.0 + 1e-12, 8.0, -1.0, -5.0, 1.0, 1.0]);
/// let f = identify_multiplicities(&p, Magnitude::from_f64(1e-10), 100.0, Weights::Coefficientwise, 256)
///     .unwrap()
///     .unwrap();
/// let mut structure: Vec<usize> = f.iter().map(|(_, j)| *j).collect();
/// structure.sort();
/// assert_eq!(structure, vec![2, 3]);
/// ```
pub fn identify_multiplicities<F: LsqField>(
    p: &DensePoly<F>,
    noise: Magnitude,
    growth: f64,
    weights: Weights,
    exact_bits: u32,
) -> Result<Option<Vec<(DensePoly<F>, usize)>>> {
    let field = p.ring().clone();
    if !(growth >= 1.0 && growth.is_finite()) {
        return Err(Error::invalid(format!(
            "the tolerance growth of the GCD chain must be a number >= 1, not {growth}"
        )));
    }
    if p.degree().is_none_or(|d| d == 0) {
        return Ok(Some(Vec::new()));
    }
    let mut u = p.monic()?;
    let mut vs: Vec<DensePoly<F>> = Vec::new();
    let mut tol = noise;
    let mut level = 0u64;
    while let Some(d) = u.degree() {
        if d == 0 {
            break;
        }
        if d == 1 {
            vs.push(u.clone());
            break;
        }
        crate::progress::report("approximate sqf: GCD chain level", level, d as u64)?;
        // only u₀ is data: the later uᵢ are computed, and a coefficient that is zero in
        // exact arithmetic comes out as a rounding residue that coefficientwise weights
        // would forbid to move, so the chain after its first level is decided normwise
        let level_weights = if level == 0 {
            weights
        } else {
            Weights::Normwise
        };
        let mut opts = ApproxGcdOptions::new(1e-10)
            .with_tolerance(tol)
            .with_weights(level_weights);
        opts.exact_bits = exact_bits;
        let g = approx_gcd(&u, &u.derivative(), &opts)?;
        let v = g.cofactors.0.monic()?;
        vs.push(v);
        if g.degree == 0 {
            break;
        }
        u = g.gcd;
        tol = tol * Magnitude::from_f64(growth);
        level += 1;
    }
    for pair in vs.windows(2) {
        if pair[1].degree() > pair[0].degree() {
            return Ok(None);
        }
    }
    let one = DensePoly::constant(field.clone(), field.one());
    let mut out = Vec::new();
    for i in 0..vs.len() {
        let next = vs.get(i + 1).unwrap_or(&one);
        let (q, _) = vs[i].div_rem(next)?;
        if q.degree().is_some_and(|d| d > 0) {
            out.push((q.monic()?, i + 1));
        }
    }
    Ok(Some(out))
}
