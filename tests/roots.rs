//! Certified univariate roots and the exact GCD / square-free machinery under them.
//!
//! The expected values never come from the root finder itself: polynomials are built from
//! known roots (rational, complex-rational, integers), or the roots come from the
//! independent SymPy/mpmath fixture `tests/fixtures/aircraft_reference.json`. Every check of
//! a disc is exact (rational arithmetic): a known root is inside a disc iff
//! `|ζ − c|² ≤ r²` with `c` and `r` read back exactly.

mod common;

use hensel_lab::Error;
use hensel_lab::algorithms::gcd::{
    gcd_primitive_prs, gcd_q, proves_squarefree_mod_p, squarefree_q, squarefree_yun,
};
use hensel_lab::algorithms::roots::{
    Root, RootKind, RootOptions, RootSet, aberth, inclusion_radii, initial_approximations,
    roots_complex_f64, roots_complex_mpfr, roots_exact, roots_exact_complex_with, roots_exact_with,
    roots_f64, roots_mpfr,
};
use hensel_lab::domain::{
    ComplexF64Field, ComplexMpfrField, F64Field, MpfrField, RationalField, Ring, parse_decimal,
};
use hensel_lab::poly::DensePoly;
use num_complex::Complex64;
use proptest::prelude::*;
use rug::{Complex, Float, Integer, Rational};

// ---------------------------------------------------------------------------------------
// helpers
// ---------------------------------------------------------------------------------------

/// The shared case count ([`common::config`]), with shrinking bounded so that a failure is
/// reported promptly.
fn config(factor: f64) -> ProptestConfig {
    ProptestConfig {
        max_shrink_iters: 512,
        ..common::config(factor)
    }
}

fn q(n: i64, d: u32) -> Rational {
    Rational::from((n, d))
}

fn ten_pow(k: i32) -> Rational {
    let p = Rational::from(Integer::from(Integer::u_pow_u(10, k.unsigned_abs())));
    if k >= 0 { p } else { p.recip() }
}

/// A known root `re + i·im` of multiplicity `mult`.
#[derive(Clone, Debug)]
struct Known {
    re: Rational,
    im: Rational,
    mult: usize,
}

fn real(re: Rational, mult: usize) -> Known {
    Known {
        re,
        im: Rational::new(),
        mult,
    }
}

fn linear(r: &Rational) -> DensePoly<RationalField> {
    DensePoly::new(RationalField, vec![Rational::from(-r), Rational::from(1)])
}

/// `∏ (x − ζ)^m` over the known roots (real ones, and conjugate pairs given once with
/// `im > 0`, expanded as `x² − 2a x + a² + b²`), times `lead`.
fn poly_from_known(known: &[Known], lead: &Rational) -> DensePoly<RationalField> {
    let mut p = DensePoly::constant(RationalField, lead.clone());
    for k in known {
        let f = if *k.im.numer() == 0 {
            linear(&k.re)
        } else {
            let a = &k.re;
            let b = &k.im;
            DensePoly::new(
                RationalField,
                vec![
                    Rational::from(a * a) + Rational::from(b * b),
                    -2 * a.clone(),
                    Rational::from(1),
                ],
            )
        };
        p = p.mul(&f.pow(k.mult as u64));
    }
    p
}

/// The known roots including the conjugates of the pairs.
fn with_conjugates(known: &[Known]) -> Vec<Known> {
    let mut all = known.to_vec();
    for k in known {
        if *k.im.numer() != 0 {
            all.push(Known {
                re: k.re.clone(),
                im: Rational::from(-&k.im),
                mult: k.mult,
            });
        }
    }
    all
}

/// Merges equal roots (summing multiplicities).
fn dedup(known: Vec<Known>) -> Vec<Known> {
    let mut out: Vec<Known> = Vec::new();
    for k in known {
        if let Some(e) = out.iter_mut().find(|e| e.re == k.re && e.im == k.im) {
            e.mult += k.mult;
        } else {
            out.push(k);
        }
    }
    out
}

/// `|ζ − c| / |ζ|` as a 512-bit float, for a non-zero ζ.
fn relative_error(r: &Root, k: &Known) -> Float {
    let c = (r.re.to_rational().unwrap(), r.im.to_rational().unwrap());
    let dr = Rational::from(&k.re - &c.0);
    let di = Rational::from(&k.im - &c.1);
    let d2 = Rational::from(&dr * &dr) + Rational::from(&di * &di);
    let z2 = Rational::from(&k.re * &k.re) + Rational::from(&k.im * &k.im);
    Float::with_val(512, d2 / z2).sqrt()
}

/// Everything a root set promises, checked exactly against the known roots:
/// the multiplicities add up to the degree; every known root lies in exactly one disc; every
/// disc contains exactly its multiplicity of known roots (one distinct root if isolated); a
/// root flagged real is real with a real centre; `certified` means isolated and accurate to
/// the target; and (if `check_digits`) every isolated disc's centre has the certified number
/// of correct digits for its root.
fn check_against_known(set: &RootSet, known: &[Known], check_digits: bool) {
    let total: usize = known.iter().map(|k| k.mult).sum();
    assert_eq!(set.count(), total, "multiplicities add up to the degree");
    for k in known {
        let n = set
            .roots
            .iter()
            .filter(|r| r.contains(&k.re, &k.im))
            .count();
        assert_eq!(
            n, 1,
            "known root {} + {}i is in exactly one disc: {set:#?}",
            k.re, k.im
        );
    }
    // the canonical order: the real roots first (proved real, or a disc that meets the real
    // axis, |im| ≤ r), ascending
    let on_axis =
        |r: &Root| r.is_real || r.radius.cmp_abs_float(&r.im) != Some(std::cmp::Ordering::Less);
    let reals = set.roots.iter().take_while(|r| on_axis(r)).count();
    assert!(
        set.roots[reals..].iter().all(|r| !on_axis(r)),
        "real roots first: {set:#?}"
    );
    for w in set.roots[..reals].windows(2) {
        assert!(w[0].re <= w[1].re, "real roots ascending");
    }
    for r in &set.roots {
        let inside: Vec<&Known> = known.iter().filter(|k| r.contains(&k.re, &k.im)).collect();
        let m: usize = inside.iter().map(|k| k.mult).sum();
        assert_eq!(m, r.multiplicity, "disc {r:?} owns its multiplicity");
        if r.kind == RootKind::Isolated {
            assert_eq!(inside.len(), 1, "an isolated disc holds one distinct root");
        }
        if r.is_real {
            assert!(r.im.is_zero(), "a real root has a real centre");
            assert!(
                inside.iter().all(|k| *k.im.numer() == 0),
                "flagged real: {r:?}"
            );
        }
        if r.certified {
            assert_eq!(r.kind, RootKind::Isolated);
            assert!(r.digits() >= f64::from(set.target_digits));
        }
        if check_digits && r.kind == RootKind::Isolated {
            let k = inside[0];
            if *k.re.numer() == 0 && *k.im.numer() == 0 {
                assert!(r.re.is_zero() && r.im.is_zero() && r.radius.is_zero());
                continue;
            }
            if r.digits().is_infinite() {
                assert!(r.radius.is_zero());
                assert!(r.re == k.re && r.im == k.im, "an exact centre is the root");
                continue;
            }
            let rel = relative_error(r, k);
            if !rel.is_zero() {
                let log = rel.log10().to_f64();
                assert!(
                    log <= -r.digits() + 1e-9,
                    "relative error 1e{log:.3} exceeds the certified 1e-{:.3}",
                    r.digits()
                );
            }
        }
    }
}

