//! Approximate GCD: known common factors plus controlled noise are recovered with a backward
//! error at most the noise level; exact, MPFR and f64 runs agree; exact inputs give exact GCDs.

mod common;

use common::Lcg;

use hensel_lab::algorithms::approx_gcd::{
    ApproxGcdOptions, Weights, approx_gcd, approx_gcd_of_degree,
};
use hensel_lab::algorithms::gcd::{gcd_modular, gcd_primitive_prs};
use hensel_lab::domain::{F64Field, Magnitude, MpfrField, RationalField, RealField, Ring};
use hensel_lab::poly::DensePoly;
use proptest::prelude::*;
use rug::Rational;

/// `∏ (x − r)` over Q.
fn from_roots(roots: &[Rational]) -> DensePoly<RationalField> {
    let q = RationalField;
    let mut p = DensePoly::constant(q, q.one());
    for r in roots {
        p = p.mul(&DensePoly::new(q, vec![Rational::from(-r), q.one()]));
    }
    p
}

/// Every coefficient multiplied by `1 + eta·r`, `r ∈ [−1, 1]`, exactly over Q.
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

/// ‖(f̃ − f, g̃ − g)‖₂ / ‖(f, g)‖₂ exactly over Q, as an f64.
fn joint_relative_distance(
    f: &DensePoly<RationalField>,
    g: &DensePoly<RationalField>,
    ft: &DensePoly<RationalField>,
    gt: &DensePoly<RationalField>,
) -> f64 {
    let sq = |p: &DensePoly<RationalField>| -> Rational {
        p.coeffs().iter().map(|c| Rational::from(c * c)).sum()
    };
    let num = sq(&ft.sub(f)) + sq(&gt.sub(g));
    let den = sq(f) + sq(g);
    ((num / den).to_f64()).sqrt()
}

fn distinct_roots() -> impl Strategy<Value = Vec<Rational>> {
    // half-integers in [-3, 3], pairwise distinct (separation >= 1/2)
    prop::collection::btree_set(-6i32..=6, 3..=7).prop_map(|s| {
        s.into_iter()
            .map(|k| Rational::from((k, 2)))
            .collect::<Vec<_>>()
    })
}

