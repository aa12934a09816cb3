//! Problem B study: the measures and fits against hand-derived values, the synthetic
//! families against their closed forms, and the collision helpers on small examples.

use hensel_lab::algorithms::collisions::{
    CollisionKind, axis_directions, collisions_tracked_from, factor_crossings,
};
use hensel_lab::algorithms::hensel::hensel_lift;
use hensel_lab::domain::*;
use hensel_lab::poly::{DensePoly, parse_exact};
use hensel_lab::study::problem_b::*;
use rug::{Float, Rational};

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

#[test]
fn fit_recovers_a_known_slope_and_skips_missing_orders() {
    // y = 3 − 0.7 k for k = 2..9, with order 5 missing and a wild value outside the window
    let mut v: Vec<Option<f64>> = (2..=9).map(|k| Some(3.0 - 0.7 * k as f64)).collect();
    v[3] = None;
    v.push(Some(1e6)); // order 10, outside 2..=9
    let f = fit_rate(&v, 2, 2, 9).unwrap();
    assert_eq!(f.points, 7);
    assert!((f.slope + 0.7).abs() < 1e-12);
    assert!((f.intercept - 3.0).abs() < 1e-12);
    assert!((f.rate - 10f64.powf(-0.7)).abs() < 1e-12);
    assert!(f.residual < 1e-12);
    // ±1 alternation around a flat line over 4 points: slope of (1,−1,1,−1) against
    // k = 1..4 is −0.4 by hand (Σ(k−2.5)y / Σ(k−2.5)² = (−1.5−0.5−0.5−1.5)·… = −2/5)
    let alt: Vec<Option<f64>> = (1..=4)
        .map(|k| Some(if k % 2 == 1 { 1.0 } else { -1.0 }))
        .collect();
    let g = fit_rate(&alt, 1, 1, 4).unwrap();
    assert!((g.slope + 0.4).abs() < 1e-12, "{g:?}");
    assert!(fit_rate(&alt, 1, 4, 4).is_none());
}

#[test]
fn sqrt_branch_correction_is_the_k_to_the_minus_three_halves_slope() {
    // over k = 1, 2 the slope of log10 k is log10 2: correction 2^(−3/2)
    assert!((sqrt_branch_correction(1, 2) - 2f64.powf(-1.5)).abs() < 1e-12);
}

#[test]
fn digits_lost_is_about_zero_for_one_rounding_and_exact_for_a_known_error() {
    let p = parse_exact("X^2 + X*u/3 - u/7 + 2*u^2/3 + X*u^2/11 + 5/9").unwrap();
    let r = p.change_field(&MpfrField::new(400)).unwrap();
    let c = p.change_field(&F64Field).unwrap();
    let u = Magnitude::pow2(-53);
    let d = digits_lost(&c, &r, u, 2).unwrap();
    for x in d.normwise.iter().chain(&d.coefficientwise).flatten() {
        assert!((LOSS_FLOOR..=0.0).contains(x), "{d:?}");
    }
    // the exact run: nothing lost at all (the floor)
    let e = digits_lost(&r, &r, u, 2).unwrap();
    assert!(e.normwise.iter().all(|x| *x == Some(LOSS_FLOOR)), "{e:?}");
    // a perturbation of 1e-10 on the coefficient 2/3 of u^2 (degree-2 max-norm 2/3):
    // normwise log10(1e-10 / (2/3) / u) = −10 + log10(1.5) + 53·log10(2)
    let bumped = parse_exact("X^2 + X*u/3 - u/7 + (2/3 + 1/10000000000)*u^2 + X*u^2/11 + 5/9")
        .unwrap()
        .change_field(&MpfrField::new(400))
        .unwrap();
    let b = digits_lost(&bumped, &r, u, 2).unwrap();
    let want = -10.0 + 1.5f64.log10() + 53.0 * 2f64.log10();
    assert!((b.normwise[1].unwrap() - want).abs() < 1e-9, "{b:?}");
    assert!((b.coefficientwise[1].unwrap() - want).abs() < 1e-9);
    assert_eq!(b.normwise[0], Some(LOSS_FLOOR));
    // the same error measured against u = 2^-2048 (an f64 unit roundoff would be 0 here):
    // −10 + log10(1.5) + 2048·log10(2)
    let b = digits_lost(&bumped, &r, Magnitude::pow2(-2048), 2).unwrap();
    let want = -10.0 + 1.5f64.log10() + 2048.0 * 2f64.log10();
    assert!((b.normwise[1].unwrap() - want).abs() < 1e-9, "{b:?}");
}

