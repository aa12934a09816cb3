//! Square-free decomposition: exact (Yun over Z) and approximate (the tolerance ladder).
//!
//! * exact factors multiply back, are square-free and pairwise coprime;
//! * section 4.3 of the paper: the three decompositions of C(X, 0, 0, 1/230) to the printed
//!   digits, in MPFR, f64 and exact arithmetic, with their backward errors;
//! * Zeng's classic (x−1)^20 (x−2)^15 (x−3)^10 (x−4)^5, rounded to f64 and with noise;
//! * two clusters 1e-8 apart, merged or split by the tolerance;
//! * known structures plus controlled noise are recovered with a backward error at most the
//!   noise level.

mod common;

use common::Lcg;

use hensel_lab::algorithms::approx_gcd::Weights;
use hensel_lab::algorithms::gcd::{
    content_multi_q, gcd_modular, gcd_multi_q, squarefree_yun, squarefree_yun_modular,
};
use hensel_lab::algorithms::sqf::{ApproxSqf, SqfOptions, SqfStructure, approx_squarefree};
use hensel_lab::cli as cli_sqf;
use hensel_lab::domain::{
    F64Field, Magnitude, MpfrField, NumericRing, RationalField, RealField, ZeroTest,
};
use hensel_lab::model::{Aircraft, ConstantSet, build_model, model_charpoly};
use hensel_lab::poly::{DensePoly, MultiPoly, parse_exact};
use hensel_lab::poly::{parse_assignments, substitute_values};
use hensel_lab::study::paper::{paper_decompositions, scale_4_13};
use proptest::prelude::*;
use rug::Rational;

// ---------------------------------------------------------------------------------------
// helpers
// ---------------------------------------------------------------------------------------

fn q(n: i64, d: u32) -> Rational {
    Rational::from((n, d))
}

fn linear(r: &Rational) -> DensePoly<RationalField> {
    DensePoly::new(RationalField, vec![Rational::from(-r), Rational::from(1)])
}

/// `∏ (x − r)^m`.
fn from_structure(roots: &[(Rational, usize)]) -> DensePoly<RationalField> {
    let mut p = DensePoly::constant(RationalField, Rational::from(1));
    for (r, m) in roots {
        p = p.mul(&linear(r).pow(*m as u64));
    }
    p
}

fn dense(p: &MultiPoly<RationalField>, var: &str) -> DensePoly<RationalField> {
    let i = p.vars().index_of(var).expect("variable");
    DensePoly::new(
        RationalField,
        p.to_univariate(i)
            .coeffs()
            .iter()
            .map(|c| c.constant_term())
            .collect(),
    )
}

