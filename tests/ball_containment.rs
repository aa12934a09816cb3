//! Ball arithmetic is rigorous: for every operation, random exact rational points of the
//! input balls (end points, centre and an interior point) are pushed through the operation in
//! exact rational arithmetic (`rug::Rational`), and the exact result must lie in the output
//! ball. The containment check is exact (the radius is read back with
//! `Magnitude::to_rational`), and a loose tightness check makes sure no radius is inflated to
//! infinity to pass.
//!
//! Both ball fields are covered: MPFR midpoints at 2..256 bits (also mixed-precision
//! operands) and f64 midpoints, with adversarial inputs: huge and tiny exponents,
//! cancellation, the f64 subnormal range and overflow.

mod common;

use hensel_lab::Error;
use hensel_lab::domain::SquareRoots;
use hensel_lab::domain::*;
use proptest::prelude::*;
use rug::ops::Pow;
use rug::{Float, Integer, Rational};

// ---------------------------------------------------------------------------------------
// exact helpers (independent of the library's own `contains`)

fn pow2(e: i32) -> Rational {
    if e >= 0 {
        Rational::from(Integer::from(1) << e as u32)
    } else {
        Rational::from((1, Integer::from(1) << (-e) as u32))
    }
}

/// The exact midpoint and radius of an element (`None`: not a finite ball).
fn mid_rad<F: RealField>(ring: &F, x: &F::Element) -> Option<(Rational, Rational)> {
    let r = ring.error_radius(x).to_rational()?;
    let m = ring.to_rational(x).ok()?;
    Some((m, r))
}

/// `exact ∈ x`, decided exactly. A non-finite ball must have an infinite radius.
fn encloses<F: RealField>(ring: &F, x: &F::Element, exact: &Rational) -> bool {
    match mid_rad(ring, x) {
        Some((m, r)) => Rational::from(exact - &m).abs() <= r,
        None => ring.error_radius(x).is_infinite(),
    }
}

fn assert_encloses<F: RealField>(ring: &F, x: &F::Element, exact: &Rational, what: &str) {
    assert!(
        encloses(ring, x, exact),
        "{what} in {}: {} ± {} does not contain {exact}",
        ring.name(),
        ring.to_string(x),
        ring.error_radius(x)
    );
}

/// Loose tightness: `rad ≤ 4·propagated + 4u·|mid| + 2^-1070` and finite.
fn assert_tight<F: RealField>(ring: &F, x: &F::Element, propagated: &Rational, what: &str) {
    let (m, r) = mid_rad(ring, x).unwrap_or_else(|| panic!("{what}: an infinite ball"));
    let u = ring.unit_roundoff().to_rational().unwrap();
    let bound = Rational::from(propagated * 4u32) + (&u * m.abs() * 4u32) + pow2(-1070);
    assert!(
        r <= bound,
        "{what} in {}: radius {} is far above the propagated {}",
        ring.name(),
        ring.error_radius(x),
        Magnitude::from_rational(propagated)
    );
}

/// Points of a ball: both end points, the centre and `mid + t·rad`.
fn points(m: &Rational, r: &Rational, t: &Rational) -> Vec<Rational> {
    vec![
        Rational::from(m - r),
        Rational::from(m + r),
        m.clone(),
        (m + Rational::from(r * t)),
    ]
}

fn ball_points<F: RealField>(
    ring: &F,
    x: &F::Element,
    t: &Rational,
) -> (Rational, Rational, Vec<Rational>) {
    let (m, r) = mid_rad(ring, x).expect("finite input ball");
    let p = points(&m, &r, t);
    (m, r, p)
}

/// `√x ∈ [c − r, c + r]`, exactly: both end points squared against x.
fn encloses_sqrt<F: RealField>(ring: &F, s: &F::Element, x: &Rational) -> bool {
    let Some((c, r)) = mid_rad(ring, s) else {
        return ring.error_radius(s).is_infinite();
    };
    let lo = Rational::from(&c - &r);
    let hi = Rational::from(&c + &r);
    let lo_ok = lo <= 0 || Rational::from(&lo * &lo) <= *x;
    let hi_ok = hi >= 0 && Rational::from(&hi * &hi) >= *x;
    lo_ok && hi_ok
}

