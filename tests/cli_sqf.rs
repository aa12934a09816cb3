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
