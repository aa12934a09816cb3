//! Multiplicity structures of noisy data (`squarefree_at_noise`): seeded families with
//! relative coefficientwise noise 1e-14 … 1e-8 — Zeng's (20,15,10,5), (10,10,10), (8,6,4,2),
//! (10,5,4) with two roots 1e-3 apart, ±i with multiplicities, roots k/11.
//!
//! The expected structure is the construction. The attainable accuracy is computed here,
//! independently of the engine: a structured least-squares fit of the known structure to the
//! noisy data at 256 bits (Gauss–Newton on the roots and a free leading coefficient, normal
//! equations, Jacobian by central differences, written in plain `rug`), started from the
//! exact roots. Wherever that fit keeps ≥ 3 digits, the engine must return the structure and
//! roots within 2 digits of the fit's accuracy, with a backward error ≤ θ, and the digits it
//! states as attainable must not promise more than the fit achieves (within one digit).
//!
//! Default runs take one seed per family at 1e-12 and 1e-8 (plus the cheap families at all
//! four levels); `HENSEL_TEST_CASES` ≥ 200 runs every family at 1e-14, 1e-12, 1e-10, 1e-8
//! with three seeds each.

mod common;

use common::Lcg;

use hensel_lab::algorithms::sqf::{
    NoiseOptions, noise_precision, squarefree_at_noise, squarefree_at_noise_mpfr,
};
use hensel_lab::domain::{F64Field, Magnitude, MpfrField, RationalField, RealField};
use hensel_lab::poly::DensePoly;
use rug::{Float, Rational};

const PREC: u32 = 256;

/// A root of the construction: real `re` (`im = 0`) or the pair `re ± im·i`.
#[derive(Clone, Debug)]
struct Root {
    re: Rational,
    im: Rational,
    mult: usize,
}

fn real(re: Rational, mult: usize) -> Root {
    Root {
        re,
        im: Rational::new(),
        mult,
    }
}

struct Family {
    name: &'static str,
    roots: Vec<Root>,
    /// Cheap enough for every noise level in the default run.
    cheap: bool,
}

/// (10,5,4) with the 10- and the 5-fold root 1e-3 apart (see
/// `close_multiple_roots_stay_within_the_noise`).
fn close_roots() -> Family {
    let int = |k: i64| Rational::from(k);
    Family {
        name: "(10,5,4), 1 and 1.001",
        roots: vec![
            real(int(1), 10),
            real(Rational::from((1001, 1000)), 5),
            real(int(2), 4),
        ],
        cheap: false,
    }
}

fn families() -> Vec<Family> {
    let int = |k: i64| Rational::from(k);
    vec![
        Family {
            name: "zeng (20,15,10,5)",
            roots: vec![
                real(int(1), 20),
                real(int(2), 15),
                real(int(3), 10),
                real(int(4), 5),
            ],
            cheap: false,
        },
        Family {
            name: "(10,10,10)",
            roots: vec![real(int(1), 10), real(int(2), 10), real(int(3), 10)],
            cheap: false,
        },
        Family {
            name: "(8,6,4,2)",
            roots: vec![
                real(int(1), 8),
                real(int(2), 6),
                real(int(3), 4),
                real(int(4), 2),
            ],
            cheap: true,
        },
        Family {
            name: "(±i)^4, 1^3, -2",
            roots: vec![
                Root {
                    re: int(0),
                    im: int(1),
                    mult: 4,
                },
                real(int(1), 3),
                real(int(-2), 1),
            ],
            cheap: true,
        },
        Family {
            name: "k/11: (1/11)^5 (4/11)^3 (7/11)^2 (10/11)",
            roots: vec![
                real(Rational::from((1, 11)), 5),
                real(Rational::from((4, 11)), 3),
                real(Rational::from((7, 11)), 2),
                real(Rational::from((10, 11)), 1),
            ],
            cheap: true,
        },
        close_roots(),
    ]
}

/// `∏ (x − z)^m` over Q (a pair as `(x² − 2a·x + a² + b²)^m`).
fn construct(roots: &[Root]) -> DensePoly<RationalField> {
    let q = RationalField;
    let mut p = DensePoly::constant(q, Rational::from(1));
    for r in roots {
        let f = if r.im == 0 {
            DensePoly::new(q, vec![Rational::from(-&r.re), Rational::from(1)])
        } else {
            let c0 = Rational::from(&r.re * &r.re) + Rational::from(&r.im * &r.im);
            let c1 = -2 * Rational::from(&r.re);
            DensePoly::new(q, vec![c0, c1, Rational::from(1)])
        };
        p = p.mul(&f.pow(r.mult as u64));
    }
    p
}

