//! The resource limits end to end: for each limit, an input just within it passes and one
//! beyond it is refused with exit 2 and a message naming the limit, its value and how to raise
//! it (the flag and the environment variable); the flags and `HENSEL_MAX_*` variables raise
//! and lower the limits, bad values are refused.

mod common;

use common::hensel;
use std::io::Write;

/// Runs the binary with `args` (and `env`), returns (exit code, stdout, stderr).
fn run(args: &[&str], env: &[(&str, &str)], stdin: Option<&str>) -> (i32, String, String) {
    let mut cmd = hensel();
    cmd.args(args);
    for (k, v) in env {
        cmd.env(k, v);
    }
    if let Some(s) = stdin {
        cmd.write_stdin(s);
    }
    let out = cmd.output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Asserts exit 2 and a message with the limit's value, its flag and its variable.
fn assert_refused(args: &[&str], env: &[(&str, &str)], stdin: Option<&str>, needles: &[&str]) {
    let (code, _, err) = run(args, env, stdin);
    assert_eq!(code, 2, "{args:?} {env:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?} {env:?}: '{n}' not in: {err}");
    }
}

fn assert_passes(args: &[&str], env: &[(&str, &str)], stdin: Option<&str>) -> String {
    let (code, out, err) = run(args, env, stdin);
    assert_eq!(code, 0, "{args:?} {env:?}: {err}");
    out
}

#[test]
fn input_size_is_capped_for_files_and_stdin() {
    // /dev/zero is endless: reading stops at the default cap (64 MiB) with an error
    assert_refused(
        &["expand", "--file", "/dev/zero"],
        &[],
        None,
        &[
            "/dev/zero",
            "input size limit (bytes) 67108864",
            "--max-input-bytes N",
            "HENSEL_MAX_INPUT_BYTES=N",
        ],
    );
    // "x + 1\n" is 6 bytes: a cap of 6 passes, 5 is refused, by flag or by variable
    let six = Some("x + 1\n");
    assert_eq!(
        assert_passes(&["expand", "-", "--max-input-bytes", "6"], &[], six).trim(),
        "x + 1"
    );
    assert_refused(
        &["expand", "-", "--max-input-bytes", "5"],
        &[],
        six,
        &["<stdin>", "input size limit (bytes) 5"],
    );
    assert_refused(
        &["expand", "-"],
        &[("HENSEL_MAX_INPUT_BYTES", "5")],
        six,
        &["input size limit (bytes) 5"],
    );
    // the flag wins over the variable
    assert_passes(
        &["expand", "-", "--max-input-bytes", "6"],
        &[("HENSEL_MAX_INPUT_BYTES", "5")],
        six,
    );
    // matrix files go through the same reader
    let mut f = tempfile("m.txt");
    f.1.write_all(b"1 1\nx\n").unwrap();
    assert_refused(
        &[
            "charpoly",
            "--matrix",
            f.0.to_str().unwrap(),
            "--max-input-bytes",
            "3",
        ],
        &[],
        None,
        &["input size limit (bytes) 3"],
    );
}

#[test]
fn degree_limit() {
    assert_eq!(
        assert_passes(&["expand", "x^4*x^12", "--max-degree", "16"], &[], None).trim(),
        "x^16"
    );
    assert_refused(
        &["expand", "x^4*x^13", "--max-degree", "16"],
        &[],
        None,
        &[
            "degree 17 in x",
            "degree limit is 16",
            "--max-degree N",
            "HENSEL_MAX_DEGREE=N",
        ],
    );
    // the wrapped exponents: (x^65536)^65536 = x^(2^32) is refused at the default
    assert_refused(
        &["expand", "(x^65536)^65536 - 1"],
        &[],
        None,
        &["degree 4294967296 in x", "degree limit is 16777216"],
    );
    assert_refused(
        &["gcd", "(x^65536)^65536", "x^2 + x"],
        &[],
        None,
        &["degree limit is 16777216"],
    );
    // it can be raised up to the 32-bit exponent range, not beyond
    assert_refused(
        &["expand", "x", "--max-degree", "4294967296"],
        &[],
        None,
        &["--max-degree 4294967296", "at most 4294967295"],
    );
}

