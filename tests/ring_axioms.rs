//! One ring-axiom suite (`hensel_lab::domain::testing`), run on every field: Q (GMP and
//! num-rational), MPFR at 53/113/256 bits, f64, complex MPFR and complex f64, the tracked
//! field, Z/p, the polynomial ring Q[x, y], the ball fields and number fields Q(α).
//!
//! Exact fields must satisfy the axioms exactly. Inexact fields must satisfy them within a
//! tolerance that follows from the unit roundoff u: an identity whose two sides each take
//! k roundings differs by at most about 2k·u times the size of the terms involved. Ball
//! fields satisfy them as containment: both sides of an identity, evaluated on the balls of
//! exact rationals, contain the exact value of that identity.

mod common;

use hensel_lab::domain::testing::*;
use hensel_lab::domain::*;
use hensel_lab::poly::{MultiPolyRing, Vars};
use proptest::prelude::*;
use rug::Rational;
use rug::ops::Pow;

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
                prop_assert_eq!(check_numeric_ring_axioms(&ring, &el[0], &el[1], &el[2], $factor), Ok(()));
                prop_assert_eq!(check_numeric_field_axioms(&ring, &el[0], &el[1], $factor), Ok(()));
                prop_assert_eq!(check_rounding(&ring, &t[0].0, &t[0].1, $complex), Ok(()));
                prop_assert_eq!(check_rounding(&ring, &t[1].0, &zero, $complex), Ok(()));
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
// the tracked field computes F's bits (plus an error estimate): F's tolerances apply
field_suite!(axioms_tracked_f64, TrackedField::new(F64Field), false, 8.0);
field_suite!(
    axioms_tracked_mpfr_113,
    TrackedField::new(MpfrField::new(113)),
    false,
    8.0
);

proptest! {
    #![proptest_config(common::config(1.0))]
    /// Z/p satisfies the axioms exactly, for a small prime (where wrap-around is frequent)
    /// and for the largest word prime; its arithmetic agrees with integer arithmetic mod p.
    #[test]
    fn axioms_zp(a in any::<i64>(), b in any::<i64>(), c in any::<i64>()) {
        for f in [Zp::new(7).unwrap(), Zp::new(65_537).unwrap(), word_primes().next().unwrap()] {
            let (x, y, z) = (f.from_i64(a), f.from_i64(b), f.from_i64(c));
            prop_assert_eq!(check_ring_axioms(&f, &x, &y, &z), Ok(()));
            prop_assert_eq!(check_field_axioms(&f, &x, &y), Ok(()));
            let p = f.modulus() as i128;
            let want = (a as i128 * b as i128 + c as i128).rem_euclid(p) as u64;
            let mut acc = z;
            f.mul_add_assign(&mut acc, &x, &y);
            prop_assert_eq!(f.to_u64(&acc), want);
        }
    }

    /// `Zp::dot` (one reduction per four products) is the sum of the products modulo p,
    /// computed over the integers, for up to 24 pairs, most of them residues near p − 1 (the
    /// largest products: a sum of more than four of them would not be reduced correctly).
    #[test]
    fn zp_dot_is_the_sum_of_products(
        pairs in proptest::collection::vec(
            (any::<u64>(), any::<u64>(), proptest::bool::weighted(0.9)),
            0..25
        )
    ) {
        for f in [Zp::new(7).unwrap(), Zp::new(1_000_003).unwrap(), word_primes().next().unwrap()] {
            let p = f.modulus();
            // elements (Montgomery forms in [0, p)), most of them near p − 1: the largest
            // products the reduction sees
            let r: Vec<(u64, u64)> = pairs
                .iter()
                .map(|&(a, b, top)| if top { (p - 1 - a % 3, p - 1 - b % 3) } else { (a % p, b % p) })
                .collect();
            let want = r.iter().fold(0u128, |s, &(a, b)| {
                (s + f.to_u64(&a) as u128 * f.to_u64(&b) as u128 % p as u128) % p as u128
            });
            let got = f.dot(r.iter().copied());
            // canonical (below p), as every element must be for comparisons
            prop_assert!(got < p, "{} is not reduced modulo {}", got, p);
            prop_assert_eq!(f.to_u64(&got) as u128, want);
        }
    }
}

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
        prop_assert_eq!(check_ring_axioms(&ring, &a, &b, &c), Ok(()));
        prop_assert_eq!(check_numeric_ring_axioms(&ring, &a, &b, &c, 0.0), Ok(()));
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
            prop_assert_eq!(check_ball_axioms(&BallMpfrField::new(bits), &q), Ok(()));
        }
        prop_assert_eq!(check_ball_axioms(&BallF64Field, &q), Ok(()));
    }
}