proptest! {
    #![proptest_config(common::config(0.5))]

    /// f = u·v, g = u·w with coprime v, w, plus relative noise η on every coefficient: at a
    /// tolerance 100η the ε-GCD has the degree of u, its backward error is at most the noise
    /// level (the exact pair (u·v, u·w) is within η), and u is recovered to about κ·η.
    #[test]
    fn noisy_common_factor_is_recovered(
        roots in distinct_roots(),
        split in 1usize..3,
        seed in any::<u64>(),
        eta_exp in 8i32..13,
    ) {
        let k = split.min(roots.len() - 2);
        let (common_roots, rest) = roots.split_at(k);
        let (vr, wr) = rest.split_at(rest.len() / 2);
        let u = from_roots(common_roots);
        let v = from_roots(vr);
        let w = from_roots(wr).scale(&Rational::from(3));
        let f = u.mul(&v);
        let g = u.mul(&w);
        let eta = 10f64.powi(-eta_exp);
        let mut rng = Lcg(seed);
        let fq = noisy(&f, eta, &mut rng);
        let gq = noisy(&g, eta, &mut rng);
        let noise = joint_relative_distance(&fq, &gq, &f, &g);
        prop_assert!(noise <= eta);
        let opts = ApproxGcdOptions::new(100.0 * eta);
        for bits in [53u32, 128] {
            let r = MpfrField::new(bits);
            let res = approx_gcd(&fq.change_field(&r).unwrap(), &gq.change_field(&r).unwrap(), &opts).unwrap();
            prop_assert_eq!(res.degree, k, "bits {}", bits);
            // the unperturbed pair is a candidate: the minimum is not larger (up to rounding)
            prop_assert!(res.backward_error.to_f64() <= noise * 1.01 + 1e-14, "{} > {}", res.backward_error, noise);
            // the reported backward error is the distance of the reported perturbed pair
            let ft = res.perturbed.0.change_field(&RationalField).unwrap();
            let gt = res.perturbed.1.change_field(&RationalField).unwrap();
            let d = joint_relative_distance(&fq, &gq, &ft, &gt);
            prop_assert!((d - res.backward_error.to_f64()).abs() <= 1e-3 * d + 1e-14);
            // u itself: first-order error bound condition · noise (relative), with margin
            let got = res.gcd.change_field(&RationalField).unwrap();
            let err = got.sub(&u).norm_max().to_f64();
            prop_assert!(err <= 100.0 * res.condition.to_f64() * noise * u.norm_max().to_f64() + 1e-12,
                "gcd error {err}, condition {}", res.condition);
        }
    }

    /// Exact input with an exact common factor: over Q the ε-GCD is the exact GCD (the
    /// modular algorithm's), with backward error exactly zero; MPFR at 256 bits agrees.
    #[test]
    fn exact_gcd_over_q_and_mpfr_agree(roots in distinct_roots(), split in 1usize..3) {
        let k = split.min(roots.len() - 2);
        let (common_roots, rest) = roots.split_at(k);
        let (vr, wr) = rest.split_at(rest.len() / 2);
        let u = from_roots(common_roots);
        let f = u.mul(&from_roots(vr)).scale(&Rational::from((2, 7)));
        let g = u.mul(&from_roots(wr));
        let opts = ApproxGcdOptions::new(1e-20);
        let exact = approx_gcd(&f, &g, &opts).unwrap();
        prop_assert_eq!(exact.degree, k);
        prop_assert!(exact.gcd.eq_exact(&gcd_modular(&f, &g)));
        prop_assert!(exact.backward_error.is_zero());
        let r = MpfrField::new(256);
        let m = approx_gcd(&f.change_field(&r).unwrap(), &g.change_field(&r).unwrap(), &opts).unwrap();
        prop_assert_eq!(m.degree, k);
        let diff = m.gcd.change_field(&RationalField).unwrap().sub(&exact.gcd).norm_max();
        prop_assert!(diff.to_f64() < 1e-60, "{}", diff);
    }

    /// The modular GCD agrees with the primitive remainder sequence.
    #[test]
    fn modular_gcd_matches_prs(a in common::dense_q(7), b in common::dense_q(6), c in common::dense_q(4)) {
        let x = a.mul(&c);
        let y = b.mul(&c);
        prop_assert!(gcd_modular(&x, &y).eq_exact(&gcd_primitive_prs(&x, &y)));
    }
}

/// The doc example of the module, in every field: (x − 1)(x − 2) perturbed against
/// (x − 1)(x + 3).
#[test]
fn tolerance_above_and_below_the_perturbation() {
    let q = RationalField;
    let one = Rational::from(1);
    let f = from_roots(&[one.clone(), Rational::from(2)]).add(&DensePoly::monomial(
        q,
        Rational::from((1, 1_000_000_000)),
        1,
    ));
    let g = from_roots(&[one, Rational::from(-3)]);
    // the perturbation 1e-9·x is a relative 2-norm change of 1e-9/‖(f, g)‖₂ = 1e-9/√28
    let noise = joint_relative_distance(&f, &g, &from_roots(&[1.into(), 2.into()]), &g);
    assert!((noise - 1e-9 / 28f64.sqrt()).abs() < 1e-15);
    let above = ApproxGcdOptions::new(1e-6);
    let below = ApproxGcdOptions::new(1e-12);
    let check = |deg_above: usize, deg_below: usize, beta: f64| {
        assert_eq!(deg_above, 1);
        assert_eq!(deg_below, 0);
        assert!(beta <= noise * 1.001, "{beta}");
    };
    let a = approx_gcd(&f, &g, &above).unwrap();
    let b = approx_gcd(&f, &g, &below).unwrap();
    check(a.degree, b.degree, a.backward_error.to_f64());
    let r = MpfrField::new(100);
    let (fr, gr) = (f.change_field(&r).unwrap(), g.change_field(&r).unwrap());
    let a = approx_gcd(&fr, &gr, &above).unwrap();
    let b = approx_gcd(&fr, &gr, &below).unwrap();
    check(a.degree, b.degree, a.backward_error.to_f64());
    let (ff, gf) = (
        f.change_field(&F64Field).unwrap(),
        g.change_field(&F64Field).unwrap(),
    );
    let a = approx_gcd(&ff, &gf, &above).unwrap();
    let b = approx_gcd(&ff, &gf, &below).unwrap();
    check(a.degree, b.degree, a.backward_error.to_f64());
    // the root of the ε-GCD is within κ·β of 1
    assert!((a.gcd.coeff(0) + 1.0).abs() < 10.0 * a.condition.to_f64() * 1e-9);
    // the Sylvester test excluded degree 2 without Gauss-Newton
    assert_eq!(a.attempts[0].degree, 2);
    assert!(a.attempts[0].backward_error.is_none());
}

