//! Ball values as printed by the CLI: `series --field ball:BITS` and `ball-f64` print every
//! coefficient with its radius, and the printed statement `|c − mid| ≤ radius`, read back
//! exactly from the decimal strings, holds for the exact Taylor coefficients.

mod common;

use assert_cmd::cargo::cargo_bin;
use rug::{Integer, Rational};
use std::process::Command;

/// The Taylor coefficients of √(9 + u) = 3·√(1 + u/9): 3·binom(1/2, k)·9^-k.
fn sqrt_nine_coefficient(k: u32) -> Rational {
    let half = Rational::from((1, 2));
    let mut binom = Rational::from(1);
    for j in 0..k {
        binom *= Rational::from(&half - j) / (j + 1);
    }
    binom * 3 / Rational::from(Integer::u_pow_u(9, k))
}

#[test]
fn series_over_balls_prints_radii_that_hold() {
    for field in ["ball:53", "ball:200", "ball-f64"] {
        let args = [
            "series",
            "X^2 - 9 - u",
            "--params",
            "u",
            "--root",
            "3",
            "--order",
            "8",
            "--field",
            field,
            "--json",
        ];
        let out = Command::new(cargo_bin("hensel-lab"))
            .args(args)
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        // the schema's polynomial: terms {exp, coeff}, a ball coefficient {mid, rad}
        let terms = v["series"]["terms"].as_array().unwrap();
        assert_eq!(terms.len(), 9, "{v:#}");
        for t in terms {
            let k = t["exp"][0].as_u64().unwrap() as u32;
            let mid = common::decimal(t["coeff"]["mid"].as_str().unwrap());
            let radius = common::decimal(t["coeff"]["rad"].as_str().expect("a radius over balls"));
            let exact = sqrt_nine_coefficient(k);
            assert!(
                Rational::from(&exact - &mid).abs() <= radius,
                "{field}: u^{k}: {exact} is not in {t}"
            );
            // and the radius is small: the ball says something
            assert!(
                radius <= exact.abs() * Rational::from((1, 1_000_000)),
                "{field}: {t}"
            );
        }
        // the root 3 is exact
        assert_eq!(v["root"]["mid"], "3e0");
        assert_eq!(v["root"]["rad"], "0");
        // the text shows the same balls
        let text = Command::new(cargo_bin("hensel-lab"))
            .args(&args[..args.len() - 1])
            .output()
            .unwrap();
        let text = String::from_utf8(text.stdout).unwrap();
        for t in terms {
            let ball = format!(
                "{} ± {}",
                t["coeff"]["mid"].as_str().unwrap(),
                t["coeff"]["rad"].as_str().unwrap()
            );
            assert!(text.contains(&ball), "{ball} in {text}");
        }
    }
    // point fields print no radius
    let out = Command::new(cargo_bin("hensel-lab"))
        .args([
            "series",
            "X^2 - 9 - u",
            "--params",
            "u",
            "--root",
            "3",
            "--order",
            "2",
            "--json",
        ])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["series"]["terms"][0]["coeff"].is_string() && v["root"].is_string());
}

#[test]
fn hensel_over_balls_prints_every_coefficient_as_a_ball() {
    // X^2 − (1 + u)^2·... : (X − 1 − u)(X + 2) = X^2 + (1 − u)X − 2 − 2u, lifted from X − 1, X + 2
    let out = Command::new(cargo_bin("hensel-lab"))
        .args([
            "hensel",
            "X^2 + X - u*X - 2 - 2*u",
            "--params",
            "u",
            "--factors",
            "X - 1; X + 2",
            "--order",
            "3",
            "--field",
            "ball:64",
            "--json",
        ])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // every coefficient of every factor is a ball {mid, rad}; exponents are (X, u)
    let balls = v["factors"].as_array().expect("factors");
    assert_eq!(balls.len(), 2, "{v:#}");
    // the exact factors: X − 1 − u and X + 2
    let exact = [
        vec![
            ([1, 0], Rational::from(1)),
            ([0, 1], Rational::from(-1)),
            ([0, 0], Rational::from(-1)),
        ],
        vec![([1, 0], Rational::from(1)), ([0, 0], Rational::from(2))],
    ];
    for (g, want) in balls.iter().zip(&exact) {
        for t in g["terms"].as_array().unwrap() {
            let m: Vec<u64> = t["exp"]
                .as_array()
                .unwrap()
                .iter()
                .map(|d| d.as_u64().unwrap())
                .collect();
            let value = want
                .iter()
                .find(|(w, _)| w[..] == m[..])
                .map(|(_, c)| c.clone())
                .unwrap_or_default();
            let b = &t["coeff"];
            let mid = common::decimal(b["mid"].as_str().unwrap());
            let r = common::decimal(b["rad"].as_str().unwrap());
            assert!(
                Rational::from(&value - &mid).abs() <= r,
                "{m:?}: {value} not in {b}"
            );
        }
    }
}
