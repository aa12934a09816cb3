//! The multiplicity structure at a noise level of a polynomial with complex coefficients
//! ([`squarefree_at_noise_complex`]): the counterpart of
//! [`squarefree_at_noise`](super::squarefree_at_noise) over the complex fields, with its
//! candidates from Zeng's GCD chain over the complex field and from the clusters of the
//! polynomial's roots.

#![allow(clippy::type_complexity)]

use super::noise::{
    COARSE_MARGIN, CandidateSource, NEIGHBOUR_SEEDS, NEIGHBOUR_WORK, NoiseOptions, NoiseSqf,
    NoisyStructure, SEED_MAX_BACKWARD_ERROR, also_within, best_within, by_error, gcd_candidates,
    keep_best,
};
use super::refine::{PejorativeFit, exact_parts, refine_structure, roots_of_factors};
use super::structure::factor_from_roots;
use super::{Centre, finite_of_degree_two};
use crate::algorithms::linalg::{LsqField, LsqQr, RealOf, Snap, conv, rounding_floor};
use crate::algorithms::roots::{RootOptions, roots_exact_complex_with};
use crate::domain::{ComplexF64Field, ConvertExact, Magnitude, NumericRing, RealField, Ring};
use crate::error::{Error, Result};
use crate::poly::DensePoly;
use num_complex::Complex64;
use rug::Complex;

/// The most clusterings proposed: the levels of the roots' single-linkage tree with the
/// largest gaps (the next merge distance over the last one merged).
const MAX_CLUSTERINGS: usize = 12;

/// The decimal digits to which the roots of the data are computed for clustering.
const CLUSTER_DIGITS: u32 = 8;

/// The multiplicity structure of `p` (complex coefficients) at the noise level `opts.noise`.
///
/// # Algorithm
/// Candidates: Zeng's multiplicity identification over the complex field
/// ([`identify_multiplicities`](super::identify_multiplicities), the GCD chain with its rank
/// decisions against θ) with each growth factor of
/// [`CHAIN_GROWTH_FACTORS`](super::CHAIN_GROWTH_FACTORS) and the residue method on one θ-GCD
/// of `(p, p')` ([`detect_structure`](super::detect_structure)), in complex f64 when θ is far
/// above its rounding; and the **clusterings of the roots**: the roots
/// of `p` (certified, [`roots_exact_complex_with`]; an unresolved cluster counts with its
/// multiplicity) joined by single linkage in the distance `|z − w|/max(1, |z|, |w|)`; the
/// 11 levels of the tree followed by the largest gaps (the next merge distance over the last
/// one) and the level with everything merged each give one structure, their clusters
/// corrected by Lloyd's reassignment to the nearest mean, each cluster a root of its size at
/// its mean; then the **neighbours** of the closest structures, best first
/// (one unit of multiplicity moved to a root from one of its three nearest roots, or the
/// two merged), as multiple as the best structure within θ, within the same work bound as
/// over the reals. Each candidate is fitted by Gauss–Newton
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
        keep_best(
            fits,
            fitted_structure(&target, p, fit, source, opts, accept)?,
        );
        Ok(())
    };
    // the GCD chains and the residues decide numerical ranks against θ: in complex f64 when
    // θ is far above its rounding (only the fits in the working field), in the working field
    // when f64 is not accurate enough or when nothing multiple came out within θ
    let coarse = coarse_complex_copy(&target, accept);
    let from_coarse = coarse.is_some();
    match &coarse {
        Some(p64) => {
            for (init, source) in gcd_candidates(p64, accept, opts)? {
                consider(&factors_in(&field, &init)?, source, &mut fits)?;
            }
        }
        None => {
            for (init, source) in gcd_candidates(&target, accept, opts)? {
                consider(&init, source, &mut fits)?;
            }
        }
    }
    let points = data_roots(&target)?;
    for clusters in clusterings(&points) {
        let init = factors_of_clusters(&field, &clusters)?;
        consider(&init, CandidateSource::Clusters, &mut fits)?;
    }
    if from_coarse
        && !fits
            .iter()
            .any(|f| f.backward_error <= accept && f.excess() > 0)
    {
        for (init, source) in gcd_candidates(&target, accept, opts)? {
            consider(&init, source, &mut fits)?;
        }
    }
    fits.sort_by(by_error);
    // the neighbours of the closest structures fitted: a root given to the wrong one of two
    // nearby clusters ([7, 7, 4, 2] for [8, 6, 4, 2]) or two clusters that are one; closest
    // seed first, only proposals as multiple as the best structure within θ
    let mut seeded: Vec<Vec<usize>> = Vec::new();
    let mut fitted = 0;
    let max_neighbours = NEIGHBOUR_WORK / ((n + 1) * (n + 1));
    'seeds: while seeded.len() < NEIGHBOUR_SEEDS {
        let least = fits
            .iter()
            .filter(|f| f.backward_error <= accept)
            .map(|f| f.excess())
            .max()
            .unwrap_or(0)
            .max(1);
        let Some(seed) = fits
            .iter()
            .filter(|f| {
                f.excess() >= least
                    && f.backward_error < Magnitude::from_f64(SEED_MAX_BACKWARD_ERROR)
                    && !seeded.contains(&f.structure)
            })
            .min_by(|a, b| by_error(a, b))
        else {
            break;
        };
        seeded.push(seed.structure.clone());
        let centres = centres_of(&field, &seed.roots)?;
        for proposal in transfers_and_merges(&centres) {
            let excess: usize = proposal.iter().map(|(_, m)| m - 1).sum();
            if excess < least {
                continue;
            }
            if fitted >= max_neighbours {
                break 'seeds;
            }
            fitted += 1;
            let init = factors_of_clusters(&field, &proposal)?;
            consider(&init, CandidateSource::Transfer, &mut fits)?;
        }
        fits.sort_by(by_error);
    }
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
    let also_within_noise = also_within(&fits, &answer, accept);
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

