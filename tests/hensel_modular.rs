//! The Hensel construction over Q by word-size primes against the sparse construction over
//! num-rational's Q (`BigRationalField`, which the prime path does not take), on random
//! inputs and on inputs built to be rejected by the first primes; the lift over Z/p against
//! its defining congruence, checked by multiplication over Z/p.

mod common;

use hensel_lab::algorithms::hensel::{hensel_lift, split_cluster};
use hensel_lab::algorithms::hensel_modular::{hensel_lift_q_modular, hensel_lift_zp};
use hensel_lab::domain::{BigRationalField, RationalField, Ring, ZeroTest, Zp, word_primes};
use hensel_lab::poly::{DensePoly, MultiPoly, Vars, parse_exact, u_degree};
use proptest::prelude::*;
use rug::{Integer, Rational};

fn lin(root: &Rational) -> DensePoly<RationalField> {
    DensePoly::new(
        RationalField,
        vec![Rational::from(-root), Rational::from(1)],
    )
}

/// Products of linear factors with the given distinct roots, split into `parts` groups.
fn factors_from_roots(roots: &[Rational], parts: usize) -> Vec<DensePoly<RationalField>> {
    let mut out = vec![DensePoly::constant(RationalField, Rational::from(1)); parts];
    for (i, r) in roots.iter().enumerate() {
        let j = i % parts;
        out[j] = out[j].mul(&lin(r));
    }
    out
}

fn to_multi(p: &DensePoly<RationalField>, vars: &Vars) -> MultiPoly<RationalField> {
    let terms = p
        .coeffs()
        .iter()
        .enumerate()
        .map(|(d, c)| {
            let mut e = vec![0; vars.len()];
            e[0] = d as u32;
            (e, c.clone())
        })
        .collect();
    MultiPoly::from_terms(RationalField, vars.clone(), terms)
}

