//! The multiplicity structure at a noise level of a polynomial with complex coefficients
//! ([`squarefree_at_noise_complex`]): the counterpart of
//! [`squarefree_at_noise`](super::squarefree_at_noise) over the complex fields, with its
//! candidates from Zeng's GCD chain over the complex field and from the clusters of the
//! polynomial's roots.

#![allow(clippy::type_complexity)]

use super::noise::{
    CHAIN_GROWTH_FACTORS, CandidateSource, NoiseOptions, NoiseSqf, NoisyStructure, best_within,
};
use super::refine::{PejorativeFit, refine_structure};
use super::structure::identify_multiplicities;
use super::{Centre, finite_of_degree_two};
use crate::algorithms::linalg::{LsqField, LsqQr, Snap, conv, rounding_floor};
use crate::algorithms::roots::{RootOptions, roots_exact_complex_with};
use crate::domain::{Magnitude, NumericRing, RationalField, RealField, Ring};
use crate::error::{Error, Result};
use crate::poly::DensePoly;
use rug::Complex;

/// A level of the roots' single-linkage tree is proposed as a clustering when the next merge
/// distance is at least this factor above the last one merged (a gap in the distances).
const CLUSTER_GAP: f64 = 2.0;

/// The most clusterings proposed, largest gaps first.
const MAX_CLUSTERINGS: usize = 12;

/// The decimal digits to which the roots of the data are computed for clustering.
const CLUSTER_DIGITS: u32 = 8;

