//! Approximate square-free decomposition and multiple roots of inexact polynomials, over any
//! real field (MPFR at any precision, f64, exact rationals with tolerance-driven decisions).
//!
//! A polynomial with inexact coefficients has, strictly speaking, only simple roots; what it
//! "has" is a set of *nearby* polynomials with multiple roots. This module reports them as a
//! **tolerance ladder**: the multiplicity structures that are reachable by small
//! perturbations, most multiple first, each with
//!
//! * its **cluster centres** and **cofactor**, computed as Sasaki & Inaba do in section 4.3 of
//!   the paper, from the monic remainder sequence of `(P, P')` ([`remainder_decompositions`]),
//!   and the paper's **tolerance** `‖R‖∞`;
//! * a proper **backward error**: the smallest relative coefficient perturbation (weighted
//!   2-norm, [`Weights`]) that gives the polynomial *exactly* that structure, found by
//!   Gauss–Newton on Zeng's *pejorative manifold* ([`refine_structure`]), with the refined
//!   square-free factors, the refined multiple roots and a structured condition number.
//!
//! The input is first normalised by the paper's scaling (4.13) ([`scale_unit_coefficients`];
//! [`crate::study::paper`] keeps the paper's names for it and for the decompositions):
//! `P(X) = s^n·C(X/s)`, `C = p/lc(p)`, with `s` chosen so that the largest coefficient of `P`
//! is 1; tolerances and backward errors are then relative to a unit-size polynomial. Centres,
//! cofactors and factors are reported both in the scaled variable `X = s·x` (the paper prints
//! its numbers there) and in the input's own variable `x`. `SqfOptions::scale = false` works
//! on `C` itself.
//!
//! # How the ladder is found
//!
//! Candidate structures come from two sources: the paper's remainder sequence (one candidate
//! `[k, 1, …, 1]` per remainder of degree `k − 1`), and Zeng's GCD chain
//! `u₀ = P`, `uᵢ = ε-gcd(uᵢ₋₁, uᵢ₋₁')` ([`detect_structure`]) run at the tolerance `ε` and then
//! repeatedly at `ε ← β/8` below the backward error `β` of the structure just found, so that
//! every rung of the ladder is visited. Every candidate is refined on its pejorative
//! manifold; the ladder keeps the Pareto-optimal ones (no other candidate is both more
//! multiple and closer) with `β ≤ ε`.
//!
//! References: T. Sasaki & D. Inaba (the paper), §4.3; Z. Zeng, "Computing multiple roots of
//! inexact polynomials", Math. Comp. 74 (2005) 869–903; Z. Zeng, "The numerical greatest
//! common divisor of univariate polynomials", Contemp. Math. 556 (2011).
//!
//! The submodules follow these concepts: the (4.13) normalisation
//! ([`scale_unit_coefficients`]), the remainder-sequence decompositions
//! ([`remainder_decompositions`]), structure detection by approximate GCDs
//! ([`detect_structure`]), the pejorative-manifold fit ([`refine_structure`]) and the
//! tolerance ladder that combines them ([`approx_squarefree`]).

mod complex_noise;
mod ladder;
mod noise;
mod refine;
mod remainder;
mod report;
mod request;
mod scaling;
mod structure;

pub use complex_noise::squarefree_at_noise_complex;
pub use ladder::approx_squarefree;
pub use noise::{
    CHAIN_GROWTH_FACTORS, CandidateSource, NoiseOptions, NoiseSqf, NoisyStructure,
    squarefree_at_noise,
};
pub use refine::{PejorativeFit, refine_structure};
pub use remainder::{RemainderDecomposition, remainder_decompositions};
pub use report::{
    ladder_json, noise_answer_json, noise_json, noisy_structure_json, structure_json,
};
pub use request::{
    APPROX_SQF_FIELDS, EXACT_SQF_METHOD, ExactSquarefree, NoiseSource, approx_squarefree_of_exact,
    decimal_noise, exact_squarefree, noise_field, noise_precision,
    squarefree_at_noise_complex_of_exact, squarefree_at_noise_mpfr, squarefree_at_noise_of_exact,
    squarefree_input,
};
pub use scaling::scale_unit_coefficients;
pub use structure::{detect_structure, identify_multiplicities};

use crate::algorithms::approx_gcd::Weights;
use crate::domain::{Magnitude, NumericRing, RealField};
use crate::poly::DensePoly;