fn read_data(name: &str) -> DensePoly<RationalField> {
    let path = format!("{}/data/bench/t3/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).expect("benchmark file");
    dense(&parse_exact(&text).expect("parses"), "x")
}

fn noisy(p: &DensePoly<RationalField>, eta: f64, rng: &mut Lcg) -> DensePoly<RationalField> {
    let e = Rational::from_f64(eta).unwrap();
    DensePoly::new(
        RationalField,
        p.coeffs()
            .iter()
            .map(|c| {
                let r = Rational::from_f64(rng.next()).unwrap();
                c * (Rational::from(1) + Rational::from(&e * &r))
            })
            .collect(),
    )
}

/// True when `x` rounds to the printed decimal `printed` (to its last printed digit).
fn rounds_to(x: f64, printed: &str) -> bool {
    let (mant, exp) = match printed.find('e') {
        Some(i) => (&printed[..i], printed[i + 1..].parse::<i32>().unwrap()),
        None => (printed, 0),
    };
    let decimals = mant.find('.').map_or(0, |i| mant.len() - i - 1) as i32;
    let value: f64 = printed.parse().unwrap();
    let half_ulp = 0.5 * 10f64.powi(exp - decimals);
    (x - value).abs() <= half_ulp * (1.0 + 1e-9)
}

fn check_exact_decomposition(
    p: &DensePoly<RationalField>,
    f: &[(DensePoly<RationalField>, usize)],
) {
    let mut prod = DensePoly::constant(RationalField, p.leading());
    for (g, m) in f {
        assert_eq!(g.leading(), 1, "monic");
        assert!(g.degree().unwrap() > 0, "non-constant");
        prod = prod.mul(&g.pow(*m as u64));
        assert_eq!(
            gcd_modular(g, &g.derivative()).degree(),
            Some(0),
            "square-free"
        );
    }
    assert!(prod.eq_exact(p), "multiplies back");
    for (i, (a, _)) in f.iter().enumerate() {
        for (b, _) in &f[i + 1..] {
            assert_eq!(gcd_modular(a, b).degree(), Some(0), "coprime");
        }
    }
    let mults: Vec<usize> = f.iter().map(|x| x.1).collect();
    assert!(
        mults.windows(2).all(|w| w[0] < w[1]),
        "ascending multiplicities"
    );
}

// ---------------------------------------------------------------------------------------
// exact
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(common::config(0.5))]

    /// Distinct linear and quadratic factors with chosen multiplicities: the decomposition is
    /// exactly the product of the factors of each multiplicity, and both Yun variants agree.
    #[test]
    fn exact_decomposition_of_a_known_structure(
        roots in prop::collection::btree_map(-40i64..40, 1usize..5, 1..6),
        quad in prop::option::of((1i64..20, 1usize..4)),
        lead in common::nonzero_rational(),
    ) {
        let mut p = DensePoly::constant(RationalField, lead.clone());
        let mut want: std::collections::BTreeMap<usize, DensePoly<RationalField>> = Default::default();
        for (&r, &m) in &roots {
            let l = linear(&q(r, 3));
            p = p.mul(&l.pow(m as u64));
            let e = want.entry(m).or_insert_with(|| DensePoly::constant(RationalField, 1.into()));
            *e = e.mul(&l);
        }
        if let Some((c, m)) = quad {
            // x^2 + c/7 has no rational roots: irreducible, coprime to the linear factors
            let f = DensePoly::new(RationalField, vec![q(c, 7), 0.into(), 1.into()]);
            p = p.mul(&f.pow(m as u64));
            let e = want.entry(m).or_insert_with(|| DensePoly::constant(RationalField, 1.into()));
            *e = e.mul(&f);
        }
        let a = squarefree_yun_modular(&p).unwrap();
        let b = squarefree_yun(&p).unwrap();
        check_exact_decomposition(&p, &a);
        prop_assert_eq!(a.len(), want.len());
        for ((f, m), (wm, wf)) in a.iter().zip(&want) {
            prop_assert_eq!(m, wm);
            prop_assert!(f.eq_exact(wf));
        }
        prop_assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            prop_assert!(x.1 == y.1 && x.0.eq_exact(&y.0));
        }
    }

    /// Random polynomials a·b²·c³: factors multiply back, are square-free, pairwise coprime.
    #[test]
    fn exact_decomposition_properties(a in common::dense_q_deg(0, 4), b in common::dense_q_deg(1, 3), c in common::dense_q_deg(1, 2)) {
        let p = a.mul(&b.pow(2)).mul(&c.pow(3));
        let f = squarefree_yun_modular(&p).unwrap();
        check_exact_decomposition(&p, &f);
        // the degree of gcd(p, p') is Σ (i − 1)·deg f_i
        let excess: usize = f.iter().map(|(g, m)| (m - 1) * g.degree().unwrap()).sum();
        prop_assert_eq!(gcd_modular(&p, &p.derivative()).degree(), Some(excess));
    }

    /// Multivariate GCD: a known common factor divides the GCD, which divides both inputs.
    #[test]
    fn multivariate_gcd_contains_the_common_factor(
        g in common::multi_q(&["x", "y"], 3, 2),
        h1 in common::multi_q(&["x", "y"], 3, 2),
        h2 in common::multi_q(&["x", "y"], 3, 2),
    ) {
        prop_assume!(!g.is_zero() && !h1.is_zero() && !h2.is_zero());
        let a = g.mul(&h1);
        let b = g.mul(&h2);
        let d = gcd_multi_q(&a, &b).unwrap();
        let exact = ZeroTest::EXACT;
        prop_assert!(a.exact_div(&d, &exact).is_ok());
        prop_assert!(b.exact_div(&d, &exact).is_ok());
        prop_assert!(d.exact_div(&g, &exact).is_ok(), "gcd {} misses {}", d, g);
    }
}

#[test]
fn zeng_polynomial_exactly() {
    let p = read_data("roots_zeng50_exact.txt");
    let want = from_structure(&[
        (1.into(), 20),
        (2.into(), 15),
        (3.into(), 10),
        (4.into(), 5),
    ]);
    assert!(
        p.eq_exact(&want),
        "the file is (x-1)^20 (x-2)^15 (x-3)^10 (x-4)^5"
    );
    let f = squarefree_yun_modular(&p).unwrap();
    check_exact_decomposition(&p, &f);
    let got: Vec<(String, usize)> = f.iter().map(|(g, m)| (g.to_string(), *m)).collect();
    assert_eq!(
        got,
        vec![
            ("x - 4".into(), 5),
            ("x - 3".into(), 10),
            ("x - 2".into(), 15),
            ("x - 1".into(), 20)
        ]
    );
}

#[test]
fn content_of_a_multivariate_polynomial() {
    let p = parse_exact("(2*y^2 + 2)*x^3 - (y^2 + 1)*(y - 1/2)*x").unwrap();
    let x = p.vars().index_of("x").unwrap();
    assert_eq!(content_multi_q(&p, x).unwrap().to_string(), "y^2 + 1");
}

// ---------------------------------------------------------------------------------------
// section 4.3
// ---------------------------------------------------------------------------------------

