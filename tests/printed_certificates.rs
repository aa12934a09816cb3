//! Printed root certificates hold: random polynomials built from known roots — non-dyadic
//! rationals, Gaussian rationals, quadratic irrationals, multiplicities 1–10, clusters down
//! to 10^-30, scales from 10^-400 to 10^400 — are solved by the library's root finders at
//! several digit counts and precisions, printed by the path the `roots` command uses
//! ([`RootSet::printed`]), and every printed disc is read back exactly from its decimal
//! strings (by this file's own reader) and checked against the known roots: every root lies
//! in a printed disc, the multiplicities the discs claim add up to the known ones, and the
//! printed certified digits bound the relative error of the printed centre.
//!
//! 2,000 cases by default; `HENSEL_TEST_CASES=N` runs `N`.

mod common;

use hensel_lab::algorithms::roots::{
    PrintedRoot, RootKind, RootOptions, RootSet, roots_exact_complex_with, roots_exact_with,
    roots_f64,
};
use hensel_lab::domain::{F64Field, RationalField};
use hensel_lab::encode::certified::CertifiedDigits;
use hensel_lab::poly::DensePoly;
use proptest::prelude::*;
use rug::{Integer, Rational};

/// The default number of cases.
const DEFAULT_CASES: u32 = 2000;
/// The largest degree of a generated polynomial (keeps the default run fast).
const MAX_DEGREE: usize = 12;