/// Options of [`approx_squarefree`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SqfOptions {
    /// The largest backward error of a structure on the ladder (relative, in the norm of
    /// `weights`, of the working polynomial). It also starts the GCD-chain search.
    pub tolerance: Magnitude,
    /// Normalise by (4.13) first (default `true`).
    pub scale: bool,
    /// The weights of the coefficient norm (default [`Weights::Hybrid`], Zeng's; on a
    /// polynomial scaled by (4.13) these are all 1, i.e. the normwise relative 2-norm).
    pub weights: Weights,
    /// Gauss–Newton iterations per structure (at most).
    pub max_iterations: usize,
    /// For exact fields: the precision of the scale `s` and of the rounded iterates.
    pub exact_bits: u32,
    /// Include the paper's remainder-sequence candidates (default `true`).
    pub paper_candidates: bool,
    /// Run Zeng's GCD chain for further candidates (default `true`).
    pub gcd_candidates: bool,
    /// Run the structure detector of the GCD chain in f64 at the tolerances where that loses
    /// nothing (far above the rounding of f64, every coefficient a normal f64; the fits stay
    /// in the working field). Default `false`: the paper's ladders are computed as before;
    /// the structure at a noise level turns it on.
    pub coarse_detection: bool,
}

impl SqfOptions {
    /// Default options with tolerance `tol`.
    pub fn new(tol: f64) -> Self {
        SqfOptions {
            tolerance: Magnitude::from_f64(tol),
            scale: true,
            weights: Weights::Hybrid,
            max_iterations: 50,
            exact_bits: 256,
            paper_candidates: true,
            gcd_candidates: true,
            coarse_detection: false,
        }
    }

    /// The same options with a tolerance of any exponent.
    pub fn with_tolerance(mut self, tol: Magnitude) -> Self {
        self.tolerance = tol;
        self
    }

    /// The same options with or without the (4.13) scaling.
    pub fn with_scale(mut self, scale: bool) -> Self {
        self.scale = scale;
        self
    }

    /// The same options with other weights.
    pub fn with_weights(mut self, weights: Weights) -> Self {
        self.weights = weights;
        self
    }
}

impl Default for SqfOptions {
    fn default() -> Self {
        SqfOptions::new(1e-3)
    }
}

/// A point of the complex plane with coordinates in a real field.
#[derive(Clone, Debug, PartialEq)]
pub struct Centre<F: NumericRing> {
    /// Real part.
    pub re: F::Element,
    /// Imaginary part (exactly zero for a real centre).
    pub im: F::Element,
}

impl<F: RealField> Centre<F> {
    pub(super) fn real(field: &F, re: F::Element) -> Self {
        Centre {
            re,
            im: field.zero(),
        }
    }

    /// True when the imaginary part is exactly zero.
    pub fn is_real(&self, field: &F) -> bool {
        field.is_zero(&self.im)
    }

    /// The centre as text, `re` or `re + im*I`.
    pub fn to_string(&self, field: &F) -> String {
        if field.is_zero(&self.im) {
            field.to_string(&self.re)
        } else if field.sign(&self.im) < 0 {
            format!(
                "{} - {}*I",
                field.to_string(&self.re),
                field.to_string(&field.neg(&self.im))
            )
        } else {
            format!(
                "{} + {}*I",
                field.to_string(&self.re),
                field.to_string(&self.im)
            )
        }
    }
}

/// One rung of the tolerance ladder: a multiplicity structure near the input.
#[derive(Clone, Debug)]
pub struct SqfStructure<F: NumericRing> {
    /// The multiplicities of the clusters (each ≥ 2), descending; parallel to `centres`.
    pub multiplicities: Vec<usize>,
    /// The full multiplicity structure: every distinct root's multiplicity, descending.
    pub structure: Vec<usize>,
    /// The cluster centres in the input's variable. For a single cluster found by the
    /// paper's method these are the paper's centres (root mean of the remainder), otherwise
    /// the refined multiple roots.
    pub centres: Vec<Centre<F>>,
    /// The same centres in the scaled variable `X = s·x`.
    pub centres_scaled: Vec<Centre<F>>,
    /// The cofactor (monic) in the input's variable: the quotient of `p/lc(p)` by
    /// `∏ (x − c_i)^(m_i)` (for the paper's method exactly the paper's `Q̃(X − c)`).
    pub cofactor: DensePoly<F>,
    /// The cofactor in the scaled variable (the paper prints these).
    pub cofactor_scaled: DensePoly<F>,
    /// The paper's tolerance: `max |P^(j)(c_i)/j!|` over the centres `c_i` and `j < m_i`, for
    /// the working polynomial `P` (for one cluster exactly `‖R‖∞` of
    /// `P(X + c) = X^k·Q̃(X) + R(X)`).
    pub tolerance_remainder: Magnitude,
    /// True when the centres, cofactor and tolerance come from the paper's remainder
    /// sequence.
    pub from_paper_method: bool,
    /// The refined square-free factors `F_j` (monic, input variable), ascending `j`:
    /// `p ≈ lc(p)·∏ F_j^j` with exactly this structure.
    pub factors: Vec<(DensePoly<F>, usize)>,
    /// The same factors in the scaled variable.
    pub factors_scaled: Vec<(DensePoly<F>, usize)>,
    /// The refined multiple roots (input variable), parallel to `multiplicities`.
    pub refined_centres: Vec<Centre<F>>,
    /// The smallest relative backward error found for this structure (weighted 2-norm on the
    /// working polynomial): the distance to the nearest polynomial with exactly this
    /// structure that Gauss–Newton reached from any candidate.
    pub backward_error: Magnitude,
    /// For a structure the paper's method offers: the backward error of the local minimum
    /// that Gauss–Newton reaches from the paper's decomposition (it can be a different,
    /// farther polynomial with the same structure than the one of `backward_error`).
    pub paper_backward_error: Option<Magnitude>,
    /// Zeng's structured condition number of the refined factors (relative; see
    /// [`PejorativeFit::condition`]).
    pub condition: Magnitude,
    /// The absolute structured condition number `‖J⁺‖₂` (see
    /// [`PejorativeFit::condition_absolute`]), for the working polynomial.
    pub condition_absolute: Magnitude,
    /// Gauss–Newton iterations of the refinement.
    pub iterations: usize,
}