/// C(X, 0, 0, 1/230): the aircraft's characteristic polynomial with f_plus → f_plus + 1/230,
/// alpha_m0 = e_plus = f_plus = 0.
fn shifted_singular() -> DensePoly<RationalField> {
    let model = build_model(&Aircraft::paper(), ConstantSet::Paper, false).unwrap();
    let c = model_charpoly(&model).unwrap().c;
    let at = parse_assignments("alpha_m0=0,e_plus=0,f_plus=1/230").unwrap();
    dense(&substitute_values(&c, &at).unwrap(), "X")
}

#[test]
fn shifted_polynomial_matches_the_reference() {
    let c = shifted_singular();
    let fx = common::fixture();
    let exact = fx["shifted_singular"]["exact"].as_array().unwrap();
    assert_eq!(exact.len(), 9);
    for (k, e) in exact.iter().enumerate() {
        let want = parse_exact(e.as_str().unwrap()).unwrap().constant_term();
        assert_eq!(c.coeff(8 - k), want, "coefficient of X^{}", 8 - k);
    }
}

/// The paper's numbers, as printed in section 4.3 and Example 1.
fn check_paper_numbers<F: RealField>(ladder: &ApproxSqf<F>) {
    let f = ladder.working.ring().clone();
    let v = |x: &F::Element| f.to_f64(x);
    // "X → 0.19046X"
    assert!(rounds_to(v(&ladder.scale), "0.19046"));
    let s: Vec<&SqfStructure<F>> = ladder.structures.iter().collect();
    let mults: Vec<Vec<usize>> = s.iter().map(|x| x.multiplicities.clone()).collect();
    assert_eq!(
        mults,
        vec![vec![4], vec![3], vec![2]],
        "three decompositions"
    );
    assert!(s.iter().all(|x| x.from_paper_method));
    // (X + 0.0003703…)^4, (X − 7.4044e-6)^3, (X − 9.4747e-6)^2: centres in the scaled variable
    let c4 = v(&s[0].centres_scaled[0].re);
    assert!(c4 < -0.00037030 && c4 > -0.00037040, "{c4}");
    assert!(rounds_to(v(&s[1].centres_scaled[0].re), "7.4044e-6"));
    assert!(rounds_to(v(&s[2].centres_scaled[0].re), "9.4747e-6"));
    // the cofactors, printed after scaling
    let cof = |i: usize, k: usize| v(&s[i].cofactor_scaled.coeff(k));
    assert_eq!(s[0].cofactor_scaled.degree(), Some(4));
    for (k, printed) in [(3, "0.33099"), (2, "0.9995"), (1, "0.1532"), (0, "0.2396")] {
        assert!(
            rounds_to(cof(0, k), printed),
            "k=4 cofactor X^{k}: {} vs {printed}",
            cof(0, k)
        );
    }
    assert_eq!(s[1].cofactor_scaled.degree(), Some(5));
    for (k, printed) in [(4, "0.3325"), (2, "0.1547"), (1, "0.2398"), (0, "0.000356")] {
        assert!(
            rounds_to(cof(1, k), printed),
            "k=3 cofactor X^{k}: {} vs {printed}",
            cof(1, k)
        );
    }
    assert_eq!(s[2].cofactor_scaled.degree(), Some(6));
    for (k, printed) in [
        (5, "0.3325"),
        (2, "0.2398"),
        (1, "0.000355"),
        (0, "-1.226e-9"),
    ] {
        assert!(
            rounds_to(cof(2, k), printed),
            "k=2 cofactor X^{k}: {} vs {printed}",
            cof(2, k)
        );
    }
    // the tolerances 4.46e-6, 6.77e-11, 1.25e-14
    for (x, printed) in s.iter().zip(["4.46e-6", "6.77e-11", "1.25e-14"]) {
        assert!(
            rounds_to(x.tolerance_remainder.to_f64(), printed),
            "{} vs {printed}",
            x.tolerance_remainder
        );
    }
    // centres in the input's variable are the scaled ones divided by s
    for x in &s {
        let back = v(&x.centres[0].re) * v(&ladder.scale);
        assert!((back / v(&x.centres_scaled[0].re) - 1.0).abs() < 1e-12);
    }
}

#[test]
fn section_4_3_reproduced_in_mpfr() {
    let c = shifted_singular();
    let r = MpfrField::new(256);
    let ladder = approx_squarefree(&c.change_field(&r).unwrap(), &SqfOptions::default()).unwrap();
    check_paper_numbers(&ladder);
    // s = 1/√C6(0) (docs/mathematics.md §3 item 5), to the working precision
    let s = ladder.scale.to_rational().unwrap();
    let err = Rational::from(&s * &s) * c.coeff(6) - Rational::from(1);
    assert!(Magnitude::from_rational(&err).log2() < -250.0);
    // Example 1 / (4.14): the remainder of the 3-fold decomposition is C̄_0 = 2.370e-20,
    // C̄_1 = -1.681e-14 X, C̄_2 = -6.766e-11 X^2 (its X-terms)
    let d = paper_decompositions(&ladder.working).unwrap();
    let three = d.iter().find(|d| d.multiplicity == 3).unwrap();
    for (k, printed) in [(0, "2.370e-20"), (1, "-1.681e-14"), (2, "-6.766e-11")] {
        assert!(
            rounds_to(r.to_f64(&three.remainder.coeff(k)), printed),
            "R_{k}"
        );
    }
}