fn known_from(roots: &[Rational]) -> Vec<Known> {
    dedup(roots.iter().map(|r| real(r.clone(), 1)).collect())
}

fn wilkinson(n: i64) -> (DensePoly<RationalField>, Vec<Known>) {
    let known: Vec<Known> = (1..=n).map(|k| real(Rational::from(k), 1)).collect();
    (poly_from_known(&known, &Rational::from(1)), known)
}

// ---------------------------------------------------------------------------------------
// exact input: random roots
// ---------------------------------------------------------------------------------------

fn small_rational() -> impl Strategy<Value = Rational> {
    (-60i64..=60, 1u32..=13).prop_map(|(n, d)| q(n, d))
}

fn nonzero_small_rational() -> impl Strategy<Value = Rational> {
    small_rational().prop_filter("non-zero", |x| *x.numer() != 0)
}

proptest! {
    #![proptest_config(config(1.0))]

    /// Random rational roots with multiplicities (and sometimes the root 0), random leading
    /// coefficient: multiplicities are exact, every root is certified real to 20 digits.
    #[test]
    fn random_rational_roots(
        roots in prop::collection::vec((small_rational(), 1usize..=3), 1..=6),
        lead in nonzero_small_rational(),
    ) {
        let known = dedup(roots.into_iter().map(|(r, m)| real(r, m)).collect());
        let p = poly_from_known(&known, &lead);
        let set = roots_exact(&p, 20).unwrap();
        check_against_known(&set, &known, true);
        prop_assert!(set.all_certified(), "{set:#?}");
        prop_assert_eq!(set.roots.len(), known.len());
        for r in &set.roots {
            prop_assert!(r.is_real && r.kind == RootKind::Isolated && r.digits() >= 20.0);
        }
    }

    /// Random complex-rational conjugate pairs and real roots: pairs are found to 25 digits,
    /// never flagged real; real roots are.
    #[test]
    fn random_conjugate_pairs(
        pairs in prop::collection::vec((small_rational(), nonzero_small_rational()), 1..=3),
        reals in prop::collection::vec(small_rational(), 0..=2),
    ) {
        let mut known: Vec<Known> = pairs
            .into_iter()
            .map(|(a, b)| Known { re: a, im: b.abs(), mult: 1 })
            .collect();
        known.extend(reals.into_iter().map(|r| real(r, 1)));
        let known = dedup(known);
        let p = poly_from_known(&known, &Rational::from(1));
        let all = with_conjugates(&known);
        let set = roots_exact(&p, 25).unwrap();
        check_against_known(&set, &all, true);
        prop_assert!(set.all_certified());
        for r in &set.roots {
            let is_pair_root = !r.im.is_zero();
            prop_assert_eq!(r.is_real, !is_pair_root);
        }
    }

    /// Pairs `a ± b·i` with tiny `b` next to real roots, at a pinned low precision: whatever
    /// is resolved, no non-real root is ever flagged real, and every disc owns its count.
    #[test]
    fn near_real_axis_pairs_at_pinned_precision(
        a in small_rational(),
        b_exp in 4u32..=30,
        shift_exp in 3u32..=30,
        prec in prop::sample::select(vec![64u32, 96, 128, 200]),
    ) {
        let b = ten_pow(-(b_exp as i32));
        let pair = Known { re: a.clone(), im: b, mult: 1 };
        let near = real(&a + ten_pow(-(shift_exp as i32)), 1);
        let known = vec![pair, near, real(Rational::from(&a - 1), 1)];
        let p = poly_from_known(&known, &q(2, 3));
        let set = roots_exact_with(&p, &RootOptions::new(20).precision(prec, prec)).unwrap();
        check_against_known(&set, &with_conjugates(&known), true);
    }

    /// Clusters of 2–4 roots spaced `10^-e` apart, plus other roots, at a pinned precision:
    /// clusters either resolve or come back as one disc owning all of them.
    #[test]
    fn clusters_at_pinned_precision(
        centre in small_rational(),
        m in 2usize..=4,
        e in 3u32..=25,
        others in prop::collection::vec(small_rational(), 0..=3),
        prec in prop::sample::select(vec![64u32, 96, 128, 256]),
    ) {
        let step = ten_pow(-(e as i32));
        let mut roots: Vec<Rational> =
            (0..m).map(|k| &centre + Rational::from(&step * k as u32)).collect();
        roots.extend(others);
        let known = known_from(&roots);
        let p = poly_from_known(&known, &Rational::from(1));
        let set = roots_exact_with(&p, &RootOptions::new(10).precision(prec, prec)).unwrap();
        check_against_known(&set, &known, true);
    }

    /// The raw certificate: whatever the centres (random perturbations of the true roots,
    /// sometimes large), every connected component of m discs contains exactly m roots —
    /// checked with exact rational overlap tests.
    #[test]
    fn inclusion_discs_count_roots(
        roots in prop::collection::vec(small_rational(), 2..=7),
        noise in prop::collection::vec((-1000i64..=1000, -1000i64..=1000, 0u32..=40), 7),
    ) {
        // repeated roots are allowed: the theorem counts with multiplicity
        let p = from_root_multiset(&roots).scale(&q(3, 7));
        let centres: Vec<Complex> = roots
            .iter()
            .zip(&noise)
            .map(|(r, &(a, b, s))| {
                let scale = Rational::from((1, Integer::from(1) << s));
                let re = r + Rational::from(a) * &scale / 1000;
                let im = Rational::from(b) * &scale / 1000;
                Complex::with_val(64, (&re, &im))
            })
            .collect();
        let radii = inclusion_radii(&p, &centres).unwrap();
        let n = roots.len();
        // exact overlap graph
        let disc_contains = |i: usize, x: &Rational| match radii[i].to_rational() {
            None => true,
            Some(r) => {
                let dr = x - centres[i].real().to_rational().unwrap();
                let di = centres[i].imag().to_rational().unwrap();
                Rational::from(&dr * &dr) + Rational::from(&di * &di) <= Rational::from(&r * &r)
            }
        };
        let overlap = |i: usize, j: usize| match (radii[i].to_rational(), radii[j].to_rational()) {
            (Some(a), Some(b)) => {
                let dr = centres[i].real().to_rational().unwrap() - centres[j].real().to_rational().unwrap();
                let di = centres[i].imag().to_rational().unwrap() - centres[j].imag().to_rational().unwrap();
                let s = a + b;
                Rational::from(&dr * &dr) + Rational::from(&di * &di) <= Rational::from(&s * &s)
            }
            _ => true,
        };
        let mut comp: Vec<usize> = (0..n).collect();
        for _ in 0..n {
            for i in 0..n {
                for j in 0..n {
                    if overlap(i, j) {
                        let m = comp[i].min(comp[j]);
                        comp[i] = m;
                        comp[j] = m;
                    }
                }
            }
        }
        for c in 0..n {
            let members: Vec<usize> = (0..n).filter(|&i| comp[i] == c).collect();
            if members.is_empty() {
                continue;
            }
            let inside = roots
                .iter()
                .filter(|x| members.iter().any(|&i| disc_contains(i, x)))
                .count();
            prop_assert_eq!(inside, members.len(), "component {:?}: radii {:?}", members, radii);
        }
    }
}

