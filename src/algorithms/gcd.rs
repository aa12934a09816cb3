//! Greatest common divisors and square-free decomposition of univariate polynomials over Q.
//!
//! * [`gcd_q`] — the GCD over Q (monic), dispatching to the method of choice; today that is
//!   [`gcd_primitive_prs`], the primitive remainder sequence over Z. (A later issue adds a
//!   modular GCD and an approximate GCD; they get their own names.)
//! * [`proves_squarefree_mod_p`] — a fast sufficient test for square-freeness: one GCD of
//!   `p` and `p'` modulo a 61-bit prime.
//! * [`squarefree_q`] — the square-free decomposition, dispatching to [`squarefree_yun`].
//!
//! # Why not Euclid over Q
//! The plain Euclidean algorithm over Q keeps every remainder with fully reduced rational
//! coefficients whose sizes grow exponentially with the number of steps. The primitive
//! remainder sequence works over Z: each pseudo-remainder is divided by its content (the GCD
//! of its coefficients), which keeps coefficient sizes bounded by those of the true
//! remainders up to a constant (Collins; Knuth TAOCP vol. 2, §4.6.1).

use crate::domain::{RationalField, ZeroTest};
use crate::error::{Error, Result};
use crate::poly::DensePoly;
use rug::{Integer, Rational};

/// The GCD over Q of two polynomials with rational coefficients, made monic (the zero
/// polynomial when both are zero).
///
/// # Algorithm
/// Dispatches to [`gcd_primitive_prs`].
///
/// ```
/// use hensel_lab::algorithms::gcd::gcd_q;
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::DensePoly;
/// use rug::Rational;
/// let lin = |n: i64, d: u32| DensePoly::new(RationalField, vec![Rational::from((-n, d)), 1.into()]);
/// let a = lin(1, 2).mul(&lin(1, 2)).mul(&lin(-3, 1)); // (x - 1/2)^2 (x + 3)
/// let b = lin(1, 2).mul(&lin(7, 1)).scale(&Rational::from(6)); // 6 (x - 1/2)(x - 7)
/// assert_eq!(gcd_q(&a, &b).to_string(), "x - 1/2");
/// ```
pub fn gcd_q(
    a: &DensePoly<RationalField>,
    b: &DensePoly<RationalField>,
) -> DensePoly<RationalField> {
    gcd_primitive_prs(a, b)
}

/// The GCD over Q by the primitive remainder sequence over Z, made monic.
///
/// # Algorithm
/// Both inputs are scaled to primitive integer polynomials (denominators cleared, content
/// removed). Then, with `deg a ≥ deg b`, repeat `a, b ← b, pp(prem(a, b))` until `b = 0`, where
/// `prem` is the pseudo-remainder (`lc(b)^k · a = q·b + r`) and `pp` divides by the content.
/// By Gauss's lemma the last non-zero `a` is the GCD over Z up to a constant, hence over Q up
/// to a unit; it is returned divided by its leading coefficient. O(deg a · deg b) integer
/// operations on coefficients of bounded size.
///
/// `gcd(a, 0) = monic(a)`, and `gcd(0, 0) = 0`.
pub fn gcd_primitive_prs(
    a: &DensePoly<RationalField>,
    b: &DensePoly<RationalField>,
) -> DensePoly<RationalField> {
    let (mut f, mut g) = (integer_primitive(a), integer_primitive(b));
    if f.len() < g.len() {
        std::mem::swap(&mut f, &mut g);
    }
    if f.is_empty() {
        return DensePoly::zero(RationalField);
    }
    while !g.is_empty() {
        if g.len() == 1 {
            // a non-zero constant divides everything: the GCD is 1
            return DensePoly::constant(RationalField, Rational::from(1));
        }
        let r = primitive(pseudo_remainder(&f, &g));
        f = g;
        g = r;
    }
    monic_from_integers(&f)
}