fn cases() -> u32 {
    std::env::var("HENSEL_TEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(DEFAULT_CASES)
}

/// A printed disc read back exactly.
#[derive(Debug)]
struct Disc {
    re: Rational,
    im: Rational,
    r: Rational,
    mult: usize,
    digits: CertifiedDigits,
    certified: bool,
    kind: RootKind,
}

fn read(p: &PrintedRoot) -> Disc {
    assert_ne!(p.disc.radius, "inf", "an infinite printed radius: {p:?}");
    Disc {
        re: common::decimal(&p.disc.re),
        im: common::decimal(&p.disc.im),
        r: common::decimal(&p.disc.radius),
        mult: p.multiplicity,
        digits: p.disc.digits,
        certified: p.certified,
        kind: p.kind,
    }
}

/// A known root: `re + i·im`, or `sign·√d` (a quadratic irrational), of multiplicity `mult`.
#[derive(Clone, Debug)]
enum Point {
    Exact(Rational, Rational),
    Sqrt { d: Rational, negative: bool },
}

#[derive(Clone, Debug)]
struct Known {
    point: Point,
    mult: usize,
}

fn sq(q: &Rational) -> Rational {
    Rational::from(q * q)
}

/// Exact: is `point` in the closed disc?
fn contains(disc: &Disc, point: &Point) -> bool {
    let r2 = sq(&disc.r);
    match point {
        Point::Exact(re, im) => {
            sq(&Rational::from(re - &disc.re)) + sq(&Rational::from(im - &disc.im)) <= r2
        }
        Point::Sqrt { d, negative } => {
            // (s − c)² ≤ W with s = ±√d, W = r² − im²: d − 2c·s + c² ≤ W, i.e. 2c·s ≥ A
            let w = r2 - sq(&disc.im);
            if w < 0 {
                return false;
            }
            // s = −√d is the case s = √d of the mirrored centre −c
            let c = if *negative {
                Rational::from(-&disc.re)
            } else {
                disc.re.clone()
            };
            let a = Rational::from(d + &sq(&c)) - w;
            // 2c√d ≥ a
            if c >= 0 {
                a <= 0 || (c > 0 && (4 * sq(&c)) * d >= sq(&a))
            } else {
                a <= 0 && (4 * sq(&c)) * d <= sq(&a)
            }
        }
    }
}

/// Every known root is in a printed disc; over each group of discs linked by a shared root,
/// the multiplicities the discs claim equal those of the roots they hold; the certified
/// digits bound the relative error of the centre for every exact root in the disc.
fn check(set: &RootSet, known: &[Known], what: &str) -> Result<(), TestCaseError> {
    let printed = set
        .printed()
        .map_err(|e| TestCaseError::fail(format!("{what}: {e}")))?;
    let discs: Vec<Disc> = printed.iter().map(read).collect();
    let degree: usize = known.iter().map(|k| k.mult).sum();
    let claimed: usize = discs.iter().map(|d| d.mult).sum();
    prop_assert_eq!(claimed, degree, "{}: multiplicities {:?}", what, printed);
    // union of discs sharing a known root
    let mut group: Vec<usize> = (0..discs.len()).collect();
    fn find(g: &mut [usize], mut i: usize) -> usize {
        while g[i] != i {
            i = g[i];
        }
        i
    }
    let mut holder = Vec::with_capacity(known.len());
    for k in known {
        let inside: Vec<usize> = (0..discs.len())
            .filter(|&i| contains(&discs[i], &k.point))
            .collect();
        prop_assert!(
            !inside.is_empty(),
            "{}: the root {:?} is in no printed disc: {:?}",
            what,
            k,
            printed
        );
        for w in inside.windows(2) {
            let (a, b) = (find(&mut group, w[0]), find(&mut group, w[1]));
            group[a.max(b)] = a.min(b);
        }
        holder.push(inside[0]);
    }
    let mut disc_sum = vec![0usize; discs.len()];
    let mut root_sum = vec![0usize; discs.len()];
    for (i, d) in discs.iter().enumerate() {
        let g = find(&mut group, i);
        disc_sum[g] += d.mult;
    }
    for (k, &h) in known.iter().zip(&holder) {
        let g = find(&mut group, h);
        root_sum[g] += k.mult;
    }
    prop_assert_eq!(
        &disc_sum,
        &root_sum,
        "{}: claimed vs held multiplicities by group: {:?}",
        what,
        printed
    );
    for d in &discs {
        for k in known {
            let Point::Exact(re, im) = &k.point else {
                continue;
            };
            if !contains(d, &k.point) {
                continue;
            }
            let err2 = sq(&Rational::from(re - &d.re)) + sq(&Rational::from(im - &d.im));
            match d.digits {
                CertifiedDigits::Exact => {
                    prop_assert!(err2 == 0, "{}: an 'exact' centre is off: {:?}", what, d)
                }
                // zero digits claim nothing (a disc reaching, or nearly, the origin)
                CertifiedDigits::AtLeast(0) => {}
                CertifiedDigits::AtLeast(n) => {
                    let size2 = sq(re) + sq(im);
                    prop_assert!(
                        err2 <= size2 * sq(&common::ten_pow(-i64::from(n))),
                        "{}: {} digits claimed for {:?} in {:?}",
                        what,
                        n,
                        k,
                        d
                    );
                }
            }
        }
        if d.certified {
            prop_assert!(d.kind == RootKind::Isolated && d.digits.reaches(set.target_digits));
        }
    }
    Ok(())
}

/// One ingredient of the root set, before scaling.
#[derive(Clone, Debug)]
enum Part {
    /// `k/d`.
    Rational { k: i64, d: u32, mult: usize },
    /// `(a + b·i)/d`, with its conjugate when `conj`.
    Gaussian {
        a: i64,
        b: i64,
        d: u32,
        mult: usize,
        conj: bool,
    },
    /// `±√n` (the factor `x² − n`).
    Sqrt { n: u32, mult: usize },
    /// `k/d` and `k/d + 10^-e`.
    Cluster {
        k: i64,
        d: u32,
        e: i64,
        m1: usize,
        m2: usize,
    },
}

fn denominator() -> impl Strategy<Value = u32> {
    prop::sample::select(vec![1u32, 3, 7, 9, 11, 13, 101, 999, 1_000_003])
}

fn mult() -> impl Strategy<Value = usize> {
    // multiplicities 1–10, small ones more often
    prop_oneof![4 => 1usize..=2, 1 => 3usize..=10]
}

fn part() -> impl Strategy<Value = Part> {
    prop_oneof![
        3 => (-60i64..=60, denominator(), mult()).prop_map(|(k, d, mult)| Part::Rational { k, d, mult }),
        2 => (-30i64..=30, (1i64..=30).prop_flat_map(|b| prop_oneof![Just(b), Just(-b)]), denominator(), mult(), prop::bool::weighted(0.85))
            .prop_map(|(a, b, d, mult, conj)| Part::Gaussian { a, b, d, mult, conj }),
        1 => (prop::sample::select(vec![2u32, 3, 5, 6, 7, 10, 11, 13, 1_000_003]), mult())
            .prop_map(|(n, mult)| Part::Sqrt { n, mult }),
        1 => (-60i64..=60, denominator(), 5i64..=30, mult(), mult())
            .prop_map(|(k, d, e, m1, m2)| Part::Cluster { k, d, e, m1, m2 }),
    ]
}

/// The known roots of `parts` scaled by `scale`, with the degree capped at [`MAX_DEGREE`]
/// (multiplicities are cut to fit).
fn known_roots(parts: &[Part], scale: &Rational) -> Vec<Known> {
    let mut out = Vec::new();
    let mut left = MAX_DEGREE;
    let take = |want: usize, per: usize, left: &mut usize| -> usize {
        let m = want.min(*left / per);
        *left -= m * per;
        m
    };
    for p in parts {
        match *p {
            Part::Rational { k, d, mult } => {
                let m = take(mult, 1, &mut left);
                if m > 0 {
                    let x = Rational::from((k, d)) * scale;
                    out.push(Known {
                        point: Point::Exact(x, Rational::new()),
                        mult: m,
                    });
                }
            }
            Part::Gaussian {
                a,
                b,
                d,
                mult,
                conj,
            } => {
                let m = take(mult, if conj { 2 } else { 1 }, &mut left);
                if m > 0 {
                    let re = Rational::from((a, d)) * scale;
                    let im = Rational::from((b, d)) * scale;
                    if conj {
                        out.push(Known {
                            point: Point::Exact(re.clone(), Rational::from(-&im)),
                            mult: m,
                        });
                    }
                    out.push(Known {
                        point: Point::Exact(re, im),
                        mult: m,
                    });
                }
            }
            Part::Sqrt { n, mult } => {
                let m = take(mult, 2, &mut left);
                if m > 0 {
                    let d = Rational::from(n) * sq(scale);
                    for negative in [false, true] {
                        out.push(Known {
                            point: Point::Sqrt {
                                d: d.clone(),
                                negative,
                            },
                            mult: m,
                        });
                    }
                }
            }
            Part::Cluster { k, d, e, m1, m2 } => {
                let m1 = take(m1, 1, &mut left);
                let m2 = take(m2, 1, &mut left);
                let x = Rational::from((k, d));
                let y = Rational::from(&x + &common::ten_pow(-e));
                for (z, m) in [(x, m1), (y, m2)] {
                    if m > 0 {
                        out.push(Known {
                            point: Point::Exact(z * scale, Rational::new()),
                            mult: m,
                        });
                    }
                }
            }
        }
    }
    // the same point from two parts is one root of the summed multiplicity
    let mut merged: Vec<Known> = Vec::new();
    for k in out {
        let same = merged.iter_mut().find(|m| match (&m.point, &k.point) {
            (Point::Exact(a, b), Point::Exact(c, d)) => a == c && b == d,
            (Point::Sqrt { d: a, negative: s }, Point::Sqrt { d: b, negative: t }) => {
                a == b && s == t
            }
            _ => false,
        });
        match same {
            Some(m) => m.mult += k.mult,
            None => merged.push(k),
        }
    }
    merged
}

/// `∏ (x − root)^mult` exactly, as (real part, imaginary part) coefficient lists.
fn expand(known: &[Known]) -> (Vec<Rational>, Vec<Rational>) {
    let mut re = vec![Rational::from(1)];
    let mut im = vec![Rational::new()];
    let mut times = |f_re: &[Rational], f_im: &[Rational]| {
        let n = re.len() + f_re.len() - 1;
        let mut nr = vec![Rational::new(); n];
        let mut ni = vec![Rational::new(); n];
        for i in 0..re.len() {
            for j in 0..f_re.len() {
                nr[i + j] += Rational::from(&re[i] * &f_re[j]) - Rational::from(&im[i] * &f_im[j]);
                ni[i + j] += Rational::from(&re[i] * &f_im[j]) + Rational::from(&im[i] * &f_re[j]);
            }
        }
        re = nr;
        im = ni;
    };
    for k in known {
        match &k.point {
            Point::Exact(a, b) => {
                for _ in 0..k.mult {
                    times(
                        &[Rational::from(-a), Rational::from(1)],
                        &[Rational::from(-b), Rational::new()],
                    );
                }
            }
            // x² − d once per ±√d pair: the positive member carries the factor
            Point::Sqrt { d, negative: false } => {
                for _ in 0..k.mult {
                    times(
                        &[Rational::from(-d), Rational::new(), Rational::from(1)],
                        &[Rational::new(), Rational::new(), Rational::new()],
                    );
                }
            }
            Point::Sqrt { negative: true, .. } => {}
        }
    }
    (re, im)
}

/// How the polynomial is solved.
#[derive(Clone, Debug)]
enum Solver {
    /// The escalating driver to `digits` digits (precision capped at `cap` bits).
    Digits { digits: u32, cap: u32 },
    /// A pinned working precision.
    Bits(u32),
    /// Integer coefficients rounded to f64 (used when they are exact in f64).
    F64,
}

fn solver() -> impl Strategy<Value = Solver> {
    prop_oneof![
        3 => (prop::sample::select(vec![1u32, 5, 15, 30, 50]), prop::sample::select(vec![1024u32, 4096]))
            .prop_map(|(digits, cap)| Solver::Digits { digits, cap }),
        1 => prop::sample::select(vec![64u32, 128, 333, 1000]).prop_map(Solver::Bits),
        1 => Just(Solver::F64),
    ]
}

fn scale() -> impl Strategy<Value = i64> {
    prop_oneof![
        4 => Just(0i64),
        1 => prop::sample::select(vec![-400i64, -300, -30, -5, 5, 30, 300, 400]),
    ]
}

/// `p · lcm(denominators)` when every coefficient is then an integer exact in f64.
fn integer_f64(re: &[Rational]) -> Option<Vec<f64>> {
    let mut l = Integer::from(1);
    for c in re {
        l.lcm_mut(c.denom());
    }
    re.iter()
        .map(|c| {
            let v = Rational::from(c * &l);
            let n = v.numer();
            (n.significant_bits() <= 53).then(|| n.to_f64())
        })
        .collect()
}

fn solve(
    re: &[Rational],
    im: &[Rational],
    how: &Solver,
) -> Result<(RootSet, String), TestCaseError> {
    let real = im.iter().all(|c| *c.numer() == 0);
    let p_re = DensePoly::new(RationalField, re.to_vec());
    let p_im = DensePoly::new(RationalField, im.to_vec());
    let fail = |e: hensel_lab::Error| TestCaseError::fail(format!("{how:?}: {e}"));
    let digits_opts = |digits: u32, cap: u32| RootOptions {
        max_precision: Some(cap),
        ..RootOptions::new(digits)
    };
    match how {
        Solver::F64 => {
            if real && let Some(c) = integer_f64(re) {
                let set = roots_f64(&DensePoly::new(F64Field, c)).map_err(fail)?;
                return Ok((set, "f64".into()));
            }
            let set =
                roots_exact_complex_with(&p_re, &p_im, &digits_opts(15, 1024)).map_err(fail)?;
            Ok((set, "15 digits (f64 inexact)".into()))
        }
        Solver::Digits { digits, cap } => {
            // a complex polynomial has no square-free split: a multiple root escalates to the
            // cap, so keep it low there
            let cap = if real { *cap } else { 512 };
            let opts = digits_opts(*digits, cap);
            let set = if real {
                roots_exact_with(&p_re, &opts)
            } else {
                roots_exact_complex_with(&p_re, &p_im, &opts)
            }
            .map_err(fail)?;
            Ok((set, format!("{digits} digits, cap {cap} bits")))
        }
        Solver::Bits(bits) => {
            let opts = RootOptions::new(5).precision(*bits, *bits);
            let set = roots_exact_complex_with(&p_re, &p_im, &opts).map_err(fail)?;
            Ok((set, format!("{bits} bits")))
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        max_shrink_iters: 256,
        ..ProptestConfig::default()
    })]

    #[test]
    fn printed_discs_contain_the_known_roots(
        parts in prop::collection::vec(part(), 1..=4),
        e in scale(),
        how in solver(),
    ) {
        let known = known_roots(&parts, &common::ten_pow(e));
        prop_assume!(!known.is_empty());
        let (re, im) = expand(&known);
        let (set, what) = solve(&re, &im, &how)?;
        check(&set, &known, &format!("{what}, scale 1e{e}, roots {known:?}"))?;
    }
}

