//! Times hensel-lab on the shared benchmark instances (`data/bench/`) and prints one JSON
//! object per (instance, method) on stdout: the per-call times of every sample and the data
//! needed to check the answer against `data/bench/expected.json` (checksums modulo
//! 2^31 − 1, root centres, multiplicities). Used by `benches/peers/run.py`, which runs the
//! peers on the same files in the same run and writes `docs/benchmarks.md`.
//!
//! ```sh
//! cargo run --release --example bench_instances -- [--data data/bench] [--samples 7]
//!     [--min-sample-ms 50] [--out-dir target/bench-instances] [--only NAME,NAME]
//! ```
//!
//! What is timed: only the operation on already-parsed objects (as for the peers, except the
//! MPSolve command line). Each sample repeats the call `inner` times, `inner` chosen so that a
//! sample lasts at least `--min-sample-ms`; the reported times are per call.

use hensel_lab::algorithms::factor::{factor_q, factor_univariate_q};
use hensel_lab::algorithms::gcd::{
    gcd_multi_modular, gcd_multi_prs, gcd_multi_q, squarefree_q, squarefree_yun,
    squarefree_yun_modular,
};
use hensel_lab::algorithms::hensel::{HenselLift, hensel_lift};
use hensel_lab::algorithms::hensel_modular::hensel_lift_zp;
use hensel_lab::algorithms::roots::roots_exact;
use hensel_lab::algorithms::sqf::{SqfOptions, approx_squarefree};
use hensel_lab::domain::{
    ConvertExact, F64Field, MpfrField, NumericField, RationalField, ZeroTest, word_primes,
};
use hensel_lab::matrix::charpoly::{charpoly_berkowitz, charpoly_modular, charpoly_q};
use hensel_lab::matrix::minors::charpoly_minors_q;
use hensel_lab::matrix::parse_matrix;
use hensel_lab::poly::{DensePoly, MultiPoly, QPoly, Series, parse_exact};
use rug::{Integer, Rational};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::time::Instant;

const P: u64 = 2_147_483_647;

struct Opts {
    data: PathBuf,
    samples: usize,
    min_sample: f64,
    out_dir: PathBuf,
    only: Option<Vec<String>>,
}

fn parse_args() -> Opts {
    let mut o = Opts {
        data: PathBuf::from("data/bench"),
        samples: 7,
        min_sample: 0.05,
        out_dir: PathBuf::from("target/bench-instances"),
        only: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || {
            args.next().unwrap_or_else(|| {
                eprintln!("{a} needs a value");
                std::process::exit(2)
            })
        };
        match a.as_str() {
            "--data" => o.data = val().into(),
            "--samples" => o.samples = val().parse().expect("--samples N"),
            "--min-sample-ms" => {
                o.min_sample = val().parse::<f64>().expect("--min-sample-ms MS") / 1000.0
            }
            "--out-dir" => o.out_dir = val().into(),
            "--only" => o.only = Some(val().split(',').map(str::to_string).collect()),
            _ => {
                eprintln!("unknown argument {a}");
                std::process::exit(2)
            }
        }
    }
    o
}

/// Per-call times of `samples` samples (each at least `min_sample` seconds) and the last
/// result.
fn time<T>(o: &Opts, mut f: impl FnMut() -> T) -> (Vec<f64>, usize, T) {
    let t = Instant::now();
    let mut out = f();
    let first = t.elapsed().as_secs_f64();
    let inner = if first >= o.min_sample {
        1
    } else {
        ((o.min_sample / first.max(1e-7)).ceil() as usize).clamp(1, 1_000_000)
    };
    let mut times = Vec::with_capacity(o.samples);
    for _ in 0..o.samples {
        let t = Instant::now();
        for _ in 0..inner {
            out = std::hint::black_box(f());
        }
        times.push(t.elapsed().as_secs_f64() / inner as f64);
    }
    (times, inner, out)
}

fn q_mod(q: &Rational) -> u64 {
    let p = Integer::from(P);
    let n = Integer::from(q.numer().modulo_ref(&p));
    let d = Integer::from(q.denom().modulo_ref(&p));
    let di = d.invert(&p).expect("denominator invertible mod p");
    (n * di).modulo(&p).to_u64().expect("fits")
}

