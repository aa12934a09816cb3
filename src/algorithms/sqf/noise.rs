//! The multiplicity structure of a polynomial whose coefficients are known to a noise level
//! θ ([`squarefree_at_noise`]): the structure of highest multiplicity within backward error
//! θ, its roots fitted on the pejorative manifold, their structure-preserving condition
//! number and the digits the data can give them.

#![allow(clippy::type_complexity)]

use super::refine::{PejorativeFit, roots_of_factors};
use super::structure::{detect_structure, identify_multiplicities};
use super::{
    ApproxSqf, Centre, SqfOptions, approx_squarefree, finite_of_degree_two, refine_structure,
};
use crate::algorithms::approx_gcd::Weights;
use crate::algorithms::linalg::{
    LsqField, Mgs, Snap, conv, rounding_floor, weighted_norm2_squared,
};
use crate::domain::{F64Field, Magnitude, NumericRing, RealField};
use crate::error::{Error, Result};
use crate::poly::DensePoly;

/// The growth factors of the tolerance along Zeng's GCD chain that are tried, each giving
/// one candidate ([`identify_multiplicities`]): the same tolerance at every level, Zeng's
/// MultRoot default 100, and 10⁴ for chains whose later GCDs are ill conditioned.
pub const CHAIN_GROWTH_FACTORS: [f64; 3] = [1.0, 100.0, 1e4];

/// How many structures (best first) have their neighbours proposed ([`repartitions`],
/// [`offset_splits`]).
pub(super) const NEIGHBOUR_SEEDS: usize = 8;

/// The work of the neighbour proposals at most, in fits times `(n + 1)²` (a fit costs about
/// that): 200 fits at degree 19, 31 at degree 50, 2 at degree 200.
pub(super) const NEIGHBOUR_WORK: usize = 80_000;

/// A fit whose backward error is above this (it removes less than half of the data's norm)
/// is no evidence of where its roots are, and seeds no neighbours.
pub(super) const SEED_MAX_BACKWARD_ERROR: f64 = 0.5;

/// The distances (relative to `max(1, |z|)`) at which a multiple root is split in two.
const SPLIT_OFFSETS: [f64; 3] = [1e-2, 1e-3, 1e-4];

/// A run of roots (real roots and conjugate pairs) is a group of close roots when its span is
/// at most this fraction of its distance to the nearest other root (and of `max(1, |z|)`).
const GROUP_SEPARATION: f64 = 0.5;

/// The most points (real roots or conjugate pairs) in one group re-partitioned by
/// [`repartitions`].
const MAX_GROUP: usize = 4;

/// Options of [`squarefree_at_noise`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseOptions {
    /// The noise level θ: the largest relative backward error (weighted 2-norm of `weights`)
    /// of an accepted structure. Zero for exact data (the rounding floor of the field then
    /// decides).
    pub noise: Magnitude,
    /// The norm of the noise: [`Weights::Coefficientwise`] (the default: every coefficient
    /// known to relative accuracy θ) or [`Weights::Normwise`] (the coefficient vector known
    /// to relative accuracy θ in the 2-norm); [`Weights::Hybrid`] is accepted too.
    pub weights: Weights,
    /// Gauss–Newton iterations per candidate (at most).
    pub max_iterations: usize,
    /// For exact fields: the precision of the rounded iterates.
    pub exact_bits: u32,
    /// Also compute the tolerance ladder at θ ([`approx_squarefree`], unscaled, same
    /// weights); its structures are candidates too (default `true`).
    pub ladder: bool,
}

impl NoiseOptions {
    /// Default options at the noise level `noise` (coefficientwise, 50 iterations, the
    /// ladder on).
    pub fn new(noise: Magnitude) -> Self {
        NoiseOptions {
            noise,
            weights: Weights::Coefficientwise,
            max_iterations: 50,
            exact_bits: 256,
            ladder: true,
        }
    }

    /// The same options with other weights.
    pub fn with_weights(mut self, weights: Weights) -> Self {
        self.weights = weights;
        self
    }

    /// The same options with or without the tolerance ladder.
    pub fn with_ladder(mut self, ladder: bool) -> Self {
        self.ladder = ladder;
        self
    }
}