/// The issue's cases, through the library path (the CLI test reads the binary's output).
#[test]
fn the_issue_cases_hold_when_printed() {
    let r = |n: i64, d: u32| Rational::from((n, d));
    let exact = |x: Rational, mult: usize| Known {
        point: Point::Exact(x, Rational::new()),
        mult,
    };
    let cases = vec![
        (
            vec![
                exact(r(10, 11), 5),
                exact(r(20, 11), 3),
                exact(r(30, 11), 2),
            ],
            30,
        ),
        (
            vec![
                exact(r(1, 1), 4),
                exact(Rational::from((100_000_001, 100_000_000)), 3),
                Known {
                    point: Point::Exact(Rational::new(), r(1, 1)),
                    mult: 1,
                },
                Known {
                    point: Point::Exact(Rational::new(), r(-1, 1)),
                    mult: 1,
                },
                exact(r(-3, 1), 1),
            ],
            20,
        ),
        (
            vec![exact(Rational::new(), 1), exact(-common::ten_pow(400), 1)],
            30,
        ),
    ];
    for (known, digits) in cases {
        let (re, im) = expand(&known);
        assert!(im.iter().all(|c| *c.numer() == 0));
        let set = roots_exact_with(
            &DensePoly::new(RationalField, re),
            &RootOptions::new(digits),
        )
        .unwrap();
        check(&set, &known, &format!("{digits} digits")).unwrap();
        assert!(set.printed().unwrap().iter().all(|p| p.certified));
    }
}