#[test]
fn synthetic_polynomials_are_the_documented_ones() {
    let eta = q(1, 100);
    let (f, g) = synthetic_polynomial(Family::ClusterCut, &eta, 4).unwrap();
    let want = parse_exact("(X^2 - 1/10000 - u)*(X - 2)").unwrap();
    assert!(f.sub(&want.with_vars(f.vars()).unwrap()).is_zero());
    assert_eq!(g[0].to_string(), "x - 1/100");
    assert_eq!(g[1].to_string(), "x^2 - 199/100*x - 1/50");
    let (f, _) = synthetic_polynomial(Family::Crossing, &eta, 3).unwrap();
    let want =
        parse_exact("(X - 1/100 - u - u^2 - u^3)*(X + 1/100 + u + u^2 + u^3)*(X - 2)").unwrap();
    assert!(f.sub(&want.with_vars(f.vars()).unwrap()).is_zero());
}

/// Over Q the construction of the crossing family gives exactly `X − η − u − … − u^K`,
/// and for the cluster cut the Taylor coefficients of `√(η² + u)` derived by hand:
/// `−η·binom(1/2, k)·η^(−2k)` = −5, 125, −6250, 390625, −27343750 at η = 1/10.
#[test]
fn exact_lifts_equal_the_closed_forms() {
    let qf = RationalField;
    let eta = q(1, 10);
    let (f, g) = synthetic_polynomial(Family::Crossing, &eta, 5).unwrap();
    let lift = hensel_lift(&f, "X", &["u"], &g, 5, &ZeroTest::EXACT).unwrap();
    let want = parse_exact("X - 1/10 - u - u^2 - u^3 - u^4 - u^5").unwrap();
    assert!(
        lift.factors[0]
            .sub(&want.with_vars(&lift.vars).unwrap())
            .is_zero()
    );
    let (f, g) = synthetic_polynomial(Family::ClusterCut, &eta, 5).unwrap();
    let lift = hensel_lift(&f, "X", &["u"], &g, 5, &ZeroTest::EXACT).unwrap();
    let want =
        parse_exact("X - 1/10 - 5*u + 125*u^2 - 6250*u^3 + 390625*u^4 - 27343750*u^5").unwrap();
    assert!(
        lift.factors[0]
            .sub(&want.with_vars(&lift.vars).unwrap())
            .is_zero()
    );
    // and the closed form the study compares its reference with is the same polynomial
    let closed = synthetic_closed_form(Family::ClusterCut, &eta, 5);
    assert!(
        closed
            .sub(&want.with_vars(closed.vars()).unwrap())
            .is_zero()
    );
    let _ = qf;
}