#[test]
fn term_and_expansion_cost_limits() {
    // (a + b)^9 has C(10, 9) = 10 terms
    let out = assert_passes(&["expand", "(a + b)^9", "--max-terms", "10"], &[], None);
    assert_eq!(out.trim().split(" + ").count(), 10);
    assert_refused(
        &["expand", "(a + b)^9", "--max-terms", "9"],
        &[],
        None,
        &[
            "about 1.00e1 terms",
            "term limit is 9",
            "--max-terms N",
            "HENSEL_MAX_TERMS=N",
        ],
    );
    // (a+…+h)^20 has C(27, 20) = 888030 terms (within the term limit), but its last product
    // multiplies two powers of C(17, 7) = 19448 terms: 3.78e8 coefficient products, above
    // the default cost limit 2·10^8 (it took 27 s and 318 MB before)
    assert_refused(
        &["expand", "(a+b+c+d+e+f+g+h)^20"],
        &[],
        None,
        &["3.78e8", "cost limit", "--max-cost N", "HENSEL_MAX_COST=N"],
    );
}

#[test]
fn precision_limit() {
    for args in [
        vec!["expand", "x + 1/3", "--prec", "16777216"],
        vec!["expand", "x + 1/3", "--field", "mpfr:70000"],
        vec!["roots", "x^2 - 2", "--prec", "70000"],
        vec!["perturb", "--aircraft", "--prec", "70000"],
    ] {
        assert_refused(
            &args,
            &[],
            None,
            &[
                "precision limit (bits) 65536",
                "--max-prec N",
                "HENSEL_MAX_PREC=N",
            ],
        );
    }
    // at the limit it runs; the flag and the variable lower or raise it
    assert_passes(&["expand", "x", "--prec", "65536"], &[], None);
    assert_passes(
        &["expand", "x", "--prec", "70000", "--max-prec", "70000"],
        &[],
        None,
    );
    assert_refused(
        &["expand", "x", "--prec", "100"],
        &[("HENSEL_MAX_PREC", "99")],
        None,
        &["--prec is 100, above the precision limit (bits) 99"],
    );
    // roots' automatic increase is bounded by it: 100000 digits need 332193 bits
    assert_refused(
        &["roots", "x^2 - 2", "--digits", "100000"],
        &[],
        None,
        &["332193", "precision limit (bits) 65536"],
    );
}

#[test]
fn order_limit_for_every_command_with_an_order() {
    let hensel_args = [
        "hensel",
        "(X - 1 - u)*(X + 1 + u^2)",
        "--params",
        "u",
        "--factors",
        "X - 1; X + 1",
    ];
    let series_args = ["series", "X^2 - 1 - u", "--params", "u", "--root", "1"];
    let cases: Vec<Vec<&str>> = vec![
        hensel_args.to_vec(),
        series_args.to_vec(),
        vec!["perturb", "--aircraft"],
        vec![
            "study",
            "cancellation",
            "--stage",
            "hensel",
            "--expr",
            "(X - 1 - u)*(X^2 + X + 1 + u^2)",
            "--params",
            "u",
            "--centre",
            "1",
            "--multiplicity",
            "1",
            "--precisions",
            "f64,q",
        ],
    ];
    for base in cases {
        let mut args = base.clone();
        args.extend(["--order", "1000000"]);
        assert_refused(
            &args,
            &[],
            None,
            &[
                "1000000",
                "order limit 1000",
                "--max-order N",
                "HENSEL_MAX_ORDER=N",
            ],
        );
        let mut args = base.clone();
        args.extend(["--order", "3"]);
        assert_refused(
            &args,
            &[("HENSEL_MAX_ORDER", "2")],
            None,
            &["order limit 2"],
        );
    }
    // within the limit the lift runs: the factors of the closed form
    let mut args = hensel_args.to_vec();
    args.extend(["--order", "3", "--field", "q", "--max-order", "3"]);
    let out = assert_passes(&args, &[], None);
    assert!(
        out.contains("X - u - 1") && out.contains("u^2 + X + 1"),
        "{out}"
    );
}

