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