/// The multiplicity structure of `p` (complex coefficients) at the noise level `opts.noise`.
///
/// # Algorithm
/// Candidates: Zeng's multiplicity identification over the complex field
/// ([`identify_multiplicities`], the GCD chain with its rank decisions against θ) with each
/// growth factor of [`CHAIN_GROWTH_FACTORS`]; and the **clusterings of the roots**: the roots
/// of `p` (certified, [`roots_exact_complex_with`]; an unresolved cluster counts with its
/// multiplicity) joined by single linkage in the distance `|z − w|/max(1, |z|, |w|)`, every
/// level of the tree followed by a gap (the next merge at least [`CLUSTER_GAP`] times
/// farther) giving one structure, each cluster a root of its size at its mean — up to
/// [`MAX_CLUSTERINGS`] levels, largest gaps first. Each candidate is fitted by Gauss–Newton
/// on its pejorative manifold ([`refine_structure`], complex least squares in real form),
/// the leading coefficient refitted as a free complex scalar, and judged by its backward
/// error; the answer is chosen as over the reals (largest excess within θ, ties by
/// condition). The condition number is that of the distinct roots as complex unknowns.
/// The tolerance ladder is not computed (`ladder` is `None`). Cost: three GCD chains
/// (O(n⁴) operations of the real form at most), one root isolation of `p`, one fit per
/// candidate and a root isolation of each fitted factor.
///
/// # Errors
/// [`Error::InvalidInput`] for a polynomial of degree < 2; [`Error::NotRepresentable`] for a
/// non-finite coefficient; [`Error::Interrupted`] when a progress sink stops it.
///
/// ```
/// use hensel_lab::algorithms::sqf::{NoiseOptions, squarefree_at_noise_complex};
/// use hensel_lab::domain::{ComplexF64Field, Magnitude};
/// use hensel_lab::poly::DensePoly;
/// use num_complex::Complex64 as C;
/// // (x - i)^3 (x - 2) = x^4 - (2 + 3i) x^3 + (-3 + 6i) x^2 + (6 + i) x - 2i, perturbed by 1e-11
/// let c = [C::new(1e-11, -2.0), C::new(6.0, 1.0), C::new(-3.0, 6.0 + 3e-11), C::new(-2.0, -3.0), C::new(1.0, 0.0)];
/// let p = DensePoly::new(ComplexF64Field, c.to_vec());
/// let a = squarefree_at_noise_complex(&p, &NoiseOptions::new(Magnitude::from_f64(1e-9))).unwrap();
/// assert_eq!(a.answer.structure, vec![3, 1]);
/// let (z, m) = &a.answer.roots[0];
/// assert_eq!(*m, 3);
/// assert!(z.re.abs() < 1e-6 && (z.im - 1.0).abs() < 1e-6);
/// ```
pub fn squarefree_at_noise_complex<K: LsqField>(
    p: &DensePoly<K>,
    opts: &NoiseOptions,
) -> Result<NoiseSqf<K>> {
    let field = p.ring().clone();
    let n = finite_of_degree_two(p, "the multiplicity structure at a noise level")?;
    let target = p.monic()?;
    let floor = rounding_floor(&field, opts.exact_bits, n + 1);
    let accept = opts.noise.max(floor);
    let mut fits: Vec<NoisyStructure<K>> = Vec::new();
    let mut candidates = 0usize;
    let mut consider = |init: &[(DensePoly<K>, usize)],
                        source: CandidateSource,
                        fits: &mut Vec<NoisyStructure<K>>|
     -> Result<()> {
        candidates += 1;
        let fit = match refine_structure(
            &target,
            init,
            opts.weights,
            opts.max_iterations,
            opts.exact_bits,
        ) {
            Ok(f) => f,
            Err(Error::InvalidInput(_)) => return Ok(()),
            Err(e) => return Err(e),
        };
        let s = fitted_structure(&target, p, fit, source, opts, accept)?;
        match fits.iter_mut().find(|f| f.structure == s.structure) {
            Some(f) => {
                if s.backward_error < f.backward_error {
                    let first = f.source;
                    *f = s;
                    f.source = first;
                }
            }
            None => fits.push(s),
        }
        Ok(())
    };
    for growth in CHAIN_GROWTH_FACTORS {
        if let Some(init) =
            identify_multiplicities(&target, accept, growth, opts.weights, opts.exact_bits)?
        {
            consider(&init, CandidateSource::GcdChain { growth }, &mut fits)?;
        }
    }
    let points = data_roots(&target)?;
    for clusters in clusterings(&points) {
        let init = factors_of_clusters(&field, &clusters)?;
        consider(&init, CandidateSource::Clusters, &mut fits)?;
    }
    let by_error = |a: &NoisyStructure<K>, b: &NoisyStructure<K>| {
        a.backward_error
            .partial_cmp(&b.backward_error)
            .unwrap_or(std::cmp::Ordering::Equal)
    };
    fits.sort_by(by_error);
    let answer = match best_within(&fits, accept) {
        Some(i) => fits.remove(i),
        None => {
            fits.retain(|f| f.excess() > 0);
            let fit = refine_structure(
                &target,
                &[(target.clone(), 1)],
                opts.weights,
                opts.max_iterations,
                opts.exact_bits,
            )?;
            candidates += 1;
            fitted_structure(&target, p, fit, CandidateSource::Simple, opts, accept)?
        }
    };
    let also_within_noise = if answer.excess() > 0 {
        fits.iter()
            .filter(|f| f.excess() == answer.excess() && f.backward_error <= accept)
            .map(|f| f.structure.clone())
            .collect()
    } else {
        Vec::new()
    };
    Ok(NoiseSqf {
        noise: opts.noise,
        working: target,
        weights: opts.weights,
        rounding_floor: floor,
        answer,
        also_within_noise,
        alternatives: fits,
        candidates,
        ladder: None,
        precision_bits: field.precision_bits(),
    })
}

/// The working precision of the root computations on exact parts: the field's, at least 64
/// bits.
fn root_bits<K: NumericRing>(field: &K) -> u32 {
    field.precision_bits().unwrap_or(256).max(64)
}

