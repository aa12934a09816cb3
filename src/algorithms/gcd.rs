//! Greatest common divisors and square-free decomposition of univariate polynomials over Q.
//!
//! * [`gcd_q`] — the GCD over Q (monic), dispatching to the method of choice; today that is
//!   [`gcd_primitive_prs`], the primitive remainder sequence over Z. (A later issue adds a
//!   modular GCD and an approximate GCD; they get their own names.)
//! * [`proves_squarefree_mod_p`] — a fast sufficient test for square-freeness: one GCD of
//!   `p` and `p'` modulo a 61-bit prime.
//! * [`squarefree_q`] — the square-free decomposition, dispatching to [`squarefree_yun`]
//!   (small degrees) or [`squarefree_yun_modular`].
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
/// Yun's algorithm: up to degree [`SQUAREFREE_PRS_MAX_DEGREE`] with the primitive remainder
/// sequence ([`squarefree_yun`], fastest on small inputs), above with modular GCDs
/// ([`squarefree_yun_modular`]; the PRS's coefficient growth makes it orders of magnitude
/// slower there: 0.4 s against 2.5 ms at degree 200). Both give the same decomposition.
///
/// # Errors
/// [`Error::InvalidInput`] for the zero polynomial.
pub fn squarefree_q(
    p: &DensePoly<RationalField>,
) -> Result<Vec<(DensePoly<RationalField>, usize)>> {
    if p.degree().is_some_and(|d| d > SQUAREFREE_PRS_MAX_DEGREE) {
        squarefree_yun_modular(p)
    } else {
        squarefree_yun(p)
    }
}

