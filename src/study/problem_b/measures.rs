//! The measures of problem B: fitted growth rates, digits lost against a reference run, and
//! the growth of the lifted coefficients by order and by parameter axis.

use super::*;
use crate::algorithms::linalg::{LineFit, fit_line};

/// A least-squares line `y ≈ intercept + slope·k` through a series indexed by the order k.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct RateFit {
    /// First order used.
    pub from_order: u32,
    /// Last order used.
    pub to_order: u32,
    /// Number of points used (orders with a value).
    pub points: usize,
    /// The slope (per order): log10 of the growth rate, or digits lost per order.
    pub slope: f64,
    /// The intercept (the value extrapolated to k = 0).
    pub intercept: f64,
    /// `10^slope`: the rate B.
    pub rate: f64,
    /// Root-mean-square residual of the fit (same units as the series).
    pub residual: f64,
}

/// Fits `values[i] ≈ intercept + slope·(first_order + i)` over the orders `from..=to` that
/// have a value. `None` with fewer than two points.
///
/// ```
/// use hensel_lab::study::problem_b::fit_rate;
/// let v: Vec<Option<f64>> = (1..=6).map(|k| Some(2.0 + 0.5 * k as f64)).collect();
/// let fit = fit_rate(&v, 1, 1, 6).unwrap();
/// assert!((fit.slope - 0.5).abs() < 1e-12 && fit.residual < 1e-12);
/// ```
pub fn fit_rate(values: &[Option<f64>], first_order: u32, from: u32, to: u32) -> Option<RateFit> {
    let pts: Vec<(f64, f64)> = values
        .iter()
        .enumerate()
        .filter_map(|(i, v)| {
            let k = first_order + i as u32;
            match v {
                Some(y) if (from..=to).contains(&k) && y.is_finite() => Some((k as f64, *y)),
                _ => None,
            }
        })
        .collect();
    let LineFit {
        slope,
        intercept,
        rms_residual: residual,
    } = fit_line(&pts)?;
    Some(RateFit {
        from_order: pts[0].0 as u32,
        to_order: pts[pts.len() - 1].0 as u32,
        points: pts.len(),
        slope,
        intercept,
        rate: 10f64.powf(slope),
        residual,
    })
}

/// Digits lost per order by a computed factor against the reference (module docs).
#[derive(Clone, Debug, Serialize)]
pub struct DigitLoss {
    /// The orders k (1..K).
    pub orders: Vec<u32>,
    /// Normwise digits lost at each order (`None` when the reference part of degree k is
    /// zero; at least [`LOSS_FLOOR`], which an exactly computed part gives).
    pub normwise: Vec<Option<f64>>,
    /// Worst coefficientwise digits lost at each order (over the reference's non-zero
    /// coefficients; at least [`LOSS_FLOOR`]).
    pub coefficientwise: Vec<Option<f64>>,
    /// Digits lost at order 0 (the initial factors: rounding of the input only), normwise.
    pub degree0: Option<f64>,
    /// Fit of the normwise digits lost against k: `slope` is digits lost per order and
    /// `rate` = `B_loss`.
    pub fit: Option<RateFit>,
    /// The same fit for the coefficientwise series.
    pub fit_coefficientwise: Option<RateFit>,
}

/// The coefficients of `p` keyed by exponent, as `bits`-bit floats (exact for inputs with at
/// most `bits` bits).
pub(super) fn coeff_map<F: ConvertExact>(
    p: &MultiPoly<F>,
    bits: u32,
) -> Result<BTreeMap<Vec<u32>, Float>> {
    let ring = p.ring();
    let mut out = BTreeMap::new();
    for (e, c) in p.terms() {
        let q = ring.to_rational(c)?;
        out.insert(e.to_vec(), Float::with_val(bits, &q));
    }
    Ok(out)
}

pub(super) fn log10_float(x: &Float) -> Option<f64> {
    if x.is_zero() {
        None
    } else {
        Some(Magnitude::from_float(x).log10())
    }
}

