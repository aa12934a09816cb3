//! The `expand` subcommand end to end: exact output, correctly rounded MPFR and f64 output,
//! JSON conventions, positioned errors with exit code 2, `--help`.

mod common;

use common::{hensel, json_of};
use rug::{Float, Rational};

#[test]
fn exact_expansion_as_json() {
    let v = json_of(&["expand", "(x + 1/3)^5 - x*y", "--json"]);
    assert_eq!(v["field"], "q");
    // binomial theorem: C(5,k)/3^(5−k)
    assert_eq!(
        v["poly"]["text"],
        "x^5 + 5/3*x^4 + 10/9*x^3 + 10/27*x^2 - x*y + 5/81*x + 1/243"
    );
    assert_eq!(v["poly"]["vars"], serde_json::json!(["x", "y"]));
}

/// Every printed coefficient is the exact coefficient rounded once to the field.
#[test]
fn mpfr_and_f64_coefficients_are_correctly_rounded() {
    let exact = [
        (4, Rational::from((5, 3))),
        (3, Rational::from((10, 9))),
        (2, Rational::from((10, 27))),
        (1, Rational::from((5, 81))),
        (0, Rational::from((1, 243))),
    ];
    for (field, prec) in [("mpfr:200", 200u32), ("f64", 53), ("mpfr:30", 30)] {
        let v = json_of(&["expand", "(x + 1/3)^5 - x*y", "--field", field, "--json"]);
        assert_eq!(v["field"], field);
        assert_eq!(v["precision_bits"], prec);
        let poly = v["poly"]["text"].as_str().unwrap();
        let terms: Vec<&str> = poly.split(" + ").flat_map(|t| t.split(" - ")).collect();
        for (k, q) in &exact {
            let suffix = match k {
                0 => String::new(),
                1 => "*x".to_string(),
                _ => format!("*x^{k}"),
            };
            let term = terms
                .iter()
                .find(|t| {
                    if suffix.is_empty() {
                        !t.contains('x')
                    } else {
                        t.ends_with(&suffix) && !t.contains('y')
                    }
                })
                .unwrap_or_else(|| panic!("{field}: no x^{k} term in {poly}"));
            let digits = term.trim_end_matches(&suffix);
            let parsed = Float::parse(digits).unwrap();
            let printed = Float::with_val(prec, parsed);
            assert_eq!(
                printed,
                Float::with_val(prec, q),
                "{field}: x^{k} coefficient {digits}"
            );
        }
    }
}

#[test]
fn text_output_and_vars_option() {
    let out = hensel()
        .args(["expand", "y*x + x", "--vars", "y,x"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "y*x + x");
}

#[test]
fn malformed_input_gets_position_and_exit_code_2() {
    let out = hensel()
        .args(["expand", "(x + 1/3)^5 - * y"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 1, column 15"), "{err}");
    assert!(out.stdout.is_empty());
    let out = hensel()
        .args(["expand", "x", "--field", "mpfr:0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = hensel()
        .args(["expand", "x", "--field", "float"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown field"));
}

#[test]
fn file_input_and_missing_file() {
    let dir = std::env::temp_dir().join(format!("hensel-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("p.txt");
    std::fs::write(&f, "x^2\n  - 1\n").unwrap();
    let v = json_of(&["expand", "--file", f.to_str().unwrap(), "--json"]);
    assert_eq!(v["poly"]["text"], "x^2 - 1");
    let out = hensel()
        .args([
            "expand",
            "--file",
            dir.join("missing.txt").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.txt"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn help_on_every_subcommand() {
    for args in [vec!["--help"], vec!["expand", "--help"]] {
        let out = hensel().args(&args).output().unwrap();
        assert!(out.status.success());
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage"));
    }
}

/// The ball fields on the command line: midpoints correctly rounded, the field name round
/// trips, a bad precision is exit code 2.
#[test]
fn ball_fields_on_the_command_line() {
    for (field, prec) in [("ball:128", 128u32), ("ball-f64", 53)] {
        let v = json_of(&["expand", "(x + 1/3)^2", "--field", field, "--json"]);
        assert_eq!(v["field"], field);
        assert_eq!(v["precision_bits"], prec);
        let poly = v["poly"]["text"].as_str().unwrap();
        // the constant term 1/9, correctly rounded at the midpoint precision
        let last = poly.rsplit(" + ").next().unwrap();
        let got = Float::parse(last)
            .map(|p| Float::with_val(prec, p))
            .unwrap();
        assert_eq!(
            got,
            Float::with_val(prec, &Rational::from((1, 9))),
            "{field}: {poly}"
        );
    }
    let v = json_of(&[
        "hensel-series",
        "(X - b^2 - a*b)*(X^2 - a*(1 + b + a)^2)",
        "--params",
        "a,b",
        "--order",
        "2",
        "--field",
        "ball:128",
        "--json",
    ]);
    assert_eq!(v["field"], "ball:128");
    let out = hensel()
        .args(["expand", "x", "--field", "ball:1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("precision 1 bits"));
}
