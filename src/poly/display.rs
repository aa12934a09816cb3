//! Printing sums of terms in the text syntax read by [`super::parse`].
//!
//! A term is a coefficient and a monomial string (`""` for 1). Signs are pulled out
//! (`x - 3`, not `x + -3`); unit coefficients are omitted (`x^2`, `-y`); coefficients that are
//! not a single factor (a polynomial coefficient with several terms) are parenthesised.

use crate::domain::Ring;
use std::fmt;

/// Writes `Σ c·m` for the terms in the order given (the caller chooses the order); writes
/// `0` for an empty sum.
pub(crate) fn write_sum<'a, R: Ring>(
    f: &mut fmt::Formatter<'_>,
    ring: &R,
    terms: impl Iterator<Item = (&'a R::Element, String)>,
) -> fmt::Result
where
    R::Element: 'a,
{
    let mut first = true;
    for (c, mono) in terms {
        let negative = ring.is_negative_for_display(c);
        let abs = if negative { ring.neg(c) } else { c.clone() };
        match (first, negative) {
            (true, true) => write!(f, "-")?,
            (true, false) => {}
            (false, true) => write!(f, " - ")?,
            (false, false) => write!(f, " + ")?,
        }
        first = false;
        if mono.is_empty() {
            write_factor(f, ring, &abs)?;
        } else if ring.is_one(&abs) {
            write!(f, "{mono}")?;
        } else {
            write_factor(f, ring, &abs)?;
            write!(f, "*{mono}")?;
        }
    }
    if first {
        write!(f, "0")?;
    }
    Ok(())
}

fn write_factor<R: Ring>(f: &mut fmt::Formatter<'_>, ring: &R, c: &R::Element) -> fmt::Result {
    if ring.is_atomic_for_display(c) {
        ring.fmt_element(c, f)
    } else {
        write!(f, "(")?;
        ring.fmt_element(c, f)?;
        write!(f, ")")
    }
}

/// `x^2*y` for exponents `[2, 1]` and names `[x, y]`; `""` for the unit monomial.
///
/// ```
/// use hensel_lab::poly::display_monomial;
/// assert_eq!(display_monomial(&["x".into(), "y".into()], &[2, 1]), "x^2*y");
/// ```
pub fn monomial_string(names: &[String], exps: &[u32]) -> String {
    let mut out = String::new();
    for (name, &e) in names.iter().zip(exps) {
        if e == 0 {
            continue;
        }
        if !out.is_empty() {
            out.push('*');
        }
        out.push_str(name);
        if e > 1 {
            out.push('^');
            out.push_str(&e.to_string());
        }
    }
    out
}
