//! The paper's cluster factor (Example 1) lifted to order k = 10, 20, 40 in f64, MPFR-256 and
//! Q (Q only to k = 10: the exactly converted 256-bit coefficients have 2^256-size
//! denominators and exact lifting cost explodes with k): time against k.

use criterion::{BenchmarkId, Criterion, black_box, criterion_group, criterion_main};
use hensel_lab::algorithms::hensel::hensel_lift;
use hensel_lab::domain::{F64Field, MpfrField, RationalField, ZeroTest};
use hensel_lab::study::example1::{PARAMS, cbar, cluster_split_inputs, printed_centre};

fn bench_hensel(c: &mut Criterion) {
    let base = cbar(256, &printed_centre(), 1e-10).unwrap();
    let mut g = c.benchmark_group("hensel_cluster_factor_example1");
    g.sample_size(10);
    let (f64p, f64g) = cluster_split_inputs(&F64Field, &base).unwrap();
    let (mp, mg) = cluster_split_inputs(&MpfrField::new(256), &base).unwrap();
    let (qp, qg) = cluster_split_inputs(&RationalField, &base).unwrap();
    for k in [10u32, 20, 40] {
        g.bench_with_input(BenchmarkId::new("f64", k), &k, |b, &k| {
            b.iter(|| {
                black_box(
                    hensel_lift(
                        &f64p,
                        "X",
                        &PARAMS,
                        &f64g,
                        k,
                        &ZeroTest::rounding(&F64Field, 64.0),
                    )
                    .unwrap(),
                )
            })
        });
        g.bench_with_input(BenchmarkId::new("mpfr256", k), &k, |b, &k| {
            b.iter(|| {
                black_box(
                    hensel_lift(
                        &mp,
                        "X",
                        &PARAMS,
                        &mg,
                        k,
                        &ZeroTest::rounding(&MpfrField::new(256), 64.0),
                    )
                    .unwrap(),
                )
            })
        });
        if k <= 10 {
            g.bench_with_input(BenchmarkId::new("q", k), &k, |b, &k| {
                b.iter(|| {
                    black_box(hensel_lift(&qp, "X", &PARAMS, &qg, k, &ZeroTest::EXACT).unwrap())
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench_hensel);
criterion_main!(benches);