/// Where a candidate structure came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CandidateSource {
    /// Zeng's GCD chain with this growth factor of the tolerance per level.
    GcdChain {
        /// The factor by which the tolerance grows per level of the chain.
        growth: f64,
    },
    /// The residue method on one θ-GCD of `(p, p')` ([`detect_structure`]).
    Residues,
    /// A rung of the tolerance ladder at θ.
    Ladder,
    /// A multiple root of one of the closest structures split into two nearby roots
    /// (`offset_splits`).
    Split,
    /// A group of close roots of one of the closest structures merged, or re-partitioned
    /// into two roots with the group's mean and variance (`repartitions`).
    Repartition,
    /// One unit of multiplicity moved between two nearby roots of one of the closest
    /// structures, or two nearby roots merged (complex coefficients,
    /// [`squarefree_at_noise_complex`](super::squarefree_at_noise_complex)).
    Transfer,
    /// A clustering of the data's roots (complex coefficients,
    /// [`squarefree_at_noise_complex`](super::squarefree_at_noise_complex)).
    Clusters,
    /// No multiple root: the data themselves (all roots simple, backward error 0).
    Simple,
}

impl CandidateSource {
    /// A short name for reports: `gcd-chain-100`, `residues`, `ladder`, `split`,
    /// `repartition`, `transfer`, `clusters`, `simple`.
    pub fn name(&self) -> String {
        match self {
            CandidateSource::GcdChain { growth } => format!("gcd-chain-{growth}"),
            CandidateSource::Residues => "residues".into(),
            CandidateSource::Ladder => "ladder".into(),
            CandidateSource::Split => "split".into(),
            CandidateSource::Repartition => "repartition".into(),
            CandidateSource::Transfer => "transfer".into(),
            CandidateSource::Clusters => "clusters".into(),
            CandidateSource::Simple => "simple".into(),
        }
    }
}

/// One multiplicity structure fitted to the data: the nearest polynomial with exactly that
/// structure that Gauss–Newton reached, its roots and their conditioning.
#[derive(Clone, Debug)]
pub struct NoisyStructure<F: LsqField> {
    /// Every distinct root's multiplicity, descending.
    pub structure: Vec<usize>,
    /// The distinct roots with their multiplicities (multiplicity descending, then by real
    /// part), in the input's variable; their parts are in the real field of `F`.
    pub roots: Vec<(Centre<F::Real>, usize)>,
    /// The square-free factors `F_j` (monic), ascending `j`: the nearest polynomial is
    /// `leading · ∏ F_j^j`.
    pub factors: Vec<(DensePoly<F>, usize)>,
    /// The leading coefficient of the nearest polynomial (the input's, refitted: a free
    /// scalar of the least-squares problem).
    pub leading: F::Element,
    /// The relative backward error `‖W(leading·∏F_j^j − p)‖₂/‖W p‖₂` (weights of the
    /// options, from the coefficients of `p`).
    pub backward_error: Magnitude,
    /// The structure-preserving condition number of the roots, relative:
    /// `κ = ‖J⁺‖₂·‖W p̂‖₂/‖z‖₂` with `J` the weighted Jacobian of the roots `z` (distinct,
    /// a conjugate pair counted once by its real and imaginary parts) ↦ the coefficients of
    /// `∏(x − z_i)^{m_i}`: to first order a relative data change θ moves the roots by at most
    /// `κ·θ` relatively (`p̂ = p/lc(p)`).
    pub condition: Magnitude,
    /// The absolute version `‖J⁺‖₂`: a weighted change `‖W δp̂‖₂` moves the roots by at most
    /// about `‖J⁺‖₂·‖W δp̂‖₂`.
    pub condition_absolute: Magnitude,
    /// `−log10(κ·θ)` (θ the noise, or the rounding floor when it is larger), at least 0: the
    /// relative accuracy of the roots the data allow, in decimal digits.
    pub attainable_digits: f64,
    /// Gauss–Newton iterations of the fit.
    pub iterations: usize,
    /// Where the candidate came from (the first source that reached this fit).
    pub source: CandidateSource,
}

impl<F: LsqField> NoisyStructure<F> {
    /// `Σ (m_i − 1)`: how far the structure is from all roots simple (the codimension of
    /// its pejorative manifold).
    pub fn excess(&self) -> usize {
        self.structure.iter().map(|m| m - 1).sum()
    }
}

/// The answer of [`squarefree_at_noise`].
#[derive(Clone, Debug)]
pub struct NoiseSqf<F: LsqField> {
    /// The noise level θ of the options.
    pub noise: Magnitude,
    /// The polynomial the backward errors refer to: the input made monic, `p/lc(p)`.
    pub working: DensePoly<F>,
    /// The weights of the noise and of the backward errors.
    pub weights: Weights,
    /// Residuals at or below this count as zero (rounding level of the working field).
    pub rounding_floor: Magnitude,
    /// The structure of highest multiplicity (lowest-dimensional pejorative manifold) whose
    /// nearest polynomial lies within θ; all roots simple when none is.
    pub answer: NoisyStructure<F>,
    /// The other structures with a multiple root that were fitted, each the best fit of its
    /// structure, ascending backward error (within θ or not).
    pub alternatives: Vec<NoisyStructure<F>>,
    /// The other structures with as many distinct roots as the answer whose backward errors
    /// lie within θ too (multiplicities descending; closest first). The data do not decide
    /// between them and the answer: the number of distinct roots is determined, how the
    /// multiplicity is shared among them is not. Empty when the answer is the only one.
    pub also_within_noise: Vec<Vec<usize>>,
    /// Candidates fitted (all sources).
    pub candidates: usize,
    /// The tolerance ladder at θ (unscaled, the same weights), when the options ask for it.
    pub ladder: Option<ApproxSqf<F>>,
    /// Working precision in bits (`None` for exact arithmetic).
    pub precision_bits: Option<u32>,
}

