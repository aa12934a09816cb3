//! Characteristic polynomial of a matrix file, timed: `cargo run --release --example
//! charpoly_file -- data/bench/t4/charpoly_dense9.mat`.

use hensel_lab::matrix::{charpoly::charpoly_berkowitz, parse_matrix};

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "data/bench/t4/charpoly_dense9.mat".into());
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{path}: {e}");
            std::process::exit(2);
        }
    };
    let m = match parse_matrix(&text, Some("x")) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{path}: {e}");
            std::process::exit(2);
        }
    };
    let t = std::time::Instant::now();
    let p = charpoly_berkowitz(&m).expect("square matrix");
    let elapsed = t.elapsed();
    let terms: usize = p.coeffs().iter().map(|c| c.len()).sum();
    println!("{path}: {terms} terms in {elapsed:?}");
}
