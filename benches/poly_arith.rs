//! Polynomial arithmetic over several fields (fixed seeds; names say algorithm, field, size).

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use hensel_lab::domain::{F64Field, MpfrField, RationalField};
use hensel_lab::poly::{DensePoly, Series, parse_exact};
use rug::Rational;

/// A deterministic pseudo-random sequence (64-bit LCG), so every run measures the same input.
fn lcg(seed: u64) -> impl FnMut() -> i64 {
    let mut s = seed;
    move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 33) as i64 % 2001) - 1000
    }
}

fn dense_q(n: usize, seed: u64) -> DensePoly<RationalField> {
    let mut r = lcg(seed);
    DensePoly::new(
        RationalField,
        (0..n)
            .map(|_| Rational::from((r(), 1 + r().unsigned_abs() as u32)))
            .collect(),
    )
}

fn bench_dense(c: &mut Criterion) {
    let a = dense_q(100, 1);
    let b = dense_q(100, 2);
    c.bench_function("mul_schoolbook_q_deg100", |bench| {
        bench.iter(|| black_box(a.mul(&b)))
    });
    let (fa, fb) = (
        a.change_field(&F64Field).unwrap(),
        b.change_field(&F64Field).unwrap(),
    );
    c.bench_function("mul_schoolbook_f64_deg100", |bench| {
        bench.iter(|| black_box(fa.mul(&fb)))
    });
    let m = MpfrField::new(256);
    let (ma, mb) = (a.change_field(&m).unwrap(), b.change_field(&m).unwrap());
    c.bench_function("mul_schoolbook_mpfr256_deg100", |bench| {
        bench.iter(|| black_box(ma.mul(&mb)))
    });
}

fn bench_series(c: &mut Criterion) {
    let p = parse_exact("1 + 3*u - 2*v + 5*w + u*v - 7*v*w + 1/3*u^2").unwrap();
    let s = Series::new(p, 10);
    let s2 = s.mul(&s);
    c.bench_function("series_mul_trivariate_q_deg10", |bench| {
        bench.iter(|| black_box(s2.mul(&s2)))
    });
    c.bench_function("series_inv_trivariate_q_deg10", |bench| {
        bench.iter(|| black_box(s.inv().unwrap()))
    });
}

criterion_group!(benches, bench_dense, bench_series);
criterion_main!(benches);