/// The multiplicity structure of `p` at the noise level `opts.noise`.
///
/// # Algorithm
/// Candidates: Zeng's multiplicity identification ([`identify_multiplicities`], the GCD
/// chain with the rank decisions against θ) with each growth factor of
/// [`CHAIN_GROWTH_FACTORS`], the residue method at θ ([`detect_structure`]), the rungs of
/// the tolerance ladder at θ ([`approx_squarefree`] without scaling, the same weights), and
/// the neighbours of the closest structures, best first (splits of their multiple roots in
/// two and re-partitions of their groups of close roots: nearby multiple roots that the
/// GCDs merge or share out wrongly), as multiple as the best structure within θ. Each
/// candidate is fitted by Gauss–Newton on its pejorative manifold ([`refine_structure`],
/// monic), the leading coefficient then refitted as a free scalar, and judged by its
/// backward error. The answer is the structure of largest excess `Σ(m_i − 1)` with backward
/// error `≤ max(θ, rounding floor)` (ties: backward errors within 1 % count as equal, then
/// the smaller condition number wins; the other structures of that excess within θ are
/// reported in `also_within_noise`); its roots are those of the fitted factors, with the structure-preserving condition number from the roots'
/// Jacobian. Cost: three GCD chains (O(n⁴) field operations at most), the ladder, one
/// Gauss–Newton fit per candidate and a certified root isolation of each fitted factor.
///
/// # Errors
/// [`Error::InvalidInput`] for a polynomial of degree < 2 or a negative noise;
/// [`Error::NotRepresentable`] for a non-finite coefficient; [`Error::Interrupted`] when a
/// progress sink stops it.
///
/// ```
/// use hensel_lab::algorithms::sqf::{NoiseOptions, squarefree_at_noise};
/// use hensel_lab::domain::{Magnitude, MpfrField, RealField};
/// use hensel_lab::poly::DensePoly;
/// let r = MpfrField::new(96);
/// // (x - 1)^3 (x + 2) = x^4 - x^3 - 3x^2 + 5x - 2, every coefficient off by up to 1e-10
/// let c = [-2.0 * (1.0 + 7e-11), 5.0 * (1.0 - 3e-11), -3.0, -1.0 * (1.0 + 9e-11), 1.0];
/// let p = DensePoly::new(r, c.iter().map(|&x| r.from_f64(x).unwrap()).collect());
/// let a = squarefree_at_noise(&p, &NoiseOptions::new(Magnitude::from_f64(1e-10))).unwrap();
/// assert_eq!(a.answer.structure, vec![3, 1]);
/// let (z, m) = &a.answer.roots[0];
/// assert_eq!(*m, 3);
/// assert!((r.to_f64(&z.re) - 1.0).abs() < 1e-8);
/// assert!(a.answer.backward_error.to_f64() <= 1e-10);
/// assert!(a.answer.attainable_digits > 5.0);
/// ```
pub fn squarefree_at_noise<F: RealField>(
    p: &DensePoly<F>,
    opts: &NoiseOptions,
) -> Result<NoiseSqf<F>> {
    let field = p.ring().clone();
    let n = finite_of_degree_two(p, "the multiplicity structure at a noise level")?;
    let target = p.monic()?;
    let floor = rounding_floor(&field, opts.exact_bits, n + 1);
    let accept = opts.noise.max(floor);
    let mut fits: Vec<NoisyStructure<F>> = Vec::new();
    let mut candidates = 0usize;
    let mut consider = |init: &[(DensePoly<F>, usize)],
                        source: CandidateSource,
                        fits: &mut Vec<NoisyStructure<F>>|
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
    // the GCD chains and the residues decide numerical ranks against θ: in f64 when θ is far
    // above the rounding of f64 (the dominant cost, ~20 times cheaper than MPFR), only the
    // fits in the working field; in the working field when f64 is not accurate enough or
    // when nothing multiple came out within θ
    let low = coarse_candidates(&target, accept, opts)?;
    let coarse = low.is_some();
    match low {
        Some(list) => {
            for (init, source) in list {
                let init = factors_from_f64(&field, &init)?;
                consider(&init, source, &mut fits)?;
            }
        }
        None => {
            for (init, source) in gcd_candidates(&target, accept, opts)? {
                consider(&init, source, &mut fits)?;
            }
        }
    }
    let ladder = if opts.ladder {
        let mut lo = SqfOptions::new(1e-3)
            .with_tolerance(accept)
            .with_scale(false)
            .with_weights(opts.weights);
        lo.max_iterations = opts.max_iterations;
        lo.exact_bits = opts.exact_bits;
        lo.coarse_detection = true;
        let ladder = approx_squarefree(p, &lo)?;
        for s in &ladder.structures {
            consider(&s.factors, CandidateSource::Ladder, &mut fits)?;
        }
        Some(ladder)
    } else {
        None
    };
    if coarse
        && !fits
            .iter()
            .any(|f| f.backward_error <= accept && f.excess() > 0)
    {
        for (init, source) in gcd_candidates(&target, accept, opts)? {
            consider(&init, source, &mut fits)?;
        }
    }
    fits.sort_by(by_error);
    // the neighbours of the closest structures: multiple roots closer than the GCDs resolve
    // (a 10- and a 5-fold root 1e-3 apart) come out merged ([15, 4]) or with their
    // multiplicity shared wrongly ([14, 4, 1], [13, 4, 1, 1]): split the multiple roots and
    // re-partition the groups of close roots of the closest structures, each proposal judged
    // like any candidate; best first, the closest structure not yet used being the next
    // seed, since a neighbour can need a neighbour in turn ([15, 2, 2] → [15, 4] →
    // [10, 5, 4]). Only proposals as multiple as the best structure within θ are fitted: a
    // less multiple one cannot change the answer.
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
        // best first: the closest structure not yet a seed
        let Some(seed) = fits.iter().find(|f| {
            f.excess() >= least
                && f.backward_error < Magnitude::from_f64(SEED_MAX_BACKWARD_ERROR)
                && !seeded.contains(&f.structure)
        }) else {
            break;
        };
        seeded.push(seed.structure.clone());
        let roots = seed.roots.clone();
        let proposals = repartitions(&field, &roots)?
            .into_iter()
            .map(|r| (r, CandidateSource::Repartition))
            .chain(
                offset_splits(&field, &roots)?
                    .into_iter()
                    .map(|r| (r, CandidateSource::Split)),
            );
        for (roots, source) in proposals {
            let excess: usize = roots.iter().map(|(_, m)| m - 1).sum();
            if excess < least {
                continue;
            }
            if fitted >= max_neighbours {
                break 'seeds;
            }
            fitted += 1;
            consider(&factors_of_roots(&field, &roots), source, &mut fits)?;
        }
        fits.sort_by(by_error);
    }
    fits.sort_by(by_error);
    let best = best_within(&fits, accept);
    let answer = match best {
        Some(i) => fits.remove(i),
        None => {
            // no multiple root within θ: the data themselves, every root simple (fitted last,
            // only when it is the answer: it needs all n roots)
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
        ladder,
        precision_bits: field.precision_bits(),
    })
}

