//! Values for variables: the `name=value,...` lists of the command line (`--at`, `--shift`,
//! `--point`), read exactly, and their substitution into polynomials over Q.

use super::MultiPoly;
use crate::domain::{RationalField, read_rational};
use crate::error::{Error, Result};
use crate::poly::Vars;
use rug::Rational;

/// Parses `name=value,name=value`; each value is an exact number in the grammar of
/// [`crate::domain::parse_rational`] (`1/1000`, `0.001`, `-2e-3`, `1e-400`).
///
/// ```
/// use hensel_lab::poly::parse_assignments;
/// let a = parse_assignments("alpha_m0=1/1000, e_plus=0").unwrap();
/// assert_eq!(a[0].0, "alpha_m0");
/// assert_eq!(a[0].1, rug::Rational::from((1, 1000)));
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] naming the malformed assignment.
pub fn parse_assignments(text: &str) -> Result<Vec<(String, Rational)>> {
    let mut out = Vec::new();
    for part in text.split(',') {
        let part = part.trim();
        if part.is_empty() {
            continue;
        }
        let (name, value) = part
            .split_once('=')
            .ok_or_else(|| Error::invalid(format!("'{part}' is not of the form name=value")))?;
        let name = name.trim();
        Vars::new([name])?;
        let v = read_rational(value.trim(), &format!("the value of '{name}'"))?;
        if out.iter().any(|(n, _): &(String, Rational)| n == name) {
            return Err(Error::invalid(format!("'{name}' is assigned twice")));
        }
        out.push((name.to_string(), v));
    }
    Ok(out)
}

/// Substitutes values for variables of `p` (the variables stay in the list with exponent 0).
///
/// # Errors
/// [`Error::InvalidInput`] for a name that is not a variable of `p`.
pub fn substitute_values(
    p: &MultiPoly<RationalField>,
    values: &[(String, Rational)],
) -> Result<MultiPoly<RationalField>> {
    let mut p = p.clone();
    for (name, v) in values {
        let i = p.vars().require(name)?;
        p = p.eval_var(i, v);
    }
    Ok(p)
}
