//! `study cancellation` and `study problem-a` from the command line.

mod common;

use common::{hensel, json_of};

#[test]
fn cancellation_on_a_user_polynomial_with_a_known_split() {
    // F = (X − 1 − u)(X² + X + 1 + u²): the factor through X = 1 is exactly X − 1 − u, so
    // (shifted to the centre 1, X stands for X − 1) G1 = X − u
    let v = json_of(&[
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
        "--order",
        "4",
        "--precisions",
        "f64,113,ball:64,q",
        "--json",
    ]);
    assert_eq!(v["stage"], "hensel");
    assert_eq!(v["reference"], "q");
    let rungs = v["rungs"].as_array().unwrap();
    assert_eq!(rungs.len(), 4);
    let q = rungs.iter().find(|r| r["rung"] == "q").unwrap();
    let coeff = |label: &str| {
        q["coefficients"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["label"] == label)
            .map(|c| c["value"].as_str().unwrap().parse::<f64>().unwrap())
    };
    assert_eq!(coeff("G1/X"), Some(1.0));
    assert_eq!(coeff("G1/u"), Some(-1.0));
    assert_eq!(coeff("G1/u^2"), None); // exactly zero: no term
    for r in rungs {
        assert_eq!(r["status"], "ok", "{r}");
        // small integers and a short lift: nothing may be lost anywhere
        let lost: f64 = r["max_digits_lost"].as_str().unwrap().parse().unwrap();
        assert!(lost < 1.0, "{r}");
    }
    let ball = rungs.iter().find(|r| r["rung"] == "ball:64").unwrap();
    for c in ball["coefficients"].as_array().unwrap() {
        assert_eq!(c["bound_holds"], true, "{c}");
    }
}

#[test]
fn cancellation_csv_is_written_atomically_and_never_over_a_file_without_force() {
    let dir = std::env::temp_dir().join(format!("hensel-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("ladder.csv");
    let matrix = dir.join("m.txt");
    std::fs::write(&matrix, "2 2\na, 1/3\n1, a + 1/7\n").unwrap();
    let args = |force: bool| {
        let mut a = vec![
            "study".to_string(),
            "cancellation".into(),
            "--stage".into(),
            "charpoly".into(),
            "--matrix".into(),
            matrix.to_str().unwrap().into(),
            "--precisions".into(),
            "f64,ball-f64,q".into(),
            "--csv".into(),
            csv.to_str().unwrap().into(),
        ];
        if force {
            a.push("--force".into());
        }
        a
    };
    let out = hensel().args(args(false)).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("stage,rung,bits_used,label"));
    // det(XI − A) = X² − 2aX − X/7 + a² + a/7 − 1/3: 6 terms, one row per rung and term
    assert_eq!(text.lines().count(), 1 + 3 * 6, "{text}");
    std::fs::write(&csv, "mine").unwrap();
    let out = hensel().args(args(false)).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--force"));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "mine");
    let out = hensel().args(args(true)).output().unwrap();
    assert!(out.status.success());
    assert!(std::fs::read_to_string(&csv).unwrap().starts_with("stage,"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn cancellation_errors_name_what_is_wrong() {
    let run = |args: &[&str]| {
        let out = hensel().args(args).output().unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).to_string(),
        )
    };
    let (code, err) = run(&[
        "study",
        "cancellation",
        "--stage",
        "hensel",
        "--expr",
        "X^2 - u",
        "--params",
        "u",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--centre"), "{err}");
    let (code, err) = run(&[
        "study",
        "cancellation",
        "--stage",
        "sqf",
        "--paper",
        "--precisions",
        "f64,mpfr:1",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("outside"), "{err}");
    let (code, err) = run(&[
        "study",
        "cancellation",
        "--stage",
        "charpoly",
        "--expr",
        "X^2 - 1",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--matrix"), "{err}");
    let (code, err) = run(&[
        "study",
        "cancellation",
        "--stage",
        "sqf",
        "--expr",
        "X^2 - 1 +",
        "--precisions",
        "q",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("column"), "{err}");
}

#[test]
fn problem_a_json() {
    let v = json_of(&["study", "problem-a", "--json"]);
    assert!(v["total_terms"].as_u64().unwrap() > 50);
    // (4.14) prints 13 terms of total degree ≤ 2 below 1e-10; the paper drops at least those
    assert!(v["paper_dropped"].as_u64().unwrap() >= 13);
    let terms = v["terms"].as_array().unwrap();
    let constant = terms.iter().find(|t| t["monomial"] == "").unwrap();
    // 2.37e-20 next to coefficients of size 1: pure rounding noise in double precision
    assert_eq!(constant["noise_certified"], true);
    let x_am = terms
        .iter()
        .find(|t| t["monomial"] == "X*alpha_m0")
        .unwrap();
    assert_eq!(x_am["structure"], "on-polygon");
    assert_eq!(x_am["paper_drops"], false);
}