// ---------------------------------------------------------------------------------------
// the checks, generic over both ball fields

/// Every binary and unary operation on `a`, `b` (and `c` for the fused operation).
fn check_all<F: RealField + SquareRoots>(
    ring: &F,
    a: &F::Element,
    b: &F::Element,
    c: &F::Element,
    t: &Rational,
    n: u64,
) {
    let (ma, ra, pa) = ball_points(ring, a, t);
    let (mb, rb, pb) = ball_points(ring, b, t);
    let (_, rc, pc) = ball_points(ring, c, t);

    let sum = ring.add(a, b);
    let diff = ring.sub(a, b);
    let prod = ring.mul(a, b);
    let mut fused = c.clone();
    ring.mul_add_assign(&mut fused, a, b);
    for x in &pa {
        for y in &pb {
            assert_encloses(ring, &sum, &Rational::from(x + y), "a + b");
            assert_encloses(ring, &diff, &Rational::from(x - y), "a − b");
            assert_encloses(ring, &prod, &Rational::from(x * y), "a·b");
            for z in &pc {
                assert_encloses(ring, &fused, &(z + Rational::from(x * y)), "c + a·b");
            }
        }
    }
    let ab_prop = (ma.clone().abs() * &rb) + (mb.clone().abs() * &ra) + Rational::from(&ra * &rb);
    if ring.to_rational(&sum).is_ok() {
        assert_tight(ring, &sum, &Rational::from(&ra + &rb), "a + b");
        assert_tight(ring, &diff, &Rational::from(&ra + &rb), "a − b");
    }
    if ring.to_rational(&prod).is_ok() {
        assert_tight(ring, &prod, &ab_prop, "a·b");
    }
    if ring.to_rational(&fused).is_ok() {
        // the f64 version rounds a·b before the sum: allow u·|a·b| for that rounding
        let u = ring.unit_roundoff().to_rational().unwrap();
        let extra = &u * Rational::from(&ma * &mb).abs();
        assert_tight(
            ring,
            &fused,
            &(Rational::from(&ab_prop + &rc) + extra),
            "c + a·b",
        );
    }

    let neg = ring.neg(a);
    let abs = ring.abs(a);
    let power = ring.pow(a, n);
    for x in &pa {
        assert_encloses(ring, &neg, &Rational::from(-x), "−a");
        assert_encloses(ring, &abs, &x.clone().abs(), "|a|");
        let xn = if n == 0 {
            Rational::from(1)
        } else {
            x.clone().pow(n as u32)
        };
        assert_encloses(ring, &power, &xn, &format!("a^{n}"));
    }
    match ring.sqrt_checked(a) {
        Some(s) => {
            // only for balls inside [0, ∞)
            assert!(
                Rational::from(&ma - &ra) >= 0,
                "a square root of a ball with negatives"
            );
            for x in &pa {
                assert!(
                    encloses_sqrt(ring, &s, x),
                    "√{x} not in {} ± {}",
                    ring.to_string(&s),
                    ring.error_radius(&s)
                );
            }
        }
        None => assert!(
            Rational::from(&ma - &ra) < 0,
            "no square root of a ball inside [0, ∞): {} ± {}",
            ring.to_string(a),
            ring.error_radius(a)
        ),
    }

    check_division(ring, a, b, &pa, &mb, &rb, &pb);
}

