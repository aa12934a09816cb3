//! One ring-axiom suite, run on every field: Q (GMP and num-rational), MPFR at 53/113/256
//! bits, f64, complex MPFR and complex f64, the polynomial ring Q[x, y], and the ball fields.
//!
//! Exact fields must satisfy the axioms exactly. Inexact fields must satisfy them within a
//! tolerance that follows from the unit roundoff u: an identity whose two sides each take
//! k roundings differs by at most about 2k·u times the size of the terms involved. Ball
//! fields satisfy them as containment: both sides of an identity, evaluated on the balls of
//! exact rationals, contain the exact value of that identity.

mod common;

use hensel_lab::domain::*;
use hensel_lab::poly::{MultiPolyRing, Vars};
use proptest::prelude::*;
use rug::Rational;
use rug::ops::Pow;

/// `x ≈ y` within `factor · u · scale` (exactly equal for exact rings).
fn close<R: Ring>(ring: &R, x: &R::Element, y: &R::Element, scale: Magnitude, factor: f64) -> bool {
    if ring.is_exact() {
        return ring.eq_exact(x, y);
    }
    let diff = ring.magnitude(&ring.sub(x, y));
    diff <= ring.unit_roundoff() * Magnitude::from_f64(factor) * scale
}

fn check_ring<R: Ring>(ring: &R, a: &R::Element, b: &R::Element, c: &R::Element, factor: f64) {
    let m = |x: &R::Element| ring.magnitude(x);
    let zero = ring.zero();
    let one = ring.one();
    // exact in every field: identities that involve a single correctly rounded operation
    assert!(ring.eq_exact(&ring.add(a, b), &ring.add(b, a)), "a+b = b+a");
    assert!(ring.eq_exact(&ring.mul(a, b), &ring.mul(b, a)), "ab = ba");
    assert!(ring.eq_exact(&ring.add(a, &zero), a), "a+0 = a");
    assert!(ring.eq_exact(&ring.mul(a, &one), a), "a·1 = a");
    assert!(ring.is_zero(&ring.sub(a, a)), "a−a = 0");
    assert!(ring.is_zero(&ring.add(a, &ring.neg(a))), "a+(−a) = 0");
    assert!(ring.is_zero(&ring.mul(a, &zero)), "a·0 = 0");
    assert!(ring.eq_exact(&ring.neg(&ring.neg(a)), a), "−(−a) = a");
    // within rounding
    let s_add = m(a) + m(b) + m(c);
    assert!(
        close(
            ring,
            &ring.add(&ring.add(a, b), c),
            &ring.add(a, &ring.add(b, c)),
            s_add,
            factor
        ),
        "(a+b)+c ≈ a+(b+c)"
    );
    let s_mul = m(a) * m(b) * m(c);
    assert!(
        close(
            ring,
            &ring.mul(&ring.mul(a, b), c),
            &ring.mul(a, &ring.mul(b, c)),
            s_mul,
            factor
        ),
        "(ab)c ≈ a(bc)"
    );
    let s_dist = m(a) * (m(b) + m(c));
    assert!(
        close(
            ring,
            &ring.mul(a, &ring.add(b, c)),
            &ring.add(&ring.mul(a, b), &ring.mul(a, c)),
            s_dist,
            factor
        ),
        "a(b+c) ≈ ab+ac"
    );
    let mut acc = c.clone();
    ring.mul_add_assign(&mut acc, a, b);
    assert!(
        close(
            ring,
            &acc,
            &ring.add(c, &ring.mul(a, b)),
            m(a) * m(b) + m(c),
            factor
        ),
        "fused c+ab ≈ c+ab"
    );
    let mut acc = a.clone();
    ring.sub_assign(&mut acc, b);
    assert!(ring.eq_exact(&acc, &ring.sub(a, b)), "a −= b is a − b");
    assert!(
        close(
            ring,
            &ring.pow(a, 3),
            &ring.mul(a, &ring.mul(a, a)),
            m(a) * m(a) * m(a),
            factor
        ),
        "a^3 ≈ a·a·a"
    );
    assert!(ring.is_one(&ring.pow(a, 0)), "a^0 = 1");
    assert!(ring.eq_exact(&ring.from_i64(-7), &ring.from_rational(&Rational::from(-7))));
}