/// The exact real and imaginary parts of `p` as two polynomials over Q.
fn exact_parts<K: LsqField>(
    p: &DensePoly<K>,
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

/// The roots of `p` (every root counted with its multiplicity), to [`CLUSTER_DIGITS`]
/// digits where the root isolation reaches them; an unresolved cluster is its centre
/// repeated.
fn data_roots<K: LsqField>(p: &DensePoly<K>) -> Result<Vec<Complex>> {
    let bits = root_bits(p.ring());
    let (re, im) = exact_parts(p)?;
    let opts = RootOptions::new(CLUSTER_DIGITS).precision(bits, 4 * bits);
    let set = roots_exact_complex_with(&re, &im, &opts)?;
    let mut out = Vec::new();
    for r in &set.roots {
        for _ in 0..r.multiplicity {
            out.push(Complex::with_val(bits, (&r.re, &r.im)));
        }
    }
    Ok(out)
}

/// The clusterings of `points` at the gaps of their single-linkage tree (see
/// [`squarefree_at_noise_complex`]): each a list of `(mean, size)`, at least one cluster of
/// size ≥ 2, largest gap first.
fn clusterings(points: &[Complex]) -> Vec<Vec<(Complex, usize)>> {
    let count = points.len();
    if count < 2 {
        return Vec::new();
    }
    let xy: Vec<(f64, f64)> = points
        .iter()
        .map(|z| (z.real().to_f64(), z.imag().to_f64()))
        .collect();
    let mut edges: Vec<(f64, usize, usize)> = Vec::with_capacity(count * (count - 1) / 2);
    for i in 0..count {
        for j in (i + 1)..count {
            let d = (xy[i].0 - xy[j].0).hypot(xy[i].1 - xy[j].1);
            let scale = 1f64.max(xy[i].0.hypot(xy[i].1)).max(xy[j].0.hypot(xy[j].1));
            edges.push((d / scale, i, j));
        }
    }
    edges.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Kruskal: the merges of the single-linkage tree, in order
    let mut sets = UnionFind::new(count);
    let mut merges: Vec<(f64, usize, usize)> = Vec::with_capacity(count - 1);
    for &(d, i, j) in &edges {
        if sets.union(i, j) {
            merges.push((d, i, j));
        }
    }
    // the levels followed by a gap: after `k` merges, when merge k + 1 is CLUSTER_GAP times
    // farther than merge k (the last level, everything merged, needs no gap)
    let mut levels: Vec<(f64, usize)> = Vec::new();
    for k in 1..=merges.len() {
        let here = merges[k - 1].0;
        let gap = match merges.get(k) {
            Some(next) if here > 0.0 => next.0 / here,
            Some(next) if next.0 > 0.0 => f64::INFINITY,
            Some(_) => continue,
            None => f64::INFINITY,
        };
        if gap >= CLUSTER_GAP {
            levels.push((gap, k));
        }
    }
    levels.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    levels.truncate(MAX_CLUSTERINGS);
    levels
        .into_iter()
        .map(|(_, k)| {
            let mut sets = UnionFind::new(count);
            for &(_, i, j) in &merges[..k] {
                sets.union(i, j);
            }
            let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
            for i in 0..count {
                groups.entry(sets.find(i)).or_default().push(i);
            }
            groups
                .into_values()
                .map(|members| {
                    let prec = points[members[0]].prec().0;
                    let mut sum = Complex::new(prec);
                    for &i in &members {
                        sum += &points[i];
                    }
                    (sum / members.len() as u32, members.len())
                })
                .collect()
        })
        .collect()
}

/// Disjoint sets of `0..n` with path halving.
struct UnionFind {
    parent: Vec<usize>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind {
            parent: (0..n).collect(),
        }
    }

    fn find(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    /// Joins the sets of `i` and `j`; false when they were one already.
    fn union(&mut self, i: usize, j: usize) -> bool {
        let (a, b) = (self.find(i), self.find(j));
        if a == b {
            return false;
        }
        self.parent[a] = b;
        true
    }
}

/// The square-free factors `F_j = ∏_{size = j} (x − mean)` of a clustering, in `field`.
fn factors_of_clusters<K: LsqField>(
    field: &K,
    clusters: &[(Complex, usize)],
) -> Result<Vec<(DensePoly<K>, usize)>> {
    let mut by_size: std::collections::BTreeMap<usize, Vec<Complex>> = Default::default();
    for (z, m) in clusters {
        by_size.entry(*m).or_default().push(z.clone());
    }
    let mut out = Vec::new();
    for (m, zs) in by_size {
        let prec = zs[0].prec().0;
        let mut c = vec![Complex::with_val(prec, 1)];
        for z in &zs {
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
                (Some(re), Some(im)) => field.from_rational_parts(&re, &im),
                _ => Err(Error::NotRepresentable(
                    "a non-finite root of the data".into(),
                )),
            })
            .collect::<Result<Vec<_>>>()?;
        out.push((DensePoly::new(field.clone(), coeffs), m));
    }
    Ok(out)
}