#[test]
fn section_4_3_reproduced_in_f64_and_exactly() {
    let c = shifted_singular();
    let f64_ladder =
        approx_squarefree(&c.change_field(&F64Field).unwrap(), &SqfOptions::default()).unwrap();
    check_paper_numbers(&f64_ladder);
    let exact = approx_squarefree(&c, &SqfOptions::default()).unwrap();
    check_paper_numbers(&exact);
    assert_eq!(exact.precision_bits, None);
    // MPFR and exact runs agree: the paper's centres and tolerances exactly as computed in
    // exact arithmetic (the only rounding is that of s), the refined ones to ~2^-200
    let r = MpfrField::new(256);
    let mp = approx_squarefree(&c.change_field(&r).unwrap(), &SqfOptions::default()).unwrap();
    for (a, b) in exact.structures.iter().zip(&mp.structures) {
        let ca = a.centres_scaled[0].re.clone();
        let cb = b.centres_scaled[0].re.to_rational().unwrap();
        let rel =
            Magnitude::from_rational(&Rational::from(&ca - &cb)).div(Magnitude::from_rational(&ca));
        assert!(rel.log2() < -200.0, "{rel}");
        let ra = a.refined_centres[0].re.clone();
        let rb = b.refined_centres[0].re.to_rational().unwrap();
        let rel =
            Magnitude::from_rational(&Rational::from(&ra - &rb)).div(Magnitude::from_rational(&ra));
        assert!(rel.log2() < -150.0, "refined {rel}");
        assert!((a.backward_error.log2() - b.backward_error.log2()).abs() < 1e-6);
    }
}

/// The backward errors against the paper's decompositions: each paper decomposition is an
/// explicit polynomial `(X − c)^k·Q̃(X − c) = P − R(X − c)` with that structure, so the
/// backward error reached from it is at most `‖R(X − c)‖₂/‖P‖₂`; and the ladder's backward
/// error (the closest polynomial found with the structure) is at most that. The reported
/// backward error is the exact distance of the reported nearest polynomial.
#[test]
fn section_4_3_backward_errors() {
    let c = shifted_singular();
    let ladder = approx_squarefree(&c, &SqfOptions::default()).unwrap();
    let p = &ladder.working;
    let norm2 = |x: &DensePoly<RationalField>| -> Rational {
        x.coeffs().iter().map(|c| Rational::from(c * c)).sum()
    };
    let dist =
        |x: &DensePoly<RationalField>| -> f64 { ((norm2(&x.sub(p)) / norm2(p)).to_f64()).sqrt() };
    let d = paper_decompositions(p).unwrap();
    for s in &ladder.structures {
        let k = s.multiplicities[0];
        let dk = d.iter().find(|d| d.multiplicity == k).unwrap();
        let explicit = linear(&dk.centre).pow(k as u64).mul(&dk.cofactor);
        let bound = dist(&explicit);
        let paper_beta = s.paper_backward_error.unwrap().to_f64();
        assert!(
            paper_beta <= bound * 1.0001,
            "k={k}: {paper_beta} > {bound}"
        );
        assert!(s.backward_error.to_f64() <= paper_beta * 1.0001);
        // the nearest polynomial: product of the refined factors
        let mut near = DensePoly::constant(RationalField, Rational::from(1));
        for (f, j) in &s.factors_scaled {
            near = near.mul(&f.pow(*j as u64));
        }
        let beta = dist(&near);
        assert!(
            (beta / s.backward_error.to_f64() - 1.0).abs() < 1e-3,
            "{beta} vs {}",
            s.backward_error
        );
        // and it has the structure: F_j square-free and pairwise coprime (exactly)
        let fs: Vec<(DensePoly<RationalField>, usize)> = s.factors_scaled.clone();
        for (i, (a, _)) in fs.iter().enumerate() {
            assert_eq!(gcd_modular(a, &a.derivative()).degree(), Some(0));
            for (b, _) in &fs[i + 1..] {
                assert_eq!(gcd_modular(a, b).degree(), Some(0));
            }
        }
    }
    // the backward errors are well below the paper's tolerances
    let t: Vec<f64> = ladder
        .structures
        .iter()
        .map(|s| s.tolerance_remainder.to_f64())
        .collect();
    let b: Vec<f64> = ladder
        .structures
        .iter()
        .map(|s| s.backward_error.to_f64())
        .collect();
    assert!(b.iter().zip(&t).all(|(b, t)| b < t));
}