fn check_division<F: RealField>(
    ring: &F,
    a: &F::Element,
    b: &F::Element,
    pa: &[Rational],
    mb: &Rational,
    rb: &Rational,
    pb: &[Rational],
) {
    let contains_zero = mb.clone().abs() <= *rb;
    match (ring.try_inv(b), ring.try_div(a, b)) {
        (Ok(inv), Ok(quo)) => {
            assert!(!contains_zero, "inverted a ball containing zero");
            for y in pb {
                assert_encloses(ring, &inv, &Rational::from(y.recip_ref()), "1/b");
                for x in pa {
                    assert_encloses(ring, &quo, &Rational::from(x / y), "a/b");
                }
            }
            // far from zero the radius is of the order of the propagated one
            if Rational::from(rb * 2u32) < mb.clone().abs() && ring.to_rational(&inv).is_ok() {
                let m2 = Rational::from(mb * mb);
                assert_tight(ring, &inv, &(Rational::from(rb * 2u32) / m2), "1/b");
            }
        }
        (Err(e1), Err(e2)) => {
            for e in [e1, e2] {
                match e {
                    Error::DivisionByZero(_) => {
                        assert!(*mb == 0 && *rb == 0, "DivisionByZero for a non-zero ball");
                    }
                    Error::InsufficientPrecision { .. } => {
                        // contains zero, or touches it within the 2^-50 slack of the test
                        let slack = rb * (Rational::from(1) + pow2(-50));
                        assert!(
                            mb.clone().abs() <= slack,
                            "refused to invert a ball away from zero"
                        );
                    }
                    Error::NotRepresentable(_) => {}
                    other => panic!("unexpected error {other}"),
                }
            }
        }
        _ => panic!("try_inv and try_div disagree on whether b is invertible"),
    }
}

// ---------------------------------------------------------------------------------------
// strategies

/// A rational `n/d · 2^e`.
fn scaled_rational(exp: std::ops::RangeInclusive<i32>) -> impl Strategy<Value = Rational> {
    (-1_000_000i64..=1_000_000, 1u32..=997, exp)
        .prop_map(|(n, d, e)| Rational::from((n, d)) * pow2(e))
}

/// A radius relative to the size of `m`: zero, or `f·2^(e(m) + k)` with `k` in `lo..=hi`.
fn radius_for(m: &Rational, sel: u8, f: f64, k: i32) -> Magnitude {
    if sel == 0 {
        return Magnitude::ZERO;
    }
    let e = if *m.numer() == 0 {
        -30
    } else {
        Magnitude::from_rational(m).exponent().unwrap() as i32
    };
    Magnitude::from_parts(f, i64::from(e + k))
}

/// A parameter `t ∈ [−1, 1]` for the interior point.
fn unit() -> impl Strategy<Value = Rational> {
    (-1000i32..=1000).prop_map(|k| Rational::from((k, 1000)))
}

fn mpfr_ball(m: &Rational, prec: u32, rad: Magnitude) -> MpfrBall {
    MpfrBall::new(Float::with_val(prec, m), rad)
}

fn f64_ball(m: &Rational, rad: Magnitude) -> F64Ball {
    F64Ball::new(BallF64Field.from_rational(m).mid(), rad)
}

const PRECS: [u32; 8] = [2, 3, 10, 24, 53, 64, 113, 256];

type BallInput = (Rational, u8, f64, i32);

fn ball_input(exp: std::ops::RangeInclusive<i32>) -> impl Strategy<Value = BallInput> {
    (scaled_rational(exp), 0u8..3, 0.5f64..1.0, -120i32..=2)
}