fn point(name: &str) -> u64 {
    match name {
        "x" => 1234567,
        "y" => 7654321,
        "z" => 1928374,
        "a" => 1111111,
        "b" => 2222223,
        "c" => 3333337,
        _ => panic!("no evaluation point for variable {name}"),
    }
}

fn pow_mod(mut b: u64, mut e: u64) -> u64 {
    let mut r = 1u64;
    b %= P;
    while e > 0 {
        if e & 1 == 1 {
            r = r * b % P;
        }
        b = b * b % P;
        e >>= 1;
    }
    r
}

/// The multivariate polynomial at the checksum point, modulo p (`extra` multiplies in).
fn eval_multi(p: &MultiPoly<RationalField>) -> u64 {
    let vals: Vec<u64> = p.vars().names().iter().map(|v| point(v)).collect();
    let mut acc = 0u64;
    for (e, c) in p.terms() {
        let mut t = q_mod(c);
        for (k, &ek) in e.iter().enumerate() {
            t = t * pow_mod(vals[k], ek as u64) % P;
        }
        acc = (acc + t) % P;
    }
    acc
}

fn eval_dense(p: &DensePoly<RationalField>, x: u64) -> u64 {
    let mut acc = 0u64;
    for c in p.coeffs().iter().rev() {
        acc = (acc * x + q_mod(c)) % P;
    }
    acc
}

fn read(o: &Opts, file: &str) -> String {
    let path = o.data.join(file);
    std::fs::read_to_string(&path).unwrap_or_else(|e| {
        eprintln!("{}: {e}", path.display());
        std::process::exit(2)
    })
}

fn dense_x(p: &MultiPoly<RationalField>) -> DensePoly<RationalField> {
    let i = p.vars().index_of("x").expect("a polynomial in x");
    let n = p.degree_in(i).map_or(0, |d| d as usize + 1);
    let mut c = vec![Rational::new(); n];
    for (e, v) in p.terms() {
        c[e[i] as usize] = v.clone();
    }
    DensePoly::new(RationalField, c)
}

fn emit(instance: &str, method: &str, times: &[f64], inner: usize, result: Value) {
    let line = json!({
        "instance": instance,
        "engine": "hensel-lab",
        "method": method,
        "times": times,
        "inner": inner,
        "result": result,
    });
    println!("{line}");
}

fn want(o: &Opts, name: &str) -> bool {
    o.only
        .as_ref()
        .is_none_or(|l| l.iter().any(|s| name.starts_with(s.as_str())))
}

fn t1(o: &Opts) {
    for name in [
        "mul_z_n100",
        "mul_z_n1000",
        "mul_z_n10000",
        "mul_q_n100",
        "mul_q_n1000",
    ] {
        if !want(o, name) {
            continue;
        }
        let a = dense_x(&parse_exact(&read(o, &format!("t1/{name}_A.txt"))).unwrap());
        let b = dense_x(&parse_exact(&read(o, &format!("t1/{name}_B.txt"))).unwrap());
        let (times, inner, prod) = time(o, || a.mul(&b));
        let text: Vec<String> = prod.coeffs().iter().map(|c| c.to_string()).collect();
        std::fs::create_dir_all(&o.out_dir).unwrap();
        let path = o.out_dir.join(format!("{name}.coeffs"));
        std::fs::write(&path, text.join(",")).unwrap();
        emit(
            name,
            "DensePoly::mul",
            &times,
            inner,
            json!({"degree": prod.degree(), "eval_mod": eval_dense(&prod, point("x")),
                   "coeffs_file": path.canonicalize().unwrap()}),
        );
        // Q[x] over one common denominator, as FLINT's fmpq_poly (converted outside the timing,
        // as python-flint's fmpq_poly is built before its product is timed)
        let (qa, qb) = (QPoly::from_dense(&a), QPoly::from_dense(&b));
        let (times, inner, qprod) = time(o, || qa.mul(&qb));
        let prod = qprod.to_dense();
        let text: Vec<String> = prod.coeffs().iter().map(|c| c.to_string()).collect();
        let path = o.out_dir.join(format!("{name}.qpoly.coeffs"));
        std::fs::write(&path, text.join(",")).unwrap();
        emit(
            name,
            "QPoly::mul (one common denominator)",
            &times,
            inner,
            json!({"degree": prod.degree(), "eval_mod": eval_dense(&prod, point("x")),
                   "coeffs_file": path.canonicalize().unwrap()}),
        );
    }
}