#[test]
fn scaling_can_be_turned_off() {
    let c = shifted_singular();
    let r = MpfrField::new(128);
    // unscaled, Zeng's weights would measure the large coefficients (27.6, 182) relatively:
    // the paper's 4-fold structure is then not within 1e-3; normwise it is
    let opts = SqfOptions::default()
        .with_scale(false)
        .with_weights(Weights::Normwise);
    let ladder = approx_squarefree(&c.change_field(&r).unwrap(), &opts).unwrap();
    assert!(!ladder.scaled && ladder.scale == 1);
    // the paper's centres are covariant (the same decomposition in either variable) ...
    let scaled = approx_squarefree(&c.change_field(&r).unwrap(), &SqfOptions::default()).unwrap();
    let four = ladder
        .structures
        .iter()
        .find(|s| s.multiplicities == vec![4])
        .unwrap();
    let four_scaled = scaled
        .structures
        .iter()
        .find(|s| s.multiplicities == vec![4])
        .unwrap();
    let a = r.to_f64(&four.centres[0].re);
    let b = r.to_f64(&four_scaled.centres[0].re);
    assert!((a / b - 1.0).abs() < 1e-20);
    // ... the tolerance is not: ‖R‖∞ of the unscaled polynomial is larger
    assert!(
        four.tolerance_remainder > four_scaled.tolerance_remainder * Magnitude::from_f64(100.0)
    );
    let (p, s) = scale_4_13(&c.change_field(&r).unwrap(), 256).unwrap();
    assert_eq!(p.leading(), 1);
    assert!((r.to_f64(&s) - 0.19046).abs() < 1e-5);
}

// ---------------------------------------------------------------------------------------
// Zeng's stress tests
// ---------------------------------------------------------------------------------------

fn zeng_exact() -> DensePoly<RationalField> {
    from_structure(&[
        (1.into(), 20),
        (2.into(), 15),
        (3.into(), 10),
        (4.into(), 5),
    ])
}

/// The file holds 17-digit decimals that read back to the f64 roundings of the exact
/// coefficients; `zeng_f64()` is that f64 polynomial.
fn zeng_f64() -> DensePoly<F64Field> {
    read_data("roots_zeng50_f64.txt")
        .change_field(&F64Field)
        .unwrap()
}

#[test]
fn zeng_file_is_the_f64_rounding() {
    let file = zeng_f64();
    let exact = zeng_exact();
    let mut changed = 0;
    for k in 0..=50 {
        let want = F64Field.from_rational(&exact.coeff(k));
        assert_eq!(file.coeff(k), want, "coefficient {k}");
        if Rational::from_f64(want).unwrap() != exact.coeff(k) {
            changed += 1;
        }
    }
    assert!(changed > 0, "rounding changed some coefficients");
}

fn check_zeng_roots<F: RealField>(s: &SqfStructure<F>, max_rel_err: f64) {
    let f = s.cofactor.ring();
    assert_eq!(s.multiplicities, vec![20, 15, 10, 5]);
    for (c, want) in s.refined_centres.iter().zip([1.0, 2.0, 3.0, 4.0]) {
        let got = f.to_f64(&c.re);
        assert!(f.is_zero(&c.im));
        assert!(
            ((got - want) / want).abs() <= max_rel_err,
            "{got} vs {want}"
        );
    }
}

/// The coefficients rounded to f64 (relative perturbation ≤ 2^-53): multiplicities 20, 15,
/// 10, 5 and the roots to at least 10 digits, in f64 and in MPFR (Zeng's weights, unscaled).
#[test]
fn zeng_rounded_to_f64() {
    let p = zeng_f64();
    let opts = SqfOptions::new(1e-10).with_scale(false);
    let ladder = approx_squarefree(&p, &opts).unwrap();
    check_zeng_roots(&ladder.structures[0], 1e-10);
    assert!(ladder.structures[0].backward_error.to_f64() < 1e-15);
    // with the default (4.13) scaling (normwise in the scaled variable) the same structure is
    // the only rung; the roots still have 10 digits
    let scaled = approx_squarefree(&p, &SqfOptions::new(1e-10)).unwrap();
    assert_eq!(scaled.structures.len(), 1);
    check_zeng_roots(&scaled.structures[0], 1e-10);
    let mut opts = opts;
    opts.paper_candidates = false;
    let r = MpfrField::new(128);
    let ladder = approx_squarefree(&p.change_field(&r).unwrap(), &opts).unwrap();
    check_zeng_roots(&ladder.structures[0], 1e-10);
    // the rounded polynomial is within 2^-53 (coefficient-wise) of the exact one
    assert!(ladder.structures[0].backward_error.to_f64() < 2f64.powi(-53));
}