proptest! {
    #![proptest_config(common::config(2.0))]

    /// MPFR balls at 2..256 bits, operands at their own (other) precision.
    #[test]
    fn mpfr_balls_enclose_every_result(
        a in ball_input(-60..=60),
        b in ball_input(-60..=60),
        c in ball_input(-60..=60),
        prec_i in 0usize..PRECS.len(),
        in_prec_i in 0usize..PRECS.len(),
        t in unit(),
        n in 0u64..=7,
    ) {
        let ring = BallMpfrField::new(PRECS[prec_i]);
        let ip = PRECS[in_prec_i];
        let mk = |x: &BallInput| mpfr_ball(&x.0, ip, radius_for(&x.0, x.1, x.2, x.3));
        check_all(&ring, &mk(&a), &mk(&b), &mk(&c), &t, n);
    }

    /// Exponents far outside the f64 range (±3000) at MPFR precisions.
    #[test]
    fn mpfr_balls_with_huge_and_tiny_exponents(
        a in ball_input(-3000..=3000),
        b in ball_input(-3000..=3000),
        c in ball_input(-3000..=3000),
        prec_i in 0usize..PRECS.len(),
        t in unit(),
    ) {
        let ring = BallMpfrField::new(PRECS[prec_i]);
        let mk = |x: &BallInput| mpfr_ball(&x.0, 300, radius_for(&x.0, x.1, x.2, x.3));
        check_all(&ring, &mk(&a), &mk(&b), &mk(&c), &t, 3);
    }

    /// f64 balls in the normal range.
    #[test]
    fn f64_balls_enclose_every_result(
        a in ball_input(-60..=60),
        b in ball_input(-60..=60),
        c in ball_input(-60..=60),
        t in unit(),
        n in 0u64..=7,
    ) {
        let mk = |x: &BallInput| f64_ball(&x.0, radius_for(&x.0, x.1, x.2, x.3));
        check_all(&BallF64Field, &mk(&a), &mk(&b), &mk(&c), &t, n);
    }

    /// f64 balls in and near the subnormal range (results underflow), and near overflow.
    #[test]
    fn f64_balls_at_the_ends_of_the_range(
        a in ball_input(-1090..=-990),
        b in ball_input(-40..=40),
        c in ball_input(-1090..=-1000),
        big in ball_input(990..=1004),
        t in unit(),
    ) {
        let mk = |x: &BallInput| f64_ball(&x.0, radius_for(&x.0, x.1, x.2, x.3));
        let (a, b, c, big) = (mk(&a), mk(&b), mk(&c), mk(&big));
        check_all(&BallF64Field, &a, &b, &c, &t, 2);
        check_all(&BallF64Field, &c, &a, &b, &t, 2);
        // overflow: either enclosed or an infinite ball
        check_all(&BallF64Field, &big, &big, &b, &t, 2);
        check_all(&BallF64Field, &big, &a, &c, &t, 2);
    }

    /// from_rational: the correctly rounded midpoint, the exact value enclosed, radius zero
    /// exactly when the value is representable.
    #[test]
    fn from_rational_encloses_and_is_exact_when_possible(
        q in scaled_rational(-1100..=1000),
        prec_i in 0usize..PRECS.len(),
    ) {
        let ring = BallMpfrField::new(PRECS[prec_i]);
        let x = ring.from_rational(&q);
        assert_encloses(&ring, &x, &q, "from_rational");
        let (m, r) = mid_rad(&ring, &x).unwrap();
        prop_assert_eq!(r == 0, m == q);
        prop_assert_eq!(x.mid().clone(), Float::with_val(PRECS[prec_i], &q));
        let y = BallF64Field.from_rational(&q);
        assert_encloses(&BallF64Field, &y, &q, "from_rational");
        if let Some((m, r)) = mid_rad(&BallF64Field, &y) {
            prop_assert_eq!(r == 0, m == q);
            // correctly rounded: no f64 is closer (the neighbours are one ulp away)
            let next_up = Rational::from_f64(y.mid().next_up()).unwrap();
            let next_down = Rational::from_f64(y.mid().next_down()).unwrap();
            let err = Rational::from(&q - &m).abs();
            prop_assert!(err <= (&q - next_up).abs());
            prop_assert!(err <= (&q - next_down).abs());
        }
    }

    /// Conversions between precisions keep the enclosure: MPFR p1 → p2, MPFR → f64, f64 → MPFR.
    #[test]
    fn conversions_between_precisions_keep_the_enclosure(
        a in ball_input(-1100..=1000),
        p1 in 0usize..PRECS.len(),
        p2 in 0usize..PRECS.len(),
        t in unit(),
    ) {
        let x = mpfr_ball(&a.0, PRECS[p1], radius_for(&a.0, a.1, a.2, a.3));
        let to = BallMpfrField::new(PRECS[p2]);
        let y = to.round_ball(&x);
        let z = BallF64Field.from_mpfr_ball(&x);
        let back = to.from_f64_ball(&z);
        let (m, r) = (x.mid().to_rational().unwrap(), x.rad().to_rational().unwrap());
        for p in points(&m, &r, &t) {
            assert_encloses(&to, &y, &p, "round_ball");
            assert_encloses(&BallF64Field, &z, &p, "from_mpfr_ball");
            assert_encloses(&to, &back, &p, "from_f64_ball");
        }
        prop_assert_eq!(y.mid().prec(), PRECS[p2]);
    }
}