// ---------------------------------------------------------------------------------------
// exact input: fixed cases
// ---------------------------------------------------------------------------------------

#[test]
fn wilkinson_20_to_30_digits() {
    let (p, known) = wilkinson(20);
    let set = roots_exact(&p, 30).unwrap();
    check_against_known(&set, &known, true);
    assert!(set.all_certified() && set.digits() >= 30.0);
    for (k, r) in set.roots.iter().enumerate() {
        assert!(r.is_real && r.multiplicity == 1);
        // the k-th root is k + 1, to 30 digits
        let err = Float::with_val(256, &r.re - (k as u32 + 1));
        assert!(err.abs().to_f64() <= 1e-30 * (k as f64 + 1.0));
    }
}

#[test]
fn tight_cluster_is_a_cluster_at_low_precision_and_resolved_at_high() {
    let one = Rational::from(1);
    let eps = ten_pow(-20);
    let roots = [
        one.clone(),
        Rational::from(&one + &eps),
        Rational::from(&one - &eps),
    ];
    let known = known_from(&roots);
    let p = poly_from_known(&known, &Rational::from(1));

    let low = roots_exact_with(&p, &RootOptions::new(30).precision(64, 64)).unwrap();
    assert_eq!(low.precision_bits, 64);
    assert_eq!(low.roots.len(), 1, "{low:#?}");
    let c = &low.roots[0];
    assert_eq!((c.kind, c.multiplicity), (RootKind::Cluster, 3));
    assert!(!c.certified && !low.all_certified());
    assert!(c.contains(&one, &Rational::new()));
    check_against_known(&low, &known, false);

    let high = roots_exact(&p, 30).unwrap();
    assert_eq!(high.roots.len(), 3);
    check_against_known(&high, &known, true);
    assert!(high.all_certified());
    assert!(
        high.roots
            .iter()
            .all(|r| r.is_real && r.kind == RootKind::Isolated)
    );
    assert!(high.precision_bits > 64);
}

#[test]
fn exact_multiple_roots_have_exact_centres() {
    // (x − 1)^5 (x + 2)^3
    let known = vec![real(Rational::from(1), 5), real(Rational::from(-2), 3)];
    let p = poly_from_known(&known, &Rational::from(-7));
    let set = roots_exact(&p, 50).unwrap();
    check_against_known(&set, &known, true);
    assert_eq!(set.roots.len(), 2);
    let (a, b) = (&set.roots[0], &set.roots[1]);
    assert!(a.re == -2 && a.im.is_zero() && a.radius.is_zero() && a.multiplicity == 3);
    assert!(b.re == 1 && b.im.is_zero() && b.radius.is_zero() && b.multiplicity == 5);
    assert!(
        set.roots
            .iter()
            .all(|r| r.is_real && r.kind == RootKind::Isolated && r.certified)
    );
    assert!(set.digits().is_infinite());
}

#[test]
fn multiple_non_rational_roots_keep_their_multiplicity() {
    // (x^2 − 2)^3 (x^2 + x + 1)^2 (x − 1/3): Yun gives degree-2 factors, solved numerically
    let sq2 = DensePoly::new(RationalField, vec![q(-2, 1), q(0, 1), q(1, 1)]);
    let cyc = DensePoly::new(RationalField, vec![q(1, 1), q(1, 1), q(1, 1)]);
    let p = sq2.pow(3).mul(&cyc.pow(2)).mul(&linear(&q(1, 3)));
    let set = roots_exact(&p, 40).unwrap();
    assert_eq!(set.count(), 11);
    assert_eq!(set.roots.len(), 5);
    assert!(set.all_certified());
    let sqrt2 = Float::with_val(300, 2).sqrt();
    let sqrt3_2 = Float::with_val(300, 3).sqrt() / 2u32;
    for r in &set.roots {
        let (re, im) = (Float::with_val(300, &r.re), Float::with_val(300, &r.im));
        let (expect_re, expect_im, mult, is_real): (Float, Float, usize, bool) =
            if r.im.is_zero() && r.re > 0.5 {
                (sqrt2.clone(), Float::new(300), 3, true)
            } else if r.im.is_zero() && r.re < -0.5 {
                (Float::with_val(300, -&sqrt2), Float::new(300), 3, true)
            } else if r.im.is_zero() {
                (Float::with_val(300, 1) / 3u32, Float::new(300), 1, true)
            } else {
                let s = if r.im > 0 {
                    sqrt3_2.clone()
                } else {
                    Float::with_val(300, -&sqrt3_2)
                };
                (Float::with_val(300, -0.5), s, 2, false)
            };
        assert_eq!((r.multiplicity, r.is_real), (mult, is_real), "{r:?}");
        let err = Float::with_val(300, (re - &expect_re).square_ref())
            + Float::with_val(300, (im - &expect_im).square_ref());
        let err = err.sqrt();
        assert!(
            err.to_f64() <= r.radius.to_f64() * (1.0 + 1e-10) + 1e-80,
            "{r:?}"
        );
        assert!(err.to_f64() <= 1e-40 * 2.0);
    }
}