/// Zeng's weights matter for polynomials whose coefficients span many orders of magnitude:
/// p = (x−1)^20 (x−2)^15 (x−3)^10 (x−4)^5 rounded to f64 and p'. Normwise, the pair is
/// within 1e-10 of pairs with a GCD of degree 47 (a spurious common root where both are
/// small); with the weights min(1, 1/|c|) the GCD has the true degree 46.
#[test]
fn weights_decide_the_zeng_gcd() {
    let one = Rational::from(1);
    let mut roots = Vec::new();
    for (r, m) in [(1, 20), (2, 15), (3, 10), (4, 5)] {
        for _ in 0..m {
            roots.push(Rational::from(r) * &one);
        }
    }
    let p = from_roots(&roots).change_field(&F64Field).unwrap();
    let dp = p.derivative();
    let hybrid = ApproxGcdOptions::new(1e-10).with_weights(Weights::Hybrid);
    let r = approx_gcd(&p, &dp, &hybrid).unwrap();
    assert_eq!(r.degree, 46);
    assert!(r.backward_error.to_f64() < 1e-14);
    // the GCD is (x−1)^19 (x−2)^14 (x−3)^9 (x−4)^4, coefficient by coefficient
    let mut exact_roots = Vec::new();
    for (r, m) in [(1, 19), (2, 14), (3, 9), (4, 4)] {
        for _ in 0..m {
            exact_roots.push(Rational::from(r));
        }
    }
    let want = from_roots(&exact_roots);
    for (c, w) in r.gcd.coeffs().iter().zip(want.coeffs()) {
        let w = w.to_f64();
        assert!(((c - w) / w).abs() < 1e-8, "{c} vs {w}");
    }
    let normwise = approx_gcd(&p, &dp, &ApproxGcdOptions::new(1e-10)).unwrap();
    assert!(normwise.degree >= 46);
}

/// A given degree: the backward error is reported whatever its size.
#[test]
fn given_degree_and_errors() {
    let q = RationalField;
    let f = from_roots(&[1.into(), 2.into(), 5.into()]);
    let g = from_roots(&[(-1).into(), 3.into()]);
    let r = approx_gcd_of_degree(&f, &g, 1, &ApproxGcdOptions::new(1e-10)).unwrap();
    assert_eq!(r.degree, 1);
    assert!(r.backward_error.to_f64() > 1e-3);
    assert!(approx_gcd_of_degree(&f, &g, 3, &ApproxGcdOptions::new(1e-10)).is_err());
    let zero = DensePoly::zero(q);
    assert!(approx_gcd(&zero, &zero, &ApproxGcdOptions::new(1e-10)).is_err());
    // gcd(f, 0) = f (monic)
    let r = approx_gcd(&f, &zero, &ApproxGcdOptions::new(1e-10)).unwrap();
    assert!(r.gcd.eq_exact(&f));
    let bad = DensePoly::new(F64Field, vec![1.0, f64::NAN, 1.0]);
    let ok = DensePoly::new(F64Field, vec![1.0, 1.0]);
    assert!(approx_gcd(&bad, &ok, &ApproxGcdOptions::new(1e-10)).is_err());
    // a tolerance far outside the f64 range works in MPFR
    let r = MpfrField::new(2000);
    let tiny = ApproxGcdOptions::new(1.0).with_tolerance(Magnitude::pow2(-1500));
    let fr = f.change_field(&r).unwrap();
    let gr = f.mul(&g).change_field(&r).unwrap();
    let res = approx_gcd(&fr, &gr, &tiny).unwrap();
    assert_eq!(res.degree, 3);
    assert!(res.backward_error < Magnitude::pow2(-1500));
    let _ = r.to_f64(&r.one());
}