/// The distinct roots of the fitted factors with their multiplicities, multiplicity
/// descending, then by real part: as elements of the field and as centres in its real field.
fn fitted_roots<K: LsqField>(
    factors: &[(DensePoly<K>, usize)],
) -> Result<Vec<(K::Element, Centre<K::Real>, usize)>> {
    let mut out = Vec::new();
    for (f, j) in factors {
        let field = f.ring().clone();
        let real = field.real_field();
        let centre = |z: &K::Element| -> Result<Centre<K::Real>> {
            let (re, im) = field.to_rational_parts(z)?;
            Ok(Centre {
                re: real.from_rational(&re),
                im: real.from_rational(&im),
            })
        };
        match f.degree() {
            None | Some(0) => {}
            Some(1) => {
                let z = field.neg(&field.try_div(&f.coeff(0), &f.coeff(1))?);
                let c = centre(&z)?;
                out.push((z, c, *j));
            }
            Some(_) => {
                let bits = root_bits(&field);
                let digits = ((bits as f64) * std::f64::consts::LOG10_2).ceil() as u32 + 2;
                let (re, im) = exact_parts(f)?;
                let set = roots_exact_complex_with(&re, &im, &RootOptions::new(digits))?;
                for r in &set.roots {
                    let (Some(a), Some(b)) = (r.re.to_rational(), r.im.to_rational()) else {
                        return Err(Error::NotRepresentable("a non-finite root".into()));
                    };
                    let z = field.from_rational_parts(&a, &b)?;
                    let c = Centre {
                        re: real.from_rational(&a),
                        im: real.from_rational(&b),
                    };
                    for _ in 0..r.multiplicity {
                        out.push((z.clone(), c.clone(), *j));
                    }
                }
            }
        }
    }
    let real = factors.first().map(|(f, _)| f.ring().real_field());
    if let Some(real) = real {
        out.sort_by(|a, b| {
            b.2.cmp(&a.2).then_with(|| {
                real.to_f64(&a.1.re)
                    .total_cmp(&real.to_f64(&b.1.re))
                    .then(real.to_f64(&a.1.im).total_cmp(&real.to_f64(&b.1.im)))
            })
        });
    }
    Ok(out)
}

/// The fit as a [`NoisyStructure`]: the leading coefficient refitted (a complex scalar), the
/// roots and their condition.
fn fitted_structure<K: LsqField>(
    target: &DensePoly<K>,
    p: &DensePoly<K>,
    fit: PejorativeFit<K>,
    source: CandidateSource,
    opts: &NoiseOptions,
    accept: Magnitude,
) -> Result<NoisyStructure<K>> {
    let field = target.ring().clone();
    let real = field.real_field();
    let snap = Snap::new(&real, opts.exact_bits);
    let w: Vec<K::Element> = opts
        .weights
        .of(&field, target.coeffs())
        .into_iter()
        .map(|c| field.snap(&snap, c))
        .collect();
    // the free scalar c minimising ‖W(c·g − P)‖₂: c = ⟨Wg, WP⟩/⟨Wg, Wg⟩ (Hermitian)
    let g = fit.nearest.coeffs();
    let pc = target.coeffs();
    let mut num = field.zero();
    let mut den = real.zero();
    for i in 0..pc.len() {
        let wg = field.mul(&w[i], &g[i]);
        let wp = field.mul(&w[i], &pc[i]);
        field.mul_add_assign(&mut num, &field.conj(&wg), &wp);
        field.add_abs2(&mut den, &wg);
    }
    let c = field.try_div(&num, &field.from_real(&den))?;
    let resid: Vec<K::Element> = (0..pc.len())
        .map(|i| field.sub(&field.mul(&c, &g[i]), &pc[i]))
        .collect();
    let data2 = field.weighted_norm2(pc, &w);
    let beta_scaled = field.weighted_norm2(&resid, &w).div(data2).sqrt();
    let (backward_error, c) = if beta_scaled < fit.backward_error {
        (beta_scaled, c)
    } else {
        (fit.backward_error, field.one())
    };
    let roots = fitted_roots(&fit.factors)?;
    let mut structure: Vec<usize> = roots.iter().map(|(_, _, m)| *m).collect();
    structure.sort_unstable_by(|a, b| b.cmp(a));
    let condition_absolute = root_condition(target, &w, &roots, opts.exact_bits);
    let znorm2 = roots
        .iter()
        .map(|(z, _, _)| field.norm2(std::slice::from_ref(z)))
        .fold(Magnitude::ZERO, |a, b| a + b);
    let condition = if znorm2.is_zero() {
        condition_absolute * data2.sqrt()
    } else {
        condition_absolute * data2.sqrt().div(znorm2.sqrt())
    };
    let attainable_digits = if condition.is_infinite() {
        0.0
    } else {
        (-(condition * accept).log10()).max(0.0)
    };
    Ok(NoisyStructure {
        structure,
        roots: roots.into_iter().map(|(_, c, m)| (c, m)).collect(),
        factors: fit.factors,
        leading: field.mul(&p.leading(), &c),
        backward_error,
        condition,
        condition_absolute,
        attainable_digits,
        iterations: fit.iterations,
        source,
    })
}

