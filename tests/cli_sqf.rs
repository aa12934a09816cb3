//! `sqf` and `gcd` end to end, including section 4.3 from the command line.

mod common;

use common::{hensel, json_of};

#[test]
fn exact_sqf_and_gcd() {
    let v = json_of(&["sqf", "(x - 1)^3*(x + 2)", "--json"]);
    let f = v["factors"].as_array().unwrap();
    assert!(
        f.iter()
            .any(|x| x["multiplicity"] == 3 && x["poly"]["text"] == "x - 1")
    );
    assert!(
        f.iter()
            .any(|x| x["multiplicity"] == 1 && x["poly"]["text"] == "x + 2")
    );
    let g = json_of(&["gcd", "x^2 - 1", "x^2 + 2*x + 1", "--json"]);
    assert_eq!(g["gcd"]["text"], "x + 1");
    let out = hensel().args(["sqf", "x^2 +"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Section 4.3: the tolerance ladder of C(X, 0, 0, 1/230) — the paper's three tolerances and
/// centres (printed in the scaled variable: (X + 0.0003703…)^4, (X − 7.4044e-6)^3,
/// (X − 9.4747e-6)^2).
#[test]
fn section_4_3_from_the_command_line() {
    let v = json_of(&[
        "sqf",
        "--aircraft",
        "--at",
        "alpha_m0=0,e_plus=0,f_plus=1/230",
        "--approx",
        "--json",
    ]);
    let s = v["structures"].as_array().unwrap();
    common::assert_paper_decompositions(s);
    assert!(s.iter().all(|d| d["backward_error"].is_string()));
}

/// Measures far below the f64 range keep their exponent and six digits: a triple root
/// perturbed by 1e-400 at 2048 bits has a backward error near 1e-400, not 0.
#[test]
fn approx_measures_below_the_f64_range() {
    let v = json_of(&[
        "sqf",
        "x^3 - 3*x^2 + 3*x - 1 + 1e-400",
        "--approx",
        "--field",
        "mpfr:2048",
        "--tol",
        "1e-300",
        "--json",
    ]);
    assert_eq!(v["tolerance"], "1e-300");
    let s = &v["structures"][0];
    assert_eq!(s["multiplicities"][0], 3);
    for key in ["backward_error", "tolerance_remainder"] {
        let t = s[key].as_str().unwrap();
        let x = common::exact_of(t);
        let lo = common::exact_of("1e-403");
        let hi = common::exact_of("1e-399");
        assert!(lo < x && x < hi, "{key} = {t}");
    }
    let be = s["backward_error"].as_str().unwrap();
    let mantissa = be.split('e').next().unwrap().replace('.', "");
    assert!(mantissa.len() >= 5, "{be}");
}

/// `--noise θ`: the structure of highest multiplicity within θ, its roots, condition and
/// attainable digits; below the perturbation all roots are simple.
#[test]
fn noise_level_from_the_command_line() {
    // (x − 1)^3 (x + 2)(x − 3) with the constant 6 moved by 1e-10 (relative 1.7e-11)
    let p = "(x - 1)^3*(x + 2)*(x - 3) + 1/10^10";
    let v = json_of(&["sqf", p, "--approx", "--noise", "1e-9", "--json"]);
    assert_eq!(v["noise_source"], "given");
    assert_eq!(v["weights"], "coefficientwise");
    let a = &v["answer"];
    assert_eq!(a["structure"], serde_json::json!([3, 1, 1]));
    let triple = a["roots"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["multiplicity"] == 3)
        .unwrap();
    let re: f64 = triple["re"].as_str().unwrap().parse().unwrap();
    // first order: the triple root moves by about (1e-10 / |p'''(1)/6 · (x+2)(x−3)|)^(1/1)
    // on the manifold — far below the noise-free cluster radius (1e-10)^(1/3) ≈ 5e-4
    assert!((re - 1.0).abs() < 1e-8, "{re}");
    let digits: f64 = a["attainable_digits"].as_str().unwrap().parse().unwrap();
    assert!(digits > 5.0 && digits < 12.0, "{digits}");
    assert!(v["ladder"]["structures"].is_array());
    let tight = json_of(&["sqf", p, "--approx", "--noise", "1e-13", "--json"]);
    assert_eq!(
        tight["answer"]["structure"],
        serde_json::json!([1, 1, 1, 1, 1])
    );
    let out = hensel()
        .args(["sqf", p, "--approx", "--noise", "1e-9"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("structure [3, 1, 1]"), "{text}");
    assert!(text.contains("attainable digits"), "{text}");
}

/// A 10- and a 5-fold root 1e-3 apart (and a 4-fold root at 2), every coefficient off by a
/// relative 1e-8 (a fixed pseudo-random pattern): several three-root structures fit within
/// the noise (the library test `close_multiple_roots_are_determined_at_1e_12_and_not_at_1e_8`
/// shows it independently), so the answer has three distinct roots and the command says that
/// their multiplicities are not determined, in the text and in `also_within_noise`.
#[test]
fn undetermined_multiplicities_are_reported() {
    use rug::Rational;
    let mut c = vec![Rational::from(1)];
    for (root, m) in [
        (Rational::from(1), 10),
        (Rational::from((1001, 1000)), 5),
        (Rational::from(2), 4),
    ] {
        for _ in 0..m {
            let mut next = vec![Rational::new(); c.len() + 1];
            for (i, a) in c.iter().enumerate() {
                next[i + 1] += a;
                next[i] -= Rational::from(a * &root);
            }
            c = next;
        }
    }
    let mut state: u64 = 12345;
    let terms: Vec<String> = c
        .iter()
        .enumerate()
        .map(|(k, a)| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            // r in [-1, 1] in steps of 1/1000
            let r = Rational::from(((state >> 33) % 2001) as i64 - 1000) / 1000;
            let noisy = a * (Rational::from(1) + r / 100_000_000);
            format!("({noisy})*x^{k}")
        })
        .collect();
    let p = terms.join(" + ");
    let v = json_of(&["sqf", &p, "--approx", "--noise", "1e-8", "--json"]);
    let structure = v["answer"]["structure"].as_array().unwrap();
    assert_eq!(structure.len(), 3, "{}", v["answer"]["structure"]);
    let also = v["also_within_noise"].as_array().unwrap();
    assert!(!also.is_empty());
    let mut listed: Vec<serde_json::Value> = also.clone();
    listed.push(v["answer"]["structure"].clone());
    assert!(
        listed.contains(&serde_json::json!([10, 5, 4])),
        "{listed:?}"
    );
    let out = hensel()
        .args(["sqf", &p, "--approx", "--noise", "1e-8"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("multiplicities not determined by the data"),
        "{text}"
    );
}

/// `--noise` without a value takes the noise from the decimals as typed: `1.000001` has 7
/// significant digits, relative half unit 5e-7.
#[test]
fn noise_level_from_the_decimals() {
    let v = json_of(&[
        "sqf",
        "(x - 1.000001)^3*(x + 2)",
        "--approx",
        "--noise",
        "data",
        "--json",
    ]);
    assert_eq!(v["noise_source"], "decimal-digits");
    let noise = common::exact_of(v["noise"].as_str().unwrap());
    let lo = common::exact_of("4.99e-7");
    let hi = common::exact_of("5.01e-7");
    assert!(lo < noise && noise < hi, "{}", v["noise"]);
    assert_eq!(v["answer"]["structure"], serde_json::json!([3, 1]));
}

/// A bare `--noise` before another flag does not take the flag as its value: it means
/// `data`, and `--json` still asks for JSON (the decimals of `1.000001` give 5e-7, as above).
#[test]
fn bare_noise_before_another_flag() {
    let v = json_of(&[
        "sqf",
        "(x - 1.000001)^3*(x + 2)",
        "--approx",
        "--noise",
        "--json",
    ]);
    assert_eq!(v["noise_source"], "decimal-digits");
    let noise = common::exact_of(v["noise"].as_str().unwrap());
    let lo = common::exact_of("4.99e-7");
    let hi = common::exact_of("5.01e-7");
    assert!(lo < noise && noise < hi, "{}", v["noise"]);
    assert_eq!(v["answer"]["structure"], serde_json::json!([3, 1]));
}

#[test]
fn noise_level_bad_input() {
    for args in [
        vec!["sqf", "(x - 1)^2", "--approx", "--noise", "-1"],
        vec![
            "sqf",
            "(x - 1)^2",
            "--approx",
            "--noise",
            "1e-9",
            "--tol",
            "1e-3",
        ],
        vec!["sqf", "(x - 1)^2", "--noise", "1e-9"],
        vec![
            "sqf",
            "(x - 1)^2",
            "--approx",
            "--noise",
            "1e-9",
            "--no-scale",
        ],
        vec!["sqf", "x - 1", "--approx", "--noise", "1e-9"],
        vec!["sqf", "(x - 1)^2", "--approx", "--noise", "lots"],
        // over a complex field only the structure at a noise level runs
        vec!["sqf", "(x - I)^2", "--field", "complex-f64"],
        vec!["sqf", "(x - I)^2", "--approx", "--field", "complex-f64"],
        vec![
            "sqf",
            "(x - I)^2",
            "--approx",
            "--noise",
            "1e-9",
            "--field",
            "complex-f64",
            "--no-scale",
        ],
    ] {
        let out = hensel().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!out.stderr.is_empty(), "{args:?}");
    }
}

/// Complex coefficients from the command line: `I` is the imaginary unit over the complex
/// fields. The structure of `(x − i)³(x − 2 + i)²` with its coefficients perturbed by
/// about 1e-12 is found at the noise level 1e-10 with its roots, in JSON and in the text;
/// the approximate GCD of two complex polynomials with a close common root is that root.
#[test]
fn complex_coefficients_from_the_command_line() {
    // (x − i)³(x − 2 + i)², then 1e-12·(1 + i)·x² added
    let p = "(x - I)^3*(x - 2 + I)^2 + (1 + I)/10^12*x^2";
    let v = json_of(&[
        "sqf",
        p,
        "--approx",
        "--noise",
        "1e-10",
        "--field",
        "complex-mpfr:128",
        "--json",
    ]);
    assert_eq!(v["field"], "complex-mpfr:128");
    assert_eq!(v["answer"]["structure"], serde_json::json!([3, 2]));
    assert!(v["ladder"].is_null());
    let roots = v["answer"]["roots"].as_array().unwrap();
    let at = |k: usize| -> (f64, f64) {
        let part = |key: &str| -> f64 {
            let x = &roots[k][key];
            x.as_str()
                .map(|t| t.parse().unwrap())
                .or_else(|| x.as_f64())
                .unwrap()
        };
        (part("re"), part("im"))
    };
    let (re, im) = at(0);
    assert_eq!(roots[0]["multiplicity"], 3);
    assert!(re.abs() < 1e-6 && (im - 1.0).abs() < 1e-6, "{re} {im}");
    let (re, im) = at(1);
    assert!(
        (re - 2.0).abs() < 1e-6 && (im + 1.0).abs() < 1e-6,
        "{re} {im}"
    );
    let out = hensel()
        .args([
            "sqf",
            p,
            "--approx",
            "--noise",
            "1e-10",
            "--field",
            "complex-f64",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("structure [3, 2]"), "{text}");
    assert!(
        text.contains("(multiplicity 3)") && text.contains("*I"),
        "{text}"
    );
    // the approximate GCD: (x − i − 1e-9) and (x − i) share a root within 1e-6
    let g = json_of(&[
        "gcd",
        "(x - I - 1/10^9)*(x - 2)",
        "(x - I)*(x + 3*I)",
        "--tol",
        "1e-6",
        "--field",
        "complex-f64",
        "--json",
    ]);
    assert_eq!(g["degree"], 1);
    let c0 = &g["gcd"]["terms"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["exp"] == serde_json::json!([0]))
        .unwrap()["coeff"];
    let im = c0["im"]
        .as_f64()
        .or_else(|| c0["im"].as_str().map(|t| t.parse().unwrap()));
    assert!((im.unwrap() + 1.0).abs() < 1e-8, "{c0}");
}