/// Adds the fit `s` to `fits`, or replaces the fit of the same structure when `s` is closer
/// (keeping the source that first reached the structure).
pub(super) fn keep_best<F: LsqField>(fits: &mut Vec<NoisyStructure<F>>, s: NoisyStructure<F>) {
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
}

/// Ascending backward error.
pub(super) fn by_error<F: LsqField>(
    a: &NoisyStructure<F>,
    b: &NoisyStructure<F>,
) -> std::cmp::Ordering {
    a.backward_error
        .partial_cmp(&b.backward_error)
        .unwrap_or(std::cmp::Ordering::Equal)
}

/// The structures of `fits` with as many distinct roots as `answer` (a multiple one) that lie
/// within `accept` too ([`NoiseSqf::also_within_noise`]); empty for an all-simple answer.
pub(super) fn also_within<F: LsqField>(
    fits: &[NoisyStructure<F>],
    answer: &NoisyStructure<F>,
    accept: Magnitude,
) -> Vec<Vec<usize>> {
    if answer.excess() == 0 {
        return Vec::new();
    }
    fits.iter()
        .filter(|f| f.excess() == answer.excess() && f.backward_error <= accept)
        .map(|f| f.structure.clone())
        .collect()
}

/// Backward errors within this fraction above the smallest one count as equal when
/// structures of the same dimension are ranked (the fits' own accuracy does not separate
/// them): the better conditioned structure is then the answer.
pub const BACKWARD_ERROR_TIE: f64 = 1e-2;