fn sqf_json(f: &[(DensePoly<RationalField>, usize)]) -> Value {
    Value::Array(
        f.iter()
            .map(|(g, m)| {
                json!({"mult": m, "degree": g.degree(),
                       "eval_monic_mod": eval_dense(&g.monic().unwrap(), point("x"))})
            })
            .collect(),
    )
}

fn t2(o: &Opts) {
    for name in ["sqf_zeng50", "sqf_rand200", "sqf_rand1000"] {
        if !want(o, name) {
            continue;
        }
        let p = dense_x(&parse_exact(&read(o, &format!("t2/{name}.txt"))).unwrap());
        let (times, inner, f) = time(o, || squarefree_q(&p).unwrap());
        emit(
            name,
            "squarefree_q (Yun on the GCD dispatcher)",
            &times,
            inner,
            json!({"sqf": sqf_json(&f)}),
        );
        let (times, inner, f) = time(o, || squarefree_yun_modular(&p).unwrap());
        emit(
            name,
            "squarefree_yun_modular",
            &times,
            inner,
            json!({"sqf": sqf_json(&f)}),
        );
        if name != "sqf_zeng50" {
            continue; // the PRS GCD takes seconds to minutes on the random products
        }
        let (times, inner, f) = time(o, || squarefree_yun(&p).unwrap());
        emit(
            name,
            "squarefree_yun (PRS gcd)",
            &times,
            inner,
            json!({"sqf": sqf_json(&f)}),
        );
    }
}

fn t3(o: &Opts) {
    for name in [
        "roots_zeng50_exact",
        "roots_wilkinson20",
        "roots_wilkinson100",
        "roots_cluster_sqrt2",
        "roots_nearcluster",
        "roots_wilkinson200",
        "roots_wilkinson400",
        "roots_chebyshev200",
        "roots_mignotte50",
    ] {
        if !want(o, name) {
            continue;
        }
        let p = dense_x(&parse_exact(&read(o, &format!("t3/{name}.txt"))).unwrap());
        let (times, inner, set) = time(o, || roots_exact(&p, 30).unwrap());
        let roots: Vec<Value> = set
            .roots
            .iter()
            .map(|r| {
                json!({"re": r.re.to_string_radix(10, Some(60)),
                       "im": r.im.to_string_radix(10, Some(60)),
                       "mult": r.multiplicity, "claimed_digits": r.certified_digits.min(1e9),
                       "cluster": r.kind == hensel_lab::algorithms::roots::RootKind::Cluster})
            })
            .collect();
        emit(
            name,
            "roots_exact(30 digits)",
            &times,
            inner,
            json!({"roots": roots}),
        );
    }
    let name = "roots_zeng50_f64";
    if want(o, name) {
        let p = dense_x(&parse_exact(&read(o, &format!("t3/{name}.txt"))).unwrap());
        let pf = p.change_field(&F64Field).unwrap();
        let opts = SqfOptions::new(1e-10).with_scale(false);
        let (times, inner, s) = time(o, || approx_squarefree(&pf, &opts).unwrap());
        // the most multiple structure the ladder finds, its refined multiple roots and the
        // simple roots of its cofactor (none for Zeng's polynomial)
        let best = s.structures.first();
        let roots: Vec<Value> = best
            .map(|st| {
                st.refined_centres
                    .iter()
                    .zip(&st.multiplicities)
                    .map(|(c, m)| json!({"re": format!("{:e}", c.re), "im": format!("{:e}", c.im), "mult": m}))
                    .collect()
            })
            .unwrap_or_default();
        emit(
            name,
            "approx_squarefree(f64, tol 1e-10)",
            &times,
            inner,
            json!({"roots": roots,
                   "structure": best.map(|st| st.structure.clone()).unwrap_or_default(),
                   "backward_error": best.map(|st| st.backward_error.to_f64())}),
        );
    }
}