#[test]
fn cost_limit_is_checked_before_the_lift_starts() {
    // three parameters, order 48: C(55, 7) = 202927725 > 2·10^8 coefficient products
    let f = "X^2 - 1 - a - b - c";
    let series = |k: &'static str| {
        vec![
            "series", f, "--params", "a,b,c", "--root", "1", "--order", k, "--field", "f64",
        ]
    };
    let start = std::time::Instant::now();
    assert_refused(
        &series("48"),
        &[],
        None,
        &[
            "order k = 48 in m = 3 parameters",
            "2.029e8",
            "cost limit (estimated coefficient products) 200000000",
            "--max-cost N",
            "HENSEL_MAX_COST=N",
        ],
    );
    assert!(start.elapsed().as_secs() < 10, "refused before any work");
    // a lower limit through the variable: order 4 in 3 parameters is C(11, 7) = 330
    assert_refused(
        &series("4"),
        &[("HENSEL_MAX_COST", "329")],
        None,
        &["3.300e2"],
    );
    assert_passes(&series("4"), &[("HENSEL_MAX_COST", "330")], None);
    // the aircraft's perturbation: 9 × 9, two free parameters (alpha_m0 fixed by default);
    // order 46 is 81 · C(51, 5) = 1.903e8, within the limit; order 47 is 81 · C(52, 5) =
    // 2.105e8 (refused at once, so only the refusal is run here)
    assert_refused(
        &["perturb", "--aircraft", "--order", "47"],
        &[],
        None,
        &["81 · C(k + 2m + 1, 2m + 1)", "2.105e8"],
    );
}

#[test]
fn matrix_dimension_limit() {
    // the dimension is checked on the header line, before any entry is read
    let mut f = tempfile("big.txt");
    f.1.write_all(b"150 150\n").unwrap();
    assert_refused(
        &["charpoly", "--matrix", f.0.to_str().unwrap()],
        &[],
        None,
        &[
            "line 1",
            "the matrix dimension (150×150) is 150, above the matrix dimension limit 64",
            "--max-matrix-dim N",
            "HENSEL_MAX_MATRIX_DIM=N",
        ],
    );
    // a 2 × 2 matrix: det(x·I − A) for A = [[1, 2], [3, 4]] is x^2 − 5x − 2
    let mut g = tempfile("two.txt");
    g.1.write_all(b"2 2\n1, 2\n3, 4\n").unwrap();
    let path = g.0.to_str().unwrap();
    let out = assert_passes(
        &["charpoly", "--matrix", path, "--max-matrix-dim", "2"],
        &[],
        None,
    );
    assert!(out.contains("x^2 - 5*x - 2"), "{out}");
    assert_refused(
        &["charpoly", "--matrix", path],
        &[("HENSEL_MAX_MATRIX_DIM", "1")],
        None,
        &["above the matrix dimension limit 1"],
    );
}

#[test]
fn bad_limit_values_are_refused() {
    for v in ["0", "-1", "x", "1.5", ""] {
        let flag = format!("--max-order={v}");
        let (code, _, err) = run(&["expand", "x", &flag], &[], None);
        assert_eq!(code, 2, "--max-order '{v}': {err}");
        assert!(err.contains("--max-order"), "{err}");
        assert_refused(
            &["expand", "x"],
            &[("HENSEL_MAX_ORDER", v)],
            None,
            &["HENSEL_MAX_ORDER"],
        );
    }
    // underscores group digits; the flag is accepted before the subcommand too
    assert_passes(&["--max-order", "1_000", "expand", "x"], &[], None);
}

/// A fresh file in the target directory's temporary folder (removed by the OS or next run).
fn tempfile(name: &str) -> (std::path::PathBuf, std::fs::File) {
    let dir = std::env::temp_dir().join(format!("hensel-cli-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let file = std::fs::File::create(&path).unwrap();
    (path, file)
}
