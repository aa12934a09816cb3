//! Checked exponent and size arithmetic at the boundary: for every operation that adds or
//! multiplies exponents (products on both code paths, powers, substitutions, Kronecker
//! packing, characteristic polynomials, the cost estimates), the largest case that fits
//! passes with the exponent the closed form gives, and the next one fails with an error
//! naming the limit — never a wrapped exponent.

use hensel_lab::domain::kronecker::{MAX_PACKED_BITS, kronecker_slot_bits};
use hensel_lab::domain::{RationalField, Ring};
use hensel_lab::limits::{Limits, check_series_work, series_work_cost};
use hensel_lab::matrix::Matrix;
use hensel_lab::matrix::charpoly::check_charpoly_exponents;
use hensel_lab::poly::{MAX_MONOMIAL_EXPONENT, MultiPoly, MultiPolyRing, Vars};

const MAX: u64 = MAX_MONOMIAL_EXPONENT;

/// The monomial with these exponents over Q.
fn mono(vars: &[&str], e: &[u64]) -> MultiPoly<RationalField> {
    let q = RationalField;
    let e = e.iter().map(|&x| u32::try_from(x).unwrap()).collect();
    MultiPoly::from_terms(
        q,
        Vars::new(vars.iter().copied()).unwrap(),
        vec![(e, q.one())],
    )
}

fn assert_names_the_limit(e: &hensel_lab::Error) {
    let m = e.to_string();
    assert!(
        m.contains("MAX_MONOMIAL_EXPONENT") && m.contains("4294967295"),
        "{m}"
    );
}

#[test]
fn the_limit_is_the_u32_range() {
    assert_eq!(MAX, (1u64 << 32) - 1);
}

#[test]
fn product_packed_path_at_the_boundary() {
    // one variable: the packed product; 2^31 + (2^31 − 1) = 2^32 − 1 fits exactly
    let a = mono(&["x"], &[1 << 31]);
    let b = mono(&["x"], &[(1 << 31) - 1]);
    let p = a.try_mul(&b).unwrap();
    assert_eq!(p.degree_in(0), Some(u32::MAX));
    assert_eq!(p.len(), 1);
    let e = a.try_mul(&a).unwrap_err(); // 2^32 would wrap to x^0
    assert_names_the_limit(&e);
    assert!(e.to_string().contains("degree 4294967296 in x"), "{e}");
}

#[test]
fn product_unpacked_path_at_the_boundary() {
    // three variables of 32 bits each do not pack into 64 bits: exponent vectors as keys
    let v = ["x", "y", "z"];
    let a = mono(&v, &[1 << 31, 1 << 31, 7]);
    let b = mono(&v, &[(1 << 31) - 1, (1 << 31) - 1, 5]);
    let p = a.try_mul(&b).unwrap();
    assert_eq!(p.exp(0), &[u32::MAX, u32::MAX, 12]);
    // a sum with another term: both monomials survive, none wraps onto the other
    let s = a.add(&mono(&v, &[0, 0, 0]));
    let p = s.try_mul(&b).unwrap();
    assert_eq!(p.len(), 2);
    assert_eq!(p.total_degree(), Some(2 * MAX + 12));
    let e = a.try_mul(&a).unwrap_err();
    assert_names_the_limit(&e);
}

#[test]
#[should_panic(expected = "MAX_MONOMIAL_EXPONENT")]
fn the_infallible_product_panics_instead_of_wrapping() {
    let a = mono(&["x"], &[1 << 31]);
    let _ = a.mul(&a);
}

#[test]
fn accumulating_product_at_the_boundary() {
    // acc += a·b (the Ring's fused multiply-add) with the largest exponent that fits
    let ring = MultiPolyRing::new(RationalField, Vars::new(["x"]).unwrap());
    let a = mono(&["x"], &[1 << 31]);
    let b = mono(&["x"], &[(1 << 31) - 1]);
    let mut acc = mono(&["x"], &[1]);
    ring.mul_add_assign(&mut acc, &a, &b);
    assert_eq!(acc.len(), 2);
    assert_eq!(acc.degree_in(0), Some(u32::MAX));
}

#[test]
fn power_at_the_boundary() {
    // 3 · 1431655765 = 2^32 − 1 exactly
    let x3 = mono(&["x"], &[3]);
    assert_eq!(
        x3.try_pow(1_431_655_765).unwrap().degree_in(0),
        Some(u32::MAX)
    );
    let e = x3.try_pow(1_431_655_766).unwrap_err();
    assert_names_the_limit(&e);
    // (x^65536)^65536 = x^(2^32): the case that printed 0 for "... - 1"
    let e = mono(&["x"], &[65536]).try_pow(65536).unwrap_err();
    assert!(e.to_string().contains("degree 4294967296"), "{e}");
    // a sum: (x^2 + 1)^n has degree 2n
    let s = mono(&["x"], &[2]).add(&mono(&["x"], &[0]));
    assert!(s.try_pow((MAX / 2) + 1).is_err());
    // the zero polynomial and the power 0 never overflow
    assert!(x3.try_pow(0).unwrap().is_constant());
}