/// The index of the answer among `fits`: of the structures with a multiple root and
/// backward error `≤ accept`, the pejorative manifold of lowest dimension (fewest distinct
/// roots, i.e. largest excess); among those the smallest backward error, backward errors
/// within [`BACKWARD_ERROR_TIE`] of each other counting as equal; among equal ones the
/// smallest condition number. `None` when no multiple structure lies within `accept`.
pub(super) fn best_within<F: LsqField>(
    fits: &[NoisyStructure<F>],
    accept: Magnitude,
) -> Option<usize> {
    let inside = |f: &&NoisyStructure<F>| f.backward_error <= accept && f.excess() > 0;
    let excess = fits.iter().filter(inside).map(|f| f.excess()).max()?;
    let lowest = fits
        .iter()
        .filter(inside)
        .filter(|f| f.excess() == excess)
        .map(|f| f.backward_error)
        .fold(Magnitude::INFINITY, |a, b| a.min(b));
    let tie = lowest * Magnitude::from_f64(1.0 + BACKWARD_ERROR_TIE);
    fits.iter()
        .enumerate()
        .filter(|(_, f)| inside(f) && f.excess() == excess && f.backward_error <= tie)
        .min_by(|(_, a), (_, b)| {
            a.condition
                .partial_cmp(&b.condition)
                .unwrap_or(std::cmp::Ordering::Equal)
                .then(
                    a.backward_error
                        .partial_cmp(&b.backward_error)
                        .unwrap_or(std::cmp::Ordering::Equal),
                )
        })
        .map(|(i, _)| i)
}

/// The structures the GCD chains ([`identify_multiplicities`], each growth factor of
/// [`CHAIN_GROWTH_FACTORS`]) and the residue method ([`detect_structure`]) find at the
/// tolerance `accept`, as initial factors with their source.
pub(super) fn gcd_candidates<G: LsqField>(
    p: &DensePoly<G>,
    accept: Magnitude,
    opts: &NoiseOptions,
) -> Result<Vec<(Vec<(DensePoly<G>, usize)>, CandidateSource)>> {
    let mut out = Vec::new();
    for growth in CHAIN_GROWTH_FACTORS {
        if let Some(init) =
            identify_multiplicities(p, accept, growth, opts.weights, opts.exact_bits)?
        {
            out.push((init, CandidateSource::GcdChain { growth }));
        }
    }
    if let Some(init) = detect_structure(p, accept, opts.weights, opts.exact_bits)? {
        out.push((init, CandidateSource::Residues));
    }
    Ok(out)
}

/// How far above the rounding of f64 (`(n + 1)·2⁻⁵³`) the tolerance must be for the
/// candidates to be generated in f64 ([`coarse_candidates`]).
pub(super) const COARSE_MARGIN: f64 = 100.0;

/// [`gcd_candidates`] computed in f64 ([`coarse_copy`]), when that loses nothing; `None`
/// otherwise. Only the candidates' initial factors come from f64: the fits run in the working
/// field.
fn coarse_candidates<F: RealField>(
    p: &DensePoly<F>,
    accept: Magnitude,
    opts: &NoiseOptions,
) -> Result<Option<Vec<(Vec<(DensePoly<F64Field>, usize)>, CandidateSource)>>> {
    match coarse_copy(p, accept) {
        Some(p64) => gcd_candidates(&p64, accept, opts).map(Some),
        None => Ok(None),
    }
}

/// `p` in f64, when numerical rank decisions against the tolerance `accept` lose nothing
/// there: the field of `p` is more precise than f64 (or exact), `accept ≥ COARSE_MARGIN·(n +
/// 1)·2⁻⁵³` (far above the rounding of f64) and every coefficient is a normal f64 (no
/// overflow, no underflow). `None` otherwise.
pub(super) fn coarse_copy<F: RealField>(
    p: &DensePoly<F>,
    accept: Magnitude,
) -> Option<DensePoly<F64Field>> {
    let field = p.ring();
    let n = p.degree().unwrap_or(0);
    if field.precision_bits().is_some_and(|b| b <= 53) {
        return None;
    }
    let u53 = F64Field.unit_roundoff();
    if accept < u53 * Magnitude::from_f64(COARSE_MARGIN * (n + 1) as f64) {
        return None;
    }
    let mut c = Vec::with_capacity(n + 1);
    for a in p.coeffs() {
        let x = field.to_f64(a);
        let zero = field.sign(a) == 0;
        if !x.is_finite() || (!zero && !(1e-280..=1e280).contains(&x.abs())) {
            return None;
        }
        c.push(x);
    }
    Some(DensePoly::new(F64Field, c))
}

/// Initial factors found in f64, in the working field.
pub(super) fn factors_from_f64<F: RealField>(
    field: &F,
    init: &[(DensePoly<F64Field>, usize)],
) -> Result<Vec<(DensePoly<F>, usize)>> {
    init.iter()
        .map(|(f, m)| {
            let c = f
                .coeffs()
                .iter()
                .map(|&x| field.from_f64(x))
                .collect::<Result<Vec<_>>>()?;
            Ok((DensePoly::new(field.clone(), c), *m))
        })
        .collect()
}

