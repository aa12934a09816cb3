//! The extended Euclidean algorithm over an exact field: the Bézout coefficients of two
//! coprime polynomials, for the Hensel lifts (over Z/p in `hensel_p_adic` and
//! `algorithms::hensel_modular`, over Q in `multivariate`).

use crate::domain::Field;
use crate::error::{Error, Result};
use crate::poly::DensePoly;

/// `(s, t)` with `s·a + t·b = 1`, `deg s < deg b`, `deg t < deg a`, for coprime `a`, `b`.
///
/// # Errors
/// [`Error::Internal`] when `a` and `b` are not coprime (the callers lift factors that are
/// coprime by construction).
pub(crate) fn bezout<F: Field>(
    a: &DensePoly<F>,
    b: &DensePoly<F>,
) -> Result<(DensePoly<F>, DensePoly<F>)> {
    bezout_if_coprime(a, b)?
        .ok_or_else(|| Error::internal("Hensel lifting: the factors to lift are not coprime"))
}

/// As [`bezout`], with `None` when `a` and `b` are not coprime (for callers to whom that is
/// an answer, not a bug: a prime that makes two images share a root).
pub(crate) fn bezout_if_coprime<F: Field>(
    a: &DensePoly<F>,
    b: &DensePoly<F>,
) -> Result<Option<(DensePoly<F>, DensePoly<F>)>> {
    let ring = a.ring().clone();
    let (mut r0, mut r1) = (a.clone(), b.clone());
    let (mut s0, mut s1) = (
        DensePoly::constant(ring.clone(), ring.one()),
        DensePoly::zero(ring.clone()),
    );
    let (mut t0, mut t1) = (
        DensePoly::zero(ring.clone()),
        DensePoly::constant(ring.clone(), ring.one()),
    );
    while !r1.is_zero() {
        let (q, r) = r0.div_rem(&r1)?;
        r0 = std::mem::replace(&mut r1, r);
        let s2 = s0.sub(&q.mul(&s1));
        s0 = std::mem::replace(&mut s1, s2);
        let t2 = t0.sub(&q.mul(&t1));
        t0 = std::mem::replace(&mut t1, t2);
    }
    if r0.degree() != Some(0) {
        return Ok(None);
    }
    let inv = ring.try_inv(&r0.leading())?;
    Ok(Some((s0.scale(&inv), t0.scale(&inv))))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{Ring, Zp};

    #[test]
    fn bezout_coefficients_satisfy_the_identity() {
        let zp = Zp::new(101).unwrap();
        let poly = |c: &[i64]| DensePoly::new(zp, c.iter().map(|&k| zp.from_i64(k)).collect());
        let a = poly(&[1, 2, 0, 1]);
        let b = poly(&[5, 1, 1]);
        let (s, t) = bezout(&a, &b).unwrap();
        assert!(s.mul(&a).add(&t.mul(&b)).eq_exact(&poly(&[1])));
        assert!(s.degree() < b.degree() && t.degree() < a.degree());
        assert!(bezout(&a, &a).is_err());
    }
}