// ---------------------------------------------------------------------------------------
// adversarial cases

#[test]
fn cancellation_keeps_the_small_term() {
    for prec in [2u32, 24, 53, 64, 200] {
        let ring = BallMpfrField::new(prec);
        for (a, b) in [
            (pow2(200) * Rational::from((1, 3)), pow2(-200)),
            (Rational::from(1), pow2(-100)),
            (Rational::from((-7, 5)), Rational::from((1, 1_000_003))),
        ] {
            let ba = ring.from_rational(&a);
            let bb = ring.from_rational(&b);
            let d = ring.sub(&ring.add(&ba, &bb), &ba);
            assert_encloses(&ring, &d, &b, "(a + b) − a");
            if prec <= 100 && a == 1 {
                // b is lost in the rounding of a + b: the ball must be wide enough to hold it
                assert!(!d.rad().is_zero());
            }
        }
    }
    let f = BallF64Field;
    let a = f.from_rational(&(pow2(60) * Rational::from((1, 3))));
    let b = f.from_rational(&Rational::from((1, 7)));
    let d = f.sub(&f.add(&a, &b), &a);
    assert_encloses(&f, &d, &Rational::from((1, 7)), "(a + b) − a");
    assert!(!d.rad().is_zero());
}

#[test]
fn two_bit_precision_still_encloses() {
    let ring = BallMpfrField::new(2);
    let x = ring.from_rational(&Rational::from((5, 7)));
    let mut acc = ring.zero();
    let mut exact = Rational::new();
    for k in 1..=20 {
        let y = ring.from_rational(&Rational::from((k, 3)));
        ring.mul_add_assign(&mut acc, &x, &y);
        exact += Rational::from((5, 7)) * Rational::from((k, 3));
        assert_encloses(&ring, &acc, &exact, "2-bit dot product");
    }
    let q = ring.try_div(&acc, &ring.from_i64(3)).unwrap();
    assert_encloses(&ring, &q, &Rational::from(&exact / 3u32), "2-bit quotient");
}

#[test]
fn inverting_a_cancelled_difference_needs_enough_bits() {
    let x = Rational::from(1) + pow2(-100);
    for bits in [53u32, 64, 100] {
        let f = BallMpfrField::new(bits);
        let d = f.sub(&f.from_rational(&x), &f.one());
        assert!(
            matches!(f.try_inv(&d), Err(Error::InsufficientPrecision { .. })),
            "{bits}"
        );
    }
    let f = BallMpfrField::new(256);
    let d = f.sub(&f.from_rational(&x), &f.one());
    let inv = f.try_inv(&d).unwrap();
    assert_encloses(&f, &inv, &pow2(100), "1/((1 + 2^-100) − 1)");
    let (inv, bits) = with_increasing_precision(53, 1 << 12, |f: BallMpfrField| {
        f.try_inv(&f.sub(&f.from_rational(&x), &f.one()))
    })
    .unwrap();
    assert_eq!(bits, 106);
    assert_encloses(&BallMpfrField::new(bits), &inv, &pow2(100), "driver result");
    // f64 balls cannot do it at all
    let g = BallF64Field;
    let d = g.sub(&g.from_rational(&x), &g.one());
    assert!(matches!(
        g.try_inv(&d),
        Err(Error::InsufficientPrecision { bits: 53, .. })
    ));
}