#[test]
fn integer_images_are_correctly_rounded_and_characteristics_forwarded() {
    // n = 2^115 + 2^62 + 1 lies just above the midpoint of 2^115 and its f64 successor
    // 2^115 + 2^63, so the one correct rounding is the successor; rounding the 62-bit pieces
    // one by one would give 2^115
    let n: i128 = (1i128 << 115) + (1i128 << 62) + 1;
    let want = 2f64.powi(115) + 2f64.powi(63);
    assert_eq!(F64Field.from_i128(n), want);
    assert_eq!(TrackedField::new(F64Field).from_i128(n).value, want);
    assert_eq!(MpfrField::new(53).from_i128(n).to_f64(), want);
    assert_eq!(BallF64Field.from_i128(n).mid(), want);
    // exact rings: exact images
    assert_eq!(RationalField.from_i128(n), Rational::from(n));
    let p = Zp::new(1_000_003).unwrap();
    assert_eq!(p.to_u64(&p.from_i128(n)), n.rem_euclid(1_000_003) as u64);
    // a polynomial ring has its coefficients' characteristic
    let ring = MultiPolyRing::new(p, Vars::new(["x"]).unwrap());
    assert_eq!(ring.characteristic(), 1_000_003);
    assert_eq!(
        MultiPolyRing::new(RationalField, Vars::new(["x"]).unwrap()).characteristic(),
        0
    );
}

/// `Q(α)` for α = 2^(1/3) (real) and for α the root of t³ − t − 1 near −0.66 + 0.56i
/// (complex): the disc centres and radii are from the closed form / a quick hand check.
fn number_fields() -> Vec<NumberField> {
    let poly = |c: &[i64]| {
        hensel_lab::poly::DensePoly::new(
            RationalField,
            c.iter().map(|&k| Rational::from(k)).collect(),
        )
    };
    vec![
        NumberField::new(
            &poly(&[-2, 0, 0, 1]),
            IsolatingDisc {
                re: Rational::from((126, 100)),
                im: Rational::new(),
                radius: Rational::from((1, 100)),
            },
            "alpha",
        )
        .unwrap(),
        NumberField::new(
            &poly(&[-1, -1, 0, 1]),
            IsolatingDisc {
                re: Rational::from((-66, 100)),
                im: Rational::from((56, 100)),
                radius: Rational::from((2, 100)),
            },
            "alpha",
        )
        .unwrap(),
    ]
}

proptest! {
    #![proptest_config(common::config(1.0))]
    /// The ring and field axioms hold exactly in Q(α), and the embedding α ↦ root is a ring
    /// homomorphism (to 200 bits).
    #[test]
    fn axioms_number_fields(t in triple(), s in triple()) {
        for k in number_fields() {
            let el: Vec<Vec<Rational>> = t
                .iter()
                .zip(&s)
                .map(|((a, b), (c, _))| k.from_coefficients(vec![a.clone(), b.clone(), c.clone()]))
                .collect();
            prop_assert_eq!(check_ring_axioms(&k, &el[0], &el[1], &el[2]), Ok(()));
            prop_assert_eq!(check_field_axioms(&k, &el[0], &el[1]), Ok(()));
            let prod = k.to_complex(&k.mul(&el[0], &el[1]), 200);
            let sep = k.to_complex(&el[0], 260) * k.to_complex(&el[1], 260);
            let diff = rug::Float::with_val(200, rug::Complex::with_val(200, &prod - &sep).abs_ref());
            let size = rug::Float::with_val(200, sep.abs_ref()) + 1u32;
            prop_assert!(diff <= size * rug::Float::with_val(200, rug::Float::i_exp(1, -190)));
        }
    }

    /// Trager's factorisation over Q(α) recovers a product of planted linear factors
    /// `∏ (y − β_i)` (β_i ∈ Q(α) distinct) and an irreducible quadratic over Q.
    #[test]
    fn factorisation_over_number_fields(t in triple()) {
        use hensel_lab::algorithms::factor::factor_univariate_number_field;
        use hensel_lab::poly::DensePoly;
        let k = &number_fields()[0];
        let betas: Vec<Vec<Rational>> = t
            .iter()
            .enumerate()
            .map(|(i, (a, b))| k.from_coefficients(vec![a.clone() + i as i64 * 7, b.clone()]))
            .collect();
        prop_assume!(betas[0] != betas[1] && betas[1] != betas[2] && betas[0] != betas[2]);
        let mut p = DensePoly::new(k.clone(), vec![k.from_i64(3), k.zero(), k.one()]); // y² + 3
        for b in &betas {
            p = p.mul(&DensePoly::new(k.clone(), vec![k.neg(b), k.one()]));
        }
        let f = factor_univariate_number_field(&p).unwrap();
        prop_assert_eq!(f.len(), 4);
        let roots: Vec<Vec<Rational>> = f
            .iter()
            .filter(|(g, _)| g.degree() == Some(1))
            .map(|(g, _)| k.neg(&g.coeff(0)))
            .collect();
        prop_assert_eq!(roots.len(), 3);
        for b in &betas {
            prop_assert!(roots.contains(b));
        }
        prop_assert!(f.iter().all(|(_, m)| *m == 1));
    }
}