/// A sufficient test for square-freeness: `true` proves that `p` has no repeated factor over
/// Q (hence over C); `false` means "not proven" (a repeated factor, or an unlucky prime).
///
/// # Algorithm
/// Write `p = c·f` with `f` a primitive integer polynomial. Choose a 61-bit prime `P` (first
/// the Mersenne prime 2^61 − 1) that does not divide `lc(f)`; then `deg(f mod P) = deg f` and
/// `deg(f' mod P) = deg f − 1`. If `gcd(f mod P, f' mod P) = 1` then `f` is square-free: a
/// repeated factor `g²` of `f` over Z (Gauss's lemma) has `lc(g) | lc(f)`, so `g mod P` has
/// positive degree and divides both reductions. One Euclidean GCD over `Z/P` (u64 arithmetic
/// with u128 products): O(deg² ) word operations. Every modular inverse is verified, so even a
/// composite modulus could not produce a wrong `true`.
///
/// ```
/// use hensel_lab::algorithms::gcd::proves_squarefree_mod_p;
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::DensePoly;
/// use rug::Rational;
/// let q = RationalField;
/// // x^3 - 2x + 1/7
/// let p = DensePoly::new(q, vec![Rational::from((1, 7)), (-2).into(), 0.into(), 1.into()]);
/// assert!(proves_squarefree_mod_p(&p));
/// // (x - 1)^2 (x + 1) = x^3 - x^2 - x + 1
/// let r = DensePoly::new(q, vec![1.into(), (-1).into(), (-1).into(), 1.into()]);
/// assert!(!proves_squarefree_mod_p(&r));
/// ```
pub fn proves_squarefree_mod_p(p: &DensePoly<RationalField>) -> bool {
    let f = integer_primitive(p);
    let n = match f.len().checked_sub(1) {
        Some(n) => n,
        None => return false, // the zero polynomial is not square-free
    };
    if n <= 1 {
        return true;
    }
    for modulus in modular_primes() {
        let m = Integer::from(modulus);
        if Integer::from(&f[n] % &m) == 0 {
            continue;
        }
        let fp: Vec<u64> = f.iter().map(|c| reduce(c, &m)).collect();
        let dp: Vec<u64> = fp
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, &c)| mul_mod(c, k as u64 % modulus, modulus))
            .collect();
        return matches!(gcd_mod(fp, dp, modulus), Some(g) if g.len() == 1);
    }
    false
}

/// The square-free decomposition over Q: factors `f_i` (monic, pairwise coprime, square-free,
/// non-constant) with multiplicities `i`, such that `p / lc(p) = ∏ f_i^i`. A constant gives an
/// empty list.
///
/// # Algorithm
/// Dispatches to [`squarefree_yun`].
///
/// # Errors
/// [`Error::InvalidInput`] for the zero polynomial.
pub fn squarefree_q(
    p: &DensePoly<RationalField>,
) -> Result<Vec<(DensePoly<RationalField>, usize)>> {
    squarefree_yun(p)
}

/// Yun's square-free decomposition over Q (see [`squarefree_q`] for the result).
///
/// # Algorithm
/// First the modular test [`proves_squarefree_mod_p`]: when it succeeds, `[(monic p, 1)]`.
/// Otherwise Yun (1976): `a₀ = gcd(p, p')`, `b₁ = p/a₀`, `c₁ = p'/a₀`, `d₁ = c₁ − b₁'`; then for
/// `i = 1, 2, …` while `deg bᵢ > 0`: `aᵢ = gcd(bᵢ, dᵢ)`, `bᵢ₊₁ = bᵢ/aᵢ`, `cᵢ₊₁ = dᵢ/aᵢ`,
/// `dᵢ₊₁ = cᵢ₊₁ − bᵢ₊₁'`; `aᵢ` is the product of the roots of multiplicity exactly `i`. All
/// divisions are exact over Q; GCDs by [`gcd_q`].
///
/// # Errors
/// [`Error::InvalidInput`] for the zero polynomial.
///
/// ```
/// use hensel_lab::algorithms::gcd::squarefree_yun;
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::DensePoly;
/// use rug::Rational;
/// let q = RationalField;
/// let poly = |c: &[i64]| DensePoly::new(q, c.iter().map(|&k| Rational::from(k)).collect());
/// // 3 (x - 1)^3 (x + 2) (x^2 + 1)
/// let p = poly(&[-1, 3, -3, 1]).mul(&poly(&[2, 1])).mul(&poly(&[1, 0, 1])).scale(&3.into());
/// let f = squarefree_yun(&p).unwrap();
/// assert_eq!(f.len(), 2);
/// assert_eq!((f[0].0.to_string(), f[0].1), ("x^3 + 2*x^2 + x + 2".to_string(), 1));
/// assert_eq!((f[1].0.to_string(), f[1].1), ("x - 1".to_string(), 3));
/// ```
pub fn squarefree_yun(
    p: &DensePoly<RationalField>,
) -> Result<Vec<(DensePoly<RationalField>, usize)>> {
    if p.is_zero() {
        return Err(Error::invalid(
            "square-free decomposition of the zero polynomial",
        ));
    }
    let f = p.monic()?;
    if f.degree() == Some(0) {
        return Ok(Vec::new());
    }
    if proves_squarefree_mod_p(&f) {
        return Ok(vec![(f, 1)]);
    }
    let exact = ZeroTest::EXACT;
    let df = f.derivative();
    let a0 = gcd_q(&f, &df);
    let mut b = f.exact_div(&a0, &exact)?;
    let c = df.exact_div(&a0, &exact)?;
    let mut d = c.sub(&b.derivative());
    let mut out = Vec::new();
    let mut i = 1usize;
    while b.degree().is_some_and(|deg| deg > 0) {
        let a = gcd_q(&b, &d);
        b = b.exact_div(&a, &exact)?;
        let c = d.exact_div(&a, &exact)?;
        d = c.sub(&b.derivative());
        if a.degree().is_some_and(|deg| deg > 0) {
            out.push((a, i));
        }
        i += 1;
    }
    Ok(out)
}