/// The degree up to which [`squarefree_q`] uses the primitive remainder sequence.
pub const SQUAREFREE_PRS_MAX_DEGREE: usize = 60;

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
/// For odd `m < 2^62` the loop runs in Montgomery form (no 128-bit division).
fn gcd_mod(mut a: Vec<u64>, mut b: Vec<u64>, m: u64) -> Option<Vec<u64>> {
    if m % 2 == 1 && m < 1 << 62 {
        return gcd_mod_montgomery(a, b, m);
    }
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

fn gcd_mod_montgomery(a: Vec<u64>, b: Vec<u64>, m: u64) -> Option<Vec<u64>> {
    let f = crate::matrix::modular::Mont::new(m);
    let mut a: Vec<u64> = a.iter().map(|&c| f.to_mont(c)).collect();
    let mut b: Vec<u64> = b.iter().map(|&c| f.to_mont(c)).collect();
    trim_mod(&mut a);
    trim_mod(&mut b);
    let inverse = |x: u64| {
        // in Montgomery form; `None` for a non-unit (m not prime)
        let y = f.inv(x);
        (f.mul(x, y) == f.one()).then_some(y)
    };
    while !b.is_empty() {
        let inv = inverse(*b.last()?)?;
        let db = b.len() - 1;
        while a.len() > db {
            let da = a.len() - 1;
            let q = f.mul(a[da], inv);
            for (j, &bj) in b.iter().enumerate() {
                a[da - db + j] = f.sub(a[da - db + j], f.mul(q, bj));
            }
            trim_mod(&mut a);
        }
        std::mem::swap(&mut a, &mut b);
    }
    let inv = inverse(*a.last()?)?;
    Some(a.iter().map(|&c| f.from_mont(f.mul(c, inv))).collect())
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

// ---------------------------------------------------------------------------------------
// Modular GCD, Yun over Z, multivariate GCD (issue 5)
// ---------------------------------------------------------------------------------------

use crate::poly::MultiPoly;

/// The GCD over Q by the modular algorithm (Brown / Collins), made monic; the same result as
/// [`gcd_primitive_prs`] (`gcd(a, 0) = monic(a)`, `gcd(0, 0) = 0`).
///
/// # Algorithm
/// Both inputs are made primitive integer polynomials `f`, `g`; `γ = gcd(lc f, lc g)`. For
/// 62-bit primes `P` not dividing `lc(f)·lc(g)`, the monic GCD `h_P` of `f mod P` and `g mod P`
/// is computed by Euclid over `Z/P` (u64 words, u128 products). Its degree is at least the
/// true degree; a smaller degree than seen so far discards the earlier primes (they were
/// unlucky), a larger one discards this prime. The images `γ·h_P` are combined by Chinese
/// remaindering (Garner) into a polynomial with coefficients modulo `M = ∏ P` in the
/// symmetric range. When one more prime leaves that image unchanged, its primitive part is
/// tested by exact trial division of `f` and `g` over Z; it is returned when it divides both
/// (then it *is* the GCD: it divides both and has the degree of every modular image, which is
/// at least the true degree). Cost: O(deg²) word operations per prime and O(deg · deg h)
/// big-integer operations for the test; the number of primes is about the bit size of
/// `γ·gcd` over 62 (Mignotte's bound bounds it a priori). Reference: Geddes, Czapor, Labahn,
/// *Algorithms for Computer Algebra*, §7.4; von zur Gathen–Gerhard, *Modern Computer Algebra*,
/// §6.7.
///
/// ```
/// use hensel_lab::algorithms::gcd::{gcd_modular, gcd_primitive_prs};
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::DensePoly;
/// use rug::Rational;
/// let poly = |c: &[i64]| DensePoly::new(RationalField, c.iter().map(|&k| Rational::from(k)).collect());
/// let a = poly(&[-1, 0, 1]).mul(&poly(&[3, 7, 2])); // (x^2 - 1)(2x^2 + 7x + 3)
/// let b = poly(&[1, 1]).mul(&poly(&[5, 0, 0, 1]));  // (x + 1)(x^3 + 5)
/// assert_eq!(gcd_modular(&a, &b).to_string(), "x + 1");
/// assert!(gcd_modular(&a, &b).eq_exact(&gcd_primitive_prs(&a, &b)));
/// ```
pub fn gcd_modular(
    a: &DensePoly<RationalField>,
    b: &DensePoly<RationalField>,
) -> DensePoly<RationalField> {
    let (f, g) = (integer_primitive(a), integer_primitive(b));
    if f.is_empty() && g.is_empty() {
        return DensePoly::zero(RationalField);
    }
    monic_from_integers(&gcd_modular_z(&f, &g))
}

/// The primitive GCD (positive leading coefficient) of two integer polynomials, low degree
/// first; empty only when both are zero. See [`gcd_modular`].
fn gcd_modular_z(f: &[Integer], g: &[Integer]) -> Vec<Integer> {
    let (mut f, mut g) = (primitive(f.to_vec()), primitive(g.to_vec()));
    if f.len() < g.len() {
        std::mem::swap(&mut f, &mut g);
    }
    if g.is_empty() {
        return f;
    }
    if g.len() == 1 {
        return vec![Integer::from(1)];
    }
    if f == g {
        return f;
    }
    let lf = f[f.len() - 1].clone();
    let lg = g[g.len() - 1].clone();
    let gamma = Integer::from(lf.gcd_ref(&lg));
    let lead_product = Integer::from(&lf * &lg);
    let mut image: Vec<Integer> = Vec::new(); // γ·gcd modulo `modulus`, symmetric range
    let mut modulus = Integer::from(1);
    let mut degree = usize::MAX;
    let mut stable_candidate: Option<Vec<Integer>> = None;
    for p in crt_primes() {
        let pi = Integer::from(p);
        if Integer::from(&lead_product % &pi) == 0 {
            continue;
        }
        let fp: Vec<u64> = f.iter().map(|c| reduce(c, &pi)).collect();
        let gp: Vec<u64> = g.iter().map(|c| reduce(c, &pi)).collect();
        let Some(hp) = gcd_mod(fp, gp, p) else {
            continue;
        };
        let dp = hp.len() - 1;
        if dp == 0 {
            return vec![Integer::from(1)];
        }
        if dp > degree {
            continue; // unlucky prime
        }
        let gam = reduce(&gamma, &pi);
        let scaled: Vec<u64> = hp.iter().map(|&c| mul_mod(c, gam, p)).collect();
        if dp < degree {
            // every earlier prime was unlucky
            degree = dp;
            modulus = pi;
            image = scaled
                .iter()
                .map(|&c| symmetric(Integer::from(c), &modulus))
                .collect();
            stable_candidate = None;
            continue;
        }
        let combined = crt_combine(&image, &modulus, &scaled, p);
        modulus *= p;
        let unchanged = combined == image;
        image = combined;
        if unchanged {
            let cand = primitive(image.clone());
            if stable_candidate.as_ref() == Some(&cand) {
                continue; // already tested and failed; wait for more primes
            }
            if cand.len() == degree + 1
                && divides_z(&cand, &f).is_some()
                && divides_z(&cand, &g).is_some()
            {
                return cand;
            }
            stable_candidate = Some(cand);
        }
    }
    // the prime supply is practically unbounded; fall back to the PRS if it ever ends
    let fq = monic_from_integers(&f);
    let gq = monic_from_integers(&g);
    integer_primitive(&gcd_primitive_prs(&fq, &gq))
}

/// An endless supply of 62-bit primes (`nextprime` from a moving start), for CRT.
fn crt_primes() -> impl Iterator<Item = u64> {
    let mut next = Integer::from(1u64 << 62) - Integer::from(1u64 << 40);
    std::iter::from_fn(move || {
        next.next_prime_mut();
        next.to_u64()
    })
}

/// The representative of `x mod m` in `(−m/2, m/2]`.
fn symmetric(x: Integer, m: &Integer) -> Integer {
    let mut r = x % m;
    if r < 0 {
        r += m;
    }
    let half = Integer::from(m >> 1);
    if r > half { r - m } else { r }
}

/// Garner's step: the polynomial `≡ image (mod m)` and `≡ residue (mod p)`, in the symmetric
/// range modulo `m·p`.
fn crt_combine(image: &[Integer], m: &Integer, residue: &[u64], p: u64) -> Vec<Integer> {
    let pi = Integer::from(p);
    let m_mod_p = reduce(m, &pi);
    let inv = inv_mod(m_mod_p, p).unwrap_or(0);
    let mp = Integer::from(m * &pi);
    residue
        .iter()
        .enumerate()
        .map(|(i, &r)| {
            let h = image.get(i).cloned().unwrap_or_default();
            let hp = reduce(&h, &pi);
            let t = mul_mod(sub_mod(r, hp, p), inv, p);
            symmetric(h + Integer::from(m * t), &mp)
        })
        .collect()
}

/// Exact division over Z: `Some(q)` with `a = q·d` (integer coefficients), else `None`.
/// `d` must be non-zero.
fn divides_z(d: &[Integer], a: &[Integer]) -> Option<Vec<Integer>> {
    let dd = d.len().checked_sub(1)?;
    if a.is_empty() {
        return Some(Vec::new());
    }
    if a.len() < d.len() {
        return None;
    }
    let lead = &d[dd];
    let mut r = a.to_vec();
    let mut q = vec![Integer::new(); a.len() - dd];
    for k in (0..q.len()).rev() {
        let top = &r[k + dd];
        if *top != 0 {
            if !top.is_divisible(lead) {
                return None;
            }
            let c = Integer::from(top.div_exact_ref(lead));
            for (j, dj) in d.iter().enumerate() {
                r[k + j] -= &c * dj; // GMP submul, no temporary
            }
            q[k] = c;
        }
    }
    if r.iter().any(|c| *c != 0) {
        return None;
    }
    Some(q)
}

fn derivative_z(f: &[Integer]) -> Vec<Integer> {
    f.iter()
        .enumerate()
        .skip(1)
        .map(|(k, c)| Integer::from(c * k as u64))
        .collect()
}

fn sub_z(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    let n = a.len().max(b.len());
    let mut out: Vec<Integer> = (0..n)
        .map(|i| {
            let x = a.get(i).cloned().unwrap_or_default();
            match b.get(i) {
                Some(y) => x - y,
                None => x,
            }
        })
        .collect();
    while out.last().is_some_and(|c| *c == 0) {
        out.pop();
    }
    out
}

/// Yun's square-free decomposition over Q computed over Z with [`gcd_modular`]: the same
/// result as [`squarefree_yun`] (monic, pairwise coprime, square-free, non-constant factors
/// `f_i` with multiplicities `i`, `p / lc(p) = ∏ f_i^i`), usually much faster on large inputs.
///
/// # Algorithm
/// First the modular test [`proves_squarefree_mod_p`]. Otherwise Yun (1976) on the primitive
/// integer polynomial `f` of `p`: `a₀ = gcd(f, f')`, `b₁ = f/a₀`, `c₁ = f'/a₀`,
/// `d₁ = c₁ − b₁'`, then `aᵢ = gcd(bᵢ, dᵢ)`, `bᵢ₊₁ = bᵢ/aᵢ`, `cᵢ₊₁ = dᵢ/aᵢ`,
/// `dᵢ₊₁ = cᵢ₊₁ − bᵢ₊₁'`. Every GCD is primitive, so by Gauss's lemma every division is an
/// exact division over Z (integer trial division, no rational arithmetic). GCDs by the
/// modular algorithm; total cost dominated by the GCDs: O(deg²) word operations per prime.
///
/// # Errors
/// [`Error::InvalidInput`] for the zero polynomial; [`Error::NotDivisible`] if an exact
/// division fails (impossible for a correct GCD; reported rather than hidden).
///
/// ```
/// use hensel_lab::algorithms::gcd::{squarefree_yun, squarefree_yun_modular};
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::DensePoly;
/// use rug::Rational;
/// let poly = |c: &[i64]| DensePoly::new(RationalField, c.iter().map(|&k| Rational::from(k)).collect());
/// // 3 (x - 1)^3 (x + 2) (x^2 + 1)
/// let p = poly(&[-1, 3, -3, 1]).mul(&poly(&[2, 1])).mul(&poly(&[1, 0, 1])).scale(&3.into());
/// let f = squarefree_yun_modular(&p).unwrap();
/// let g = squarefree_yun(&p).unwrap();
/// assert_eq!(f.len(), g.len());
/// assert!(f.iter().zip(&g).all(|(a, b)| a.1 == b.1 && a.0.eq_exact(&b.0)));
/// ```
pub fn squarefree_yun_modular(
    p: &DensePoly<RationalField>,
) -> Result<Vec<(DensePoly<RationalField>, usize)>> {
    if p.is_zero() {
        return Err(Error::invalid(
            "square-free decomposition of the zero polynomial",
        ));
    }
    let f = integer_primitive(p);
    if f.len() == 1 {
        return Ok(Vec::new());
    }
    if proves_squarefree_mod_p(p) {
        return Ok(vec![(monic_from_integers(&f), 1)]);
    }
    let not_exact = || Error::NotDivisible("exact division in Yun's algorithm over Z".into());
    let df = derivative_z(&f);
    let a0 = gcd_modular_z(&f, &df);
    let mut b = divides_z(&a0, &f).ok_or_else(not_exact)?;
    let c = divides_z(&a0, &df).ok_or_else(not_exact)?;
    let mut d = sub_z(&c, &derivative_z(&b));
    let mut out = Vec::new();
    let mut i = 1usize;
    while b.len() > 1 {
        let a = if d.is_empty() {
            primitive(b.clone())
        } else {
            gcd_modular_z(&b, &d)
        };
        b = divides_z(&a, &b).ok_or_else(not_exact)?;
        let c = divides_z(&a, &d).ok_or_else(not_exact)?;
        d = sub_z(&c, &derivative_z(&b));
        if a.len() > 1 {
            out.push((monic_from_integers(&a), i));
        }
        i += 1;
    }
    Ok(out)
}

/// The GCD of two multivariate polynomials over Q, normalised so that its leading coefficient
/// (in the graded lexicographic order of [`MultiPoly`]) is 1; `gcd(0, 0) = 0`. The result is
/// over the union of the two variable lists.
///
/// # Algorithm
/// Recursive primitive remainder sequence (Collins; Knuth TAOCP vol. 2, §4.6.1): choose a main
/// variable `x` occurring in the inputs; split each input into its content (the GCD of its
/// coefficients as a polynomial in `x`, computed recursively in fewer variables) and
/// primitive part; run `a, b ← b, pp(prem_x(a, b))` on the primitive parts until `b = 0`; the
/// GCD is `gcd(cont a, cont b) · pp(last a)`. Rational numbers are cleared to primitive
/// integer coefficients along the way, so sizes stay those of the primitive sequence. Good for
/// content removal and checks on moderate inputs; the cost grows quickly with the number of
/// variables and degrees (no modular or sparse interpolation method).
///
/// # Errors
/// Only if an internal exact division fails (it cannot for a correct computation; reported as
/// [`Error::NotDivisible`]).
///
/// ```
/// use hensel_lab::algorithms::gcd::gcd_multi_q;
/// use hensel_lab::poly::parse_exact;
/// let a = parse_exact("(x*y + 1/2)^2 * (x - y)").unwrap();
/// let b = parse_exact("(x*y + 1/2) * (x + y^2)").unwrap();
/// assert_eq!(gcd_multi_q(&a, &b).unwrap().to_string(), "x*y + 1/2");
/// ```
pub fn gcd_multi_q(
    a: &MultiPoly<RationalField>,
    b: &MultiPoly<RationalField>,
) -> Result<MultiPoly<RationalField>> {
    let vars = a.vars().union(b.vars());
    let (a, b) = (a.with_vars(&vars)?, b.with_vars(&vars)?);
    let g = gcd_multi_rec(&a, &b)?;
    multi_monic(&g)
}

/// The content of `p` with respect to variable number `i` (the GCD of its coefficients as a
/// polynomial in `x_i`), normalised to leading coefficient 1; zero for zero.
///
/// # Algorithm
/// Folds [`gcd_multi_q`] over the coefficients, stopping early at a constant.
///
/// # Errors
/// As [`gcd_multi_q`].
pub fn content_multi_q(p: &MultiPoly<RationalField>, i: usize) -> Result<MultiPoly<RationalField>> {
    let c = content_rec(p, i)?;
    multi_monic(&c)
}

/// The primitive part of `p` with respect to variable number `i`: `p / content`, with
/// leading coefficient 1 (zero for zero).
///
/// # Algorithm
/// [`content_multi_q`], then one exact multivariate division.
///
/// # Errors
/// As [`gcd_multi_q`].
pub fn primitive_part_multi_q(
    p: &MultiPoly<RationalField>,
    i: usize,
) -> Result<MultiPoly<RationalField>> {
    if p.is_zero() {
        return Ok(p.clone());
    }
    let c = content_rec(p, i)?;
    multi_monic(&p.exact_div(&c, &ZeroTest::EXACT)?)
}

/// Divides by the leading (grlex) coefficient.
fn multi_monic(p: &MultiPoly<RationalField>) -> Result<MultiPoly<RationalField>> {
    match p.leading_term() {
        None => Ok(p.clone()),
        Some((_, c)) => {
            let inv = Rational::from(c.recip_ref());
            Ok(p.scale(&inv))
        }
    }
}

/// Clears denominators and divides by the integer content (positive leading coefficient).
fn multi_integer_primitive(p: &MultiPoly<RationalField>) -> MultiPoly<RationalField> {
    let Some((_, lead)) = p.leading_term() else {
        return p.clone();
    };
    let mut lcm = Integer::from(1);
    let mut g = Integer::new();
    for c in p.coeffs() {
        lcm.lcm_mut(c.denom());
    }
    for c in p.coeffs() {
        g.gcd_mut(&(c.numer() * Integer::from(&lcm / c.denom())));
    }
    if *lead < 0 {
        g = -g;
    }
    let factor = Rational::from((lcm, g));
    p.scale(&factor)
}

/// A variable that occurs in `p` (the last one), if any.
fn occurring_var(p: &MultiPoly<RationalField>) -> Option<usize> {
    (0..p.vars().len())
        .rev()
        .find(|&i| p.degree_in(i).is_some_and(|d| d > 0))
}

fn content_rec(p: &MultiPoly<RationalField>, i: usize) -> Result<MultiPoly<RationalField>> {
    let u = p.to_univariate(i);
    let mut g = MultiPoly::zero(RationalField, p.vars().clone());
    for c in u.coeffs() {
        if c.is_zero() {
            continue;
        }
        g = gcd_multi_rec(&g, c)?;
        if g.is_constant() && !g.is_zero() {
            return Ok(MultiPoly::constant(
                RationalField,
                p.vars().clone(),
                Rational::from(1),
            ));
        }
    }
    Ok(g)
}

/// The GCD up to a rational factor (inputs over the same variable list).
fn gcd_multi_rec(
    a: &MultiPoly<RationalField>,
    b: &MultiPoly<RationalField>,
) -> Result<MultiPoly<RationalField>> {
    if a.is_zero() {
        return Ok(multi_integer_primitive(b));
    }
    if b.is_zero() {
        return Ok(multi_integer_primitive(a));
    }
    let one = || MultiPoly::constant(RationalField, a.vars().clone(), Rational::from(1));
    if a.is_constant() || b.is_constant() {
        return Ok(one());
    }
    let i = match (occurring_var(a), occurring_var(b)) {
        (Some(x), Some(y)) => x.max(y),
        (Some(x), None) | (None, Some(x)) => x,
        (None, None) => return Ok(one()),
    };
    let (da, db) = (a.degree_in(i).unwrap_or(0), b.degree_in(i).unwrap_or(0));
    if da == 0 || db == 0 {
        // one of them is free of x_i: the GCD divides every coefficient of the other
        let (free, other) = if da == 0 { (a, b) } else { (b, a) };
        let c = content_rec(other, i)?;
        return gcd_multi_rec(free, &c);
    }
    let ca = content_rec(a, i)?;
    let cb = content_rec(b, i)?;
    let exact = ZeroTest::EXACT;
    let mut f = multi_integer_primitive(&a.exact_div(&ca, &exact)?);
    let mut g = multi_integer_primitive(&b.exact_div(&cb, &exact)?);
    if f.degree_in(i) < g.degree_in(i) {
        std::mem::swap(&mut f, &mut g);
    }
    while !g.is_zero() {
        if g.degree_in(i).unwrap_or(0) == 0 {
            f = one();
            break;
        }
        let (_, r) = f.pseudo_div_rem_in(i, &g)?;
        let r = if r.is_zero() {
            r
        } else {
            let cr = content_rec(&r, i)?;
            multi_integer_primitive(&r.exact_div(&cr, &exact)?)
        };
        f = g;
        g = r;
    }
    let c = gcd_multi_rec(&ca, &cb)?;
    Ok(multi_integer_primitive(&c.mul(&f)))
}

#[cfg(test)]
mod modular_tests {
    use super::*;
    use crate::poly::parse_exact;
    use rug::ops::Pow;

    fn poly(c: &[i64]) -> DensePoly<RationalField> {
        DensePoly::new(
            RationalField,
            c.iter().map(|&k| Rational::from(k)).collect(),
        )
    }

    #[test]
    fn modular_gcd_matches_prs() {
        let big = Integer::from(10).pow(40u32);
        let lin = DensePoly::new(
            RationalField,
            vec![Rational::from(big.clone() + 7u32), Rational::from(3)],
        );
        let a = lin.pow(3).mul(&poly(&[1, 2, 3]));
        let b = lin.pow(2).mul(&poly(&[5, 0, 0, 11]));
        assert!(gcd_modular(&a, &b).eq_exact(&gcd_primitive_prs(&a, &b)));
        assert!(gcd_modular(&a, &DensePoly::zero(RationalField)).eq_exact(&a.monic().unwrap()));
        assert!(
            gcd_modular(
                &DensePoly::zero(RationalField),
                &DensePoly::zero(RationalField)
            )
            .is_zero()
        );
        assert_eq!(
            gcd_modular(&poly(&[1, 1]), &poly(&[2, 1])).degree(),
            Some(0)
        );
    }

    #[test]
    fn yun_over_z_matches_yun_over_q() {
        let p = poly(&[-1, 1])
            .pow(4)
            .mul(&poly(&[2, 0, 1]).pow(2))
            .mul(&poly(&[3, 5]))
            .scale(&Rational::from((7, 3)));
        let a = squarefree_yun_modular(&p).unwrap();
        let b = squarefree_yun(&p).unwrap();
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.1, y.1);
            assert!(x.0.eq_exact(&y.0));
        }
    }

    #[test]
    fn multivariate_gcd_and_content() {
        let a = parse_exact("(x^2*y - 3*z)*(y + z)^2*(2*x + 1)").unwrap();
        let b = parse_exact("(x^2*y - 3*z)*(y + z)*(x - z^3)").unwrap();
        let g = gcd_multi_q(&a, &b).unwrap();
        let want = multi_monic(&parse_exact("(x^2*y - 3*z)*(y + z)").unwrap()).unwrap();
        assert!(g.eq_exact(&want), "{g}");
        let p = parse_exact("(y^2 + 1)*x^2 + (y^2 + 1)*(y - 2)*x").unwrap();
        let vx = p.vars().index_of("x").unwrap();
        assert_eq!(content_multi_q(&p, vx).unwrap().to_string(), "y^2 + 1");
        assert_eq!(
            primitive_part_multi_q(&p, vx).unwrap().to_string(),
            "x^2 + x*y - 2*x"
        );
    }
}
