//! The shared benchmark instances of data/bench (the rows of docs/benchmarks.md), one
//! criterion benchmark per (task, algorithm, field, size), plus the 2-core rayon speedup of
//! the parallel paths (same call in a 1-thread pool and in the default pool).

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use hensel_lab::algorithms::gcd::squarefree_yun_modular;
use hensel_lab::algorithms::roots::roots_exact;
use hensel_lab::domain::RationalField;
use hensel_lab::matrix::charpoly::charpoly_modular;
use hensel_lab::matrix::parse_matrix;
use hensel_lab::poly::{DensePoly, MultiPoly, Series, parse_exact};
use rug::Rational;
use std::time::Duration;

fn read(rel: &str) -> String {
    std::fs::read_to_string(format!("{}/data/bench/{rel}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn dense_x(p: &MultiPoly<RationalField>) -> DensePoly<RationalField> {
    let n = p.degree_in(0).map_or(0, |d| d as usize + 1);
    let mut c = vec![Rational::new(); n];
    for (e, v) in p.terms() {
        c[e[0] as usize] = v.clone();
    }
    DensePoly::new(RationalField, c)
}

fn poly(rel: &str) -> DensePoly<RationalField> {
    dense_x(&parse_exact(&read(rel)).unwrap())
}

fn t1(c: &mut Criterion) {
    let mut g = c.benchmark_group("t1_mul");
    g.sample_size(10).warm_up_time(Duration::from_millis(500));
    for (name, label) in [
        ("mul_z_n100", "kronecker_z_deg100"),
        ("mul_z_n1000", "kronecker_z_deg1000"),
        ("mul_z_n10000", "kronecker_z_deg10000"),
        ("mul_q_n100", "kronecker_common_den_q_deg100"),
        ("mul_q_n1000", "kronecker_common_den_q_deg1000"),
    ] {
        let a = poly(&format!("t1/{name}_A.txt"));
        let b = poly(&format!("t1/{name}_B.txt"));
        g.bench_function(label, |bn| bn.iter(|| black_box(a.mul(&b))));
        if name.ends_with("n100") {
            g.bench_function(label.replace("kronecker", "schoolbook"), |bn| {
                bn.iter(|| black_box(a.mul_schoolbook(&b)))
            });
        }
    }
    g.finish();
}

fn t2(c: &mut Criterion) {
    let mut g = c.benchmark_group("t2_sqf");
    g.sample_size(10).warm_up_time(Duration::from_millis(500));
    for name in ["sqf_zeng50", "sqf_rand200", "sqf_rand1000"] {
        let p = poly(&format!("t2/{name}.txt"));
        g.bench_function(format!("yun_modular_q_{}", &name[4..]), |bn| {
            bn.iter(|| black_box(squarefree_yun_modular(&p).unwrap()))
        });
    }
    g.finish();
}

fn t3(c: &mut Criterion) {
    let mut g = c.benchmark_group("t3_roots_30digits");
    g.sample_size(10).warm_up_time(Duration::from_millis(500));
    for name in [
        "roots_zeng50_exact",
        "roots_wilkinson20",
        "roots_cluster_sqrt2",
        "roots_nearcluster",
    ] {
        let p = poly(&format!("t3/{name}.txt"));
        g.bench_function(format!("exact_{}", &name[6..]), |bn| {
            bn.iter(|| black_box(roots_exact(&p, 30).unwrap()))
        });
    }
    g.finish();
}

fn t4(c: &mut Criterion) {
    let mut g = c.benchmark_group("t4_charpoly_q_abc");
    g.sample_size(10).warm_up_time(Duration::from_millis(500));
    for name in ["charpoly_sparse9", "charpoly_dense9", "charpoly_dense16"] {
        let m = parse_matrix(&read(&format!("t4/{name}.mat")), Some("x")).unwrap();
        g.bench_function(format!("modular_{}", &name[9..]), |bn| {
            bn.iter(|| black_box(charpoly_modular(&m).unwrap()))
        });
    }
    g.finish();
}

fn t5(c: &mut Criterion) {
    let mut g = c.benchmark_group("t5_mul_truncated_z_xyz");
    g.sample_size(10).warm_up_time(Duration::from_millis(500));
    for d in [10u32, 20, 40] {
        let a = Series::new(
            parse_exact(&read(&format!("t5/series_d{d}_A.txt"))).unwrap(),
            d,
        );
        let b = Series::new(
            parse_exact(&read(&format!("t5/series_d{d}_B.txt"))).unwrap(),
            d,
        );
        g.bench_function(format!("packed_i128_d{d}"), |bn| {
            bn.iter(|| black_box(a.mul(&b)))
        });
    }
    g.finish();
}

/// The parallel paths (rayon): the Kronecker unpacking and canonicalisation over Q, and the
/// evaluation points of the modular characteristic polynomial.
fn rayon_speedup(c: &mut Criterion) {
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut g = c.benchmark_group("rayon_speedup");
    g.sample_size(10).warm_up_time(Duration::from_millis(500));
    let a = poly("t1/mul_q_n1000_A.txt");
    let b = poly("t1/mul_q_n1000_B.txt");
    g.bench_function("kronecker_q_deg1000_1thread", |bn| {
        bn.iter(|| one.install(|| black_box(a.mul(&b))))
    });
    g.bench_function("kronecker_q_deg1000_all_threads", |bn| {
        bn.iter(|| black_box(a.mul(&b)))
    });
    let m = parse_matrix(&read("t4/charpoly_dense16.mat"), Some("x")).unwrap();
    g.bench_function("charpoly_modular_dense16_1thread", |bn| {
        bn.iter(|| one.install(|| black_box(charpoly_modular(&m).unwrap())))
    });
    g.bench_function("charpoly_modular_dense16_all_threads", |bn| {
        bn.iter(|| black_box(charpoly_modular(&m).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, t1, t2, t3, t4, t5, rayon_speedup);
criterion_main!(benches);