/// `‖J⁺‖₂ = 1/σ_min(W·J)` for the Jacobian `J` of the distinct roots (complex unknowns) ↦
/// the non-leading coefficients of `∏(x − z_i)^{m_i}`: the root `z` of multiplicity `m`
/// gives the column `−m·(x − z)^{m−1}·r(x)`, `r` the product of the other roots' factors.
/// Infinite when `J` is numerically singular.
fn root_condition<K: LsqField>(
    target: &DensePoly<K>,
    w: &[K::Element],
    roots: &[(K::Element, Centre<K::Real>, usize)],
    exact_bits: u32,
) -> Magnitude {
    let field = target.ring().clone();
    let n = target.degree().unwrap_or(0);
    let mut qr = LsqQr::new(field.clone(), exact_bits);
    for (idx, (_, _, m)) in roots.iter().enumerate() {
        let mut h = vec![field.neg(&field.from_i64(*m as i64))];
        for (l, (zl, _, ml)) in roots.iter().enumerate() {
            let times = if l == idx { ml - 1 } else { *ml };
            let lin = [field.neg(zl), field.one()];
            for _ in 0..times {
                h = conv(&field, &h, &lin);
            }
        }
        let col: Vec<K::Element> = (0..n)
            .map(|i| {
                h.get(i)
                    .map_or_else(|| field.zero(), |x| field.mul(x, &w[i]))
            })
            .collect();
        qr.push(col);
    }
    if qr.is_empty() {
        return Magnitude::ZERO;
    }
    let (s2, _) = qr.sigma_min(&Snap::new(&field.real_field(), exact_bits));
    if s2.is_zero() {
        Magnitude::INFINITY
    } else {
        Magnitude::ONE.div(s2).sqrt()
    }
}

/// The structures (cluster sizes, descending) of the clusterings of points given in f64,
/// for the tests.
#[cfg(test)]
fn clusters_of(points: &[(f64, f64)]) -> Vec<Vec<usize>> {
    let pts: Vec<Complex> = points
        .iter()
        .map(|&(a, b)| Complex::with_val(64, (a, b)))
        .collect();
    clusterings(&pts)
        .into_iter()
        .map(|c| {
            let mut s: Vec<usize> = c.iter().map(|(_, m)| *m).collect();
            s.sort_unstable_by(|a, b| b.cmp(a));
            s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three tight groups far apart: the level with the largest gap is the three groups.
    #[test]
    fn clusters_at_the_largest_gap_first() {
        let mut pts = Vec::new();
        for k in 0..4 {
            let t = k as f64 * std::f64::consts::FRAC_PI_2;
            pts.push((1.0 + 1e-3 * t.cos(), 1e-3 * t.sin()));
        }
        for k in 0..3 {
            let t = k as f64 * 2.0;
            pts.push((-2.0 + 1e-3 * t.cos(), 3.0 + 1e-3 * t.sin()));
        }
        pts.push((0.0, -5.0));
        let levels = clusters_of(&pts);
        assert_eq!(levels[0], vec![4, 3, 1], "{levels:?}");
    }

    #[test]
    fn coincident_points_are_one_cluster() {
        let pts = [(0.5, 0.5), (0.5, 0.5), (3.0, 0.0)];
        let levels = clusters_of(&pts);
        assert!(levels.contains(&vec![2, 1]), "{levels:?}");
    }
}