#[test]
fn roots_across_magnitudes_at_200_bits() {
    // 10^k for k = −30, −20, …, 30, and −3·10^k for k = −25, −5, 15, and a triple zero
    let mut known: Vec<Known> = (-3..=3).map(|k| real(ten_pow(10 * k), 1)).collect();
    known.extend([-25, -5, 15].map(|k| real(Rational::from(-3) * ten_pow(k), 1)));
    known.push(real(Rational::new(), 3));
    let p = poly_from_known(&known, &Rational::from(1));
    let set = roots_exact_with(&p, &RootOptions::new(15).precision(200, 200)).unwrap();
    assert_eq!(set.precision_bits, 200);
    check_against_known(&set, &known, true);
    assert!(set.all_certified(), "{set:#?}");
    assert!(set.roots.iter().all(|r| r.is_real));
}

#[test]
fn roots_beyond_the_f64_range() {
    // 10^-400, −10^400, 3·10^350 and the pair 10^380·(1 ± i)
    let known = vec![
        real(ten_pow(-400), 1),
        real(-ten_pow(400), 1),
        real(Rational::from(3) * ten_pow(350), 1),
        Known {
            re: ten_pow(380),
            im: ten_pow(380),
            mult: 1,
        },
    ];
    let p = poly_from_known(&known, &q(5, 3));
    let set = roots_exact(&p, 25).unwrap();
    check_against_known(&set, &with_conjugates(&known), true);
    assert!(set.all_certified());
    assert_eq!(set.real_roots().count(), 3);
}

#[test]
fn complex_rational_input() {
    // (x − i)(x − 1/3 − 2i)(x + 5) (x − i): a double root i, no square-free step
    let known = vec![
        Known {
            re: Rational::new(),
            im: Rational::from(1),
            mult: 1,
        },
        Known {
            re: q(1, 3),
            im: Rational::from(2),
            mult: 1,
        },
        real(Rational::from(-5), 1),
    ];
    // expand over Q(i) by hand as pairs (re, im)
    let mul = |a: &[(Rational, Rational)], b: &[(Rational, Rational)]| {
        let mut out = vec![(Rational::new(), Rational::new()); a.len() + b.len() - 1];
        for (i, (ar, ai)) in a.iter().enumerate() {
            for (j, (br, bi)) in b.iter().enumerate() {
                out[i + j].0 += Rational::from(ar * br) - Rational::from(ai * bi);
                out[i + j].1 += Rational::from(ar * bi) + Rational::from(ai * br);
            }
        }
        out
    };
    let lin = |k: &Known| {
        vec![
            (Rational::from(-&k.re), Rational::from(-&k.im)),
            (Rational::from(1), Rational::new()),
        ]
    };
    let mut c = vec![(Rational::from(1), Rational::new())];
    for k in &known {
        c = mul(&c, &lin(k));
    }
    let re = DensePoly::new(RationalField, c.iter().map(|x| x.0.clone()).collect());
    let im = DensePoly::new(RationalField, c.iter().map(|x| x.1.clone()).collect());
    let set = roots_exact_complex_with(&re, &im, &RootOptions::new(30)).unwrap();
    check_against_known(&set, &known, true);
    assert!(set.all_certified());
    assert_eq!(
        set.real_roots().count(),
        0,
        "no real-root claim for complex input"
    );

    // with the double root i: a cluster of 2 at a pinned precision
    c = mul(&c, &lin(&known[0]));
    let re = DensePoly::new(RationalField, c.iter().map(|x| x.0.clone()).collect());
    let im = DensePoly::new(RationalField, c.iter().map(|x| x.1.clone()).collect());
    let set =
        roots_exact_complex_with(&re, &im, &RootOptions::new(30).precision(128, 256)).unwrap();
    let mut known2 = known.clone();
    known2[0].mult = 2;
    check_against_known(&set, &known2, false);
    let double = set
        .roots
        .iter()
        .find(|r| r.contains(&Rational::new(), &Rational::from(1)));
    let double = double.unwrap();
    assert_eq!((double.kind, double.multiplicity), (RootKind::Cluster, 2));
}

// ---------------------------------------------------------------------------------------
// the aircraft polynomial C(X, 1/1000, 0, 0)
// ---------------------------------------------------------------------------------------

fn signed_decimal(s: &str) -> Rational {
    match s.strip_prefix('-') {
        Some(rest) => -parse_decimal(rest).unwrap(),
        None => parse_decimal(s).unwrap(),
    }
}

fn parse_q(s: &str) -> Rational {
    let (neg, body) = match s.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, s),
    };
    let v = match body.split_once('/') {
        Some((n, d)) => {
            Rational::from((n.parse::<Integer>().unwrap(), d.parse::<Integer>().unwrap()))
        }
        None => Rational::from(body.parse::<Integer>().unwrap()),
    };
    if neg { -v } else { v }
}