/// Every coefficient times `1 + θ·r`, `r` uniform in [−1, 1] (exactly, over Q).
fn noisy(p: &DensePoly<RationalField>, theta: f64, seed: u64) -> DensePoly<RationalField> {
    let mut rng = Lcg(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03);
    let e = Rational::from_f64(theta).unwrap();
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

// ---------------------------------------------------------------------------------------
// the independent reference: a structured least-squares fit in plain MPFR
// ---------------------------------------------------------------------------------------

fn fl(x: impl Into<f64>) -> Float {
    Float::with_val(PREC, x.into())
}

fn flq(q: &Rational) -> Float {
    Float::with_val(PREC, q)
}

/// The coefficients of `c·∏(x − z_i)^{m_i}·∏(x² − 2a x + a² + b²)^m` for the parameter
/// vector `[c, z or (a, b) per root]`.
fn model(params: &[Float], roots: &[Root]) -> Vec<Float> {
    let mut g = vec![params[0].clone()];
    let mut k = 1;
    for r in roots {
        let f = if r.im == 0 {
            let z = &params[k];
            k += 1;
            vec![Float::with_val(PREC, -z), fl(1.0)]
        } else {
            let (a, b) = (&params[k], &params[k + 1]);
            k += 2;
            let c0 = Float::with_val(PREC, a * a) + Float::with_val(PREC, b * b);
            let c1 = Float::with_val(PREC, a * -2i32);
            vec![c0, c1, fl(1.0)]
        };
        for _ in 0..r.mult {
            let mut next = vec![fl(0.0); g.len() + f.len() - 1];
            for (i, gi) in g.iter().enumerate() {
                for (j, fj) in f.iter().enumerate() {
                    next[i + j] += Float::with_val(PREC, gi * fj);
                }
            }
            g = next;
        }
    }
    g
}

/// Solves the small dense system `a·x = b` (partial pivoting).
fn solve(mut a: Vec<Vec<Float>>, mut b: Vec<Float>) -> Vec<Float> {
    let n = b.len();
    for col in 0..n {
        let piv = (col..n)
            .max_by(|&i, &j| {
                Float::with_val(PREC, a[i][col].abs_ref())
                    .partial_cmp(&Float::with_val(PREC, a[j][col].abs_ref()))
                    .unwrap()
            })
            .unwrap();
        a.swap(col, piv);
        b.swap(col, piv);
        for row in col + 1..n {
            let f = Float::with_val(PREC, &a[row][col] / &a[col][col]);
            let pivot_row = a[col].clone();
            for (x, p) in a[row].iter_mut().zip(&pivot_row).skip(col) {
                *x -= Float::with_val(PREC, &f * p);
            }
            let t = Float::with_val(PREC, &f * &b[col]);
            b[row] -= t;
        }
    }
    let mut x = vec![fl(0.0); n];
    for row in (0..n).rev() {
        let mut s = b[row].clone();
        for k in row + 1..n {
            s -= Float::with_val(PREC, &a[row][k] * &x[k]);
        }
        x[row] = s / &a[row][row];
    }
    x
}

/// The best fit of the known structure to `data` (coefficientwise weights `1/|c_j|`, a zero
/// coefficient weighted `1/‖c‖∞`): the roots, as `(re, im)` per distinct root of `roots`
/// (a pair once, by its upper root).
fn reference_fit(data: &DensePoly<RationalField>, roots: &[Root]) -> Vec<(Float, Float)> {
    reference_fit_with_error(data, roots).0
}

/// [`reference_fit`] started from the values in `roots` (any structure, not only the
/// construction's), with the backward error it reaches: `‖W(g − d)‖₂/‖W d‖₂` for the fitted
/// coefficients `g` and the data `d`.
fn reference_fit_with_error(
    data: &DensePoly<RationalField>,
    roots: &[Root],
) -> (Vec<(Float, Float)>, f64) {
    let d: Vec<Float> = data.coeffs().iter().map(flq).collect();
    let inf = d
        .iter()
        .map(|x| Float::with_val(PREC, x.abs_ref()))
        .fold(fl(0.0), |a, b| if b > a { b } else { a });
    let w: Vec<Float> = d
        .iter()
        .map(|x| {
            let a = Float::with_val(PREC, x.abs_ref());
            if a.is_zero() {
                Float::with_val(PREC, 1 / &inf)
            } else {
                Float::with_val(PREC, 1 / a)
            }
        })
        .collect();
    let mut params = vec![flq(&data.leading())];
    for r in roots {
        params.push(flq(&r.re));
        if r.im != 0 {
            params.push(flq(&r.im));
        }
    }
    let residual = |p: &[Float]| -> Vec<Float> {
        model(p, roots)
            .iter()
            .zip(&d)
            .zip(&w)
            .map(|((g, x), wi)| Float::with_val(PREC, g - x) * wi)
            .collect()
    };
    let h = Float::with_val(PREC, Float::i_exp(1, -90));
    for _ in 0..30 {
        let r = residual(&params);
        let mut cols = Vec::new();
        for k in 0..params.len() {
            let step = Float::with_val(
                PREC,
                &h * Float::with_val(PREC, params[k].abs_ref()).max(&fl(1.0)),
            );
            let mut plus = params.clone();
            plus[k] += &step;
            let mut minus = params.clone();
            minus[k] -= &step;
            let (rp, rm) = (residual(&plus), residual(&minus));
            let two_h = Float::with_val(PREC, &step * 2u32);
            cols.push(
                rp.iter()
                    .zip(&rm)
                    .map(|(a, b)| Float::with_val(PREC, a - b) / &two_h)
                    .collect::<Vec<_>>(),
            );
        }
        let m = params.len();
        let mut jtj = vec![vec![fl(0.0); m]; m];
        let mut jtr = vec![fl(0.0); m];
        for a in 0..m {
            for b in 0..m {
                jtj[a][b] = cols[a]
                    .iter()
                    .zip(&cols[b])
                    .fold(fl(0.0), |s, (x, y)| s + Float::with_val(PREC, x * y));
            }
            jtr[a] = -cols[a]
                .iter()
                .zip(&r)
                .fold(fl(0.0), |s, (x, y)| s + Float::with_val(PREC, x * y));
        }
        let delta = solve(jtj, jtr);
        for (p, dlt) in params.iter_mut().zip(&delta) {
            *p += dlt;
        }
    }
    let norm2 = |v: &[Float]| {
        v.iter()
            .fold(fl(0.0), |s, x| s + Float::with_val(PREC, x * x))
    };
    let weighted_data: Vec<Float> = d
        .iter()
        .zip(&w)
        .map(|(x, wi)| Float::with_val(PREC, x * wi))
        .collect();
    let beta = (norm2(&residual(&params)) / norm2(&weighted_data))
        .sqrt()
        .to_f64();
    let mut out = Vec::new();
    let mut k = 1;
    for r in roots {
        if r.im == 0 {
            out.push((params[k].clone(), fl(0.0)));
            k += 1;
        } else {
            out.push((
                params[k].clone(),
                Float::with_val(PREC, params[k + 1].abs_ref()),
            ));
            k += 2;
        }
    }
    (out, beta)
}

/// `‖ẑ − z‖₂ / ‖z‖₂` over the distinct roots (a pair once), as digits `−log10`.
fn digits(found: &[(f64, f64)], roots: &[Root]) -> f64 {
    let mut err2 = 0.0;
    let mut norm2 = 0.0;
    for ((re, im), r) in found.iter().zip(roots) {
        let (zr, zi) = (r.re.to_f64(), r.im.to_f64());
        err2 += (re - zr).powi(2) + (im - zi).powi(2);
        norm2 += zr * zr + zi * zi;
    }
    if err2 == 0.0 {
        return 300.0;
    }
    -((err2 / norm2).sqrt()).log10()
}

/// The engine's roots matched to the construction's: for each root, the nearest engine root
/// of the same multiplicity in the upper half plane.
fn matched(found: &[(f64, f64, usize)], roots: &[Root]) -> Option<Vec<(f64, f64)>> {
    roots
        .iter()
        .map(|r| {
            let (zr, zi) = (r.re.to_f64(), r.im.to_f64());
            found
                .iter()
                .filter(|(_, im, m)| *m == r.mult && *im >= 0.0)
                .min_by(|a, b| {
                    let da = (a.0 - zr).hypot(a.1 - zi);
                    let db = (b.0 - zr).hypot(b.1 - zi);
                    da.partial_cmp(&db).unwrap()
                })
                .map(|(re, im, _)| (*re, *im))
        })
        .collect()
}

fn expected_structure(roots: &[Root]) -> Vec<usize> {
    let mut s: Vec<usize> = roots
        .iter()
        .flat_map(|r| std::iter::repeat_n(r.mult, if r.im == 0 { 1 } else { 2 }))
        .collect();
    s.sort_unstable_by(|a, b| b.cmp(a));
    s
}

/// One case: a line for the report, and `Err` with the line when a promise fails.
fn check_case(f: &Family, theta: f64, seed: u64) -> Result<String, String> {
    let exact = construct(&f.roots);
    let data = noisy(&exact, theta, seed);
    let fit = reference_fit(&data, &f.roots);
    let fit64: Vec<(f64, f64)> = fit.iter().map(|(a, b)| (a.to_f64(), b.to_f64())).collect();
    let attainable = digits(&fit64, &f.roots);
    let n = exact.degree().unwrap();
    let noise = Magnitude::from_f64(theta);
    let (a, _) = squarefree_at_noise_mpfr(
        &data,
        noise_precision(noise, n),
        Some(noise),
        None,
        &NoiseOptions::new(noise),
    )
    .map_err(|e| format!("{} θ={theta:e} seed {seed}: {e}", f.name))?;
    let field = a.working.ring();
    let others: Vec<String> = a
        .alternatives
        .iter()
        .take(12)
        .map(|s| format!("{:?} {} κ={}", s.structure, s.backward_error, s.condition))
        .collect();
    let line = format!(
        "{} θ={theta:e} seed {seed}: fit {attainable:.2} digits, engine {:?} β={} κ={} states {:.2} ({}; others {})",
        f.name,
        a.answer.structure,
        a.answer.backward_error,
        a.answer.condition,
        a.answer.attainable_digits,
        a.answer.source.name(),
        others.join(", ")
    );
    if a.answer.backward_error > noise.max(a.rounding_floor) {
        return Err(format!("{line}: backward error above the noise"));
    }
    if attainable >= 3.0 {
        let expected = expected_structure(&f.roots);
        let line = format!("{line}; also within θ {:?}", a.also_within_noise);
        // the construction's structure as the engine fitted it: the answer, or — when the
        // data do not decide how the multiplicity is shared — one of the structures it
        // reports as lying within θ as well
        let fitted = if a.answer.structure == expected {
            &a.answer
        } else {
            undetermined_by_the_data(f, &data, theta, &a).map_err(|e| format!("{line}: {e}"))?
        };
        let got: Vec<(f64, f64, usize)> = fitted
            .roots
            .iter()
            .map(|(z, m)| (field.to_f64(&z.re), field.to_f64(&z.im), *m))
            .collect();
        let m = matched(&got, &f.roots).ok_or_else(|| format!("{line}: roots not matched"))?;
        let engine = digits(&m, &f.roots);
        if engine < attainable - 2.0 {
            return Err(format!(
                "{line}: engine roots {engine:.2} digits, more than 2 below the fit"
            ));
        }
        if attainable < fitted.attainable_digits - 1.0 {
            return Err(format!(
                "{line}: states {:.2} attainable digits, the fit reaches {attainable:.2}",
                fitted.attainable_digits
            ));
        }
        return Ok(format!("{line}; engine roots {engine:.2} digits"));
    }
    Ok(line)
}

/// The answer is not the construction's structure: acceptable only when the data really do
/// not decide. Checked here independently of the engine: the reference fit of the
/// construction's structure and the reference fit of the engine's answer (started from its
/// roots) both reach a backward error ≤ θ with the same number of distinct roots; and the
/// engine must say so (`also_within_noise` lists the construction's structure). Returns the
/// engine's fit of the construction's structure.
fn undetermined_by_the_data<'a>(
    f: &Family,
    data: &DensePoly<RationalField>,
    theta: f64,
    a: &'a hensel_lab::algorithms::sqf::NoiseSqf<MpfrField>,
) -> Result<&'a hensel_lab::algorithms::sqf::NoisyStructure<MpfrField>, String> {
    let expected = expected_structure(&f.roots);
    if a.answer.structure.len() != expected.len() {
        return Err("structure not recovered (another number of distinct roots)".into());
    }
    if !a.also_within_noise.contains(&expected) {
        return Err("structure not recovered, and not reported as within θ as well".into());
    }
    let (_, beta_construction) = reference_fit_with_error(data, &f.roots);
    let field = a.working.ring();
    let answer: Vec<Root> = a
        .answer
        .roots
        .iter()
        .filter(|(z, _)| field.to_f64(&z.im) >= 0.0)
        .map(|(z, m)| Root {
            re: Rational::from_f64(field.to_f64(&z.re)).unwrap(),
            im: Rational::from_f64(field.to_f64(&z.im)).unwrap(),
            mult: *m,
        })
        .collect();
    let (_, beta_answer) = reference_fit_with_error(data, &answer);
    if beta_construction > theta || beta_answer > theta {
        return Err(format!(
            "structure not recovered: the reference fits reach {beta_construction:e} \
             (construction) and {beta_answer:e} (answer {:?}), θ = {theta:e}",
            a.answer.structure
        ));
    }
    a.alternatives
        .iter()
        .find(|s| s.structure == expected)
        .ok_or_else(|| "the construction's structure is not among the fits".into())
}