/// Every coefficient perturbed by a relative 1e-10 (seeded): the structure is recovered, the
/// backward error is at most the noise level, and the roots are within the first-order bound
/// `2·‖J⁺‖·η` of the exact ones (η the weighted size of the noise).
#[test]
fn zeng_with_relative_noise() {
    let exact = zeng_exact();
    let mut rng = Lcg(20_240_501);
    let p = noisy(&exact, 1e-10, &mut rng);
    let opts = SqfOptions::new(1e-8).with_scale(false);
    let ladder = approx_squarefree(&p.change_field(&F64Field).unwrap(), &opts).unwrap();
    let top = &ladder.structures[0];
    assert_eq!(top.multiplicities, vec![20, 15, 10, 5]);
    // noise: |δ_j| ≤ 1e-10 |p_j|, weights 1/|p_j| (all |p_j| ≥ 1): ‖Wδ‖/‖Wp‖ ≤ 1e-10
    assert!(
        top.backward_error.to_f64() <= 1e-10,
        "{}",
        top.backward_error
    );
    let eta: f64 = p
        .coeffs()
        .iter()
        .zip(exact.coeffs())
        .map(|(a, b)| (Rational::from(a - b) / b).to_f64().powi(2))
        .sum::<f64>()
        .sqrt();
    let bound = 2.0 * top.condition_absolute.to_f64() * eta;
    for (c, want) in top.refined_centres.iter().zip([1.0, 2.0, 3.0, 4.0]) {
        assert!(
            (c.re - want).abs() <= 2.0 * bound,
            "{} vs {want}, bound {bound}",
            c.re
        );
    }
    assert!(
        bound < 1e-6,
        "the structured condition number is moderate: {bound}"
    );
}

// ---------------------------------------------------------------------------------------
// clusters
// ---------------------------------------------------------------------------------------

/// (x − 1)^3 (x − 1 − δ)^2 (x + 2)(x − 3) with δ = 1e-8. Merging the two clusters into a
/// 5-fold root costs a backward error of order δ² (to first order the weighted mean
/// c = 1 + 2δ/5 cancels the δ-term: (x−1)^3(x−1−δ)^2 − (x−c)^5 = −(3/5)δ²(x−c)^3 + O(δ³)).
/// Above that tolerance the structure merges, below it splits.
#[test]
fn two_close_clusters_merge_or_split() {
    let delta = q(1, 100_000_000);
    let one = Rational::from(1);
    let b = Rational::from(&one + &delta);
    let p = from_structure(&[
        (one.clone(), 3),
        (b.clone(), 2),
        ((-2).into(), 1),
        (3.into(), 1),
    ]);
    let r = MpfrField::new(200);
    let pr = p.change_field(&r).unwrap();
    let ladder = approx_squarefree(&pr, &SqfOptions::new(1e-6)).unwrap();
    let structures: Vec<Vec<usize>> = ladder
        .structures
        .iter()
        .map(|s| s.multiplicities.clone())
        .collect();
    assert_eq!(
        structures[0],
        vec![5],
        "merged at a tolerance above δ²: {structures:?}"
    );
    assert!(structures.contains(&vec![3, 2]), "{structures:?}");
    let merged = &ladder.structures[0];
    // an explicit merged polynomial: (x − c)^5 (x + 2)(x − 3), c the weighted mean
    let c = &one + (&delta * q(2, 5));
    let explicit = from_structure(&[(c, 5), ((-2).into(), 1), (3.into(), 1)]);
    let (work, s) = scale_4_13(&p, 256).unwrap();
    let (explicit_scaled, _) = {
        // the same scaling as the working polynomial: coefficient k times s^(n−k)
        let n = 7;
        let mut pw = Rational::from(1);
        let mut out = vec![Rational::new(); n + 1];
        for k in (0..=n).rev() {
            out[k] = explicit.coeff(k) * &pw;
            pw *= &s;
        }
        (DensePoly::new(RationalField, out), ())
    };
    let norm2 = |x: &DensePoly<RationalField>| -> Rational {
        x.coeffs().iter().map(|c| Rational::from(c * c)).sum()
    };
    let bound = ((norm2(&explicit_scaled.sub(&work)) / norm2(&work)).to_f64()).sqrt();
    let beta = merged.backward_error.to_f64();
    assert!(
        beta <= bound * 1.0001 && beta > 1e-30,
        "{beta} vs explicit {bound}"
    );
    let d2 = 1e-16;
    assert!(beta < 100.0 * d2 && bound > d2 / 100.0);
    // split: the exact structure, at rounding level, with the roots to ~2^-200
    let split = ladder
        .structures
        .iter()
        .find(|s| s.multiplicities == vec![3, 2])
        .unwrap();
    assert!(split.backward_error.to_f64() < 1e-55);
    let z1 = split.refined_centres[0].re.to_rational().unwrap();
    let z2 = split.refined_centres[1].re.to_rational().unwrap();
    assert!(Magnitude::from_rational(&Rational::from(&z1 - &one)).log10() < -50.0);
    assert!(Magnitude::from_rational(&Rational::from(&z2 - &b)).log10() < -50.0);
    // below δ² the top structure is the split one
    let tight = approx_squarefree(&pr, &SqfOptions::new(1e-25)).unwrap();
    assert_eq!(tight.structures[0].multiplicities, vec![3, 2]);
}