/// The primitive integer polynomial with the same roots (positive leading coefficient; empty
/// for zero).
fn integer_primitive(p: &DensePoly<RationalField>) -> Vec<Integer> {
    if p.is_zero() {
        return Vec::new();
    }
    let mut lcm = Integer::from(1);
    for c in p.coeffs() {
        lcm.lcm_mut(c.denom());
    }
    let ints: Vec<Integer> = p
        .coeffs()
        .iter()
        .map(|c| c.numer() * Integer::from(&lcm / c.denom()))
        .collect();
    primitive(ints)
}

/// Divides by the content and makes the leading coefficient positive; strips trailing zeros.
fn primitive(mut v: Vec<Integer>) -> Vec<Integer> {
    while v.last().is_some_and(|c| *c == 0) {
        v.pop();
    }
    let Some(last) = v.last() else {
        return v;
    };
    let mut content = Integer::new();
    for c in &v {
        content.gcd_mut(c);
        if content == 1 {
            break;
        }
    }
    if *last < 0 {
        content = -content;
    }
    if content != 1 {
        for c in &mut v {
            c.div_exact_mut(&content);
        }
    }
    v
}

/// The pseudo-remainder of `a` by `b` over Z, up to a non-zero constant factor (which the
/// caller removes with [`primitive`]). Requires `b` non-zero.
fn pseudo_remainder(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    let db = b.len() - 1;
    let lc = &b[db];
    let mut r = a.to_vec();
    while r.len() > db {
        let dr = r.len() - 1;
        let s = r[dr].clone();
        // r ← lc·r − s·x^(dr−db)·b ; the top coefficient cancels exactly
        for c in r.iter_mut() {
            *c *= lc;
        }
        for (j, bj) in b.iter().enumerate() {
            r[dr - db + j] -= Integer::from(&s * bj);
        }
        r.pop();
        while r.last().is_some_and(|c| *c == 0) {
            r.pop();
        }
        // keep sizes in check: any constant factor may be removed
        if r.len() > db && r.len() % 8 == 0 {
            r = primitive(r);
        }
    }
    r
}

fn monic_from_integers(f: &[Integer]) -> DensePoly<RationalField> {
    let lead = f.last().cloned().unwrap_or_else(|| Integer::from(1));
    DensePoly::new(
        RationalField,
        f.iter()
            .map(|c| Rational::from((c.clone(), lead.clone())))
            .collect(),
    )
}

/// 61-bit moduli for the modular test: the Mersenne prime 2^61 − 1, then primes found by
/// GMP's `nextprime` (their use is safe even if one were composite; see
/// [`proves_squarefree_mod_p`]).
fn modular_primes() -> impl Iterator<Item = u64> {
    let mersenne = (1u64 << 61) - 1;
    std::iter::once(mersenne).chain((1..6u64).map(move |i| {
        let start = Integer::from((1u64 << 60) + i * (1u64 << 56));
        start.next_prime().to_u64().unwrap_or(mersenne)
    }))
}

fn reduce(c: &Integer, m: &Integer) -> u64 {
    // a non-negative remainder < m < 2^61
    let mut r = Integer::from(c % m);
    if r < 0 {
        r += m;
    }
    r.to_u64().unwrap_or(0)
}

