//! How values leave the engine: decimal strings that say exactly what they mean.
//!
//! Everything the engine prints or writes — the CLI's text and JSON, the ladder's CSV files,
//! the report — spells its numbers through this module, so one rule holds everywhere:
//!
//! * an exact rational is printed exactly (`p/q`);
//! * a binary float is printed with enough decimal digits to read back the same bits
//!   ([`number::float_full`], [`number::f64_full`]);
//! * a measure (an error, a bound, a tolerance, a unit roundoff) keeps an unbounded exponent
//!   and at least [`number::MEASURE_DIGITS`] significant digits ([`number::measure`]);
//! * a bound is rounded in the direction that keeps it a bound ([`number::Rounding`]).
//!
//! The JSON documents of `--json` are built from these spellings by [`json`] (schema
//! `hensel-lab/1`).
//!
//! Decimal strings are in one scientific form, `[-]d[.ddd]e[-]N` (or `0`, `inf`, `-inf`,
//! `nan`), which Python's `float`, `fractions.Fraction`, `decimal.Decimal` and `mpmath.mpf`
//! all read.

pub mod certified;
pub mod json;
pub mod number;