#[test]
fn substitution_at_the_boundary() {
    // x^3 with x → y^b has degree 3b in y: b = 1431655765 gives 2^32 − 1, b + 1 overflows
    let v = ["x", "y"];
    let f = mono(&v, &[3, 0]);
    let ok = f.try_substitute(0, &mono(&v, &[0, 1_431_655_765])).unwrap();
    assert_eq!(ok.exp(0), &[0, u32::MAX]);
    let e = f
        .try_substitute(0, &mono(&v, &[0, 1_431_655_766]))
        .unwrap_err();
    assert_names_the_limit(&e);
    assert!(e.to_string().contains("substituting for x"), "{e}");
    // the bound counts the exponents already there: y^(2^32 − 4) · (x → y) ^3 fits exactly
    let g = mono(&v, &[3, MAX - 3]);
    assert_eq!(
        g.try_substitute(0, &mono(&v, &[0, 1])).unwrap().exp(0),
        &[0, u32::MAX]
    );
    assert!(
        mono(&v, &[3, MAX - 2])
            .try_substitute(0, &mono(&v, &[0, 1]))
            .is_err()
    );
}

#[test]
fn kronecker_packing_at_the_boundary() {
    // one coefficient each: s = bits_a + bits_b + bits(1) + 2 = bits_a + 3, packed size s
    assert_eq!(
        kronecker_slot_bits(MAX_PACKED_BITS - 3, 0, 1, 1).unwrap(),
        MAX_PACKED_BITS
    );
    let e = kronecker_slot_bits(MAX_PACKED_BITS - 2, 0, 1, 1).unwrap_err();
    assert!(e.to_string().contains("MAX_PACKED_BITS"), "{e}");
    // long operands: (len_a + len_b − 1) · s; lengths near usize::MAX cannot wrap either
    assert!(kronecker_slot_bits(1, 1, usize::MAX, usize::MAX).is_err());
    assert_eq!(MAX_PACKED_BITS, ((1u64 << 31) - 1) * 64);
}

#[test]
fn charpoly_degree_growth_at_the_boundary() {
    // a 2 × 2 matrix: det(x·I − A) has degree at most 2·d in t
    let ring = MultiPolyRing::new(RationalField, Vars::new(["t"]).unwrap());
    let m = |d: u64| {
        let one = ring.one();
        Matrix::from_rows(
            ring.clone(),
            vec![
                vec![mono(&["t"], &[d]), one.clone()],
                vec![one.clone(), one],
            ],
        )
        .unwrap()
    };
    assert!(check_charpoly_exponents(&m((1 << 31) - 1)).is_ok()); // 2^32 − 2
    let e = check_charpoly_exponents(&m(1 << 31)).unwrap_err(); // 2^32
    assert_names_the_limit(&e);
    assert!(e.to_string().contains("degree 4294967296 in t"), "{e}");
}

#[test]
fn series_work_estimates_at_the_boundary() {
    // the defaults are in force in this test process (nothing installs others)
    assert_eq!(hensel_lab::limits::current(), Limits::DEFAULT);
    let max_order = Limits::DEFAULT.max_order;
    assert!(check_series_work("the lift", max_order, 0, 1).is_ok());
    let e = check_series_work("the lift", max_order + 1, 0, 1)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("order limit 1000") && e.contains("--max-order"),
        "{e}"
    );
    // three parameters: C(k + 7, 7) is 177100560 at k = 47 and 202927725 at k = 48, around
    // the default cost limit 2·10^8
    assert_eq!(series_work_cost(47, 3), 177_100_560.0);
    assert!(check_series_work("the lift", 47, 3, 1).is_ok());
    let e = check_series_work("the lift", 48, 3, 1)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("2.029e8") && e.contains("cost limit") && e.contains("HENSEL_MAX_COST"),
        "{e}"
    );
    // a factor (an 8 × 8 perturbation: 64 series products per order): k = 48 passes
    // (64 · C(53, 5) = 1.837e8), k = 49 does not (64 · C(54, 5) = 2.024e8)
    assert!(check_series_work("the perturbation", 48, 2, 64).is_ok());
    assert!(check_series_work("the perturbation", 49, 2, 64).is_err());
}