/// Digits lost by `computed` against `reference` at each total degree 0..=order in the
/// variables after the first (the parameters; the first variable is X), relative to the unit
/// roundoff `u` (a [`Magnitude`]: any precision, no f64 underflow; module docs for the
/// definitions). Both polynomials must have the same
/// variable list.
///
/// ```
/// use hensel_lab::domain::{F64Field, Magnitude, MpfrField, Ring};
/// use hensel_lab::poly::parse_exact;
/// use hensel_lab::study::problem_b::digits_lost;
/// let q = parse_exact("X + u/3 + u^2/7").unwrap();
/// let r = q.change_field(&MpfrField::new(300)).unwrap();
/// let c = q.change_field(&F64Field).unwrap(); // one rounding: at most u relative
/// let d = digits_lost(&c, &r, Magnitude::pow2(-53), 2).unwrap();
/// assert!(d.normwise.iter().flatten().all(|&x| x <= 0.0 && x > -2.0));
/// ```
///
/// # Errors
/// When a coefficient is not finite.
pub fn digits_lost<F: ConvertExact, R: ConvertExact>(
    computed: &MultiPoly<F>,
    reference: &MultiPoly<R>,
    u: Magnitude,
    order: u32,
) -> Result<DigitLoss> {
    let bits = 1100u32.max(reference_bits_of(reference) + 64);
    let cm = coeff_map(computed, bits)?;
    let rm = coeff_map(reference, bits)?;
    let log_u = u.log10();
    let zero = Float::with_val(bits, 0);
    let mut err = vec![Float::with_val(bits, 0); order as usize + 1];
    let mut norm = vec![Float::with_val(bits, 0); order as usize + 1];
    let mut worst: Vec<Option<f64>> = vec![None; order as usize + 1];
    for (e, c) in &rm {
        let k = u_degree(e);
        if k > order as u64 {
            continue;
        }
        let a = Float::with_val(bits, c.abs_ref());
        if a > norm[k as usize] {
            norm[k as usize] = a.clone();
        }
        let d = Float::with_val(bits, cm.get(e).unwrap_or(&zero) - c).abs();
        if d > err[k as usize] {
            err[k as usize] = d.clone();
        }
        if !a.is_zero() {
            let rel = match log10_float(&d) {
                Some(ld) => ld - Magnitude::from_float(&a).log10() - log_u,
                None => f64::NEG_INFINITY,
            };
            let w = &mut worst[k as usize];
            *w = Some(w.map_or(rel, |x: f64| x.max(rel)));
        }
    }
    for (e, c) in &cm {
        let k = u_degree(e);
        if k > order as u64 || rm.contains_key(e) {
            continue;
        }
        let d = Float::with_val(bits, c.abs_ref());
        if d > err[k as usize] {
            err[k as usize] = d;
        }
    }
    let normwise: Vec<Option<f64>> = (0..=order as usize)
        .map(|k| {
            let ln = log10_float(&norm[k])?;
            Some(log10_float(&err[k]).map_or(LOSS_FLOOR, |le| (le - ln - log_u).max(LOSS_FLOOR)))
        })
        .collect();
    let worst: Vec<Option<f64>> = worst
        .into_iter()
        .map(|w| w.map(|x| x.max(LOSS_FLOOR)))
        .collect();
    let orders: Vec<u32> = (1..=order).collect();
    let nw = normwise[1..].to_vec();
    let cw = worst[1..].to_vec();
    let from = order.div_ceil(2).max(1);
    Ok(DigitLoss {
        fit: fit_rate(&nw, 1, from, order),
        fit_coefficientwise: fit_rate(&cw, 1, from, order),
        orders,
        normwise: nw,
        coefficientwise: cw,
        degree0: normwise[0],
    })
}

/// The floor of the digits-lost measures: an error below a tenth of the unit roundoff (an
/// exactly computed coefficient, or one correctly rounded) counts as −1.
pub const LOSS_FLOOR: f64 = -1.0;

/// `log10 max_α |a_α − b_α| / |b_α|` over the non-zero coefficients of `b` (a coefficient
/// of `a` where `b` has none counts relative to `b`'s max-norm); `None` when equal.
pub(super) fn max_relative_deviation<F: ConvertExact, R: ConvertExact>(
    a: &MultiPoly<F>,
    b: &MultiPoly<R>,
) -> Result<Option<f64>> {
    let bits = 2200;
    let am = coeff_map(a, bits)?;
    let bm = coeff_map(b, bits)?;
    let zero = Float::with_val(bits, 0);
    let norm = bm
        .values()
        .map(|c| Float::with_val(bits, c.abs_ref()))
        .fold(zero.clone(), |x, y| if y > x { y } else { x });
    let mut worst: Option<f64> = None;
    let keys: std::collections::BTreeSet<&Vec<u32>> = am.keys().chain(bm.keys()).collect();
    for e in keys {
        let x = am.get(e).unwrap_or(&zero);
        let y = bm.get(e).unwrap_or(&zero);
        let d = Float::with_val(bits, x - y).abs();
        let scale = if y.is_zero() {
            norm.clone()
        } else {
            Float::with_val(bits, y.abs_ref())
        };
        if let (Some(ld), Some(ls)) = (log10_float(&d), log10_float(&scale)) {
            let r = ld - ls;
            worst = Some(worst.map_or(r, |w| w.max(r)));
        }
    }
    Ok(worst)
}

pub(super) fn reference_bits_of<R: NumericRing>(p: &MultiPoly<R>) -> u32 {
    let u = p.ring().unit_roundoff();
    if u.is_zero() {
        2048
    } else {
        (-u.log2()).ceil().max(53.0) as u32
    }
}

pub(super) fn refit(d: &mut DigitLoss, from: u32, to: u32) {
    d.fit = fit_rate(&d.normwise, 1, from, to);
    d.fit_coefficientwise = fit_rate(&d.coefficientwise, 1, from, to);
}