fn t4(o: &Opts) {
    for name in ["charpoly_sparse9", "charpoly_dense9", "charpoly_dense16"] {
        if !want(o, name) {
            continue;
        }
        let m = parse_matrix(&read(o, &format!("t4/{name}.mat")), Some("x")).unwrap();
        let check = |p: &DensePoly<hensel_lab::poly::MultiPolyRing<RationalField>>| {
            let x = point("x");
            let mut acc = 0u64;
            for c in p.coeffs().iter().rev() {
                acc = (acc * x + eval_multi(c)) % P;
            }
            let terms: usize = p.coeffs().iter().map(|c| c.len()).sum();
            json!({"eval_mod": acc, "terms": terms})
        };
        let (times, inner, cp) = time(o, || charpoly_q(&m).unwrap());
        emit(name, "charpoly_q (dispatcher)", &times, inner, check(&cp));
        // the expansion into minors alone (dense16: 16·2^15 extensions of large minors, not timed)
        if name != "charpoly_dense16" {
            let (times, inner, cp) = time(o, || charpoly_minors_q(&m, u64::MAX).unwrap().unwrap());
            emit(name, "charpoly_minors_q", &times, inner, check(&cp));
        }
        let (times, inner, cp) = time(o, || charpoly_modular(&m).unwrap());
        emit(name, "charpoly_modular", &times, inner, check(&cp));
        let (times, inner, cp) = time(o, || charpoly_berkowitz(&m).unwrap());
        emit(name, "charpoly_berkowitz", &times, inner, check(&cp));
    }
}

fn t5(o: &Opts) {
    for (name, d) in [("series_d10", 10), ("series_d20", 20), ("series_d40", 40)] {
        if !want(o, name) {
            continue;
        }
        let a = parse_exact(&read(o, &format!("t5/{name}_A.txt"))).unwrap();
        let b = parse_exact(&read(o, &format!("t5/{name}_B.txt"))).unwrap();
        let (sa, sb) = (Series::new(a, d), Series::new(b, d));
        let (times, inner, prod) = time(o, || sa.mul(&sb));
        let p = prod.to_poly();
        emit(
            name,
            "Series::mul (mul_truncated)",
            &times,
            inner,
            json!({"eval_mod": eval_multi(&p), "nterms": p.len()}),
        );
    }
}

/// The check value of a factor: `(mult, total degree, f(P) / lc_x(f)(P) mod p)`.
fn factor_key(g: &MultiPoly<RationalField>, m: usize) -> Value {
    let i = g.vars().index_of("x").expect("a factor in x");
    let lc = g.to_univariate(i).leading();
    let v = eval_multi(g) * pow_mod(eval_multi(&lc), P - 2) % P;
    json!([m, g.total_degree(), v])
}

fn t6(o: &Opts) {
    for name in [
        "factor_rand50",
        "factor_rand100",
        "factor_rand200",
        "factor_sd5",
        "factor_biv",
    ] {
        if !want(o, name) {
            continue;
        }
        let p = parse_exact(&read(o, &format!("t6/{name}.txt"))).unwrap();
        if p.vars().len() == 1 {
            let d = dense_x(&p);
            let (times, inner, f) = time(o, || factor_univariate_q(&d).unwrap());
            let keys: Vec<Value> = f
                .factors
                .iter()
                .map(|(g, m)| json!([m, g.degree(), eval_dense(&g.monic().unwrap(), point("x"))]))
                .collect();
            emit(
                name,
                "factor_univariate_q",
                &times,
                inner,
                json!({"factors": keys}),
            );
        } else {
            let (times, inner, f) = time(o, || factor_q(&p).unwrap());
            let keys: Vec<Value> = f.factors.iter().map(|(g, m)| factor_key(g, *m)).collect();
            emit(name, "factor_q", &times, inner, json!({"factors": keys}));
        }
    }
}

/// The max-norm of `exact − lifted` over the factors, the exact factors rounded to `field`.
fn lift_error<F: NumericField + ConvertExact>(
    exact: &[MultiPoly<RationalField>],
    lifted: &HenselLift<F>,
) -> f64 {
    let field = lifted.factors[0].ring().clone();
    exact
        .iter()
        .zip(&lifted.factors)
        .map(|(e, g)| e.change_field(&field).unwrap().sub(g).norm_max().to_f64())
        .fold(0.0, f64::max)
}

