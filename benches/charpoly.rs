//! Characteristic polynomials: the aircraft matrix (symbolic in the three parameters) and the
//! shared benchmark matrices over Q[a, b, c] (data/bench/t4).

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use hensel_lab::matrix::charpoly::charpoly_berkowitz;
use hensel_lab::matrix::parse_matrix;
use hensel_lab::model::{Aircraft, ConstantSet, build_model, model_charpoly};

fn bench_aircraft(c: &mut Criterion) {
    let m = build_model(&Aircraft::paper(), ConstantSet::Paper, false).unwrap();
    c.bench_function("charpoly_berkowitz_aircraft_q_am_e_f", |b| {
        b.iter(|| black_box(charpoly_berkowitz(&m.a).unwrap()))
    });
    c.bench_function("charpoly_blocks_aircraft_q_am_e_f", |b| {
        b.iter(|| black_box(model_charpoly(&m).unwrap()))
    });
    let s = build_model(&Aircraft::paper(), ConstantSet::Paper, true).unwrap();
    c.bench_function("charpoly_blocks_aircraft_symbolic_constants", |b| {
        b.iter(|| black_box(model_charpoly(&s).unwrap()))
    });
}

fn bench_t4(c: &mut Criterion) {
    let mut g = c.benchmark_group("t4");
    g.sample_size(10);
    for name in ["charpoly_sparse9", "charpoly_dense9", "charpoly_dense16"] {
        let text = std::fs::read_to_string(format!(
            "{}/data/bench/t4/{name}.mat",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let m = parse_matrix(&text, Some("x")).unwrap();
        g.bench_function(format!("{name}_berkowitz_q_abc"), |b| {
            b.iter(|| black_box(charpoly_berkowitz(&m).unwrap()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench_aircraft, bench_t4);
criterion_main!(benches);