#[test]
fn aircraft_polynomial_against_the_fixture() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/aircraft_reference.json"
    ))
    .unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    let c = &json["c_at_am_0.001"];
    assert_eq!(c["order"], "X^8 .. X^0");
    let mut coeffs: Vec<Rational> = c["exact"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| parse_q(v.as_str().unwrap()))
        .collect();
    coeffs.reverse();
    let p = DensePoly::new(RationalField, coeffs);
    assert_eq!(p.degree(), Some(8));
    let refs: Vec<(Rational, Rational)> = json["roots_at_am_0.001"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                signed_decimal(r["re"].as_str().unwrap()),
                signed_decimal(r["im"].as_str().unwrap()),
            )
        })
        .collect();
    assert_eq!(refs.len(), 8);

    let set = roots_exact(&p, 30).unwrap();
    assert_eq!(set.roots.len(), 8);
    assert!(set.all_certified() && set.digits() >= 30.0);
    let tol = ten_pow(-38); // the fixture has 40 significant digits
    for (re, im) in &refs {
        let k = Known {
            re: re.clone(),
            im: im.clone(),
            mult: 1,
        };
        let r = set
            .roots
            .iter()
            .min_by(|a, b| relative_error(a, &k).total_cmp(&relative_error(b, &k)))
            .unwrap();
        let rel = relative_error(r, &k);
        assert!(rel <= 1e-30, "root {re} + {im}i: relative error {rel}");
        // |ref − c| ≤ r + (the fixture's own error)
        let modulus =
            Float::with_val(200, Rational::from(re * re) + Rational::from(im * im)).sqrt();
        let slack = Float::with_val(200, &tol * &modulus).to_f64();
        let abs_err = (rel * modulus).to_f64();
        assert!(abs_err <= r.radius.to_f64() * (1.0 + 1e-12) + slack);
        assert_eq!(
            r.is_real,
            *im.numer() == 0,
            "the fixture decides which roots are real"
        );
    }
    // the paper's four real roots to the printed 4 digits (it prints −0.0002192 without
    // its sign: a misprint; the fixture confirms the root is negative)
    let reals: Vec<f64> = set.real_roots().map(|r| r.re.to_f64()).collect();
    assert_eq!(reals.len(), 4);
    for printed in [-0.003371f64, -0.0002192, 0.002881, -0.007481] {
        let half_unit = 0.5 * 10f64.powf(printed.abs().log10().floor() - 3.0);
        assert!(
            reals
                .iter()
                .any(|x| (x - printed).abs() <= half_unit * 1.000001),
            "printed root {printed} not among {reals:?}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// float input
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(1.0))]

    /// f64 polynomials from small integer roots (the coefficients are exact in f64, so the
    /// exact binary polynomial has exactly these roots): the discs are rigorous, and simple
    /// roots are isolated.
    #[test]
    fn f64_integer_roots(roots in prop::collection::vec((-20i64..=20, 1usize..=2), 1..=6)) {
        let known = dedup(roots.iter().map(|&(r, m)| real(Rational::from(r), m)).collect());
        let p = poly_from_known(&known, &Rational::from(1));
        let coeffs: Vec<f64> = p.coeffs().iter().map(|c| c.to_f64()).collect();
        for (c, x) in p.coeffs().iter().zip(&coeffs) {
            prop_assert_eq!(Rational::from_f64(*x).unwrap(), c.clone());
        }
        let set = roots_f64(&DensePoly::new(F64Field, coeffs)).unwrap();
        prop_assert_eq!(set.precision_bits, 53);
        check_against_known(&set, &known, true);
        if known.iter().all(|k| k.mult == 1) {
            prop_assert!(set.all_certified(), "{set:#?}");
            prop_assert!(set.roots.iter().all(|r| r.is_real));
        }
    }

    /// Gaussian-integer roots in complex f64.
    #[test]
    fn complex_f64_gaussian_roots(roots in prop::collection::vec((-6i64..=6, -6i64..=6), 1..=5)) {
        let known = dedup(
            roots
                .iter()
                .map(|&(a, b)| Known { re: Rational::from(a), im: Rational::from(b), mult: 1 })
                .collect(),
        );
        let mut c = vec![Complex64::new(1.0, 0.0)];
        for k in &known {
            let z = Complex64::new(k.re.to_f64(), k.im.to_f64());
            for _ in 0..k.mult {
                let mut next = vec![Complex64::new(0.0, 0.0); c.len() + 1];
                for (i, a) in c.iter().enumerate() {
                    next[i + 1] += a;
                    next[i] -= a * z;
                }
                c = next;
            }
        }
        let set = roots_complex_f64(&DensePoly::new(ComplexF64Field, c)).unwrap();
        check_against_known(&set, &known, true);
        if known.iter().all(|k| k.mult == 1) {
            prop_assert!(set.all_certified(), "{set:#?}");
        }
    }
}

#[test]
fn f64_clusters_and_zero_roots() {
    // (x − 1)^3 exactly: one cluster disc of multiplicity 3
    let set = roots_f64(&DensePoly::new(F64Field, vec![-1.0, 3.0, -3.0, 1.0])).unwrap();
    check_against_known(&set, &[real(Rational::from(1), 3)], false);
    assert_eq!(set.roots.len(), 1);
    assert_eq!(set.roots[0].kind, RootKind::Cluster);
    // x^2 (x − 3)(x + 1/2): exact zero root of multiplicity 2, linear-exact others
    let p = DensePoly::new(F64Field, vec![0.0, 0.0, -1.5, -2.5, 1.0]);
    let set = roots_f64(&p).unwrap();
    check_against_known(
        &set,
        &[
            real(Rational::new(), 2),
            real(Rational::from(3), 1),
            real(q(-1, 2), 1),
        ],
        true,
    );
    assert!(set.all_certified());
    let zero = set.roots.iter().find(|r| r.multiplicity == 2).unwrap();
    assert!(zero.re.is_zero() && zero.radius.is_zero() && zero.is_real);
}

#[test]
fn f64_roots_of_very_different_magnitudes() {
    // (x − 1e-4)(x − 5)(x + 2^-40)(x − 2^30): coefficients rounded to f64, so the exact
    // polynomial differs: its roots are within a relative 1e-10 of these
    let roots = [1e-4, 5.0, -(2f64.powi(-40)), 2f64.powi(30)];
    let mut c = vec![1.0];
    for &r in &roots {
        let mut next = vec![0.0; c.len() + 1];
        for (i, a) in c.iter().enumerate() {
            next[i + 1] += a;
            next[i] -= a * r;
        }
        c = next;
    }
    let set = roots_f64(&DensePoly::new(F64Field, c)).unwrap();
    assert_eq!(set.roots.len(), 4);
    assert!(set.all_certified());
    for (r, &x) in set
        .roots
        .iter()
        .zip([-(2f64.powi(-40)), 1e-4, 5.0, 2f64.powi(30)].iter())
    {
        assert!(r.is_real);
        assert!(((r.re.to_f64() - x) / x).abs() < 1e-10, "{r:?} vs {x}");
        assert!(r.digits() > 8.0);
    }
}

