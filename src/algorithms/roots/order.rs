//! The canonical order of reported roots, the same at every precision: real roots ascending,
//! then the non-real ones by real part, each conjugate pair with the negative imaginary part
//! first.
//!
//! A root finder at f64 and one at 1000 bits return centres that differ in the last digits, so
//! an order by the raw centres (real part, then imaginary part) can swap two conjugates whose
//! computed real parts differ by an ulp. The order here compares centres only where their
//! discs tell them apart: two discs whose real-part intervals `[re − r, re + r]` overlap (a
//! conjugate pair always does: both contain the same real part) have the same place along the
//! real axis and are ordered by `|im|`, then by the sign of `im`.

use super::Root;
use crate::domain::Magnitude;
use rug::Float;
use std::cmp::Ordering;

/// True when the disc is placed among the real roots: proved real, or the disc meets the real
/// axis (`|im| ≤ r`: an unresolved cluster around a real multiple root, say).
fn on_real_axis(r: &Root) -> bool {
    r.is_real || r.radius.cmp_abs_float(&r.im) != Some(Ordering::Less)
}

/// `(x − r, x + r)` at a little above the precision of `x` (an ordering aid, not a bound).
fn interval(x: &Float, r: Magnitude) -> (Float, Float) {
    let prec = x.prec().saturating_add(64).min(rug::float::prec_max());
    let rf = r.to_float_up(53);
    (
        Float::with_val(prec, x - &rf),
        Float::with_val(prec, x + &rf),
    )
}

/// Splits `items` (already sorted by `key`) into maximal runs whose intervals
/// `key ± radius` overlap in a chain.
fn chains(items: Vec<&Root>, key: impl Fn(&Root) -> Float) -> Vec<Vec<&Root>> {
    let mut out: Vec<Vec<&Root>> = Vec::new();
    let mut hi: Option<Float> = None;
    for r in items {
        let (lo, up) = interval(&key(r), r.radius);
        match (&mut hi, out.last_mut()) {
            (Some(h), Some(run)) if lo <= *h => {
                run.push(r);
                if up > *h {
                    *h = up;
                }
            }
            _ => {
                out.push(vec![r]);
                hi = Some(up);
            }
        }
    }
    out
}

fn by_float(a: &Float, b: &Float) -> Ordering {
    a.total_cmp(b)
}

/// Sorts roots into the canonical order: real roots (proved real, or discs meeting the real
/// axis) ascending; then the others by real part, where discs whose real parts cannot be told
/// apart (overlapping intervals) go by `|im|` and a conjugate pair puts its negative imaginary
/// part first.
///
/// The result depends only on the set of discs, not on the order they come in.
///
/// ```
/// use hensel_lab::algorithms::roots::roots_exact;
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::DensePoly;
/// // (x + 1)(x^2 − 2x + 5)(x − 3): roots −1, 3, 1 − 2i, 1 + 2i
/// let p = DensePoly::new(RationalField, [-15, -4, 6, -4, 1].iter().map(|&c| c.into()).collect());
/// let set = roots_exact(&p, 20).unwrap();
/// let order: Vec<(f64, f64)> = set.roots.iter().map(|r| (r.re.to_f64(), r.im.to_f64())).collect();
/// assert_eq!(order, vec![(-1.0, 0.0), (3.0, 0.0), (1.0, -2.0), (1.0, 2.0)]);
/// ```
pub fn sort_canonical(roots: &mut Vec<Root>) {
    let (mut real, mut complex): (Vec<Root>, Vec<Root>) =
        std::mem::take(roots).into_iter().partition(on_real_axis);
    real.sort_by(|a, b| by_float(&a.re, &b.re).then(by_float(&a.im, &b.im)));
    complex.sort_by(|a, b| by_float(&a.re, &b.re).then(by_float(&a.im, &b.im)));
    let mut order: Vec<usize> = Vec::with_capacity(complex.len());
    let index = |r: &Root| {
        complex
            .iter()
            .position(|c| std::ptr::eq(c, r))
            .unwrap_or_else(|| unreachable!("a root of the list"))
    };
    for run in chains(complex.iter().collect(), |r| r.re.clone()) {
        let abs_im = |r: &Root| Float::with_val(r.im.prec(), r.im.abs_ref());
        let mut run = run;
        run.sort_by(|a, b| by_float(&abs_im(a), &abs_im(b)).then(by_float(&a.re, &b.re)));
        for mut level in chains(run, abs_im) {
            level.sort_by(|a, b| {
                let neg = |r: &Root| !r.im.is_sign_negative();
                neg(a)
                    .cmp(&neg(b))
                    .then(by_float(&a.re, &b.re))
                    .then(by_float(&a.im, &b.im))
            });
            order.extend(level.into_iter().map(index));
        }
    }
    let mut slots: Vec<Option<Root>> = complex.into_iter().map(Some).collect();
    real.extend(order.into_iter().filter_map(|i| slots[i].take()));
    *roots = real;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algorithms::roots::RootKind;

    fn root(re: f64, im: f64, r: f64, is_real: bool) -> Root {
        Root {
            re: Float::with_val(53, re),
            im: Float::with_val(53, im),
            radius: Magnitude::from_f64(r),
            multiplicity: 1,
            kind: RootKind::Isolated,
            is_real,
            certified_digits: 10.0,
            certified: true,
        }
    }

    fn listed(v: &[Root]) -> Vec<(f64, f64)> {
        v.iter().map(|r| (r.re.to_f64(), r.im.to_f64())).collect()
    }

    #[test]
    fn conjugates_with_unequal_computed_real_parts_keep_their_order() {
        // a pair 1 ± 2i whose computed real parts differ in the last bit, the "+" one smaller
        let a = 1.0 - f64::EPSILON;
        let mut v = vec![
            root(1.0, -2.0, 1e-14, false),
            root(a, 2.0, 1e-14, false),
            root(5.0, 0.0, 1e-14, true),
            root(-7.0, 0.0, 1e-14, true),
            root(0.5, 1.0, 1e-14, false),
            root(0.5, -1.0, 1e-14, false),
        ];
        sort_canonical(&mut v);
        assert_eq!(
            listed(&v),
            vec![
                (-7.0, 0.0),
                (5.0, 0.0),
                (0.5, -1.0),
                (0.5, 1.0),
                (1.0, -2.0),
                (a, 2.0)
            ]
        );
        // the same set in another order gives the same list
        let mut w = v.clone();
        w.reverse();
        sort_canonical(&mut w);
        assert_eq!(listed(&w), listed(&v));
    }

    #[test]
    fn pairs_with_the_same_real_part_go_by_imaginary_size() {
        // ±i and ±2i (x^4 + 5x^2 + 4), centres off by an ulp in the real part
        let e = f64::EPSILON;
        let mut v = vec![
            root(e, 2.0, 1e-13, false),
            root(-e, -1.0, 1e-13, false),
            root(0.0, -2.0, 1e-13, false),
            root(e, 1.0, 1e-13, false),
        ];
        sort_canonical(&mut v);
        assert_eq!(
            listed(&v),
            vec![(-e, -1.0), (e, 1.0), (0.0, -2.0), (e, 2.0)]
        );
    }

    #[test]
    fn clusters_meeting_the_real_axis_are_listed_with_the_real_roots() {
        let mut v = vec![
            root(0.0, 3.0, 1e-10, false),
            root(1.0, 1e-17, 1e-5, false),
            root(-1.0, 0.0, 0.0, true),
        ];
        sort_canonical(&mut v);
        assert_eq!(listed(&v), vec![(-1.0, 0.0), (1.0, 1e-17), (0.0, 3.0)]);
    }
}