/// The quick study: the measured rates of the synthetic families against the hand-derived
/// ones, the extended-Hensel cut comparison against closed forms, and the aircraft runs
/// against their own reference.
#[test]
fn quick_study_matches_the_closed_forms() {
    let mut opts = ProblemBOptions::quick();
    opts.synthetic_exponents = vec![1, 2, 3];
    let b = problem_b(&opts).unwrap();
    let order = opts.synthetic_order;
    let from = order.div_ceil(2);
    let crossing = b.synthetic.iter().find(|f| f.name == "crossing").unwrap();
    let cut = b
        .synthetic
        .iter()
        .find(|f| f.name == "cluster cut")
        .unwrap();
    for case in &crossing.cases {
        let eta = case.eta;
        // coefficients all −1: no growth
        let g = case.growth.fit.as_ref().unwrap();
        assert!(g.slope.abs() < 1e-12, "{g:?}");
        // digits lost per order: log10 of 1/|u_c|, u_c = −η/(1 − η) the crossing
        for r in &case.runs {
            let l = r.cluster_factor.fit.as_ref().unwrap();
            let want = ((1.0 - eta) / eta).log10();
            assert!((l.slope - want).abs() < 0.02, "{eta}: {} {l:?}", r.field);
        }
        assert!(case.closed_form_deviation.unwrap() < -100.0);
    }
    for case in &cut.cases {
        let eta = case.eta;
        // the same window fitted on |binom(1/2, k)|·η^(1−2k) computed here
        let mut binom = 1.0f64;
        let mut logs = Vec::new();
        for k in 1..=order {
            binom *= (0.5 - (k - 1) as f64) / k as f64;
            logs.push(Some(
                binom.abs().log10() + (1.0 - 2.0 * k as f64) * eta.log10(),
            ));
        }
        let want = fit_rate(&logs, 1, from, order).unwrap();
        let got = case.growth.fit.as_ref().unwrap();
        assert!(
            (got.slope - want.slope).abs() < 1e-9,
            "{eta}: {got:?} vs {want:?}"
        );
        assert!((got.slope + 2.0 * eta.log10()).abs() < 0.2);
        // no exponential digit loss: a couple of digits at most (η = 1/10 even gives exact
        // coefficients at some orders, so a slope says little there)
        for r in &case.runs {
            let worst = r
                .cluster_factor
                .normwise
                .iter()
                .flatten()
                .fold(f64::MIN, |a, &b| a.max(b));
            assert!(
                worst < 2.5,
                "{eta}: {} {:?}",
                r.field,
                r.cluster_factor.normwise
            );
        }
    }
    let p = cut
        .exponents
        .iter()
        .find(|e| e.quantity == "growth")
        .unwrap();
    assert!((p.exponent - 2.0).abs() < 1e-6, "{p:?}");
    let p = crossing
        .exponents
        .iter()
        .find(|e| e.quantity == "loss f64")
        .unwrap();
    assert!((p.exponent - 1.0).abs() < 0.05, "{p:?}");

    // extended Hensel on the projected cut factor X² − u: the series is ±√u, one term
    let e = &b.extended;
    assert_eq!(e.cut_series_nonzero_terms, vec![1, 1]);
    for a in &e.cut_accuracy {
        let rho = a.rho;
        let want = (1.0 - (rho / (1.0 + rho)).sqrt()).abs();
        assert!(
            (a.extended_error - want).abs() < 1e-12 * want.max(1.0),
            "{a:?}"
        );
    }
    // the truncated ordinary series converges for ρ < 1 and diverges for ρ > 1
    let small = e.cut_accuracy.iter().find(|a| a.rho == 0.1).unwrap();
    let large = e.cut_accuracy.iter().find(|a| a.rho == 10.0).unwrap();
    assert!(small.ordinary_error < 1e-5 && large.ordinary_error > 1.0);
    // the paper's Newton polygon of the 3-cluster factor along alpha_m0
    assert_eq!(e.aircraft_newton_vertices, vec![(3, 0), (1, 1), (0, 2)]);
    // the first Hensel-series coefficient of the ±√am pair: the paper's 5.633e-3
    let pair = &e.aircraft_branches[0];
    assert_eq!(pair.slope, (1, 2));
    assert!((pair.log10_coefficients[0].unwrap() - 5.633e-3f64.log10()).abs() < 1e-3);

    // the aircraft runs: f64 and MPFR-53 carry the same precision; each loses a bounded
    // number of digits at order 1 and the reference is far more accurate than any run
    for c in &b.aircraft {
        assert_eq!(c.runs.len(), 2);
        assert_eq!(
            c.cluster_factor.orders,
            (1..=opts.order).collect::<Vec<_>>()
        );
        for r in &c.runs {
            assert_eq!(r.cluster_factor.normwise.len(), opts.order as usize);
            assert!(
                r.cluster_factor
                    .normwise
                    .iter()
                    .flatten()
                    .all(|d| *d < 15.0)
            );
        }
        assert!(c.reference_error.iter().flatten().all(|d| *d < -100.0));
        assert_eq!(c.cluster_roots.len(), c.multiplicity);
        assert_eq!(c.cluster_roots.len() + c.cofactor_roots.len(), 8);
    }
    // serialisable
    let json = serde_json::to_string(&b).unwrap();
    assert!(json.contains("\"cluster cut\""));
}