fn full_grid() -> bool {
    std::env::var("HENSEL_TEST_CASES")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
        .is_some_and(|v| v >= 200)
}

#[test]
fn seeded_families_recover_their_structures() {
    let full = full_grid();
    let mut report = Vec::new();
    let mut failed = Vec::new();
    for f in families() {
        let levels: &[f64] = if full || f.cheap {
            &[1e-14, 1e-12, 1e-10, 1e-8]
        } else {
            &[1e-12, 1e-8]
        };
        let seeds: &[u64] = if full { &[1, 2, 3] } else { &[1] };
        for &theta in levels {
            for &seed in seeds {
                match check_case(&f, theta, seed) {
                    Ok(line) => report.push(line),
                    Err(line) => failed.push(line),
                }
            }
        }
    }
    println!("{}", report.join("\n"));
    assert!(failed.is_empty(), "failed:\n{}", failed.join("\n"));
}

/// The reference fit itself: on exact data it returns the construction's roots (so its
/// accuracy on noisy data is the data's, not the fit's).
#[test]
fn reference_fit_is_exact_on_exact_data() {
    let f = &families()[3];
    let exact = construct(&f.roots);
    let fit = reference_fit(&exact, &f.roots);
    let fit64: Vec<(f64, f64)> = fit.iter().map(|(a, b)| (a.to_f64(), b.to_f64())).collect();
    assert!(digits(&fit64, &f.roots) > 15.0);
}

