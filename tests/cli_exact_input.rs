//! Exact input (issue 13, item 1): every number typed on the command line or in a file is
//! read as an exact rational and rounded once into the working field (or kept exact over Q).
//! Expected values come from closed forms (the series root of a quadratic by the binomial
//! series) and from rug's own correct rounding of the exact rational.

mod common;

use common::{hensel, json_of};
use rug::{Float, Integer, Rational};
use serde_json::Value;

/// The exit code and stderr of a run that must fail; it must print nothing on stdout.
fn refused(args: &[&str]) -> (i32, String) {
    let out = hensel().args(args).output().unwrap();
    assert!(out.stdout.is_empty(), "{args:?} printed a result");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A bad number: exit 2 and a message naming the option and the text typed.
fn assert_refused_naming(args: &[&str], option: &str, text: &str) {
    let (code, err) = refused(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(
        err.contains(option) && err.contains(text),
        "{args:?}: the message should name {option} and {text}: {err}"
    );
}

/// The coefficient of `u^k` in the series of `series --json` output (one parameter `u`).
fn coeff(v: &Value, k: u64) -> &str {
    v["series"]["terms"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["exp"] == serde_json::json!([k]))
        .unwrap_or_else(|| panic!("no term u^{k} in {v}"))["coeff"]
        .as_str()
        .unwrap()
}

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

#[test]
fn series_over_q_takes_the_exact_root_two_thirds() {
    // X^2 + X/3 - 2/3 = (X - 2/3)(X + 1); the root near 2/3 is
    // X(u) = (-1/3 + (5/3)·sqrt(1 - 36u/25))/2 = 2/3 - 3/5 u - 27/125 u^2 - ...
    let v = json_of(&[
        "series",
        "X^2 + 1/3*X - 2/3 + u",
        "--params",
        "u",
        "--field",
        "q",
        "--root=2/3",
        "--order",
        "2",
        "--collisions",
        "0",
        "--json",
    ]);
    assert_eq!(v["root"], "2/3");
    assert_eq!(coeff(&v, 0), "2/3");
    assert_eq!(coeff(&v, 1), "-3/5");
    assert_eq!(coeff(&v, 2), "-27/125");
}

#[test]
fn series_over_q_reads_a_decimal_root_as_the_exact_decimal() {
    // X^2 - 11/10 X + 1/10 = (X - 1/10)(X - 1); the root near 1/10 is
    // X(u) = (11/10 - (9/10)·sqrt(1 - 400u/81))/2 = 1/10 + 10/9 u + 1000/729 u^2 + ...
    let v = json_of(&[
        "series",
        "X^2 - 11/10*X + 1/10 + u",
        "--params",
        "u",
        "--field",
        "q",
        "--root",
        "0.1",
        "--order",
        "2",
        "--collisions",
        "0",
        "--json",
    ]);
    assert_eq!(v["root"], "1/10");
    assert_eq!(coeff(&v, 1), "10/9");
    assert_eq!(coeff(&v, 2), "1000/729");
    // a decimal that is not the root is refused over q, not rounded to a nearby one
    let (code, err) = refused(&[
        "series",
        "X^2 - 11/10*X + 1/10 + u",
        "--params",
        "u",
        "--field",
        "q",
        "--root",
        "0.1000001",
        "--collisions",
        "0",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not a root"), "{err}");
}

#[test]
fn series_over_mpfr_starts_from_the_correctly_rounded_decimal() {
    for bits in [53u32, 100, 256, 1000] {
        let prec = bits.to_string();
        let v = json_of(&[
            "series",
            "X^2 - 11/10*X + 1/10 + u",
            "--params",
            "u",
            "--prec",
            &prec,
            "--root",
            "0.1",
            "--order",
            "1",
            "--collisions",
            "0",
            "--json",
        ]);
        // the printed root read back at the working precision is rug's rounding of 1/10
        let printed = Float::parse(v["root"].as_str().unwrap()).unwrap();
        let got = Float::with_val(bits, printed);
        let want = Float::with_val(bits, &q(1, 10));
        assert_eq!(got, want, "at {bits} bits: {}", v["root"]);
    }
}

#[test]
fn bad_roots_are_refused_naming_the_option() {
    let base = ["series", "X^2 - u", "--params", "u", "--root"];
    for bad in ["1/x", "nan", "inf", "1 + 2*J", "0.1.2", "1/0"] {
        let mut args = base.to_vec();
        args.push(bad);
        assert_refused_naming(&args, "--root", bad);
    }
}

#[test]
fn at_values_are_exact_decimals_and_tiny_ones_survive() {
    let v = json_of(&["sqf", "(x - a)^2*(x + 1)", "--at", "a=0.1", "--json"]);
    let factors: Vec<&str> = v["factors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["poly"]["text"].as_str().unwrap())
        .collect();
    assert_eq!(factors, ["x + 1", "x - 1/10"]);
    // 1e-400 is exactly 1/10^400, far below the f64 range
    let tiny = json_of(&["sqf", "(x - a)^2*(x + 1)", "--at", "a=1e-400", "--json"]);
    let fraction = format!("a=1/{}", Integer::from(Integer::u_pow_u(10, 400)));
    let exact = json_of(&["sqf", "(x - a)^2*(x + 1)", "--at", &fraction, "--json"]);
    assert_eq!(tiny, exact);
    assert_refused_naming(&["sqf", "x^2 - a", "--at", "a=nan"], "--at", "nan");
    assert_refused_naming(&["sqf", "x^2 - a", "--at", "a=1/x"], "--at", "1/x");
    assert_refused_naming(&["perturb", "--at", "alpha_m0=nan"], "--at", "nan");
    assert_refused_naming(&["charpoly", "--at", "alpha_m0=1/x"], "--at", "1/x");
    let series = ["series", "X^2 - 1 - u", "--params", "u", "--root", "1"];
    for (flag, value, bad) in [
        ("--point", "u=nan", "nan"),
        ("--verdict-at", "u=0.1.1", "0.1.1"),
        ("--at", "v=inf", "inf"),
    ] {
        let mut args = series.to_vec();
        args.extend([flag, value]);
        assert_refused_naming(&args, flag, bad);
    }
}

#[test]
fn hensel_shift_and_scale_read_decimals_exactly() {
    // (X - 1 - u)(X + 2) shifted by u -> u + 1/10 and scaled by 1/2 (new X = old X / 2):
    // the roots 11/10 and -2 become 11/20 and -1
    let run = |shift: &str, scale: &str| {
        json_of(&[
            "hensel",
            "(X - 1 - u)*(X + 2)",
            "--params",
            "u",
            "--shift",
            shift,
            "--scale",
            scale,
            "--factors",
            "X - 11/20; X + 1",
            "--order",
            "3",
            "--field",
            "q",
            "--json",
        ])
    };
    let decimal = run("u=0.1", "0.5");
    assert_eq!(decimal, run("u=1/10", "1/2"));
    assert_eq!(decimal["initial_defect"], "0");
    assert_refused_naming(
        &[
            "hensel",
            "X^2 - u",
            "--params",
            "u",
            "--scale",
            "0x10",
            "--factors",
            "X; X",
        ],
        "--scale",
        "0x10",
    );
    assert_refused_naming(
        &[
            "hensel",
            "X^2 - u",
            "--params",
            "u",
            "--shift",
            "u=inf",
            "--factors",
            "X; X",
        ],
        "--shift",
        "inf",
    );
    assert_refused_naming(
        &[
            "hensel",
            "X^2 - u",
            "--params",
            "u",
            "--split-at",
            "1/0",
            "--multiplicity",
            "1",
        ],
        "--split-at",
        "1/0",
    );
}

#[test]
fn drop_below_is_not_lost_below_the_f64_range() {
    // 1e-340 underflows to 0 in f64 (which would drop nothing); held exactly it drops the
    // 1e-350 term and the factors are those of the polynomial without it
    let run = |poly: &str, drop: Option<&str>| {
        let mut args = vec![
            "hensel",
            poly,
            "--params",
            "u",
            "--factors",
            "X - 1; X + 2",
            "--order",
            "2",
            "--field",
            "q",
            "--json",
        ];
        if let Some(t) = drop {
            args.extend(["--drop-below", t]);
        }
        json_of(&args)["factors"].clone()
    };
    let with_tiny = "(X - 1 - u)*(X + 2) + 1e-350*X*u^2";
    let clean = run("(X - 1 - u)*(X + 2)", None);
    assert_eq!(run(with_tiny, Some("1e-340")), clean);
    assert_ne!(run(with_tiny, Some("1e-360")), clean);
    for cmd in ["hensel", "hensel-series"] {
        for bad in ["nan", "-1", "1/x"] {
            assert_refused_naming(
                &[cmd, "X^2 - u", "--params", "u", "--drop-below", bad],
                "--drop-below",
                bad,
            );
        }
    }
}

#[test]
fn tolerances_far_below_the_f64_range_are_kept() {
    for field in ["--prec=2000", "--field=q"] {
        let v = json_of(&[
            "sqf",
            "(x - 1)^2*(x + 3)",
            "--approx",
            "--tol",
            "1e-400",
            field,
            "--json",
        ]);
        // the typed 1e-400, a measure with six significant digits (trailing zeros dropped)
        assert_eq!(v["tolerance"], "1e-400", "{field}");
    }
    for bad in ["nan", "1/x", "1e", "-1", "0"] {
        assert_refused_naming(
            &["sqf", "(x - 1)^2", "--approx", "--tol", bad],
            "--tol",
            bad,
        );
        assert_refused_naming(&["gcd", "x - 1", "x - 1", "--tol", bad], "--tol", bad);
    }
}

#[test]
fn study_and_direction_numbers_name_their_option() {
    for (flag, bad) in [("--centre", "nan"), ("--root", "1/x")] {
        assert_refused_naming(
            &[
                "study",
                "cancellation",
                "--stage",
                "hensel",
                "x^2 - 1",
                flag,
                bad,
            ],
            flag,
            bad,
        );
    }
    assert_refused_naming(
        &[
            "series",
            "X^2 - 1 - u",
            "--params",
            "u",
            "--root",
            "1",
            "--directions",
            "0.5e",
        ],
        "--directions",
        "0.5e",
    );
}

#[test]
fn matrix_file_entries_are_exact() {
    let m = hensel_lab::matrix::parse_matrix("2 2\n0.1, 1e-400\n2/3, -1.5e3\n", None).unwrap();
    let tiny = Rational::from((Integer::from(1), Integer::from(Integer::u_pow_u(10, 400))));
    let want = [q(1, 10), tiny, q(2, 3), q(-1500, 1)];
    for (i, w) in want.iter().enumerate() {
        let e = m.get(i / 2, i % 2);
        assert!(e.is_constant(), "entry {i}");
        assert_eq!(&e.constant_term(), w, "entry {i}");
    }
}