fn check_field<R: Field>(ring: &R, a: &R::Element, b: &R::Element, factor: f64) {
    if ring.is_zero(a) {
        assert!(ring.try_inv(a).is_err(), "1/0 is an error");
        return;
    }
    let inv = ring.try_inv(a).unwrap();
    assert!(
        close(
            ring,
            &ring.mul(a, &inv),
            &ring.one(),
            Magnitude::ONE,
            factor
        ),
        "a·(1/a) ≈ 1"
    );
    let q = ring.try_div(b, a).unwrap();
    assert!(
        close(ring, &ring.mul(&q, a), b, ring.magnitude(b), factor),
        "(b/a)·a ≈ b"
    );
}

/// Correct rounding of the conversion from Q: |fl(q) − q| ≤ u·|q| (per part).
fn check_rounding<R: ConvertExact>(ring: &R, re: &Rational, im: &Rational) {
    let x = match ring.from_rational_parts(re, im) {
        Ok(x) => x,
        Err(_) => {
            assert!(*im.numer() != 0, "a real value must convert");
            return;
        }
    };
    let (xr, xi) = ring.to_rational_parts(&x).unwrap();
    let u = ring.unit_roundoff();
    for (exact, got) in [(re, &xr), (im, &xi)] {
        let err = Magnitude::from_rational(&Rational::from(exact - got));
        assert!(
            err <= u * Magnitude::from_rational(exact),
            "rounding of {exact} gave {got}"
        );
    }
}

fn triple() -> impl Strategy<Value = [(Rational, Rational); 3]> {
    let pair = || (common::rational(), common::rational());
    (pair(), pair(), pair()).prop_map(|(a, b, c)| [a, b, c])
}

macro_rules! field_suite {
    ($name:ident, $ring:expr, $complex:expr, $factor:expr) => {
        proptest! {
            #![proptest_config(common::config(1.0))]
            #[test]
            fn $name(t in triple()) {
                let ring = $ring;
                let zero = Rational::new();
                let el: Vec<_> = t
                    .iter()
                    .map(|(re, im)| {
                        let im = if $complex { im.clone() } else { zero.clone() };
                        ring.from_rational_parts(re, &im).unwrap()
                    })
                    .collect();
                check_ring(&ring, &el[0], &el[1], &el[2], $factor);
                check_field(&ring, &el[0], &el[1], $factor);
                check_rounding(&ring, &t[0].0, &t[0].1);
                check_rounding(&ring, &t[1].0, &zero);
            }
        }
    };
}

field_suite!(axioms_q_gmp, RationalField, false, 0.0);
field_suite!(axioms_q_num_rational, BigRationalField, false, 0.0);
field_suite!(axioms_mpfr_53, MpfrField::new(53), false, 8.0);
field_suite!(axioms_mpfr_113, MpfrField::new(113), false, 8.0);
field_suite!(axioms_mpfr_256, MpfrField::new(256), false, 8.0);
field_suite!(axioms_f64, F64Field, false, 8.0);
field_suite!(
    axioms_complex_mpfr_53,
    ComplexMpfrField::new(53),
    true,
    16.0
);
field_suite!(
    axioms_complex_mpfr_256,
    ComplexMpfrField::new(256),
    true,
    16.0
);
field_suite!(axioms_complex_f64, ComplexF64Field, true, 16.0);