fn mul_mod(a: u64, b: u64, m: u64) -> u64 {
    ((a as u128 * b as u128) % m as u128) as u64
}

fn sub_mod(a: u64, b: u64, m: u64) -> u64 {
    if a >= b { a - b } else { a + (m - b) }
}

fn pow_mod(mut a: u64, mut e: u64, m: u64) -> u64 {
    let mut r = 1u64 % m;
    while e > 0 {
        if e & 1 == 1 {
            r = mul_mod(r, a, m);
        }
        a = mul_mod(a, a, m);
        e >>= 1;
    }
    r
}

/// A verified inverse (None when `a` is not invertible by Fermat's formula).
fn inv_mod(a: u64, m: u64) -> Option<u64> {
    let x = pow_mod(a, m - 2, m);
    (mul_mod(a, x, m) == 1).then_some(x)
}

fn trim_mod(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

/// Monic GCD over Z/m by Euclid; `None` if a leading coefficient is not invertible.
fn gcd_mod(mut a: Vec<u64>, mut b: Vec<u64>, m: u64) -> Option<Vec<u64>> {
    trim_mod(&mut a);
    trim_mod(&mut b);
    while !b.is_empty() {
        let inv = inv_mod(*b.last()?, m)?;
        let db = b.len() - 1;
        while a.len() > db {
            let da = a.len() - 1;
            let q = mul_mod(a[da], inv, m);
            for (j, &bj) in b.iter().enumerate() {
                let t = mul_mod(q, bj, m);
                a[da - db + j] = sub_mod(a[da - db + j], t, m);
            }
            trim_mod(&mut a);
        }
        std::mem::swap(&mut a, &mut b);
    }
    let inv = inv_mod(*a.last()?, m)?;
    Some(a.iter().map(|&c| mul_mod(c, inv, m)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::Ring;

    fn from_roots(roots: &[(i64, u32)]) -> DensePoly<RationalField> {
        let q = RationalField;
        let mut p = DensePoly::constant(q, q.one());
        for &(n, d) in roots {
            let lin = DensePoly::new(q, vec![Rational::from((-n, d)), q.one()]);
            p = p.mul(&lin);
        }
        p
    }

    #[test]
    fn gcd_of_products_is_the_common_part() {
        let a = from_roots(&[(1, 2), (3, 1), (3, 1), (-5, 7)]);
        let b = from_roots(&[(3, 1), (-5, 7), (11, 3)]);
        let g = gcd_q(&a, &b);
        assert!(g.eq_exact(&from_roots(&[(3, 1), (-5, 7)])));
        assert!(gcd_q(&a, &DensePoly::zero(RationalField)).eq_exact(&a.monic().unwrap()));
        assert!(
            gcd_q(
                &DensePoly::zero(RationalField),
                &DensePoly::zero(RationalField)
            )
            .is_zero()
        );
        let one = gcd_q(&from_roots(&[(1, 1)]), &from_roots(&[(2, 1)]));
        assert_eq!(one.degree(), Some(0));
    }

    #[test]
    fn modular_test_is_sound() {
        assert!(proves_squarefree_mod_p(&from_roots(&[
            (1, 2),
            (1, 3),
            (-4, 1)
        ])));
        assert!(!proves_squarefree_mod_p(&from_roots(&[
            (1, 2),
            (1, 2),
            (-4, 1)
        ])));
        assert!(!proves_squarefree_mod_p(&DensePoly::zero(RationalField)));
    }

    #[test]
    fn yun_multiplicities() {
        let p = from_roots(&[(1, 1), (1, 1), (1, 1), (2, 3), (2, 3), (-1, 5), (7, 1)])
            .scale(&Rational::from((-9, 4)));
        let f = squarefree_yun(&p).unwrap();
        assert_eq!(f.len(), 3);
        assert!(f[0].0.eq_exact(&from_roots(&[(-1, 5), (7, 1)])) && f[0].1 == 1);
        assert!(f[1].0.eq_exact(&from_roots(&[(2, 3)])) && f[1].1 == 2);
        assert!(f[2].0.eq_exact(&from_roots(&[(1, 1)])) && f[2].1 == 3);
        assert!(squarefree_yun(&DensePoly::zero(RationalField)).is_err());
        assert!(squarefree_yun(&from_roots(&[])).unwrap().is_empty());
    }
}