/// Coefficient growth of one lifted factor, measured in the reference run.
#[derive(Clone, Debug, Serialize)]
pub struct FactorGrowth {
    /// The orders k (1..K).
    pub orders: Vec<u32>,
    /// `log10 max|coefficient|` of the part of total degree k in the parameters (all powers
    /// of X); `None` for a zero part.
    pub log10_norms: Vec<Option<f64>>,
    /// Fit of `log10_norms` against k: `rate` = `B_growth`.
    pub fit: Option<RateFit>,
    /// The same restricted to each parameter axis (the coefficients of `X^j·u_i^k`: the
    /// factor with the other parameters set to zero).
    pub axes: Vec<AxisGrowth>,
}

/// Coefficient growth along one parameter axis, with the nearest singularities there.
#[derive(Clone, Debug, Serialize)]
pub struct AxisGrowth {
    /// The parameter.
    pub param: String,
    /// `log10 max_j |coefficient of X^j·param^k|`, k = 1..K.
    pub log10_norms: Vec<Option<f64>>,
    /// Fit against k: `rate` = directional growth rate.
    pub fit: Option<RateFit>,
    /// |param*| of the nearest branch point on this axis between a cluster root and a
    /// cofactor root (`None` if none was found or the search was off).
    pub branch_point_distance: Option<f64>,
    /// `1/branch_point_distance`: the predicted rate.
    pub predicted_rate: Option<f64>,
    /// The rate a fit over the same orders would give for coefficients `k^(−3/2)·d^(−k)`
    /// (a square-root branch point at distance d): `predicted_rate ·
    /// 10^(−1.5·slope of log10 k)`.
    pub predicted_fit_rate: Option<f64>,
    /// |param*| of the nearest cluster–cofactor branch point on this axis of `F̃ = F − R`,
    /// the polynomial the split actually factors (see [`ClusterSplit::lifted_branch_points`]).
    pub lifted_branch_point_distance: Option<f64>,
    /// `sqrt_branch_correction / lifted_branch_point_distance`: the fitted rate predicted by
    /// that branch point.
    pub lifted_predicted_fit_rate: Option<f64>,
    /// |param*| of the nearest crossing on this axis between a cluster root and a cofactor
    /// root (only on the [`ProblemBOptions::crossing_axes`] for crossings of Lat with Lon).
    pub crossing_distance: Option<f64>,
}

/// `10^(−1.5·slope)` with `slope` the least-squares slope of `log10 k` over `from..=to`:
/// the factor by which the `k^(−3/2)` of a square-root branch point lowers a fitted rate.
///
/// ```
/// use hensel_lab::study::problem_b::sqrt_branch_correction;
/// let c = sqrt_branch_correction(7, 14);
/// assert!((c - 0.8632).abs() < 1e-4);
/// ```
pub fn sqrt_branch_correction(from: u32, to: u32) -> f64 {
    let v: Vec<Option<f64>> = (from..=to).map(|k| Some((k as f64).log10())).collect();
    fit_rate(&v, from, from, to).map_or(1.0, |f| 10f64.powf(-1.5 * f.slope))
}

pub(super) fn growth_of<F: NumericField>(
    p: &MultiPoly<F>,
    order: u32,
    from: u32,
    params: &[&str],
) -> FactorGrowth {
    let mut total = vec![Magnitude::ZERO; order as usize + 1];
    let mut axes = vec![vec![Magnitude::ZERO; order as usize + 1]; params.len()];
    for (e, c) in p.terms() {
        let k = u_degree(e);
        if k == 0 || k > order as u64 {
            continue;
        }
        let m = p.ring().magnitude(c);
        total[k as usize] = total[k as usize].max(m);
        let nz: Vec<usize> = (1..e.len()).filter(|&i| e[i] > 0).collect();
        if nz.len() == 1 {
            let a = &mut axes[nz[0] - 1][k as usize];
            *a = a.max(m);
        }
    }
    let logs = |v: &[Magnitude]| -> Vec<Option<f64>> {
        v[1..]
            .iter()
            .map(|m| if m.is_zero() { None } else { Some(m.log10()) })
            .collect()
    };
    let log10_norms = logs(&total);
    FactorGrowth {
        orders: (1..=order).collect(),
        fit: fit_rate(&log10_norms, 1, from, order),
        log10_norms,
        axes: params
            .iter()
            .zip(&axes)
            .map(|(name, v)| {
                let l = logs(v);
                AxisGrowth {
                    param: name.to_string(),
                    fit: fit_rate(&l, 1, from, order),
                    log10_norms: l,
                    branch_point_distance: None,
                    predicted_rate: None,
                    predicted_fit_rate: None,
                    lifted_branch_point_distance: None,
                    lifted_predicted_fit_rate: None,
                    crossing_distance: None,
                }
            })
            .collect(),
    }
}