#[test]
fn mpfr_input_is_taken_exactly() {
    // (x − 1/4)(x − 3)^2 (x^2 + 1) has dyadic coefficients: exact in MPFR
    let known = vec![
        real(q(1, 4), 1),
        real(Rational::from(3), 2),
        Known {
            re: Rational::new(),
            im: Rational::from(1),
            mult: 1,
        },
    ];
    let p = poly_from_known(&known, &Rational::from(1));
    let field = MpfrField::new(100);
    let pf = p.change_field(&field).unwrap();
    let set = roots_mpfr(&pf, &RootOptions::new(40)).unwrap();
    check_against_known(&set, &with_conjugates(&known), true);
    assert!(set.all_certified());
    let three = set.roots.iter().find(|r| r.multiplicity == 2).unwrap();
    assert!(
        three.radius.is_zero() && three.re == 3,
        "Yun on the binary polynomial"
    );

    // pinned precision: no escalation
    let pinned = roots_mpfr(&pf, &RootOptions::new(40).precision(100, 100)).unwrap();
    assert_eq!(pinned.precision_bits, 100);
    check_against_known(&pinned, &with_conjugates(&known), false);

    // complex MPFR: (x − i)(x + 2 − i/2)
    let cf = ComplexMpfrField::new(80);
    let c = |a: f64, b: f64| Complex::with_val(80, (a, b));
    // x^2 + (2 − 3i/2) x + (i·(2 − i/2))·(−1)... expanded: (x − i)(x + 2 − 0.5i)
    let coeffs = vec![c(-0.5, -2.0), c(2.0, -1.5), c(1.0, 0.0)];
    let set = roots_complex_mpfr(&DensePoly::new(cf, coeffs), &RootOptions::new(30)).unwrap();
    let known = vec![
        Known {
            re: Rational::new(),
            im: Rational::from(1),
            mult: 1,
        },
        Known {
            re: Rational::from(-2),
            im: q(1, 2),
            mult: 1,
        },
    ];
    check_against_known(&set, &known, true);
    assert!(set.all_certified());
}

// ---------------------------------------------------------------------------------------
// the building blocks and the errors
// ---------------------------------------------------------------------------------------

#[test]
fn aberth_is_generic_over_the_complex_field() {
    // x^3 − 2 in complex MPFR at 300 bits and in complex f64
    let mp = ComplexMpfrField::new(300);
    let coeffs = vec![mp.from_i64(-2), mp.zero(), mp.zero(), mp.one()];
    let start = initial_approximations(&mp, &coeffs);
    let out = aberth(&mp, &coeffs, start, 100).unwrap();
    assert!(out.converged && out.iterations < 100);
    let p = DensePoly::new(RationalField, vec![q(-2, 1), q(0, 1), q(0, 1), q(1, 1)]);
    let radii = inclusion_radii(&p, &out.approximations).unwrap();
    assert!(radii.iter().all(|r| r.log2() < -250.0), "{radii:?}");

    let f = ComplexF64Field;
    let coeffs = vec![f.from_i64(-2), f.zero(), f.zero(), f.one()];
    let start = initial_approximations(&f, &coeffs);
    let out = aberth(&f, &coeffs, start, 100).unwrap();
    assert!(out.converged);
    let cbrt2 = 2f64.cbrt();
    assert!(
        out.approximations
            .iter()
            .all(|z| (z.norm() - cbrt2).abs() < 1e-14)
    );

    assert!(aberth(&f, &coeffs, vec![], 10).is_err());
    assert!(inclusion_radii(&p, &[]).is_err());
    let nan = vec![Complex::with_val(53, (f64::NAN, 0.0)); 3];
    assert!(inclusion_radii(&p, &nan).is_err());
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let zero = DensePoly::zero(RationalField);
    assert!(matches!(
        roots_exact(&zero, 10),
        Err(Error::InvalidInput(_))
    ));
    assert!(roots_f64(&DensePoly::zero(F64Field)).is_err());
    assert!(roots_f64(&DensePoly::new(F64Field, vec![1.0, f64::NAN, 1.0])).is_err());
    assert!(roots_f64(&DensePoly::new(F64Field, vec![1.0, f64::INFINITY])).is_err());
    let mp = MpfrField::new(64);
    let inf = DensePoly::new(
        mp,
        vec![Float::with_val(64, 1), Float::with_val(64, f64::INFINITY)],
    );
    assert!(roots_mpfr(&inf, &RootOptions::new(10)).is_err());
    let p = linear(&q(1, 3));
    assert!(roots_exact(&p, 2_000_000).is_err());
    assert!(roots_exact_with(&p, &RootOptions::new(10).precision(256, 128)).is_err());
    assert!(roots_exact_with(&p, &RootOptions::new(10).precision(1, 128)).is_err());
    // a constant has no roots
    let c = DensePoly::constant(RationalField, q(5, 2));
    let set = roots_exact(&c, 10).unwrap();
    assert!(set.roots.is_empty() && set.all_certified() && set.digits().is_infinite());
    assert!(
        roots_f64(&DensePoly::new(F64Field, vec![2.0]))
            .unwrap()
            .roots
            .is_empty()
    );
}

#[test]
fn linear_factors_are_rounded_once() {
    // 3x − 1: the root 1/3 rounded to the target precision, radius = the rounding error
    let p = DensePoly::new(RationalField, vec![q(-1, 1), q(3, 1)]);
    let set = roots_exact(&p, 50).unwrap();
    let r = &set.roots[0];
    check_against_known(&set, &[real(q(1, 3), 1)], true);
    assert!(r.certified && r.digits() >= 50.0 && !r.radius.is_zero());
}

// ---------------------------------------------------------------------------------------
// GCD and square-free decomposition
// ---------------------------------------------------------------------------------------

