//! Certified univariate roots (fixed inputs; names say driver, input, target digits).
//!
//! * Wilkinson's polynomials `∏_{k=1}^{n} (x − k)`, n = 20 and 100, to 30 and 100 digits from
//!   exact input (precision escalation included).
//! * Clusters: three roots `1, 1 ± 10^-20` resolved to 30 digits, and the same reported as a
//!   cluster at a pinned 64 bits; exact multiple roots through the square-free decomposition.
//! * f64: a degree-20 polynomial with integer roots in double precision.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use hensel_lab::algorithms::roots::{RootOptions, roots_exact, roots_exact_with, roots_f64};
use hensel_lab::domain::{F64Field, RationalField};
use hensel_lab::poly::DensePoly;
use rug::{Integer, Rational};
use std::time::Duration;

fn from_roots(roots: &[Rational]) -> DensePoly<RationalField> {
    roots.iter().fold(
        DensePoly::constant(RationalField, Rational::from(1)),
        |p, r| {
            p.mul(&DensePoly::new(
                RationalField,
                vec![Rational::from(-r), Rational::from(1)],
            ))
        },
    )
}

fn wilkinson(n: i64) -> DensePoly<RationalField> {
    from_roots(&(1..=n).map(Rational::from).collect::<Vec<_>>())
}

fn bench_wilkinson(c: &mut Criterion) {
    let w20 = wilkinson(20);
    let w100 = wilkinson(100);
    for digits in [30, 100] {
        c.bench_function(&format!("roots_exact_wilkinson20_{digits}digits"), |b| {
            b.iter(|| black_box(roots_exact(&w20, digits).unwrap()))
        });
    }
    let mut slow = c.benchmark_group("roots_exact_wilkinson100");
    slow.sample_size(10)
        .measurement_time(Duration::from_secs(20))
        .warm_up_time(Duration::from_secs(1));
    for digits in [30, 100] {
        slow.bench_function(format!("{digits}digits"), |b| {
            b.iter(|| black_box(roots_exact(&w100, digits).unwrap()))
        });
    }
    slow.finish();
}

fn bench_clusters(c: &mut Criterion) {
    let one = Rational::from(1);
    let eps = Rational::from((1, Integer::from(Integer::u_pow_u(10, 20))));
    let cluster = from_roots(&[
        one.clone(),
        Rational::from(&one + &eps),
        Rational::from(&one - &eps),
    ]);
    c.bench_function("roots_exact_cluster3_1e-20_30digits", |b| {
        b.iter(|| black_box(roots_exact(&cluster, 30).unwrap()))
    });
    let pinned = RootOptions::new(30).precision(64, 64);
    c.bench_function("roots_exact_cluster3_1e-20_pinned64", |b| {
        b.iter(|| black_box(roots_exact_with(&cluster, &pinned).unwrap()))
    });
    // (x − 1)^5 (x + 2)^3 (x^2 − 2)^2 (x^2 + x + 1): Yun, then numerical factors
    let q = |c: &[i64]| {
        DensePoly::new(
            RationalField,
            c.iter().map(|&k| Rational::from(k)).collect(),
        )
    };
    let multiple = q(&[-1, 1])
        .pow(5)
        .mul(&q(&[2, 1]).pow(3))
        .mul(&q(&[-2, 0, 1]).pow(2))
        .mul(&q(&[1, 1, 1]));
    c.bench_function("roots_exact_multiple_deg16_50digits", |b| {
        b.iter(|| black_box(roots_exact(&multiple, 50).unwrap()))
    });
}

fn bench_f64(c: &mut Criterion) {
    // integer roots −10..=9: coefficients rounded to f64
    let p = from_roots(&(-10..10).map(Rational::from).collect::<Vec<_>>());
    let pf = DensePoly::new(F64Field, p.coeffs().iter().map(|c| c.to_f64()).collect());
    c.bench_function("roots_f64_deg20", |b| {
        b.iter(|| black_box(roots_f64(&pf).unwrap()))
    });
}

criterion_group!(benches, bench_wilkinson, bench_clusters, bench_f64);
criterion_main!(benches);
