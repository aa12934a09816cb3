//! Shared helpers of the integration tests: case counts and random inputs.
#![allow(dead_code)]

use hensel_lab::domain::RationalField;
use hensel_lab::poly::{DensePoly, MultiPoly, Vars};
use proptest::prelude::*;
use rug::Rational;

/// Proptest case count: `HENSEL_TEST_CASES` (default 48, small for a 2-core CI machine).
pub fn cases() -> u32 {
    std::env::var("HENSEL_TEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(48)
}

/// A proptest configuration with [`cases`] cases, scaled by `factor`.
pub fn config(factor: f64) -> ProptestConfig {
    ProptestConfig {
        cases: ((cases() as f64 * factor).ceil() as u32).max(1),
        ..ProptestConfig::default()
    }
}

/// A small random rational `n/d`.
pub fn rational() -> impl Strategy<Value = Rational> {
    (-1000i64..=1000, 1u32..=60).prop_map(|(n, d)| Rational::from((n, d)))
}

/// A non-zero random rational.
pub fn nonzero_rational() -> impl Strategy<Value = Rational> {
    rational().prop_filter("non-zero", |q| *q.numer() != 0)
}

/// A random dense polynomial over Q of degree < `max_len`.
pub fn dense_q(max_len: usize) -> impl Strategy<Value = DensePoly<RationalField>> {
    prop::collection::vec(rational(), 0..max_len).prop_map(|c| DensePoly::new(RationalField, c))
}

/// A random dense polynomial over Q of degree exactly `min_deg..max_deg` (non-zero leading
/// coefficient).
pub fn dense_q_deg(
    min_deg: usize,
    max_deg: usize,
) -> impl Strategy<Value = DensePoly<RationalField>> {
    (
        prop::collection::vec(rational(), min_deg..=max_deg),
        nonzero_rational(),
    )
        .prop_map(|(mut c, lead)| {
            c.push(lead);
            DensePoly::new(RationalField, c)
        })
}

/// A random sparse polynomial over Q in the given variables.
pub fn multi_q(
    names: &'static [&'static str],
    max_terms: usize,
    max_exp: u32,
) -> impl Strategy<Value = MultiPoly<RationalField>> {
    let n = names.len();
    prop::collection::vec(
        (prop::collection::vec(0..=max_exp, n), rational()),
        0..=max_terms,
    )
    .prop_map(move |terms| {
        MultiPoly::from_terms(
            RationalField,
            Vars::new(names.iter().copied()).unwrap(),
            terms,
        )
    })
}

/// The built `hensel-lab` binary.
pub fn hensel() -> assert_cmd::Command {
    assert_cmd::Command::cargo_bin("hensel-lab").unwrap()
}

