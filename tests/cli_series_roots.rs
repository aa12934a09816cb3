//! `roots` and `series` end to end.

mod common;

use common::{fixture, hensel, json_of};
use hensel_lab::encode::json::terms_text;

/// Section 4.1: the roots of C(X, 0.001, 0, 0), against the independent 40-digit values;
/// the paper's "0.0002192" is really negative (misprint 7).
#[test]
fn roots_of_the_aircraft_polynomial() {
    let c = json_of(&[
        "charpoly",
        "--at",
        "alpha_m0=1/1000,e_plus=0,f_plus=0",
        "--json",
    ]);
    let v = json_of(&[
        "roots",
        c["poly"]["text"].as_str().unwrap(),
        "--digits",
        "30",
        "--json",
    ]);
    assert!(v["precision_bits"].as_u64().unwrap() >= 100);
    assert_eq!(v["all_certified"], true);
    let roots = v["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 8);
    let f = fixture();
    for r in f["roots_at_am_0.001"].as_array().unwrap() {
        let (re, im): (f64, f64) = (
            r["re"].as_str().unwrap().parse().unwrap(),
            r["im"].as_str().unwrap().parse().unwrap(),
        );
        let ours = roots.iter().find(|o| {
            let ore: f64 = o["re"].as_str().unwrap().parse().unwrap();
            let oim: f64 = o["im"].as_str().unwrap().parse().unwrap();
            (ore - re).abs() <= 1e-14 * re.abs().max(1e-3)
                && (oim - im).abs() <= 1e-14 * im.abs().max(1e-3)
        });
        assert!(ours.is_some(), "root {re} {im} not found");
    }
    let reals: Vec<f64> = roots
        .iter()
        .filter(|r| r["is_real"] == true)
        .map(|r| r["re"].as_str().unwrap().parse().unwrap())
        .collect();
    for printed in [-0.007481, -0.003371, -0.0002192, 0.002881] {
        assert!(
            reals.iter().any(|r| (r - printed).abs()
                < 0.5e-6 * 10f64.powi(printed.abs().log10().ceil() as i32 + 3)),
            "{printed}"
        );
    }
    assert!(
        !reals.iter().any(|r| (r - 0.0002192).abs() < 1e-6),
        "+0.0002192 is not a root"
    );
}

#[test]
fn roots_clusters_and_bad_input() {
    // (x − 1)^3 (x + 2): exact multiplicities
    let v = json_of(&["roots", "(x - 1)^3*(x + 2)", "--json"]);
    let roots = v["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    assert!(
        roots
            .iter()
            .any(|r| r["multiplicity"] == 3 && r["radius"] == "0")
    );
    // the f64 run of a tight cluster reports a cluster disc
    let v = json_of(&[
        "roots",
        "(x - 1)*(x - 1 - 1/10^20)*(x - 1 + 1/10^20)",
        "--f64",
        "--json",
    ]);
    assert_eq!(v["roots"][0]["kind"], "cluster");
    assert_eq!(v["roots"][0]["multiplicity"], 3);
    let out = hensel().args(["roots", "x*y + 1"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = hensel().args(["roots", "x^2 +"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("column"));
}

#[test]
fn series_json_conventions() {
    let v = json_of(&[
        "series",
        "--aircraft",
        "--params",
        "f_plus,e_plus",
        "--at",
        "alpha_m0=1/1000",
        "--root=-0.003371",
        "--order",
        "3",
        "--collisions",
        "1",
        "--json",
    ]);
    let terms = terms_text(&v["series"]);
    assert_eq!(terms.len(), 10);
    let f2 = terms.iter().find(|t| t.0 == "f_plus^2").unwrap();
    let c: f64 = f2.1.parse().unwrap();
    assert!((c - 0.1677).abs() < 5e-5);
    assert_eq!(v["degree_norms"].as_array().unwrap().len(), 4);
    assert!(v["radius_estimate"].is_string());
    assert!(!v["nearest_collisions"].as_array().unwrap().is_empty());
    // an exact rational root over q
    let v = json_of(&[
        "series",
        "X^2 - 3*X + 2 - u",
        "--params",
        "u",
        "--root",
        "1",
        "--order",
        "4",
        "--field",
        "q",
        "--collisions",
        "1",
        "--json",
    ]);
    // X = (3 − √(1 + 4u))/2 = 1 − u + u^2 − 2u^3 + 5u^4 (signed Catalan numbers)
    let coeffs: Vec<&str> = v["series"]["terms"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["coeff"].as_str().unwrap())
        .collect();
    assert_eq!(coeffs, ["5", "-2", "1", "-1", "1"]);
    assert_eq!(v["nearest_collisions"][0]["kind"], "branch_point");
    // a double root is refused with a clear message
    let out = hensel()
        .args(["series", "(X - 1)^2 - u", "--params", "u", "--root", "1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("multiplicity 2"));
}

/// `perturb` (the corrected recurrence (4.12)) and `series` (Newton on C) give the same
/// coefficients for the root −0.003371 — two independent routes.
#[test]
fn perturb_agrees_with_series() {
    let p = json_of(&[
        "perturb",
        "--at",
        "alpha_m0=1/1000",
        "--order",
        "3",
        "--json",
    ]);
    let s = json_of(&[
        "series",
        "--aircraft",
        "--params",
        "e_plus,f_plus",
        "--at",
        "alpha_m0=1/1000",
        "--root=-0.003371",
        "--order",
        "3",
        "--collisions",
        "0",
        "--json",
    ]);
    let eig = p["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| {
            (e["zeta"]["re"].as_str().unwrap().parse::<f64>().unwrap() + 0.003371).abs() < 1e-6
        })
        .expect("the eigenvalue -0.003371");
    let ps = terms_text(&eig["eigenvalue_series"]);
    let ss = terms_text(&s["series"]);
    assert_eq!(ps.len(), ss.len());
    for t in &ss {
        let other = ps.iter().find(|q| q.0 == t.0).unwrap();
        let a: f64 = t.1.parse().unwrap();
        let b: f64 = other.1.parse().unwrap();
        assert!((a - b).abs() <= 1e-14 * a.abs(), "{}: {a} vs {b}", t.0);
    }
    // the zero eigenvalue of the lateral block stays exactly zero
    assert!(p["eigenvalues"].as_array().unwrap().len() == 9);
}

/// `hensel`: a given factorisation is lifted exactly over q; the paper's cluster split in f64
/// gives (4.16)'s 59.11·X²·alpha_m0².
#[test]
fn hensel_subcommand() {
    let v = json_of(&[
        "hensel",
        "(X - 1 - u)*(X + 2 + u^2)",
        "--params",
        "u",
        "--factors",
        "X - 1; X + 2",
        "--order",
        "3",
        "--field",
        "q",
        "--json",
    ]);
    assert_eq!(v["order"], 3);
    let f: Vec<&str> = v["factors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["text"].as_str().unwrap())
        .collect();
    assert_eq!(f, ["X - u - 1", "u^2 + X + 2"]);
    let v = json_of(&[
        "hensel",
        "--aircraft",
        "--params",
        "alpha_m0,e_plus,f_plus",
        "--shift",
        "f_plus=1/230",
        "--scale",
        "0.19046395263182608",
        "--split-at",
        "7.4044e-6",
        "--multiplicity",
        "3",
        "--drop-below",
        "1e-10",
        "--order",
        "4",
        "--joint",
        "--field",
        "f64",
        "--json",
    ]);
    let g1 = hensel_lab::poly::parse_exact(v["factors"][0]["text"].as_str().unwrap()).unwrap();
    let e: Vec<u32> = g1
        .vars()
        .names()
        .iter()
        .map(|n| match n.as_str() {
            "X" => 2,
            "alpha_m0" => 2,
            _ => 0,
        })
        .collect();
    let c = g1.coeff_of(&e).to_f64();
    assert!((c - 59.11).abs() < 0.005, "{c}");
    let out = hensel()
        .args([
            "hensel",
            "X^2 - 1 + u",
            "--params",
            "u",
            "--factors",
            "X - 1; X - 1",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