/// Every lifted coefficient rounds to the exact (integer) one: `exact` rounded to `field`.
fn rounds_to_exact<F: NumericField + ConvertExact>(
    exact: &[MultiPoly<RationalField>],
    lifted: &HenselLift<F>,
) -> bool {
    lift_error(exact, lifted) < 0.5
}

/// T7: the multivariate Hensel lift of F = G·H(·K), each factor monic in x, from the
/// irreducible factors of F(x, 0, 0) to order k = the total degree of F in the parameters, over
/// Q (timed with and without the univariate factorisation of the image), over Z/p for the
/// largest word prime (checked against the lift over Q reduced modulo p), MPFR-256 and f64 (the
/// max coefficient error of the lifted factors against the exact ones).
fn t7(o: &Opts) {
    for name in [
        "lift_biv_dense10",
        "lift_biv_dense30",
        "lift_biv_sparse40",
        "lift_tri_dense12",
        "lift_tri_dense20",
        "lift_tri_sparse30",
        "lift_tri3_dense18",
    ] {
        if !want(o, name) {
            continue;
        }
        let f = parse_exact(&read(o, &format!("t7/{name}.txt"))).unwrap();
        let all = ["y", "z"];
        let params: Vec<&str> = all
            .iter()
            .copied()
            .filter(|v| f.vars().index_of(v).is_some())
            .collect();
        let xi = f.vars().index_of("x").expect("F in x");
        let k = f
            .terms()
            .map(|(e, _)| {
                e.iter()
                    .enumerate()
                    .filter(|&(i, _)| i != xi)
                    .map(|(_, &d)| d)
                    .sum::<u32>()
            })
            .max()
            .unwrap_or(0);
        let image = f.to_univariate(xi).at_params_zero();
        let images = |img: &DensePoly<RationalField>| -> Vec<DensePoly<RationalField>> {
            let fac = factor_univariate_q(img).unwrap();
            fac.factors
                .iter()
                .map(|(g, m)| {
                    assert_eq!(*m, 1, "a repeated factor of F(x, 0)");
                    g.monic().unwrap()
                })
                .collect()
        };
        let g0 = images(&image);
        let lift_q = |g0: &[DensePoly<RationalField>]| {
            hensel_lift(&f, "x", &params, g0, k, &ZeroTest::EXACT).unwrap()
        };
        // the whole construction from F: the image, its factors, the lift
        let (times, inner, lift) = time(o, || {
            let img = f.to_univariate(xi).at_params_zero();
            lift_q(&images(&img))
        });
        let mut prod = MultiPoly::constant(RationalField, lift.vars.clone(), Rational::from(1));
        for g in &lift.factors {
            prod = prod.mul(g);
        }
        let product_exact = f.with_vars(&lift.vars).unwrap().sub(&prod).is_zero();
        let keys: Vec<Value> = lift.factors.iter().map(|g| factor_key(g, 1)).collect();
        let terms: Vec<usize> = lift.factors.iter().map(|g| g.len()).collect();
        let info = json!({"factors": keys, "product_exact": product_exact, "order": k,
                          "factor_terms": terms, "f_terms": f.len()});
        emit(
            name,
            "factor_univariate_q(F(x,0)) + hensel_lift (Q)",
            &times,
            inner,
            info.clone(),
        );
        let (times, inner, lift2) = time(o, || lift_q(&g0));
        let same = lift2
            .factors
            .iter()
            .zip(&lift.factors)
            .all(|(a, b)| a.sub(b).is_zero());
        let mut info2 = info.clone();
        info2["product_exact"] = json!(product_exact && same);
        emit(name, "hensel_lift (Q, images given)", &times, inner, info2);
        let exact = &lift.factors;
        // the same lift over Z/p, p the largest word prime (the first the lift over Q uses)
        let zp = word_primes().next().expect("a word prime");
        let to_zp = |c: &Rational| zp.from_rational(c).expect("integer coefficients");
        let fp = f.map(&zp, to_zp);
        let gp: Vec<_> = g0.iter().map(|g| g.map(&zp, to_zp)).collect();
        let (times, inner, lp) = time(o, || hensel_lift_zp(&fp, "x", &params, &gp, k).unwrap());
        let matches_q = lp.iter().zip(exact).all(|(a, b)| {
            a.sub(&b.with_vars(a.vars()).unwrap().map(&zp, to_zp))
                .is_zero()
        });
        let mut info_zp = info.clone();
        info_zp["modulus"] = json!(zp.modulus());
        info_zp["matches_q"] = json!(matches_q);
        emit(
            name,
            "hensel_lift_zp (Z/p, images given)",
            &times,
            inner,
            info_zp,
        );
        let numeric = |method: &str,
                       times: Vec<f64>,
                       inner: usize,
                       err: f64,
                       rounds: bool,
                       terms: Vec<usize>| {
            let mut i = info.clone();
            i["max_error"] = json!(err);
            i["rounds_to_exact"] = json!(rounds);
            // the floating-point lift keeps its rounding noise as terms (no trimming)
            i["lifted_terms"] = json!(terms);
            emit(name, method, &times, inner, i);
        };
        let m = MpfrField::new(256);
        let fm = f.change_field(&m).unwrap();
        let gm: Vec<_> = g0.iter().map(|g| g.change_field(&m).unwrap()).collect();
        let test = ZeroTest::rounding(&m, 64.0);
        let (times, inner, lm) = time(o, || hensel_lift(&fm, "x", &params, &gm, k, &test).unwrap());
        numeric(
            "hensel_lift (MPFR-256, images given)",
            times,
            inner,
            lift_error(exact, &lm),
            rounds_to_exact(exact, &lm),
            lm.factors.iter().map(|g| g.len()).collect(),
        );
        let ff = f.change_field(&F64Field).unwrap();
        let gf: Vec<_> = g0
            .iter()
            .map(|g| g.change_field(&F64Field).unwrap())
            .collect();
        let test = ZeroTest::rounding(&F64Field, 64.0);
        let (times, inner, lf) = time(o, || hensel_lift(&ff, "x", &params, &gf, k, &test).unwrap());
        numeric(
            "hensel_lift (f64, images given)",
            times,
            inner,
            lift_error(exact, &lf),
            rounds_to_exact(exact, &lf),
            lf.factors.iter().map(|g| g.len()).collect(),
        );
    }
}