/// The lift over Q (word primes) and over num-rational's Q (sparse construction) agree term
/// by term, and so do their step norms.
fn assert_lifts_agree(
    f: &MultiPoly<RationalField>,
    params: &[&str],
    g0: &[DensePoly<RationalField>],
    order: u32,
) -> Result<(), TestCaseError> {
    let q = hensel_lift(f, "X", params, g0, order, &ZeroTest::EXACT).unwrap();
    // the prime path is the one taken over Q
    let vars = Vars::new(std::iter::once("X").chain(params.iter().copied())).unwrap();
    let direct = hensel_lift_q_modular(&f.with_vars(&vars).unwrap(), &vars, g0, order)
        .unwrap()
        .expect("the lift by primes takes this input");
    for (x, y) in q.factors.iter().zip(&direct.factors) {
        prop_assert!(x.eq_exact(y));
    }
    let fb = f.change_field(&BigRationalField).unwrap();
    let gb: Vec<_> = g0
        .iter()
        .map(|g| g.change_field(&BigRationalField).unwrap())
        .collect();
    let b = hensel_lift(&fb, "X", params, &gb, order, &ZeroTest::EXACT).unwrap();
    prop_assert_eq!(q.factors.len(), b.factors.len());
    for (x, y) in q.factors.iter().zip(&b.factors) {
        let y = y.change_field(&RationalField).unwrap();
        prop_assert!(x.eq_exact(&y), "{} against {}", x, y);
    }
    prop_assert_eq!(q.step_norms.len(), b.step_norms.len());
    for (x, y) in q.step_norms.iter().zip(&b.step_norms) {
        // magnitudes of up to 10^600 here: compared by their logarithms
        prop_assert!(
            x.is_zero() == y.is_zero() && (x.is_zero() || (x.log2() - y.log2()).abs() <= 1e-9),
            "step norm {} against {}",
            x,
            y
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(common::config(0.5))]

    /// Random F (monic in X, arbitrary terms of positive degree in the parameters, rational
    /// coefficients), two or three factors, one to three parameters.
    #[test]
    fn prime_lift_matches_the_sparse_lift(
        roots in prop::collection::btree_set(-12i64..12, 3..7),
        den in 1i64..5,
        parts in 2usize..4,
        extra in common::multi_q(&["X", "u", "v", "w"], 10, 3),
        params in 1usize..4,
        order in 1u32..7,
    ) {
        let roots: Vec<Rational> = roots.into_iter().map(|r| Rational::from((r, den))).collect();
        let parts = parts.min(roots.len());
        let g0 = factors_from_roots(&roots, parts);
        let names = ["u", "v", "w"];
        let mut all = vec!["X"];
        all.extend_from_slice(&names[..params]);
        let vars = Vars::new(all.iter().copied()).unwrap();
        let n = roots.len() as u32;
        let extra = extra
            .filter_terms(|e| e[1..].iter().sum::<u32>() > 0 && e[0] < n && e[1 + params..].iter().all(|&d| d == 0))
            .with_vars(&Vars::new(["X", "u", "v", "w"]).unwrap())
            .unwrap();
        let mut prod = DensePoly::constant(RationalField, Rational::from(1));
        for g in &g0 {
            prod = prod.mul(g);
        }
        let f = to_multi(&prod, &Vars::new(["X", "u", "v", "w"]).unwrap()).add(&extra);
        let f = f.with_vars(&vars).unwrap();
        assert_lifts_agree(&f, &names[..params], &g0, order)?;
    }

    /// F = G·H built from factors with positive degree in the parameters: the lift to an
    /// order beyond their degree (which stops once the factors are complete) returns them.
    #[test]
    fn prime_lift_recovers_a_product(
        roots in prop::collection::btree_set(-9i64..9, 2..6),
        h1 in common::multi_q(&["X", "u", "v"], 5, 2),
        h2 in common::multi_q(&["X", "u", "v"], 5, 2),
        extra_order in 0u32..4,
    ) {
        let roots: Vec<Rational> = roots.into_iter().map(Rational::from).collect();
        let g0 = factors_from_roots(&roots, 2);
        let vars = Vars::new(["X", "u", "v"]).unwrap();
        let (d1, d2) = (g0[0].degree().unwrap() as u32, g0[1].degree().unwrap() as u32);
        let a = to_multi(&g0[0], &vars).add(&h1.filter_terms(|e| e[1] + e[2] > 0 && e[0] < d1));
        let b = to_multi(&g0[1], &vars).add(&h2.filter_terms(|e| e[1] + e[2] > 0 && e[0] < d2));
        let f = a.mul(&b);
        let degree = f.terms().map(|(e, _)| u_degree(e)).max().unwrap_or(0) as u32;
        let order = degree + extra_order;
        let lift = hensel_lift(&f, "X", &["u", "v"], &g0, order, &ZeroTest::EXACT).unwrap();
        prop_assert!(lift.factors[0].eq_exact(&a), "{} against {}", lift.factors[0], a);
        prop_assert!(lift.factors[1].eq_exact(&b));
        assert_lifts_agree(&f, &["u", "v"], &g0, order)?;
    }

    /// The lift over Z/p satisfies `F ≡ ∏ Gi (mod p, (u)^(k+1))`, keeps the images as its
    /// degree-0 parts and its corrections below their degrees in X.
    #[test]
    fn zp_lift_satisfies_its_congruence(
        roots in prop::collection::btree_set(0u64..1000, 3..7),
        extra in common::multi_q(&["X", "u", "v"], 10, 3),
        order in 1u32..8,
        small in any::<bool>(),
    ) {
        let zp = if small { Zp::new(1_000_003).unwrap() } else { word_primes().next().unwrap() };
        let vars = Vars::new(["X", "u", "v"]).unwrap();
        let reduce = |p: &MultiPoly<RationalField>| p.map(&zp, |c| zp.from_rational(c).unwrap());
        let roots: Vec<Rational> = roots.into_iter().map(Rational::from).collect();
        let g0 = factors_from_roots(&roots, 2);
        let n = roots.len() as u32;
        let extra = extra.filter_terms(|e| e[1] + e[2] > 0 && e[0] < n);
        let mut prod = to_multi(&g0[0], &vars).mul(&to_multi(&g0[1], &vars));
        prod = prod.add(&extra);
        let f = reduce(&prod);
        let gp: Vec<DensePoly<Zp>> = g0
            .iter()
            .map(|g| g.map(&zp, |c| zp.from_rational(c).unwrap()))
            .collect();
        let lift = hensel_lift_zp(&f, "X", &["u", "v"], &gp, order).unwrap();
        let k = u64::from(order);
        let product = lift[0].mul(&lift[1]).filter_terms(|e| u_degree(e) <= k);
        let f_trunc = f.filter_terms(|e| u_degree(e) <= k);
        prop_assert!(product.sub(&f_trunc).is_zero());
        for (g, g0) in lift.iter().zip(&gp) {
            let d = g0.degree().unwrap() as u32;
            prop_assert!(g.terms().all(|(e, _)| u_degree(e) == 0 || e[0] < d));
            let base = g.filter_terms(|e| u_degree(e) == 0);
            let image = MultiPoly::from_terms(zp, vars.clone(), g0.coeffs().iter().enumerate()
                .filter(|(_, c)| **c != 0)
                .map(|(j, c)| (vec![j as u32, 0, 0], *c)).collect());
            prop_assert!(base.sub(&image).is_zero());
        }
    }
}

/// The largest word prime: the first the lift over Q tries.
fn first_prime() -> u64 {
    word_primes().next().unwrap().modulus()
}

#[test]
fn images_not_coprime_modulo_the_first_primes_are_skipped() {
    // G1 = X, G2 = X − p1·p2: the resultant p1·p2 makes both primes reject the images
    let mut primes = word_primes();
    let (p1, p2) = (
        primes.next().unwrap().modulus(),
        primes.next().unwrap().modulus(),
    );
    let shift = Integer::from(p1) * p2;
    let text = format!("X*(X - {shift}) + u*X + 3*u^2 - u*v + 5*v^3*X");
    let f = parse_exact(&text).unwrap();
    let vars = Vars::new(["X", "u", "v"]).unwrap();
    let f = f.with_vars(&vars).unwrap();
    let g0 = vec![lin(&Rational::from(0)), lin(&Rational::from(shift))];
    assert_lifts_agree(&f, &["u", "v"], &g0, 6).unwrap();
}

#[test]
fn denominators_divisible_by_the_first_prime_are_skipped() {
    let p1 = first_prime();
    let text = format!("(X - 1)*(X + 2) + u/{p1} + X*u^2*3/{p1} - v*u/7");
    let f = parse_exact(&text).unwrap();
    let f = f.with_vars(&Vars::new(["X", "u", "v"]).unwrap()).unwrap();
    let g0 = vec![lin(&Rational::from(1)), lin(&Rational::from(-2))];
    assert_lifts_agree(&f, &["u", "v"], &g0, 7).unwrap();
}

#[test]
fn a_factor_vanishing_modulo_the_first_prime_does_not_end_the_lift() {
    // modulo the first prime p1, F ≡ (X − 1)(X + 1 + u) factors at degree 1 in u; over Q the
    // factor X − 1 + p1·u² goes on to degree 2
    let p1 = first_prime();
    let text = format!("(X - 1 + {p1}*u^2)*(X + 1 + u)");
    let f = parse_exact(&text).unwrap();
    let f = f.with_vars(&Vars::new(["X", "u"]).unwrap()).unwrap();
    let g0 = vec![lin(&Rational::from(1)), lin(&Rational::from(-1))];
    let lift = hensel_lift(&f, "X", &["u"], &g0, 5, &ZeroTest::EXACT).unwrap();
    let g1 = parse_exact(&format!("X - 1 + {p1}*u^2")).unwrap();
    assert!(
        lift.factors[0].eq_exact(&g1.with_vars(&lift.vars).unwrap()),
        "{}",
        lift.factors[0]
    );
    assert_lifts_agree(&f, &["u"], &g0, 5).unwrap();
}

#[test]
fn no_parameters_and_order_zero() {
    // without parameters the lift is the images themselves; to order 0 likewise
    let f = parse_exact("(X - 1)*(X + 2)*(X - 1/3)").unwrap();
    let g0 = vec![
        lin(&Rational::from(1)).mul(&lin(&Rational::from((1, 3)))),
        lin(&Rational::from(-2)),
    ];
    let lift = hensel_lift(&f, "X", &[], &g0, 4, &ZeroTest::EXACT).unwrap();
    assert_eq!(lift.factors[0].to_string(), "X^2 - 4/3*X + 1/3");
    assert_eq!(lift.factors[1].to_string(), "X + 2");
    assert_eq!(lift.step_norms.len(), 4);
    assert_lifts_agree(&f, &[], &g0, 4).unwrap();
    let g = parse_exact("(X - 1 + u)*(X + 2 - u^2)").unwrap();
    let g0 = vec![lin(&Rational::from(1)), lin(&Rational::from(-2))];
    let lift = hensel_lift(&g, "X", &["u"], &g0, 0, &ZeroTest::EXACT).unwrap();
    assert_eq!(lift.factors[0].to_string(), "X - 1");
    assert!(lift.step_norms.is_empty());
}

#[test]
fn huge_coefficients_need_many_primes() {
    // coefficients of 300 digits: the reconstruction needs about 16 word primes, more for the
    // growth of the lift
    let big = Integer::from(Integer::u_pow_u(10, 300)) + 7;
    let text = format!("(X - 3)*(X + 5)*(X - 1/2) + {big}*u*X + u^2/{big} - 11*u^3*X^2");
    let f = parse_exact(&text).unwrap();
    let f = f.with_vars(&Vars::new(["X", "u"]).unwrap()).unwrap();
    let g0 = vec![
        lin(&Rational::from(3)).mul(&lin(&Rational::from((1, 2)))),
        lin(&Rational::from(-5)),
    ];
    assert_lifts_agree(&f, &["u"], &g0, 6).unwrap();
}

#[test]
fn many_primes_in_parallel_batches_give_the_sparse_lift_on_one_and_two_threads() {
    // coefficients of 3000 digits: about 160 word primes, lifted in batches of several sizes
    // (odd ones included) whose Chinese remaindering is a tree of several levels; the result
    // must not depend on the number of threads
    let big = Integer::from(Integer::u_pow_u(10, 3000)) + 13;
    let text = format!("(X - 3)*(X + 5)*(X - 1/2) + {big}*u*X + v^2/{big} - 11*u^3*X^2 + u*v/7");
    let f = parse_exact(&text).unwrap();
    let f = f.with_vars(&Vars::new(["X", "u", "v"]).unwrap()).unwrap();
    let g0 = vec![
        lin(&Rational::from(3)).mul(&lin(&Rational::from((1, 2)))),
        lin(&Rational::from(-5)),
    ];
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| assert_lifts_agree(&f, &["u", "v"], &g0, 4))
            .unwrap();
    }
}