// ---------------------------------------------------------------------------------------
// known structures plus controlled noise
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(common::config(0.25))]

    /// Roots in ±[1, 3] (separation ≥ 1/2) with multiplicities 1..=4, every coefficient
    /// perturbed by a relative η: at a tolerance 100η the true structure is on the ladder
    /// with a backward error at most the noise level (the unperturbed polynomial has the
    /// structure and is within η, normwise relative after the diagonal (4.13) scaling).
    #[test]
    fn noisy_known_structure_is_recovered(
        roots in prop::collection::btree_map(prop::sample::select(vec![-6i64, -5, -4, -3, -2, 2, 3, 4, 5, 6]), 1usize..=4, 2..=4),
        seed in any::<u64>(),
        eta_exp in 9i32..=13,
    ) {
        let structure: Vec<(Rational, usize)> = roots.iter().map(|(&r, &m)| (q(r, 2), m)).collect();
        prop_assume!(structure.iter().any(|(_, m)| *m >= 2));
        let exact = from_structure(&structure);
        let eta = 10f64.powi(-eta_exp);
        let mut rng = Lcg(seed);
        let p = noisy(&exact, eta, &mut rng);
        let mut want: Vec<usize> = structure.iter().map(|(_, m)| *m).filter(|m| *m >= 2).collect();
        want.sort_unstable_by(|a, b| b.cmp(a));
        let r = MpfrField::new(128);
        let ladder = approx_squarefree(&p.change_field(&r).unwrap(), &SqfOptions::new(100.0 * eta)).unwrap();
        prop_assert!(!ladder.structures.is_empty());
        // The true structure is on the ladder, within the noise level (the unperturbed
        // polynomial has it and is within η), and its refined multiple roots are near the
        // true ones. It need not be the *top* rung: with high multiplicities (e.g. four
        // 4-fold roots in [1.5, 3]) a more multiple structure can lie within the tolerance
        // 100η in the normwise relative metric, and the ladder rightly lists it first.
        let found = ladder.structures.iter().find(|s| s.multiplicities == want);
        prop_assert!(found.is_some(), "true structure {:?} not on the ladder {:?}", want,
            ladder.structures.iter().map(|s| s.multiplicities.clone()).collect::<Vec<_>>());
        let found = found.unwrap();
        prop_assert!(found.backward_error.to_f64() <= eta * 1.001, "{} > {eta}", found.backward_error);
        for c in &found.refined_centres {
            let x = r.to_f64(&c.re);
            prop_assert!(structure.iter().any(|(z, m)| *m >= 2 && (x - z.to_f64()).abs() < 1e-3));
        }
        // every rung above it is at least as multiple and within the tolerance
        let total = |m: &[usize]| m.iter().sum::<usize>();
        for s in ladder.structures.iter().take_while(|s| s.multiplicities != want) {
            prop_assert!(total(&s.multiplicities) >= total(&want), "{:?} above {:?}", s.multiplicities, want);
            prop_assert!(s.backward_error.to_f64() <= 100.0 * eta * 1.001);
        }
    }
}

// ---------------------------------------------------------------------------------------
// command-line functions
// ---------------------------------------------------------------------------------------

fn sqf_args(text: &str) -> cli_sqf::SqfInput {
    cli_sqf::SqfInput {
        poly: parse_exact(text).unwrap(),
        var: None,
        approx: false,
        tol: None,
        field: None,
        no_scale: false,
        weights: None,
        noise: None,
        source_text: None,
    }
}