#[test]
fn zero_test_is_undecided_for_balls_straddling_the_threshold() {
    let f = BallMpfrField::new(64);
    let ball = |m: f64, r: f64| MpfrBall::new(Float::with_val(64, m), Magnitude::from_f64(r));
    let exact = ZeroTest::EXACT;
    assert_eq!(
        exact.decide(&f, &ball(1e-30, 1e-20), Magnitude::ONE),
        Decision::Undecided
    );
    assert_eq!(
        exact.decide(&f, &ball(1.0, 1e-20), Magnitude::ONE),
        Decision::NonZero
    );
    assert_eq!(exact.decide(&f, &f.zero(), Magnitude::ONE), Decision::Zero);
    // a − a is not exactly zero when a is inexact: undecided under the exact policy
    let third = f.from_rational(&Rational::from((1, 3)));
    assert_eq!(
        exact.decide(&f, &f.sub(&third, &third), Magnitude::ONE),
        Decision::Undecided
    );
    let tol = ZeroTest::absolute(Magnitude::from_f64(1e-10));
    assert_eq!(
        tol.decide(&f, &ball(1e-30, 1e-20), Magnitude::ONE),
        Decision::Zero
    );
    assert_eq!(
        tol.decide(&f, &ball(1e-10, 1e-12), Magnitude::ONE),
        Decision::Undecided
    );
    assert_eq!(
        tol.decide(&f, &ball(1e-9, 1e-12), Magnitude::ONE),
        Decision::NonZero
    );
    // the same for f64 balls, and the checked form turns Undecided into an error
    let g = BallF64Field;
    let b = F64Ball::new(1e-30, Magnitude::from_f64(1e-20));
    assert_eq!(exact.decide(&g, &b, Magnitude::ONE), Decision::Undecided);
    assert!(matches!(
        exact.is_zero_checked(&g, &b, Magnitude::ONE, "x"),
        Err(Error::InsufficientPrecision { bits: 53, .. })
    ));
    assert!(
        !exact
            .is_zero_checked(&g, &g.one(), Magnitude::ONE, "x")
            .unwrap()
    );
    // at the boundary |mid| = rad the ball contains zero: never NonZero
    let touch = ball(0.5, 0.5);
    assert_ne!(exact.decide(&f, &touch, Magnitude::ONE), Decision::NonZero);
}

#[test]
fn accuracy_and_printing() {
    let f = BallMpfrField::new(100);
    let x = f.from_rational(&Rational::from((1, 3)));
    let bits = x.relative_accuracy_bits();
    assert!((100.0..=102.0).contains(&bits), "{bits}");
    assert_eq!(f.one().relative_accuracy_bits(), f64::INFINITY);
    let z = MpfrBall::new(Float::with_val(10, 0), Magnitude::ONE);
    assert_eq!(z.relative_accuracy_bits(), f64::NEG_INFINITY);
    // the midpoint prints so that it parses back to the same bits
    let text = f.to_string(&x);
    let back = hensel_lab::poly::parse(&text, &MpfrField::new(100))
        .unwrap()
        .constant_term();
    assert_eq!(&back, x.mid());
    let s = x.to_string_with_radius();
    let (mid, rad) = s.split_once(" ± ").unwrap();
    // the printed midpoint reads back to the same bits
    let mid_back = Float::with_val(100, Float::parse(mid).unwrap());
    assert_eq!(&mid_back, x.mid());
    // the printed radius covers the radius and the decimal move of the midpoint: the
    // printed ball contains the binary one
    let printed = hensel_lab::domain::parse_decimal(rad).unwrap();
    let mid_exact = hensel_lab::domain::parse_decimal(mid).unwrap();
    let moved = Rational::from(&mid_exact - &x.mid().to_rational().unwrap()).abs();
    assert!(printed >= x.rad().to_rational().unwrap() + moved);
    let g = BallF64Field;
    let y = g.from_rational(&Rational::from((1, 10)));
    assert_eq!(g.to_string(&y), "0.1");
    // 17 digits of the f64 nearest 1/10 (0.1000000000000000055511...)
    assert!(
        y.to_string_with_radius()
            .starts_with("1.0000000000000001e-1 ± ")
    );
    assert!((50.0..=60.0).contains(&y.relative_accuracy_bits()));
}