/// Exact data (noise 0): the exact structure, roots to the working precision.
#[test]
fn exact_data_give_the_exact_structure() {
    let roots = vec![
        real(Rational::from((1, 3)), 4),
        real(Rational::from(-2), 2),
        real(Rational::from(5), 1),
    ];
    let p = construct(&roots);
    let r = MpfrField::new(128);
    let a = squarefree_at_noise(
        &p.change_field(&r).unwrap(),
        &NoiseOptions::new(Magnitude::ZERO),
    )
    .unwrap();
    assert_eq!(a.answer.structure, vec![4, 2, 1]);
    let third = a.answer.roots.iter().find(|(_, m)| *m == 4).unwrap();
    assert!((r.to_f64(&third.0.re) - 1.0 / 3.0).abs() < 1e-15);
    assert!(a.answer.attainable_digits > 20.0);
}

/// Noise far above the structure's distance merges nothing it should not, and a noise level
/// below the perturbation gives all roots simple.
#[test]
fn noise_level_decides_between_structures() {
    // (x − 1)^3 (x + 2) with its constant term off by 1e-6 (relative 5e-7)
    let f = F64Field;
    let p = DensePoly::new(f, vec![-2.0 * (1.0 + 5e-7), 5.0, -3.0, -1.0, 1.0]);
    let loose = squarefree_at_noise(&p, &NoiseOptions::new(Magnitude::from_f64(1e-5))).unwrap();
    assert_eq!(loose.answer.structure, vec![3, 1]);
    let tight = squarefree_at_noise(&p, &NoiseOptions::new(Magnitude::from_f64(1e-12))).unwrap();
    assert_eq!(tight.answer.structure, vec![1, 1, 1, 1]);
    assert!(tight.answer.backward_error.is_zero());
    // every structure with a multiple root that was fitted lies outside θ
    let theta = Magnitude::from_f64(1e-12);
    assert!(tight.alternatives.iter().all(|s| s.backward_error > theta));
}