#[test]
fn cli_exact_sqf() {
    let (text, json) = cli_sqf::sqf_report(&sqf_args("-2*(y - 1)^3*(y^2 + 1)^2*y")).unwrap();
    assert_eq!(text, "-2 * y * (y^2 + 1)^2 * (y - 1)^3");
    assert_eq!(json["leading"], "-2");
    assert_eq!(json["var"], "y");
    let f = json["factors"].as_array().unwrap();
    assert_eq!(f.len(), 3);
    assert_eq!(
        (f[1]["multiplicity"].as_u64(), f[1]["poly"]["text"].as_str()),
        (Some(2), Some("y^2 + 1"))
    );
    // errors on bad arguments
    let mut bad = sqf_args("x^2 - 1");
    bad.tol = Some("1e-3".into());
    assert!(matches!(
        cli_sqf::sqf_report(&bad),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
    assert!(matches!(
        cli_sqf::sqf_report(&sqf_args("x*y")),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
    assert!(matches!(
        cli_sqf::sqf_report(&sqf_args("0")),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
}

#[test]
fn cli_approx_sqf_json() {
    let c = shifted_singular();
    let text = c.display("X").to_string();
    let mut args = sqf_args(&text);
    args.approx = true;
    args.field = Some(hensel_lab::domain::FieldSpec::Mpfr(128));
    let (out, json) = cli_sqf::sqf_report(&args).unwrap();
    assert!(out.contains("tolerance (paper"));
    let s = json["structures"].as_array().unwrap();
    assert_eq!(s.len(), 3);
    assert_eq!(s[0]["multiplicities"], serde_json::json!([4]));
    // the paper's three digits; six are printed (1.24835174e-14: issue 13's cross-check)
    for (i, printed) in [(0, "4.46e-6"), (1, "6.77e-11"), (2, "1.25e-14")] {
        common::assert_measure_rounds_to(s[i]["tolerance_remainder"].as_str().unwrap(), printed);
    }
    assert_eq!(s[2]["tolerance_remainder"], "1.24835e-14");
    let c3: f64 = s[1]["centres_scaled"][0]["re"]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!(rounds_to(c3, "7.4044e-6"));
    // centres in the input's variable: divided by the scale
    let scale: f64 = json["scale"].as_str().unwrap().parse().unwrap();
    let c3x: f64 = s[1]["centres"][0]["re"].as_str().unwrap().parse().unwrap();
    assert!((c3x * scale / c3 - 1.0).abs() < 1e-15);
    assert!(
        s.iter()
            .all(|x| x["backward_error"].is_string() && x["cofactor"]["terms"].is_array())
    );
    // options
    args.tol = Some("-1".into());
    assert!(matches!(
        cli_sqf::sqf_report(&args),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
    args.tol = Some("1e-3".into());
    args.weights = Some("bogus".into());
    assert!(matches!(
        cli_sqf::sqf_report(&args),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
    args.weights = Some("normwise".into());
    args.field = Some(hensel_lab::domain::FieldSpec::Mpfr(1));
    assert!(matches!(
        cli_sqf::sqf_report(&args),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
    // degree 1 has no multiple roots to look for
    let mut lin = sqf_args("x - 1");
    lin.approx = true;
    assert!(matches!(
        cli_sqf::sqf_report(&lin),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
}

#[test]
fn cli_gcd() {
    let args = |a: &str, b: &str, tol: Option<&str>| cli_sqf::GcdArgs {
        a: a.into(),
        b: b.into(),
        var: None,
        tol: tol.map(String::from),
        field: cli_sqf::FieldArgs::default(),
        weights: None,
        output: cli_sqf::OutputArgs::default(),
    };
    let (t, j) = cli_sqf::gcd_command(&args(
        "(x*y + 1/2)^2*(x - y)",
        "(x*y + 1/2)*(x + y^2)",
        None,
    ))
    .unwrap();
    assert_eq!(t, "x*y + 1/2");
    assert_eq!(j["cofactors"][0]["text"], "x^2*y - x*y^2 + 1/2*x - 1/2*y");
    let (t, _) = cli_sqf::gcd_command(&args("6*(x - 1/3)^2", "9*(x - 1/3)*(x + 1)", None)).unwrap();
    assert_eq!(t, "x - 1/3");
    let mut a = args("x^2 - 3*x + 2.000000001", "x^2 + 2*x - 3", Some("1e-6"));
    a.field.precision.prec = Some(100);
    let (_, j) = cli_sqf::gcd_command(&a).unwrap();
    assert_eq!(j["degree"], 1);
    assert!(j["backward_error"].is_string());
    // the monic gcd x - r: terms [x, -r]
    assert_eq!(j["gcd"]["terms"][0]["coeff"], "1e0");
    let minus_root: f64 = j["gcd"]["terms"][1]["coeff"]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    let root = -minus_root;
    assert!((root - 1.0).abs() < 1e-8);
    assert!(matches!(
        cli_sqf::gcd_command(&args("x*y", "x", Some("1e-3"))),
        Err(hensel_lab::Error::InvalidInput(_))
    ));
    assert!(cli_sqf::gcd_command(&args("x +", "x", None)).is_err());
}

#[test]
fn command_line() {
    let j = common::json_of(&[
        "sqf",
        "--aircraft",
        "--at",
        "alpha_m0=0,e_plus=0,f_plus=1/230",
        "--approx",
        "--prec",
        "128",
        "--json",
    ]);
    let s = j["structures"].as_array().unwrap();
    assert_eq!(s.len(), 3);
    // 1.24835174e-14 (issue 13's independent cross-check) with six digits
    assert_eq!(s[2]["tolerance_remainder"], "1.24835e-14");
    let j = common::json_of(&["sqf", "x^3 - x^2 - x + 1", "--json"]);
    assert_eq!(j["factors"][1]["poly"]["text"], "x - 1");
    let j = common::json_of(&["gcd", "x^2 - 1", "x^2 + 2*x + 1", "--json"]);
    assert_eq!(j["gcd"]["text"], "x + 1");
    common::hensel()
        .args(["sqf", "x^2", "--approx", "--tol", "abc"])
        .assert()
        .code(2);
    common::hensel()
        .args(["gcd", "x^2", "x", "--tol", "0"])
        .assert()
        .code(2);
}