/// Runs the binary, asserts success, parses the one JSON object on stdout.
pub fn json_of(args: &[&str]) -> serde_json::Value {
    let out = hensel().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

/// The three approximate square-free decompositions of section 4.3 as the paper prints them,
/// checked in the `structures` of `sqf --approx --json`: the multiplicity, the centre in the
/// scaled variable and the tolerance ‖R‖∞. "0.0003703…" is truncated (one unit in its last
/// digit of slack); the other centres are rounded (half a unit).
pub fn assert_paper_decompositions(structures: &[serde_json::Value]) {
    for (m, centre, slack, tol) in [
        (4u64, -0.0003703, 1e-7, "4.46e-6"),
        (3, 7.4044e-6, 0.5e-10, "6.77e-11"),
        (2, 9.4747e-6, 0.5e-10, "1.25e-14"),
    ] {
        let d = structures
            .iter()
            .find(|x| x["multiplicities"][0] == m)
            .unwrap_or_else(|| panic!("no {m}-fold structure"));
        // printed as a measure (six significant digits); the paper's three digits are its
        // rounding
        let t = d["tolerance_remainder"].as_str().unwrap();
        let mantissa = t.split('e').next().unwrap().replace(['.', '-'], "");
        assert!(
            mantissa.len() >= 6,
            "{m}: tolerance {t} has fewer than 6 digits"
        );
        assert_eq!(
            format!("{:.2e}", t.parse::<f64>().unwrap()),
            tol,
            "{m}: {t}"
        );
        if m == 2 {
            // 1.24835174e-14 (issue 13, an independent cross-check) to six digits
            assert_eq!(t, "1.24835e-14");
        }
        // a centre is {re, im}; a part is a number string or, over balls, {mid, rad}
        let re = &d["centres_scaled"][0]["re"];
        let text = re.as_str().or(re["mid"].as_str()).unwrap();
        // exact over q (p/q), a decimal string otherwise
        let c: f64 = match text.parse::<rug::Rational>() {
            Ok(q) => q.to_f64(),
            Err(_) => text.parse().unwrap(),
        };
        assert!((c - centre).abs() <= slack, "{m}: centre {c} vs {centre}");
    }
}

/// A measure printed with six significant digits whose three-digit rounding is `printed`
/// (e.g. the paper's `4.46e-6`).
///
/// # Panics
/// When either fails (a test failure naming both).
pub fn assert_measure_rounds_to(measure: &str, printed: &str) {
    let mantissa = measure.split('e').next().unwrap().replace(['.', '-'], "");
    assert!(mantissa.len() >= 6, "{measure} has fewer than 6 digits");
    assert_eq!(
        format!("{:.2e}", measure.parse::<f64>().unwrap()),
        printed,
        "{measure} does not round to {printed}"
    );
}

/// The independent SymPy reference values (tests/fixtures/aircraft_reference.json).
pub fn fixture() -> serde_json::Value {
    serde_json::from_str(include_str!("../fixtures/aircraft_reference.json")).unwrap()
}

/// A number the engine printed, read back exactly: `p/q`, an integer, or a decimal in
/// scientific form (`-1.25e-14`); `inf`/`nan` are not numbers here.
///
/// # Panics
/// On any other text (a test failure naming it).
pub fn exact_of(text: &str) -> Rational {
    let (negative, body) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let q = if body.contains('/') {
        Rational::parse(body)
            .map(Rational::from)
            .unwrap_or_else(|e| panic!("'{text}' is not p/q: {e}"))
    } else {
        hensel_lab::domain::parse_decimal(body)
            .unwrap_or_else(|e| panic!("'{text}' is not a decimal: {e}"))
    };
    if negative { -q } else { q }
}

/// The exact value of a printed decimal `[-]d[.ddd]e[-]N` or `0`, read by hand (independent
/// of the library's own decimal readers, so a test of the printing does not trust them).
///
/// # Panics
/// On text of another form (a test failure).
pub fn decimal(s: &str) -> Rational {
    let (neg, body) = match s.strip_prefix('-') {
        Some(b) => (true, b),
        None => (false, s),
    };
    let v = if body == "0" {
        Rational::new()
    } else {
        let (mant, exp) = body
            .split_once('e')
            .unwrap_or_else(|| panic!("'{s}' has no exponent"));
        let exp: i64 = exp.parse().unwrap();
        let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
        let digits: rug::Integer = format!("{int}{frac}").parse().unwrap();
        let k = exp - frac.len() as i64;
        let p = Rational::from(rug::Integer::from(rug::Integer::u_pow_u(
            10,
            k.unsigned_abs() as u32,
        )));
        Rational::from(digits) * if k >= 0 { p } else { p.recip() }
    };
    if neg { -v } else { v }
}

/// The exact power 10^k of an integer k of any sign.
pub fn ten_pow(k: i64) -> Rational {
    let p = Rational::from(rug::Integer::from(rug::Integer::u_pow_u(
        10,
        k.unsigned_abs() as u32,
    )));
    if k >= 0 { p } else { p.recip() }
}

/// A deterministic sequence in [−1, 1] (a 64-bit LCG, the high 53 bits): seeded noise for
/// the tests.
pub struct Lcg(pub u64);

impl Lcg {
    /// The next value in [−1, 1].
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
    }
}