#[test]
fn bad_input_is_an_error() {
    let f = F64Field;
    let p = DensePoly::new(f, vec![1.0, 1.0]);
    let e = squarefree_at_noise(&p, &NoiseOptions::new(Magnitude::from_f64(1e-8))).unwrap_err();
    assert!(e.to_string().contains("degree at least 2"), "{e}");
    let inf = DensePoly::new(f, vec![1.0, f64::INFINITY, 1.0]);
    assert!(squarefree_at_noise(&inf, &NoiseOptions::new(Magnitude::from_f64(1e-8))).is_err());
}

/// The two-root distribution of multiplicities `(a, b)` with the mean and variance of the
/// construction's 10- and 5-fold roots 1 and 1.001: `(μ − √(V·b/a), μ + √(V·a/b))`.
fn moment_matched(a: usize, b: usize) -> (f64, f64) {
    let (m1, m2, d) = (10.0, 5.0, 1e-3);
    let mean = m2 * d / (m1 + m2);
    let var = (m1 * mean * mean + m2 * (d - mean) * (d - mean)) / (m1 + m2);
    let (af, bf) = (a as f64, b as f64);
    (
        1.0 + mean - (var * bf / af).sqrt(),
        1.0 + mean + (var * af / bf).sqrt(),
    )
}