fn from_root_multiset(roots: &[Rational]) -> DensePoly<RationalField> {
    roots.iter().fold(
        DensePoly::constant(RationalField, Rational::from(1)),
        |p, r| p.mul(&linear(r)),
    )
}

proptest! {
    #![proptest_config(config(1.0))]

    /// gcd(∏_A (x − a), ∏_B (x − b)) = ∏_{A ∩ B} (x − c) for multisets A, B.
    #[test]
    fn gcd_of_root_products(
        a in prop::collection::vec(-8i64..=8, 0..=7),
        b in prop::collection::vec(-8i64..=8, 0..=7),
        la in nonzero_small_rational(),
        lb in nonzero_small_rational(),
    ) {
        let to_q = |v: &[i64]| v.iter().map(|&n| q(n, 3)).collect::<Vec<_>>();
        let (ra, rb) = (to_q(&a), to_q(&b));
        let mut rest = rb.clone();
        let mut common = Vec::new();
        for x in &ra {
            if let Some(i) = rest.iter().position(|y| y == x) {
                common.push(rest.remove(i));
            }
        }
        let pa = from_root_multiset(&ra).scale(&la);
        let pb = from_root_multiset(&rb).scale(&lb);
        let g = gcd_q(&pa, &pb);
        prop_assert!(g.eq_exact(&from_root_multiset(&common)), "gcd {} expected {}", g, from_root_multiset(&common));
        prop_assert!(gcd_primitive_prs(&pb, &pa).eq_exact(&g));
    }

    /// Yun: the factor of multiplicity i is the product of the roots of multiplicity i; the
    /// modular test never proves a polynomial with a repeated root square-free.
    #[test]
    fn yun_recovers_multiplicities(
        roots in prop::collection::vec((small_rational(), 1usize..=4), 1..=5),
        lead in nonzero_small_rational(),
    ) {
        let known = dedup(roots.into_iter().map(|(r, m)| real(r, m)).collect());
        let p = poly_from_known(&known, &lead);
        let factors = squarefree_q(&p).unwrap();
        let max_mult = known.iter().map(|k| k.mult).max().unwrap();
        for i in 1..=max_mult {
            let expect: Vec<Rational> =
                known.iter().filter(|k| k.mult == i).map(|k| k.re.clone()).collect();
            let got = factors.iter().find(|(_, m)| *m == i);
            match got {
                Some((f, _)) => prop_assert!(f.eq_exact(&from_root_multiset(&expect))),
                None => prop_assert!(expect.is_empty()),
            }
        }
        prop_assert!(factors.iter().all(|(f, _)| f.degree().unwrap() > 0));
        let repeated = known.iter().any(|k| k.mult > 1);
        if repeated {
            prop_assert!(!proves_squarefree_mod_p(&p));
        }
        prop_assert!(squarefree_yun(&p).unwrap().len() == factors.len());
    }
}

// ---------------------------------------------------------------------------------------
// the floating-point stage (extended exponent), precision from the discs, larger degrees
// ---------------------------------------------------------------------------------------

#[test]
fn coefficients_far_below_the_f64_range() {
    // 10^-400 x^2 − 1: roots ±10^200, and x^3 − 10^-1200: 10^-400 times the cube roots of 1;
    // the coefficients underflow in f64, the floating-point stage has an extended exponent
    let p = DensePoly::new(
        RationalField,
        vec![Rational::from(-1), Rational::new(), ten_pow(-400)],
    );
    let set = roots_exact(&p, 30).unwrap();
    check_against_known(&set, &[real(-ten_pow(200), 1), real(ten_pow(200), 1)], true);
    assert!(set.all_certified() && set.roots.iter().all(|r| r.is_real));
    let p = DensePoly::new(
        RationalField,
        vec![
            -ten_pow(-1200),
            Rational::new(),
            Rational::new(),
            Rational::from(1),
        ],
    );
    let set = roots_exact(&p, 30).unwrap();
    assert!(set.all_certified() && set.roots.len() == 3, "{set:#?}");
    let real_root = set.roots.iter().find(|r| r.is_real).unwrap();
    assert!(real_root.contains(&ten_pow(-400), &Rational::new()));
    // the pair 10^-400·(−1/2 ± i√3/2), compared at 1400 bits
    let s3 = Float::with_val(1400, 3).sqrt() / 2u32;
    let t = Float::with_val(1400, &ten_pow(-400));
    for r in set.roots.iter().filter(|r| !r.is_real) {
        let im = if r.im > 0 {
            Float::with_val(1400, &s3 * &t)
        } else {
            -Float::with_val(1400, &s3 * &t)
        };
        let re = -Float::with_val(1400, &t / 2u32);
        let d = Float::with_val(1400, (Float::with_val(1400, &r.re - &re)).square_ref())
            + Float::with_val(1400, (Float::with_val(1400, &r.im - &im)).square_ref());
        assert!(d.sqrt() <= r.radius.to_float_up(1400), "{r:?}");
        assert!(r.digits() >= 30.0);
    }
}

#[test]
fn mignotte_close_pair_is_separated() {
    // x^50 − 2(10x − 1)^2 has two real roots 1/10 ± 10^-26/√2 (to first order; the next
    // term is below 10^-50): the floating-point stage sees one cluster, a higher precision
    // separates them
    let mut c = vec![Rational::new(); 51];
    c[0] = Rational::from(-2);
    c[1] = Rational::from(40);
    c[2] = Rational::from(-200);
    c[50] = Rational::from(1);
    let p = DensePoly::new(RationalField, c);
    let set = roots_exact(&p, 30).unwrap();
    assert!(set.all_certified(), "{set:#?}");
    assert_eq!(set.count(), 50);
    let tenth = Float::with_val(400, 1) / 10u32;
    let mut near: Vec<&Root> = set
        .roots
        .iter()
        .filter(|r| Float::with_val(400, &r.re - &tenth).abs() < 1e-20 && r.im.is_zero())
        .collect();
    assert_eq!(near.len(), 2, "{set:#?}");
    near.sort_by(|a, b| a.re.partial_cmp(&b.re).unwrap());
    let off = Float::with_val(400, &ten_pow(-26)) / Float::with_val(400, 2).sqrt();
    for (r, sign) in near.iter().zip([-1, 1]) {
        let expect = Float::with_val(400, &tenth + Float::with_val(400, &off * sign));
        let err = Float::with_val(400, &r.re - &expect).abs();
        assert!(err < r.radius.to_float_up(400) + 1e-49, "{r:?}");
        assert!(r.is_real && r.kind == RootKind::Isolated);
    }
}

