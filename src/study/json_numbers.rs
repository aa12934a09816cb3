//! How the studies' numbers are serialised: every number as a decimal string, through
//! [`crate::encode::number`].
//!
//! * a measure ([`Magnitude`]: a relative error, a unit roundoff, a running error estimate) is
//!   written by [`measure`] — six significant digits and an exponent that is never cut to the
//!   f64 range (`2^-5000` is `7.07981e-1506`, not `0`);
//! * an upper bound (a certified relative radius) by [`bound_up`], rounded up so that the
//!   printed number is still a bound;
//! * a plain f64 (digits lost, cancellation in digits, seconds) by [`f64_full`], the shortest
//!   decimal that reads back the same bits (`inf` for an infinite loss).
//!
//! The functions here are `serialize_with` helpers for serde.

use crate::domain::Magnitude;
use crate::encode::number::{bound_up, f64_full, measure};
use serde::Serializer;

/// A [`Magnitude`] as a measure string.
///
/// # Errors
/// Those of the serializer.
pub fn measure_str<S: Serializer>(m: &Magnitude, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(&measure(*m))
}

/// An optional [`Magnitude`] as a measure string or `null`.
///
/// # Errors
/// Those of the serializer.
pub fn measure_opt<S: Serializer>(m: &Option<Magnitude>, s: S) -> Result<S::Ok, S::Error> {
    match m {
        Some(m) => s.serialize_str(&measure(*m)),
        None => s.serialize_none(),
    }
}

/// An optional upper bound as a string rounded up, or `null`.
///
/// # Errors
/// Those of the serializer.
pub fn bound_opt<S: Serializer>(m: &Option<Magnitude>, s: S) -> Result<S::Ok, S::Error> {
    match m {
        Some(m) => s.serialize_str(&bound_up(*m)),
        None => s.serialize_none(),
    }
}

/// A list of optional upper bounds, each a string rounded up or `null`.
///
/// # Errors
/// Those of the serializer.
pub fn bound_opt_vec<S: Serializer>(v: &[Option<Magnitude>], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(v.iter().map(|m| m.map(bound_up)))
}

/// An f64 as its shortest round-trip decimal string.
///
/// # Errors
/// Those of the serializer.
pub fn f64_str<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(&f64_full(*x))
}

/// An optional f64 as a string or `null`.
///
/// # Errors
/// Those of the serializer.
pub fn f64_opt<S: Serializer>(x: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match x {
        Some(x) => s.serialize_str(&f64_full(*x)),
        None => s.serialize_none(),
    }
}

/// A list of f64 as strings.
///
/// # Errors
/// Those of the serializer.
pub fn f64_vec<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(v.iter().map(|x| f64_full(*x)))
}

/// A list of optional f64, each a string or `null`.
///
/// # Errors
/// Those of the serializer.
pub fn f64_opt_vec<S: Serializer>(v: &[Option<f64>], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(v.iter().map(|x| x.map(f64_full)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Probe {
        #[serde(serialize_with = "measure_str")]
        rel: Magnitude,
        #[serde(serialize_with = "bound_opt")]
        bound: Option<Magnitude>,
        #[serde(serialize_with = "f64_str")]
        digits: f64,
        #[serde(serialize_with = "f64_opt_vec")]
        list: Vec<Option<f64>>,
    }

    #[test]
    fn numbers_become_strings_that_keep_their_value() {
        let v = serde_json::to_value(Probe {
            rel: Magnitude::pow2(-5000),
            bound: Some(Magnitude::from_f64(1.24835174e-14)),
            digits: f64::INFINITY,
            list: vec![Some(0.1), None],
        })
        .unwrap();
        // 2^-5000 = 7.0798112...e-1506 (Python: Decimal(2)**-5000)
        assert_eq!(v["rel"], "7.07981e-1506");
        assert_eq!(v["bound"], "1.24836e-14");
        assert_eq!(v["digits"], "inf");
        assert_eq!(v["list"], serde_json::json!(["1e-1", null]));
    }
}