/// The re-partitions of the groups of close roots of `roots`. A group is a run of 1 to
/// [`MAX_GROUP`] points consecutive by real part — a point is a real root or a conjugate pair
/// (counted twice); a single point only if it is a pair — whose span is at most [`GROUP_SEPARATION`] times its distance to the
/// nearest other root and its scale `max(1, |z|)`. With the group's total multiplicity `M`,
/// mean `μ` and variance `V = Σ m_i (z_i − μ)²/M` (real: the pairs' imaginary parts count
/// negatively), it is replaced by
/// * one real root of multiplicity `M` at `μ` (the group merged);
/// * for `V > 0`, two real roots of multiplicities `(M − a, a)`, `a = 1 … M − 1`, at
///   `μ − √(V·a/(M − a))` and `μ + √(V·(M − a)/a)`;
/// * for `V < 0` and `M` even, the conjugate pair `μ ± i·√(−V)` of multiplicity `M/2`:
///
/// the distributions on one or two points with the group's first two moments, which the data
/// determine far better than how the multiplicity is shared. Each list holds every root
/// (both of a conjugate pair); a re-partition equal to the group as it is is left out.
fn repartitions<F: RealField>(
    field: &F,
    roots: &[(Centre<F>, usize)],
) -> Result<Vec<Vec<(Centre<F>, usize)>>> {
    // the points: real roots and the upper roots of pairs, by real part
    let mut points: Vec<usize> = (0..roots.len())
        .filter(|&i| field.sign(&roots[i].0.im) >= 0)
        .collect();
    points.sort_by(|&a, &b| {
        field
            .to_f64(&roots[a].0.re)
            .partial_cmp(&field.to_f64(&roots[b].0.re))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let im = |i: usize| field.to_f64(&roots[i].0.im).abs();
    // |z_j − z_i| in f64 (exact enough for starting points and grouping)
    let dist = |i: usize, j: usize| -> f64 {
        let d = field.to_f64(&field.sub(&roots[j].0.re, &roots[i].0.re));
        let e = field.to_f64(&field.sub(&roots[j].0.im, &roots[i].0.im));
        d.hypot(e)
    };
    let conjugate_of = |i: usize| -> Option<usize> {
        (0..roots.len()).find(|&j| {
            j != i
                && roots[j].1 == roots[i].1
                && field.sign(&roots[j].0.im) < 0
                && field.to_f64(&field.sub(&roots[j].0.re, &roots[i].0.re)) == 0.0
                && field.to_f64(&field.add(&roots[j].0.im, &roots[i].0.im)) == 0.0
        })
    };
    let mut out = Vec::new();
    for start in 0..points.len() {
        for len in 1..=MAX_GROUP.min(points.len() - start) {
            let run = &points[start..start + len];
            let first = run[0];
            if len == 1 && im(first) == 0.0 {
                continue;
            }
            // every root of the run, conjugates included
            let members: Vec<usize> = run
                .iter()
                .flat_map(|&r| std::iter::once(r).chain(conjugate_of(r).filter(|_| im(r) > 0.0)))
                .collect();
            let span = members
                .iter()
                .flat_map(|&a| members.iter().map(move |&b| (a, b)))
                .map(|(a, b)| dist(a, b))
                .fold(0.0, f64::max);
            let scale = field
                .magnitude(&roots[first].0.re)
                .max(Magnitude::ONE)
                .to_f64();
            let outside = (0..roots.len())
                .filter(|i| !members.contains(i))
                .map(|i| {
                    members
                        .iter()
                        .map(|&r| dist(r, i))
                        .fold(f64::INFINITY, f64::min)
                })
                .fold(scale, f64::min);
            if !(span > 0.0 && span <= GROUP_SEPARATION * outside) {
                continue;
            }
            // moments of the offsets from the first point's real part
            let mut total = 0usize;
            let (mut s1, mut s2) = (0.0, 0.0);
            for &r in run {
                let x = field.to_f64(&field.sub(&roots[r].0.re, &roots[first].0.re));
                let (y, m) = (im(r), roots[r].1);
                if y > 0.0 {
                    total += 2 * m;
                    s1 += 2.0 * m as f64 * x;
                    s2 += 2.0 * m as f64 * (x * x - y * y);
                } else {
                    total += m;
                    s1 += m as f64 * x;
                    s2 += m as f64 * x * x;
                }
            }
            let mf = total as f64;
            let mean = s1 / mf;
            let var = s2 / mf - mean * mean;
            let at = |x: f64, y: f64| -> Result<Centre<F>> {
                Ok(Centre {
                    re: field.add(&roots[first].0.re, &field.from_f64(x)?),
                    im: field.from_f64(y)?,
                })
            };
            let rest: Vec<(Centre<F>, usize)> = (0..roots.len())
                .filter(|i| !members.contains(i))
                .map(|i| roots[i].clone())
                .collect();
            let mut push = |new: Vec<(Centre<F>, usize)>| {
                let mut list = rest.clone();
                list.extend(new);
                out.push(list);
            };
            push(vec![(at(mean, 0.0)?, total)]);
            if var > 0.0 {
                for a in 1..total {
                    let b = total - a;
                    let same = len == 2
                        && members.len() == 2
                        && roots[run[0]].1 == b
                        && roots[run[1]].1 == a;
                    if same {
                        continue;
                    }
                    let (af, bf) = (a as f64, b as f64);
                    push(vec![
                        (at(mean - (var * af / bf).sqrt(), 0.0)?, b),
                        (at(mean + (var * bf / af).sqrt(), 0.0)?, a),
                    ]);
                }
            } else if var < 0.0 && total.is_multiple_of(2) && len > 1 {
                let y = (-var).sqrt();
                push(vec![(at(mean, y)?, total / 2), (at(mean, -y)?, total / 2)]);
            }
        }
    }
    Ok(out)
}

/// The splits of every real multiple root `(z, m)` of `roots` in two, `(m − a, a)` for
/// `a = 1 … ⌊m/2⌋`, at each distance `d` of [`SPLIT_OFFSETS`] (relative to `max(1, |z|)`),
/// either way round: `a` roots at `z ± d·(m − a)/m`, `m − a` at `z ∓ d·a/m` (the mean kept).
/// Each list holds every root.
fn offset_splits<F: RealField>(
    field: &F,
    roots: &[(Centre<F>, usize)],
) -> Result<Vec<Vec<(Centre<F>, usize)>>> {
    let mut out = Vec::new();
    for (i, (z, m)) in roots.iter().enumerate() {
        if *m < 2 || field.sign(&z.im) != 0 {
            continue;
        }
        let scale = field.magnitude(&z.re).max(Magnitude::ONE).to_f64();
        let shift = |t: f64| -> Result<Centre<F>> {
            Ok(Centre {
                re: field.add(&z.re, &field.from_f64(t)?),
                im: field.zero(),
            })
        };
        for a in 1..=m / 2 {
            for off in SPLIT_OFFSETS {
                for side in [1.0, -1.0] {
                    let d = side * off * scale;
                    let mut split = roots.to_vec();
                    split[i] = (shift(d * (m - a) as f64 / *m as f64)?, a);
                    split.push((shift(-d * a as f64 / *m as f64)?, m - a));
                    out.push(split);
                }
            }
        }
    }
    Ok(out)
}

/// The square-free factors `F_j = ∏_{m_i = j}(x − z_i)` of a list of distinct roots (a
/// conjugate pair as its real quadratic, taken from the root with positive imaginary part).
fn factors_of_roots<F: RealField>(
    field: &F,
    roots: &[(Centre<F>, usize)],
) -> Vec<(DensePoly<F>, usize)> {
    let mut by_mult: std::collections::BTreeMap<usize, Vec<F::Element>> = Default::default();
    for (z, m) in roots {
        let f = match field.sign(&z.im) {
            0 => vec![field.neg(&z.re), field.one()],
            s if s > 0 => vec![
                field.add(&field.mul(&z.re, &z.re), &field.mul(&z.im, &z.im)),
                field.neg(&field.mul(&field.from_i64(2), &z.re)),
                field.one(),
            ],
            _ => continue,
        };
        let acc = by_mult.entry(*m).or_insert_with(|| vec![field.one()]);
        *acc = conv(field, acc, &f);
    }
    by_mult
        .into_iter()
        .map(|(m, c)| (DensePoly::new(field.clone(), c), m))
        .collect()
}

/// The fit as a [`NoisyStructure`]: the leading coefficient refitted, the roots and their
/// condition.
fn fitted_structure<F: RealField>(
    target: &DensePoly<F>,
    p: &DensePoly<F>,
    fit: PejorativeFit<F>,
    source: CandidateSource,
    opts: &NoiseOptions,
    accept: Magnitude,
) -> Result<NoisyStructure<F>> {
    let field = target.ring().clone();
    let snap = Snap::new(&field, opts.exact_bits);
    let w: Vec<F::Element> = opts
        .weights
        .of(&field, target.coeffs())
        .into_iter()
        .map(|c| snap.apply(c))
        .collect();
    // the free scalar c minimising ‖W(c·g − P)‖₂: c = ⟨Wg, WP⟩/⟨Wg, Wg⟩
    let g = fit.nearest.coeffs();
    let pc = target.coeffs();
    let mut num = field.zero();
    let mut den = field.zero();
    for i in 0..pc.len() {
        let wg = field.mul(&w[i], &g[i]);
        let wp = field.mul(&w[i], &pc[i]);
        field.mul_add_assign(&mut num, &wg, &wp);
        field.mul_add_assign(&mut den, &wg, &wg);
    }
    let c = snap.apply(field.try_div(&num, &den)?);
    let resid: Vec<F::Element> = (0..pc.len())
        .map(|i| field.sub(&field.mul(&c, &g[i]), &pc[i]))
        .collect();
    let data2 = weighted_norm2_squared(&field, pc, &w);
    let beta_scaled = weighted_norm2_squared(&field, &resid, &w).div(data2).sqrt();
    let (backward_error, c) = if beta_scaled < fit.backward_error {
        (beta_scaled, c)
    } else {
        (fit.backward_error, field.one())
    };
    let roots = roots_of_factors(&fit.factors, 1)?;
    let mut structure: Vec<usize> = roots.iter().map(|(_, m)| *m).collect();
    structure.sort_unstable_by(|a, b| b.cmp(a));
    let condition_absolute = root_condition(target, &w, &roots, opts.exact_bits);
    let znorm2 = roots
        .iter()
        .filter(|(z, _)| field.sign(&z.im) >= 0)
        .map(|(z, _)| {
            field.magnitude(&z.re) * field.magnitude(&z.re)
                + field.magnitude(&z.im) * field.magnitude(&z.im)
        })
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
        roots,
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

/// `‖J⁺‖₂ = 1/σ_min(W·J)` for the Jacobian `J` of the distinct roots ↦ the non-leading
/// coefficients of `∏(x − z_i)^{m_i}`: a real root `z` of multiplicity `m` gives the column
/// `−m·(x − z)^{m−1}·r(x)`, a pair `a ± bi` (factor `e = x² − 2a·x + a² + b²`) the columns
/// `m·e^{m−1}·(2a − 2x)·r(x)` and `m·e^{m−1}·2b·r(x)`, with `r` the product of the other
/// roots' factors. Infinite when `J` is numerically singular.
fn root_condition<F: RealField>(
    target: &DensePoly<F>,
    w: &[F::Element],
    roots: &[(Centre<F>, usize)],
    exact_bits: u32,
) -> Magnitude {
    let field = target.ring().clone();
    let n = target.degree().unwrap_or(0);
    // the real elementary factors: (coefficients, multiplicity, real root?)
    let mut elems: Vec<(Vec<F::Element>, usize, bool, Centre<F>)> = Vec::new();
    for (z, m) in roots {
        let s = field.sign(&z.im);
        if s == 0 {
            elems.push((vec![field.neg(&z.re), field.one()], *m, true, z.clone()));
        } else if s > 0 {
            let two = field.from_i64(2);
            let c0 = field.add(&field.mul(&z.re, &z.re), &field.mul(&z.im, &z.im));
            let c1 = field.neg(&field.mul(&two, &z.re));
            elems.push((vec![c0, c1, field.one()], *m, false, z.clone()));
        }
    }
    let mut qr = Mgs::new(field.clone(), exact_bits);
    let column = |h: &[F::Element]| -> Vec<F::Element> {
        (0..n)
            .map(|i| {
                h.get(i)
                    .map_or_else(|| field.zero(), |x| field.mul(x, &w[i]))
            })
            .collect()
    };
    for (idx, (e, m, real, z)) in elems.iter().enumerate() {
        let mut rest = vec![field.from_i64(*m as i64)];
        for (l, (el, ml, _, _)) in elems.iter().enumerate() {
            let times = if l == idx { ml - 1 } else { *ml };
            for _ in 0..times {
                rest = conv(&field, &rest, el);
            }
        }
        if *real {
            let col: Vec<F::Element> = rest.iter().map(|x| field.neg(x)).collect();
            qr.push(column(&col));
        } else {
            let _ = e;
            let two = field.from_i64(2);
            let da = conv(&field, &rest, &[field.mul(&two, &z.re), field.neg(&two)]);
            let db: Vec<F::Element> = rest
                .iter()
                .map(|x| field.mul(x, &field.mul(&two, &z.im)))
                .collect();
            qr.push(column(&da));
            qr.push(column(&db));
        }
    }
    if qr.is_empty() {
        return Magnitude::ZERO;
    }
    let (s2, _) = qr.sigma_min(&Snap::new(&field, exact_bits));
    if s2.is_zero() {
        Magnitude::INFINITY
    } else {
        Magnitude::ONE.div(s2).sqrt()
    }
}