/// `p` in complex f64 when numerical rank decisions against `accept` lose nothing there (as
/// [`coarse_copy`](super::noise) over the reals): the field is more precise than f64,
/// `accept ≥ COARSE_MARGIN·(n + 1)·2⁻⁵³` and every nonzero part of a coefficient is a normal
/// f64. `None` otherwise.
fn coarse_complex_copy<K: LsqField>(
    p: &DensePoly<K>,
    accept: Magnitude,
) -> Option<DensePoly<ComplexF64Field>> {
    let field = p.ring();
    let real = field.real_field();
    let n = p.degree().unwrap_or(0);
    if field.precision_bits().is_some_and(|b| b <= 53) {
        return None;
    }
    let u53 = ComplexF64Field.unit_roundoff();
    if accept < u53 * Magnitude::from_f64(COARSE_MARGIN * (n + 1) as f64) {
        return None;
    }
    let mut c = Vec::with_capacity(n + 1);
    for a in p.coeffs() {
        let (re, im) = field.parts(a);
        let part = |x: &RealOf<K>| -> Option<f64> {
            let v = real.to_f64(x);
            let zero = real.sign(x) == 0;
            (v.is_finite() && (zero || (1e-280..=1e280).contains(&v.abs()))).then_some(v)
        };
        c.push(Complex64::new(part(&re)?, part(&im)?));
    }
    Some(DensePoly::new(ComplexF64Field, c))
}