/// (10,5,4) with the 10- and the 5-fold root 1e-3 apart. Whether the data decide how the
/// 15 roots near 1 are shared is checked here independently of the engine, by the reference
/// fit of other three-root structures started from the same mean and variance: at 1e-12
/// [14, 4, 1] and [8, 7, 4] lie outside θ (the structure is determined: the engine must
/// answer [10, 5, 4] and say nothing else lies within θ); at 1e-8 they lie within θ (no
/// method can single out [10, 5, 4]: the engine must answer three distinct roots within θ
/// and list [10, 5, 4] among the structures that lie within θ as well).
#[test]
fn close_multiple_roots_are_determined_at_1e_12_and_not_at_1e_8() {
    let f = close_roots();
    for theta in [1e-12, 1e-8] {
        let data = noisy(&construct(&f.roots), theta, 1);
        let (_, beta) = reference_fit_with_error(&data, &f.roots);
        assert!(
            beta <= theta,
            "θ={theta:e}: the construction fits to {beta:e}"
        );
        let others: Vec<f64> = [(14, 1), (8, 7)]
            .iter()
            .map(|&(a, b)| {
                let (left, right) = moment_matched(a, b);
                let roots = vec![
                    real(Rational::from_f64(left).unwrap(), a),
                    real(Rational::from_f64(right).unwrap(), b),
                    real(Rational::from(2), 4),
                ];
                reference_fit_with_error(&data, &roots).1
            })
            .collect();
        let noise = Magnitude::from_f64(theta);
        let (a, _) = squarefree_at_noise_mpfr(
            &data,
            noise_precision(noise, 19),
            Some(noise),
            None,
            &NoiseOptions::new(noise),
        )
        .unwrap();
        let line = format!(
            "θ={theta:e}: reference [14,4,1], [8,7,4] at {others:?}; engine {:?} β={}, also within θ {:?}",
            a.answer.structure, a.answer.backward_error, a.also_within_noise
        );
        println!("{line}");
        assert!(a.answer.backward_error <= noise, "{line}");
        if theta == 1e-12 {
            assert!(others.iter().all(|&b| b > theta), "{line}");
            assert_eq!(a.answer.structure, vec![10, 5, 4], "{line}");
            assert!(a.also_within_noise.is_empty(), "{line}");
        } else {
            assert!(others.iter().all(|&b| b <= theta), "{line}");
            assert_eq!(a.answer.structure.len(), 3, "{line}");
            let mut listed = a.also_within_noise.clone();
            listed.push(a.answer.structure.clone());
            for s in [vec![10, 5, 4], vec![14, 4, 1], vec![8, 7, 4]] {
                assert!(listed.contains(&s), "{s:?} missing: {line}");
            }
        }
    }
}

