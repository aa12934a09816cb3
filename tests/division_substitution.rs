//! Division identities, substitution composition, the univariate view and truncated series.

mod common;

use hensel_lab::domain::*;
use hensel_lab::poly::{DensePoly, MultiPoly, Series, parse_exact};
use proptest::prelude::*;
use rug::Rational;

proptest! {
    #![proptest_config(common::config(1.0))]

    /// a = q·b + r with deg r < deg b, exactly over Q.
    #[test]
    fn euclidean_division_identity(a in common::dense_q(12), b in common::dense_q_deg(0, 6)) {
        let (q, r) = a.div_rem(&b).unwrap();
        prop_assert!(q.mul(&b).add(&r).eq_exact(&a));
        prop_assert!(r.degree().is_none_or(|d| d < b.degree().unwrap()));
        prop_assert!(q.is_valid() && r.is_valid());
    }

    /// lc(b)^(deg a − deg b + 1)·a = q·b + r with deg r < deg b.
    #[test]
    fn pseudo_division_identity(a in common::dense_q_deg(3, 10), b in common::dense_q_deg(0, 5)) {
        let (q, r) = a.pseudo_div_rem(&b).unwrap();
        let da = a.degree().unwrap();
        let db = b.degree().unwrap();
        let q_ring = RationalField;
        if da >= db {
            let f = q_ring.pow(&b.leading(), (da - db + 1) as u64);
            prop_assert!(q.mul(&b).add(&r).eq_exact(&a.scale(&f)));
        }
        prop_assert!(r.degree().is_none_or(|d| d < db));
    }

    /// The same identity in MPFR(200): a − (q·b + r) is at rounding level.
    #[test]
    fn division_identity_mpfr(a in common::dense_q(10), b in common::dense_q_deg(1, 4)) {
        let f = MpfrField::new(200);
        let (fa, fb) = (a.change_field(&f).unwrap(), b.change_field(&f).unwrap());
        let (q, r) = fa.div_rem(&fb).unwrap();
        let residual = q.mul(&fb).add(&r).sub(&fa);
        let scale = fa.norm_max() + q.norm_max() * fb.norm_max();
        prop_assert!(residual.norm_max() <= f.unit_roundoff() * Magnitude::from_f64(64.0) * scale);
    }

    /// Division by a polynomial monic in a chosen main variable, over Q[y, z] coefficients.
    #[test]
    fn monic_division_in_main_variable(
        a in common::multi_q(&["x", "y", "z"], 8, 4),
        tail in common::multi_q(&["x", "y", "z"], 4, 2),
    ) {
        // b = x^3 + (terms of degree < 3 in x)
        let low = tail.filter_terms(|e| e[0] < 3);
        let b = parse_exact("x^3").unwrap().with_vars(low.vars()).unwrap().add(&low);
        let (q, r) = a.div_rem_monic_in(0, &b).unwrap();
        prop_assert!(q.mul(&b).add(&r).eq_exact(&a));
        prop_assert!(r.degree_in(0).is_none_or(|d| d < 3));
        let (pq, pr) = a.pseudo_div_rem_in(0, &b).unwrap();
        prop_assert!(pq.eq_exact(&q) && pr.eq_exact(&r), "monic pseudo-division is division");
    }

    /// Exact multivariate division recovers a factor.
    #[test]
    fn exact_division_recovers_factor(
        a in common::multi_q(&["x", "y"], 6, 3),
        b in common::multi_q(&["x", "y"], 4, 3),
    ) {
        prop_assume!(!b.is_zero());
        let p = a.mul(&b);
        prop_assert!(p.exact_div(&b, &ZeroTest::EXACT).unwrap().eq_exact(&a));
        let extra = parse_exact("x^7*y^7 + 1").unwrap();
        // p + a non-multiple is not divisible (unless b is a constant)
        if !b.is_constant() {
            let q = p.add(&extra.with_vars(p.vars()).unwrap());
            let divisible = q.exact_div(&b, &ZeroTest::EXACT);
            if let Ok(quo) = divisible {
                prop_assert!(quo.mul(&b).eq_exact(&q));
            }
        }
    }

    /// Substitution composes: p[x := q1][x := q2] = p[x := q1[x := q2]], and it agrees with
    /// evaluation.
    #[test]
    fn substitution_composes(
        p in common::multi_q(&["x", "y"], 5, 3),
        q1 in common::multi_q(&["x", "y"], 3, 2),
        q2 in common::multi_q(&["x", "y"], 3, 2),
        pt in prop::collection::vec(common::rational(), 2),
    ) {
        let left = p.substitute(0, &q1).substitute(0, &q2);
        let right = p.substitute(0, &q1.substitute(0, &q2));
        prop_assert!(left.eq_exact(&right));
        let x_val = q1.eval(&pt).unwrap();
        let direct = p.eval(&[x_val, pt[1].clone()]).unwrap();
        prop_assert_eq!(p.substitute(0, &q1).eval(&pt).unwrap(), direct);
    }

    /// x → a·x + b then x → c·x + d is x → a·(c·x + d) + b, in the dense and sparse types.
    #[test]
    fn linear_substitution_composes(
        p in common::dense_q(8),
        a in common::rational(), b in common::rational(),
        c in common::rational(), d in common::rational(),
    ) {
        let left = p.substitute_linear(&a, &b).substitute_linear(&c, &d);
        let ac = Rational::from(&a * &c);
        let adb = Rational::from(&a * &d) + &b;
        prop_assert!(left.eq_exact(&p.substitute_linear(&ac, &adb)));
        // the sparse version agrees with the dense one
        let coeffs: Vec<(Vec<u32>, Rational)> = p.coeffs().iter().enumerate().map(|(i, c)| (vec![i as u32], c.clone())).collect();
        let sparse = MultiPoly::from_terms(RationalField, hensel_lab::poly::Vars::new(["x"]).unwrap(), coeffs);
        let s = sparse.substitute_linear(0, &a, &b);
        for (i, c) in p.substitute_linear(&a, &b).coeffs().iter().enumerate() {
            prop_assert_eq!(&s.coeff_of(&[i as u32]), c);
        }
    }

    /// The univariate view and back is the identity; its coefficients are free of the main
    /// variable.
    #[test]
    fn univariate_view_round_trip(p in common::multi_q(&["x", "y", "z"], 10, 4), main in 0usize..3) {
        let u = p.to_univariate(main);
        for c in u.coeffs() {
            prop_assert!(c.degree_in(main).is_none_or(|d| d == 0));
        }
        prop_assert!(MultiPoly::from_univariate(main, &u).unwrap().eq_exact(&p));
    }

    /// Homogeneous parts add up to the polynomial; derivatives obey the product rule.
    #[test]
    fn homogeneous_parts_and_product_rule(a in common::multi_q(&["x", "y"], 6, 4), b in common::multi_q(&["x", "y"], 6, 4)) {
        let mut sum = MultiPoly::zero(RationalField, a.vars().clone());
        for d in 0..=a.total_degree().unwrap_or(0) {
            let h = a.homogeneous_part(d);
            prop_assert!(h.terms().all(|(e, _)| e.iter().map(|&x| x as u64).sum::<u64>() == d));
            sum = sum.add(&h);
        }
        prop_assert!(sum.eq_exact(&a));
        let lhs = a.mul(&b).derivative(1);
        let rhs = a.derivative(1).mul(&b).add(&a.mul(&b.derivative(1)));
        prop_assert!(lhs.eq_exact(&rhs));
    }

    /// Truncated series: the product is the polynomial product truncated; f·f⁻¹ ≡ 1.
    #[test]
    fn series_product_and_inverse(
        a in common::multi_q(&["u", "v"], 8, 4),
        b in common::multi_q(&["u", "v"], 8, 4),
        c0 in common::nonzero_rational(),
        order in 0u32..7,
    ) {
        let sa = Series::new(a.clone(), order);
        let sb = Series::new(b.clone(), order);
        let expected = Series::new(a.mul(&b), order);
        prop_assert!(sa.mul(&sb).eq_exact(&expected));
        let f = a.filter_terms(|e| e.iter().any(|&x| x > 0)).add(&MultiPoly::constant(RationalField, a.vars().clone(), c0));
        let sf = Series::new(f, order);
        let inv = sf.inv().unwrap();
        let one = Series::new(MultiPoly::constant(RationalField, a.vars().clone(), Rational::from(1)), order);
        prop_assert!(sf.mul(&inv).eq_exact(&one));
    }

    /// Weighted truncation keeps exactly the monomials of weighted degree ≤ N.
    #[test]
    fn weighted_series(a in common::multi_q(&["u", "v"], 10, 5), b in common::multi_q(&["u", "v"], 10, 5)) {
        let w = [1u32, 2];
        let sa = Series::with_weights(a.clone(), 6, &w).unwrap();
        let sb = Series::with_weights(b.clone(), 6, &w).unwrap();
        let prod = sa.mul(&sb).to_poly();
        let expected = a.mul(&b).filter_terms(|e| e[0] + 2 * e[1] <= 6);
        prop_assert!(prod.eq_exact(&expected));
    }
}

#[test]
fn geometric_series_inverse() {
    // 1/(1 − u − v) = Σ (u + v)^k: the coefficient of u^i v^j is C(i+j, i)
    let f = parse_exact("1 - u - v").unwrap();
    let inv = Series::new(f, 6).inv().unwrap().to_poly();
    assert_eq!(inv.coeff_of(&[2, 3]), Rational::from(10));
    assert_eq!(inv.coeff_of(&[3, 3]), Rational::from(20));
    assert_eq!(
        inv.coeff_of(&[4, 3]),
        Rational::from(0),
        "degree 7 is beyond the order"
    );
}

#[test]
fn monic_division_rejects_non_monic() {
    let q = RationalField;
    let a = DensePoly::new(
        q,
        vec![Rational::from(1), Rational::from(1), Rational::from(1)],
    );
    let b = DensePoly::new(q, vec![Rational::from(1), Rational::from(2)]);
    assert!(a.div_rem_monic(&b).is_err());
    assert!(a.div_rem(&DensePoly::zero(q)).is_err());
}