/// Initial factors found in complex f64, in the working field.
fn factors_in<K: LsqField>(
    field: &K,
    init: &[(DensePoly<ComplexF64Field>, usize)],
) -> Result<Vec<(DensePoly<K>, usize)>> {
    init.iter()
        .map(|(f, m)| {
            let c = f
                .coeffs()
                .iter()
                .map(|z| {
                    let (re, im) = ComplexF64Field.to_rational_parts(z)?;
                    field.from_rational_parts(&re, &im)
                })
                .collect::<Result<Vec<_>>>()?;
            Ok((DensePoly::new(field.clone(), c), *m))
        })
        .collect()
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
    // the levels after `k < count − 1` merges, ranked by the gap to merge k + 1; the last
    // level (everything merged: one root of multiplicity n) is always proposed, last
    let mut levels: Vec<(f64, usize)> = Vec::new();
    for k in 1..merges.len() {
        let (here, next) = (merges[k - 1].0, merges[k].0);
        let gap = if here > 0.0 {
            next / here
        } else if next > 0.0 {
            f64::INFINITY
        } else {
            continue;
        };
        levels.push((gap, k));
    }
    levels.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    levels.truncate(MAX_CLUSTERINGS - 1);
    levels.push((0.0, merges.len()));
    levels
        .into_iter()
        .map(|(_, k)| {
            let mut sets = UnionFind::new(count);
            for &(_, i, j) in &merges[..k] {
                sets.union(i, j);
            }
            let mut label: Vec<usize> = (0..count).map(|i| sets.find(i)).collect();
            lloyd(&xy, &mut label);
            let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
            for (i, l) in label.iter().enumerate() {
                groups.entry(*l).or_default().push(i);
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

/// At most this many reassignment rounds in [`lloyd`].
const LLOYD_ROUNDS: usize = 10;

/// Lloyd's reassignment of a clustering of the points `xy` (labels, one per point): each
/// point to the cluster with the nearest mean, means recomputed, until nothing moves (at
/// most [`LLOYD_ROUNDS`] rounds; a cluster that would become empty keeps its points). Single
/// linkage chains: a point of one cluster that lies closest to a point of another one is
/// joined to it; by the means it comes back.
fn lloyd(xy: &[(f64, f64)], label: &mut [usize]) {
    for _ in 0..LLOYD_ROUNDS {
        let mut sums: std::collections::BTreeMap<usize, (f64, f64, usize)> = Default::default();
        for (p, l) in xy.iter().zip(label.iter()) {
            let e = sums.entry(*l).or_insert((0.0, 0.0, 0));
            e.0 += p.0;
            e.1 += p.1;
            e.2 += 1;
        }
        let means: Vec<(usize, f64, f64)> = sums
            .iter()
            .map(|(l, (x, y, c))| (*l, x / *c as f64, y / *c as f64))
            .collect();
        let mut sizes: std::collections::BTreeMap<usize, usize> =
            sums.iter().map(|(l, v)| (*l, v.2)).collect();
        let mut moved = false;
        for (i, p) in xy.iter().enumerate() {
            let best = means
                .iter()
                .min_by(|a, b| {
                    let da = (p.0 - a.1).hypot(p.1 - a.2);
                    let db = (p.0 - b.1).hypot(p.1 - b.2);
                    da.total_cmp(&db)
                })
                .map(|m| m.0);
            if let Some(b) = best
                && b != label[i]
                && sizes[&label[i]] > 1
            {
                *sizes.entry(label[i]).or_default() -= 1;
                *sizes.entry(b).or_default() += 1;
                label[i] = b;
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
}

/// How many nearest other roots each root exchanges multiplicity with, or merges with, in
/// [`transfers_and_merges`].
const NEAREST: usize = 3;

/// The centres of a fitted structure's roots as MPC numbers (at the field's precision).
fn centres_of<K: LsqField>(
    field: &K,
    roots: &[(Centre<K::Real>, usize)],
) -> Result<Vec<(Complex, usize)>> {
    let real = field.real_field();
    let bits = root_bits(field);
    roots
        .iter()
        .map(|(z, m)| {
            let re = real.to_rational(&z.re)?;
            let im = real.to_rational(&z.im)?;
            Ok((Complex::with_val(bits, (&re, &im)), *m))
        })
        .collect()
}

/// The neighbours of a structure with the distinct roots `roots`: for each root and each of
/// its [`NEAREST`] nearest other roots, one unit of multiplicity moved from the other root
/// to it (the centres kept), and the two merged into one root at their weighted mean.
fn transfers_and_merges(roots: &[(Complex, usize)]) -> Vec<Vec<(Complex, usize)>> {
    let count = roots.len();
    let xy: Vec<(f64, f64)> = roots
        .iter()
        .map(|(z, _)| (z.real().to_f64(), z.imag().to_f64()))
        .collect();
    let mut out = Vec::new();
    let mut merged: Vec<(usize, usize)> = Vec::new();
    for i in 0..count {
        let mut others: Vec<(f64, usize)> = (0..count)
            .filter(|&j| j != i)
            .map(|j| ((xy[i].0 - xy[j].0).hypot(xy[i].1 - xy[j].1), j))
            .collect();
        others.sort_by(|a, b| a.0.total_cmp(&b.0));
        for &(_, j) in others.iter().take(NEAREST) {
            if roots[j].1 >= 2 {
                let mut moved = roots.to_vec();
                moved[i].1 += 1;
                moved[j].1 -= 1;
                out.push(moved);
            }
            let pair = (i.min(j), i.max(j));
            if !merged.contains(&pair) {
                merged.push(pair);
                let (a, b) = (&roots[pair.0], &roots[pair.1]);
                let total = a.1 + b.1;
                let prec = a.0.prec().0;
                let mut mean = Complex::with_val(prec, &a.0 * a.1 as u32);
                mean += Complex::with_val(prec, &b.0 * b.1 as u32);
                mean /= total as u32;
                let mut next: Vec<(Complex, usize)> = roots
                    .iter()
                    .enumerate()
                    .filter(|&(k, _)| k != pair.0 && k != pair.1)
                    .map(|(_, r)| r.clone())
                    .collect();
                next.push((mean, total));
                out.push(next);
            }
        }
    }
    out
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
    by_size
        .into_iter()
        .map(|(m, zs)| Ok((factor_from_roots(field, &zs)?, m)))
        .collect()
}

/// The distinct roots of the fitted factors with their multiplicities ([`roots_of_factors`]),
/// also as elements of the field.
fn fitted_roots<K: LsqField>(
    factors: &[(DensePoly<K>, usize)],
) -> Result<Vec<(K::Element, Centre<K::Real>, usize)>> {
    let Some(field) = factors.first().map(|(f, _)| f.ring().clone()) else {
        return Ok(Vec::new());
    };
    let real = field.real_field();
    roots_of_factors(factors, 1)?
        .into_iter()
        .map(|(c, m)| {
            let z =
                field.from_rational_parts(&real.to_rational(&c.re)?, &real.to_rational(&c.im)?)?;
            Ok((z, c, m))
        })
        .collect()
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