/// The structure-preserving condition number `‖J⁺‖₂·‖W p‖₂/‖z‖₂` of the construction's
/// roots, computed here independently of the engine: the weighted Jacobian of the distinct
/// roots (a pair by its real and imaginary parts) ↦ the non-leading coefficients, at 256 bits
/// by central differences of [`model`], and `σ_min(J)²` as the smallest eigenvalue of `JᵀJ`
/// by inverse iteration with [`solve`].
fn reference_condition(roots: &[Root]) -> f64 {
    let mut params = vec![fl(1.0)];
    for r in roots {
        params.push(flq(&r.re));
        if r.im != 0 {
            params.push(flq(&r.im));
        }
    }
    let p = model(&params, roots);
    let n = p.len() - 1;
    let w: Vec<Float> = p
        .iter()
        .map(|c| Float::with_val(PREC, 1 / Float::with_val(PREC, c.abs_ref())))
        .collect();
    let h = Float::with_val(PREC, Float::i_exp(1, -90));
    let cols: Vec<Vec<Float>> = (1..params.len())
        .map(|k| {
            let mut plus = params.clone();
            plus[k] += &h;
            let mut minus = params.clone();
            minus[k] -= &h;
            let (a, b) = (model(&plus, roots), model(&minus, roots));
            (0..n)
                .map(|i| {
                    Float::with_val(PREC, &a[i] - &b[i]) / Float::with_val(PREC, &h * 2u32) * &w[i]
                })
                .collect()
        })
        .collect();
    let m = cols.len();
    let gram: Vec<Vec<Float>> = (0..m)
        .map(|a| {
            (0..m)
                .map(|b| {
                    cols[a]
                        .iter()
                        .zip(&cols[b])
                        .fold(fl(0.0), |s, (x, y)| s + Float::with_val(PREC, x * y))
                })
                .collect()
        })
        .collect();
    let mut x: Vec<Float> = (0..m).map(|i| fl(1.0 + (i % 7) as f64 / 10.0)).collect();
    let mut lambda = fl(0.0);
    for _ in 0..60 {
        let y = solve(gram.clone(), x.clone());
        let ny = y
            .iter()
            .fold(fl(0.0), |s, v| s + Float::with_val(PREC, v * v))
            .sqrt();
        let nx = x
            .iter()
            .fold(fl(0.0), |s, v| s + Float::with_val(PREC, v * v))
            .sqrt();
        lambda = nx / &ny;
        x = y.into_iter().map(|v| v / &ny).collect();
    }
    let sigma_min = lambda.sqrt();
    let wp = (n + 1) as f64; // every weighted coefficient is ±1
    let z2: f64 = roots
        .iter()
        .map(|r| r.re.to_f64().powi(2) + r.im.to_f64().powi(2))
        .sum();
    wp.sqrt() / z2.sqrt() / sigma_min.to_f64()
}

/// Ten 5-fold conjugate pairs spread around a circle (degree 100): forming the nearest
/// polynomial cancels heavily (its terms are up to ~1e20 times its coefficients), and at the
/// precision chosen from θ alone (64 bits) the condition number came out as 65 where it is
/// 373. The precision now counts that cancellation: the condition number must agree with the
/// independent computation within 5 %.
#[test]
fn condition_number_survives_cancellation() {
    let roots: Vec<Root> = (1..=10)
        .map(|k| {
            let rad = 1.0 + k as f64 / 20.0;
            let phi = k as f64 * std::f64::consts::PI / 11.0;
            Root {
                re: Rational::from_f64(rad * phi.cos()).unwrap(),
                im: Rational::from_f64(rad * phi.sin()).unwrap(),
                mult: 5,
            }
        })
        .collect();
    let kappa = reference_condition(&roots);
    let theta = 1e-10;
    let data = noisy(&construct(&roots), theta, 1);
    let noise = Magnitude::from_f64(theta);
    let (a, _) = squarefree_at_noise_mpfr(
        &data,
        noise_precision(noise, 100),
        Some(noise),
        None,
        &NoiseOptions::new(noise),
    )
    .unwrap();
    let got = a.answer.condition.to_f64();
    println!(
        "κ engine {got} (at {:?} bits), reference {kappa}",
        a.precision_bits
    );
    assert_eq!(a.answer.structure, vec![5; 20]);
    assert!((got / kappa - 1.0).abs() < 0.05, "κ {got} against {kappa}");
}