/// The T8 instances the recursive PRS is timed on: on the others one call takes minutes
/// (`gcd_biv_dense30`: 315 s, measured once on 2026-12-25).
const PRS_INSTANCES: [&str; 1] = ["gcd_biv_dense10"];

/// T8: the multivariate GCD of A = G·H1 and B = G·H2 over Z, by the dispatcher (Brown's dense
/// modular algorithm on these inputs), the modular algorithm itself and, on
/// [`PRS_INSTANCES`], the recursive PRS.
fn t8(o: &Opts) {
    for name in [
        "gcd_biv_dense10",
        "gcd_biv_dense30",
        "gcd_tri_dense12",
        "gcd_tri_dense20",
        "gcd_tri_sparse30",
        "gcd_quad_sparse20",
    ] {
        if !want(o, name) {
            continue;
        }
        let a = parse_exact(&read(o, &format!("t8/{name}_A.txt"))).unwrap();
        let b = parse_exact(&read(o, &format!("t8/{name}_B.txt"))).unwrap();
        let info = |g: &MultiPoly<RationalField>| {
            let key = factor_key(g, 1);
            json!({"gcd": [key[1], key[2]], "terms": g.len()})
        };
        let (times, inner, g) = time(o, || gcd_multi_q(&a, &b).unwrap());
        emit(name, "gcd_multi_q (dispatcher)", &times, inner, info(&g));
        let (times, inner, g) = time(o, || gcd_multi_modular(&a, &b).unwrap());
        emit(
            name,
            "gcd_multi_modular (Brown, dense)",
            &times,
            inner,
            info(&g),
        );
        if PRS_INSTANCES.contains(&name) {
            let (times, inner, g) = time(o, || gcd_multi_prs(&a, &b).unwrap());
            emit(
                name,
                "gcd_multi_prs (recursive PRS)",
                &times,
                inner,
                info(&g),
            );
        }
    }
}

fn main() {
    let o = parse_args();
    if !Path::new(&o.data).join("expected.json").exists() {
        eprintln!("{}: no expected.json (use --data)", o.data.display());
        std::process::exit(2);
    }
    t1(&o);
    t2(&o);
    t3(&o);
    t4(&o);
    t5(&o);
    t6(&o);
    t7(&o);
    t8(&o);
}