#[test]
fn a_cluster_split_with_a_defect_matches_the_sparse_lift() {
    // F(X, 0) = (X − 1)^2·(X + 3) + 10^-6: the split at 1 with multiplicity 2 drops the
    // remainder and lifts the rest
    let f = parse_exact("(X - 1)^2*(X + 3) + 1/1000000 + u*X - 2*u^2 + u*v*X^2/3 + v^2").unwrap();
    let f = f.with_vars(&Vars::new(["X", "u", "v"]).unwrap()).unwrap();
    let centre = Rational::from(1);
    let q = split_cluster(&f, "X", &["u", "v"], &centre, 2, 6, false, &ZeroTest::EXACT).unwrap();
    let fb = f.change_field(&BigRationalField).unwrap();
    let cb = hensel_lab::domain::NumericRing::from_rational(&BigRationalField, &centre);
    let b = split_cluster(&fb, "X", &["u", "v"], &cb, 2, 6, false, &ZeroTest::EXACT).unwrap();
    for (x, y) in q.factors.iter().zip(&b.factors) {
        assert!(x.eq_exact(&y.change_field(&RationalField).unwrap()), "{x}");
    }
    assert_eq!(q.initial_defect.to_f64(), 1e-6);
    assert_eq!(q.initial_defect.to_f64(), b.initial_defect.to_f64());
}