proptest! {
    #![proptest_config(common::config(0.5))]
    /// The polynomial ring Q[x, y] as a ring object satisfies the axioms exactly.
    #[test]
    fn axioms_polynomial_ring_q_xy(
        a in common::multi_q(&["x", "y"], 5, 3),
        b in common::multi_q(&["x", "y"], 5, 3),
        c in common::multi_q(&["x", "y"], 5, 3),
    ) {
        let ring = MultiPolyRing::new(RationalField, Vars::new(["x", "y"]).unwrap());
        check_ring(&ring, &a, &b, &c, 0.0);
    }
}

#[test]
fn division_by_exact_zero_is_an_error_in_every_field() {
    assert!(RationalField.try_inv(&RationalField.zero()).is_err());
    assert!(BigRationalField.try_inv(&BigRationalField.zero()).is_err());
    assert!(F64Field.try_div(&1.0, &0.0).is_err());
    let m = MpfrField::new(80);
    assert!(m.try_div(&m.one(), &m.zero()).is_err());
    let c = ComplexMpfrField::new(80);
    assert!(c.try_inv(&c.zero()).is_err());
    assert!(ComplexF64Field.try_inv(&ComplexF64Field.zero()).is_err());
}

#[test]
fn conversions_chain_exactly() {
    // Q → MPFR(200) → MPFR(60) → f64 → Q: each step one correct rounding, read back exactly
    let q = RationalField;
    let third = Rational::from((1, 3));
    let m200 = convert(&q, &MpfrField::new(200), &third).unwrap();
    let m60 = convert(&MpfrField::new(200), &MpfrField::new(60), &m200).unwrap();
    assert_eq!(m60.prec(), 60);
    let d = convert(&MpfrField::new(60), &F64Field, &m60).unwrap();
    assert_eq!(d, 1.0 / 3.0);
    let back = convert(&F64Field, &q, &d).unwrap();
    assert_eq!(back, Rational::from_f64(1.0 / 3.0).unwrap());
    // f64 → Q is exact: 0.1 is 3602879701896397/2^55
    let tenth = F64Field.to_rational(&0.1).unwrap();
    assert_eq!(
        tenth,
        Rational::from((3602879701896397u64, rug::Integer::from(1) << 55))
    );
    // a complex value does not go into a real field
    let c = ComplexF64Field;
    let z = c.from_parts(&1.0, &2.0);
    assert!(convert(&c, &F64Field, &z).is_err());
    assert!(
        F64Field
            .from_rational_parts(
                &Rational::from(rug::Integer::from(10).pow(400u32)),
                &Rational::new()
            )
            .is_err()
    );
}

#[test]
fn zero_test_policy_is_exact_for_q_and_thresholded_for_floats() {
    let q = RationalField;
    let tiny = Rational::from((1, rug::Integer::from(10).pow(500)));
    assert_eq!(
        ZeroTest::EXACT.decide(&q, &tiny, Magnitude::ONE),
        Decision::NonZero
    );
    assert_eq!(
        ZeroTest::EXACT.decide(&q, &q.zero(), Magnitude::ONE),
        Decision::Zero
    );
    let f = F64Field;
    let policy = ZeroTest::rounding(&f, 4.0);
    // 4u relative to norm 1: 1e-16 is negligible, 1e-15 is not
    assert!(policy.is_negligible(&f, &1e-16, Magnitude::ONE));
    assert!(!policy.is_negligible(&f, &1e-15, Magnitude::ONE));
    // an exact-zero policy never calls a tiny float zero
    assert!(!ZeroTest::EXACT.is_negligible(&f, &1e-300, Magnitude::ONE));
    // MPFR values far below the f64 range are still compared correctly
    let m = MpfrField::new(100);
    let small = m.from_rational(&tiny);
    let norm = Magnitude::from_rational(&Rational::from((1, rug::Integer::from(10).pow(490))));
    assert!(ZeroTest::relative(Magnitude::from_f64(1e-9)).is_negligible(&m, &small, norm));
    assert!(!ZeroTest::relative(Magnitude::from_f64(1e-11)).is_negligible(&m, &small, norm));
}