/// Crossings of two exact factors: `(X − u)` and `(X − 1 + u)` meet at u = 1/2, the roots
/// 0 and 1 of u = 0.
#[test]
fn factor_crossings_identify_the_pair() {
    let f = parse_exact("X - u").unwrap();
    let g = parse_exact("X - 1 + u").unwrap();
    let z = Float::with_val(64, 0);
    let cs = factor_crossings(
        &f,
        &g,
        "X",
        &["u"],
        &[Rational::new()],
        (&z, &z),
        &axis_directions(1),
        2,
    )
    .unwrap();
    assert_eq!(cs.len(), 1);
    assert_eq!(cs[0].kind, CollisionKind::Crossing);
    assert!((cs[0].distance - 0.5).abs() < 1e-15);
    let mut pair: Vec<f64> = cs[0].pair_start.unwrap().iter().map(|p| p.0).collect();
    pair.sort_by(f64::total_cmp);
    assert!(
        pair[0].abs() < 1e-12 && (pair[1] - 1.0).abs() < 1e-12,
        "{pair:?}"
    );
}

/// `X³ − X² − u` has the double root 0 at u = 0; its other branch point is u = −4/27
/// (X = 2/3), where a root from the cluster at 0 meets the root starting at 1.
#[test]
fn tracking_from_near_a_multiple_root() {
    let f = parse_exact("X^3 - X^2 - u").unwrap();
    let z = Float::with_val(64, 0);
    let cs = collisions_tracked_from(
        &f,
        "X",
        &["u"],
        &[Rational::new()],
        (&z, &z),
        &axis_directions(1),
        3,
        1e-6,
    )
    .unwrap();
    let bp = cs.iter().find(|c| c.distance > 0.0).unwrap();
    assert!((bp.s.re.to_f64() + 4.0 / 27.0).abs() < 1e-12);
    assert_eq!(bp.kind, CollisionKind::BranchPoint);
    let mut pair: Vec<f64> = bp
        .pair_start
        .unwrap()
        .iter()
        .map(|p| p.0.hypot(p.1))
        .collect();
    pair.sort_by(f64::total_cmp);
    assert!(pair[0] < 1e-2 && (pair[1] - 1.0).abs() < 1e-2, "{pair:?}");
    assert!(
        collisions_tracked_from(
            &f,
            "X",
            &["u"],
            &[Rational::new()],
            (&z, &z),
            &axis_directions(1),
            3,
            0.0
        )
        .is_err()
    );
    let _ = DensePoly::<RationalField>::zero(RationalField);
}

/// The 2-cluster split of the aircraft: the fitted growth rate along alpha_m0 of the lifted
/// cluster factor agrees with the one predicted from the nearest cluster–cofactor branch
/// point of `F − R`, located independently from the exact discriminant.
#[test]
fn aircraft_two_cluster_growth_matches_its_branch_point() {
    let mut opts = ProblemBOptions::quick();
    opts.order = 10;
    opts.multiplicities = vec![2];
    opts.lifted_axes = vec![0];
    opts.mpfr_bits = Vec::new();
    opts.f64_run = false;
    opts.synthetic_exponents = vec![1];
    let b = problem_b(&opts).unwrap();
    let two = &b.aircraft[0];
    let am = &two.cluster_factor.axes[0];
    assert_eq!(am.param, "alpha_m0");
    let measured = am.fit.as_ref().unwrap().rate;
    let bp = two.nearest_lifted_branch_point.as_ref().unwrap();
    assert_eq!(bp.kind, "branch point");
    let predicted = sqrt_branch_correction(5, 10) / bp.distance;
    assert!(
        (measured / predicted - 1.0).abs() < 0.03,
        "measured {measured}, predicted {predicted} from {bp:?}"
    );
    // and the total-degree rate is the alpha_m0 one
    let total = two.cluster_factor.fit.as_ref().unwrap().rate;
    assert!((total / measured - 1.0).abs() < 1e-9);
}