#[test]
fn bad_inputs_are_errors() {
    assert!(BallMpfrField::try_new(1).is_err());
    assert!(BallMpfrField::try_new(1 << 25).is_err());
    assert_eq!(BallMpfrField::try_new(2).unwrap().prec(), 2);
    for f in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(BallMpfrField::new(53).from_f64(f).is_err());
        assert!(BallF64Field.from_f64(f).is_err());
        let b = F64Ball::new(f, Magnitude::ZERO);
        assert!(b.rad().is_infinite());
        assert!(BallF64Field.to_rational(&b).is_err());
        assert!(BallF64Field.try_inv(&b).is_err());
        assert!(BallF64Field.sqrt(&b).is_none());
    }
    let f = BallMpfrField::new(53);
    assert!(
        f.from_rational_parts(&Rational::from(1), &Rational::from(1))
            .is_err()
    );
    assert!(
        BallF64Field
            .from_rational_parts(&Rational::from(1), &Rational::from(1))
            .is_err()
    );
    assert!(
        BallF64Field
            .from_rational_parts(&pow2(1100), &Rational::new())
            .is_err()
    );
}

// ---------------------------------------------------------------------------------------
// the directed magnitude operations the radii rest on, against exact rationals

fn magnitude() -> impl Strategy<Value = Magnitude> {
    (0.5f64..1.0, -1200i64..=1200, 0u8..8).prop_map(|(m, e, z)| {
        if z == 0 {
            Magnitude::ZERO
        } else {
            Magnitude::from_parts(m, e)
        }
    })
}

fn exact(m: Magnitude) -> Rational {
    m.to_rational().expect("finite")
}

proptest! {
    #![proptest_config(common::config(4.0))]

    /// `add_up`, `mul_up`, `div_up`, `sqrt_up` bound the exact result from above,
    /// `sub_down`, `mul_down`, `div_down`, `sqrt_down` from below; the float conversions are
    /// upper bounds; `cmp_abs_float` is exact.
    #[test]
    fn magnitude_directed_operations_are_rigorous(
        a in magnitude(),
        b in magnitude(),
        q in scaled_rational(-1100..=1100),
        prec_i in 0usize..PRECS.len(),
    ) {
        let (qa, qb) = (exact(a), exact(b));
        prop_assert!(exact(a.add_up(b)) >= Rational::from(&qa + &qb));
        prop_assert!(exact(a.add_down(b)) <= Rational::from(&qa + &qb));
        prop_assert!(exact(a.mul_up(b)) >= Rational::from(&qa * &qb));
        prop_assert!(exact(a.mul_down(b)) <= Rational::from(&qa * &qb));
        let d = Rational::from(&qa - &qb);
        prop_assert!(exact(a.sub_down(b)) <= d.clone().max(Rational::new()));
        if !b.is_zero() {
            prop_assert!(exact(a.div_up(b)) >= Rational::from(&qa / &qb));
            prop_assert!(exact(a.div_down(b)) <= Rational::from(&qa / &qb));
        }
        let s = exact(a.sqrt_up());
        prop_assert!(Rational::from(&s * &s) >= qa);
        let s = exact(a.sqrt_down());
        prop_assert!(Rational::from(&s * &s) <= qa);
        prop_assert!(exact(Magnitude::from_rational_up(&q)) >= q.clone().abs());
        prop_assert!(exact(Magnitude::from_rational_down(&q)) <= q.clone().abs());
        let x = Float::with_val(PRECS[prec_i], &q);
        let xq = x.to_rational().unwrap().abs();
        prop_assert!(exact(Magnitude::from_float_up(&x)) >= xq);
        prop_assert!(exact(Magnitude::from_float_down(&x)) <= xq);
        let ord = a.cmp_abs_float(&x).unwrap();
        prop_assert_eq!(ord, qa.cmp(&xq));
        // Magnitude → float / f64, rounded up
        let up = a.to_float_up(PRECS[prec_i]);
        prop_assert!(up.is_infinite() || up.to_rational().unwrap() >= qa);
        let up = a.to_f64_up();
        prop_assert!(up.is_infinite() || Rational::from_f64(up).unwrap() >= qa);
        if PRECS[prec_i] >= 53 {
            prop_assert_eq!(a.to_float_up(PRECS[prec_i]).to_rational().unwrap(), qa.clone());
        }
    }
}