/// The tolerance ladder of [`approx_squarefree`].
#[derive(Clone, Debug)]
pub struct ApproxSqf<F: NumericRing> {
    /// The scale `s` of (4.13) (1 when scaling is off).
    pub scale: F::Element,
    /// Whether the (4.13) scaling was applied.
    pub scaled: bool,
    /// The leading coefficient of the input.
    pub leading: F::Element,
    /// The working polynomial `P` (monic; scaled unless `scale` is off).
    pub working: DensePoly<F>,
    /// The structures, most multiple first.
    pub structures: Vec<SqfStructure<F>>,
    /// The tolerance (largest backward error listed).
    pub tolerance: Magnitude,
    /// The weights of the backward errors.
    pub weights: Weights,
    /// Residuals at or below this count as zero.
    pub rounding_floor: Magnitude,
    /// Candidate structures examined.
    pub candidates: usize,
    /// Working precision in bits (`None` for exact arithmetic).
    pub precision_bits: Option<u32>,
}

/// The MPFR precision of the auxiliary computations (roots of `|C_j|`, complex Taylor
/// shifts, residues): the working precision + 32 bits, or `max(exact_bits, 64)` for exact
/// fields.
fn mpfr_precision<F: NumericRing>(field: &F, exact_bits: u32) -> u32 {
    field
        .precision_bits()
        .map_or(exact_bits.max(64), |b| b + 32)
}

/// The degree of `p`, checked as the input of an approximate square-free decomposition:
/// every coefficient finite ([`crate::error::Error::NotRepresentable`] names the first one
/// that is not) and degree at least 2 ([`crate::error::Error::InvalidInput`]: "`what` needs
/// degree at least 2").
fn finite_of_degree_two<F: NumericRing>(
    p: &DensePoly<F>,
    what: &str,
) -> crate::error::Result<usize> {
    let field = p.ring();
    if let Some(c) = p.coeffs().iter().find(|c| field.magnitude(c).is_infinite()) {
        return Err(crate::error::Error::NotRepresentable(format!(
            "the coefficient {} is not a finite number",
            field.to_string(c)
        )));
    }
    match p.degree() {
        Some(n) if n >= 2 => Ok(n),
        _ => Err(crate::error::Error::invalid(format!(
            "{what} needs degree at least 2"
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::scaling::unscale_variable;
    use super::*;
    use crate::domain::{F64Field, MpfrField, RationalField};
    use rug::Rational;

    #[test]
    fn scale_and_unscale_are_inverse() {
        let q = RationalField;
        let p = DensePoly::new(
            q,
            [7, -3, 5, 2].iter().map(|&c| Rational::from(c)).collect(),
        );
        let (big, s) = scale_unit_coefficients(&p, 128).unwrap();
        let back = unscale_variable(&big, &s).unwrap();
        assert!(back.eq_exact(&p.monic().unwrap()));
        let m = big.coeffs()[..3]
            .iter()
            .map(|c| q.magnitude(c))
            .fold(Magnitude::ZERO, Magnitude::max);
        assert!((m.to_f64() - 1.0).abs() < 1e-30);
    }

    #[test]
    fn double_root_f64() {
        let f = F64Field;
        // (x - 0.5)^2 (x^2 + 1) = x^4 - x^3 + 1.25x^2 - x + 0.25, perturbed
        let p = DensePoly::new(f, vec![0.25 + 1e-13, -1.0, 1.25, -1.0, 1.0]);
        let ladder = approx_squarefree(&p, &SqfOptions::new(1e-8)).unwrap();
        let top = &ladder.structures[0];
        assert_eq!(top.multiplicities, vec![2]);
        assert!((top.refined_centres[0].re - 0.5).abs() < 1e-9);
        let _ = MpfrField::new(64);
    }
}