#[test]
fn zp_lift_rejects_bad_input() {
    let zp = Zp::new(101).unwrap();
    let f = parse_exact("(X - 1 - u)*(X + 1 + u^2)").unwrap();
    let f = f.map(&zp, |c| zp.from_rational(c).unwrap());
    let g = |c: &[i64]| DensePoly::new(zp, c.iter().map(|&x| zp.from_i64(x)).collect());
    // images that do not multiply to F(X, 0)
    let err = hensel_lift_zp(&f, "X", &["u"], &[g(&[-1, 1]), g(&[2, 1])], 3).unwrap_err();
    assert!(err.to_string().contains("do not multiply"), "{err}");
    // images with a common root
    let f2 = parse_exact("(X - 1)^2 + u")
        .unwrap()
        .map(&zp, |c| zp.from_rational(c).unwrap());
    let err = hensel_lift_zp(&f2, "X", &["u"], &[g(&[-1, 1]), g(&[-1, 1])], 3).unwrap_err();
    assert!(err.to_string().contains("not coprime"), "{err}");
    // a constant factor
    let err = hensel_lift_zp(&f, "X", &["u"], &[g(&[3]), g(&[-1, 0, 1])], 3).unwrap_err();
    assert!(err.to_string().contains("constant"), "{err}");
    // a leading coefficient depending on the parameter
    let f3 = parse_exact("(1 + u)*X^2 - 1")
        .unwrap()
        .map(&zp, |c| zp.from_rational(c).unwrap());
    let err = hensel_lift_zp(&f3, "X", &["u"], &[g(&[-1, 1]), g(&[1, 1])], 3).unwrap_err();
    assert!(err.to_string().contains("leading coefficient"), "{err}");
    // another variable
    let f4 = parse_exact("X^2 - 1 + w")
        .unwrap()
        .map(&zp, |c| zp.from_rational(c).unwrap());
    assert!(hensel_lift_zp(&f4, "X", &["u"], &[g(&[-1, 1]), g(&[1, 1])], 3).is_err());
}