#[test]
fn wilkinson_200_and_chebyshev_60() {
    let (p, known) = wilkinson(200);
    let set = roots_exact(&p, 30).unwrap();
    check_against_known(&set, &known, true);
    assert!(set.all_certified() && set.roots.iter().all(|r| r.is_real));
    // T_60 by the recurrence T_{k+1} = 2x T_k − T_{k−1}; roots cos((2k−1)π/120)
    let x = DensePoly::new(RationalField, vec![Rational::new(), Rational::from(2)]);
    let (mut a, mut b) = (
        DensePoly::constant(RationalField, Rational::from(1)),
        DensePoly::new(RationalField, vec![Rational::new(), Rational::from(1)]),
    );
    for _ in 1..60 {
        let next = x.mul(&b).sub(&a);
        a = b;
        b = next;
    }
    let set = roots_exact(&b, 40).unwrap();
    assert!(set.all_certified() && set.roots.len() == 60);
    let pi = Float::with_val(300, rug::float::Constant::Pi);
    for (i, r) in set.roots.iter().enumerate() {
        // ascending: the i-th root is cos((2(60 − i) − 1)π/120)
        let k = 60 - i as u32;
        let expect = Float::with_val(300, &pi * (2 * k - 1)) / 120u32;
        let expect = expect.cos();
        let err = Float::with_val(300, &r.re - &expect).abs();
        assert!(r.is_real && err <= r.radius.to_float_up(300), "{r:?}");
        assert!(r.digits() >= 40.0);
    }
}

#[test]
fn f64_wilkinson_20_is_isolated_by_sign_changes() {
    // the f64-rounded Wilkinson polynomial: its double-precision discs overlap, the exact
    // sign changes isolate its 20 real roots; each disc must contain the root the exact
    // driver finds for the same (binary) polynomial to 30 digits
    let (p, _) = wilkinson(20);
    let pf = DensePoly::new(F64Field, p.coeffs().iter().map(|c| c.to_f64()).collect());
    let set = roots_f64(&pf).unwrap();
    assert_eq!(set.roots.len(), 20, "{set:#?}");
    assert!(set.isolating_precision.is_none());
    assert!(
        set.roots
            .iter()
            .all(|r| r.is_real && r.kind == RootKind::Isolated && r.certified)
    );
    let exact = DensePoly::new(
        RationalField,
        pf.coeffs()
            .iter()
            .map(|&c| Rational::from_f64(c).unwrap())
            .collect(),
    );
    let reference = roots_exact(&exact, 30).unwrap();
    assert!(reference.all_certified() && reference.roots.len() == 20);
    for (r, z) in set.roots.iter().zip(&reference.roots) {
        let zr = z.re.to_rational().unwrap();
        assert!(
            z.is_real && r.contains(&zr, &Rational::new()),
            "{r:?} vs {z:?}"
        );
        assert!(r.radius.to_f64() < 1.0, "{r:?}");
    }
}

#[test]
fn f64_complex_cluster_says_which_precision_isolates_it() {
    // ((x − 1)^2 + 1)((x − 1 − 10^-9)^2 + 1): two conjugate pairs 10^-9 apart, beyond the
    // reach of double precision; the estimate must be a precision that isolates them
    let d = 1.0 + 1e-9;
    let a = DensePoly::new(F64Field, vec![2.0, -2.0, 1.0]);
    let b = DensePoly::new(F64Field, vec![d * d + 1.0, -2.0 * d, 1.0]);
    let pf = a.mul(&b);
    let set = roots_f64(&pf).unwrap();
    assert!(
        set.roots.iter().any(|r| r.kind == RootKind::Cluster),
        "{set:#?}"
    );
    let bits = set.isolating_precision.expect("a cluster remains");
    assert!(bits > 53);
    let exact = DensePoly::new(
        RationalField,
        pf.coeffs()
            .iter()
            .map(|&c| Rational::from_f64(c).unwrap())
            .collect(),
    );
    let at = roots_exact_with(&exact, &RootOptions::new(1).precision(bits, bits)).unwrap();
    assert_eq!(at.roots.len(), 4, "{at:#?}");
    assert!(at.roots.iter().all(|r| r.kind == RootKind::Isolated));
}

/// The MPFR stage sweeps in parallel from `PARALLEL_REFINE_MIN_WORK` = 16384 (active roots ×
/// degree × limbs) on; its result must not depend on the number of threads, and must still be
/// right: Wilkinson 100 (its first MPFR stage: 100 roots × 100 × ≥ 2 limbs) against its known
/// roots, and x^128 − 2 (complex roots 2^(1/128)·e^(2πik/128), every one iterated off the real
/// line) against |z|^128 = 2.
#[test]
fn parallel_refinement_is_independent_of_the_thread_count() {
    let pool = |t: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .unwrap()
    };
    let (w, known) = wilkinson(100);
    let mut xn = vec![Rational::new(); 129];
    xn[0] = Rational::from(-2);
    xn[128] = Rational::from(1);
    let circle = DensePoly::new(RationalField, xn);
    for (p, check) in [(&w, true), (&circle, false)] {
        let one = pool(1).install(|| roots_exact(p, 30).unwrap());
        let two = pool(2).install(|| roots_exact(p, 30).unwrap());
        assert_eq!(one.roots.len(), two.roots.len());
        for (a, b) in one.roots.iter().zip(&two.roots) {
            assert_eq!(
                (&a.re, &a.im, a.multiplicity),
                (&b.re, &b.im, b.multiplicity)
            );
            assert_eq!(a.radius, b.radius);
        }
        assert!(two.all_certified() && two.digits() >= 30.0);
        if check {
            check_against_known(&two, &known, true);
        } else {
            for r in &two.roots {
                let z = rug::Complex::with_val(256, (&r.re, &r.im));
                let m = rug::ops::Pow::pow(Float::with_val(256, z.abs_ref()), 128u32) - 2u32;
                assert!(m.to_f64().abs() < 1e-27, "|z|^128 − 2 = {m}");
            }
        }
    }
}