#[test]
fn the_readers_of_this_file_are_right() {
    assert_eq!(common::decimal("-1.25e-2"), Rational::from((-1, 80)));
    assert_eq!(
        common::decimal("3e400"),
        Rational::from(3) * common::ten_pow(400)
    );
    assert_eq!(common::decimal("0"), Rational::new());
    // √2 ∈ [1.41, 1.42], not in [1.415, 1.42]; −√2 by the mirrored centre
    let disc = |c: (i64, u32), r: (i64, u32)| Disc {
        re: Rational::from(c),
        im: Rational::new(),
        r: Rational::from(r),
        mult: 1,
        digits: CertifiedDigits::AtLeast(0),
        certified: false,
        kind: RootKind::Isolated,
    };
    let s2 = Point::Sqrt {
        d: Rational::from(2),
        negative: false,
    };
    let m2 = Point::Sqrt {
        d: Rational::from(2),
        negative: true,
    };
    assert!(contains(&disc((283, 200), (1, 200)), &s2));
    assert!(!contains(&disc((1417, 1000), (2, 1000)), &s2));
    assert!(!contains(&disc((283, 200), (1, 200)), &m2));
    assert!(contains(&disc((-283, 200), (1, 200)), &m2));
    // a disc around 0 holds both
    assert!(contains(&disc((0, 1), (3, 2)), &s2) && contains(&disc((0, 1), (3, 2)), &m2));
    assert!(!contains(&disc((0, 1), (1, 1)), &s2));
}