/// `exact ∈ x` for a ball element, decided exactly.
fn ball_contains<F: RealField>(ring: &F, x: &F::Element, exact: &Rational) -> bool {
    match (ring.to_rational(x), ring.error_radius(x).to_rational()) {
        (Ok(m), Some(r)) => (exact - m).abs() <= r,
        _ => false, // these small inputs never overflow
    }
}

/// The axioms as containment: each side of each identity, computed on the balls of the
/// exact rationals `q`, contains the exact value.
fn check_ball_axioms<F: RealField>(ring: &F, q: &[Rational; 3]) {
    let [a, b, c] = q.clone().map(|x| ring.from_rational(&x));
    let [qa, qb, qc] = q;
    let has = |x: &F::Element, v: Rational, what: &str| {
        assert!(
            ball_contains(ring, x, &v),
            "{what} in {}: {} ± {} does not contain {v}",
            ring.name(),
            ring.to_string(x),
            ring.error_radius(x)
        );
    };
    let sum = Rational::from(qa + qb) + qc;
    has(&ring.add(&ring.add(&a, &b), &c), sum.clone(), "(a+b)+c");
    has(&ring.add(&a, &ring.add(&b, &c)), sum, "a+(b+c)");
    let prod = Rational::from(qa * qb) * qc;
    has(&ring.mul(&ring.mul(&a, &b), &c), prod.clone(), "(ab)c");
    has(&ring.mul(&a, &ring.mul(&b, &c)), prod, "a(bc)");
    let dist = qa * Rational::from(qb + qc);
    has(&ring.mul(&a, &ring.add(&b, &c)), dist.clone(), "a(b+c)");
    has(
        &ring.add(&ring.mul(&a, &b), &ring.mul(&a, &c)),
        dist,
        "ab+ac",
    );
    has(&ring.sub(&a, &a), Rational::new(), "a−a");
    has(&ring.add(&a, &ring.neg(&a)), Rational::new(), "a+(−a)");
    has(&ring.mul(&a, &ring.zero()), Rational::new(), "a·0");
    assert!(
        ring.is_zero(&ring.mul(&a, &ring.zero())),
        "a·0 is the exact zero"
    );
    assert!(
        ring.eq_exact(&ring.add(&a, &b), &ring.add(&b, &a)),
        "a+b = b+a"
    );
    assert!(
        ring.eq_exact(&ring.mul(&a, &b), &ring.mul(&b, &a)),
        "ab = ba"
    );
    assert!(ring.eq_exact(&ring.neg(&ring.neg(&a)), &a), "−(−a) = a");
    let mut acc = c.clone();
    ring.mul_add_assign(&mut acc, &a, &b);
    has(&acc, Rational::from(qa * qb) + qc, "c+ab fused");
    has(&ring.pow(&a, 3), qa.clone().pow(3u32), "a^3");
    assert!(ring.is_one(&ring.pow(&a, 0)), "a^0 = 1");
    if *qa.numer() != 0 {
        let inv = ring.try_inv(&a).unwrap();
        has(&ring.mul(&a, &inv), Rational::from(1), "a·(1/a)");
        let quo = ring.try_div(&b, &a).unwrap();
        has(&ring.mul(&quo, &a), qb.clone(), "(b/a)·a");
    } else {
        assert!(ring.try_inv(&a).is_err(), "1/0 is an error");
    }
}

proptest! {
    #![proptest_config(common::config(1.0))]
    #[test]
    fn axioms_ball_fields_as_containment(
        a in common::rational(),
        b in common::rational(),
        c in common::rational(),
    ) {
        let q = [a, b, c];
        for bits in [2u32, 24, 53, 256] {
            check_ball_axioms(&BallMpfrField::new(bits), &q);
        }
        check_ball_axioms(&BallF64Field, &q);
    }
}
