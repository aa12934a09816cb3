//! Z/p for a word-size prime p (3 ≤ p < 2^62), in Montgomery form, and the one supply of
//! such primes for the modular algorithms.
//!
//! # Representation
//!
//! An element is a `u64` holding `a·R mod p` with `R = 2^64` (Montgomery form): a product is
//! one 64×64→128-bit multiplication and one Montgomery reduction (no division). Zero is `0`
//! in both forms, so the structural zero test is `a == 0`; [`Zp::to_u64`] and
//! [`Zp::from_u64`] convert to and from the canonical residue in `[0, p)`, which is also what
//! prints. Reference: P. L. Montgomery, "Modular multiplication without trial division",
//! Math. Comp. 44 (1985).
//!
//! Z/p is an exact field of characteristic p: it implements [`Ring`] and [`Field`] only —
//! none of the numerical traits (rounding, magnitudes, the embedding of Q) is true of it.
//! The modular GCD and square-free decomposition (`algorithms::gcd`) and the modular
//! characteristic polynomial (`matrix::modular`) compute on `DensePoly<Zp>` and `Zp` values.
//!
//! ```
//! use hensel_lab::domain::{Field, Ring, Zp};
//! let f = Zp::new(7).unwrap();
//! let three = f.from_i64(3);
//! assert_eq!(f.to_u64(&f.mul(&three, &f.from_i64(5))), 1); // 15 = 1 mod 7
//! assert_eq!(f.to_u64(&f.try_inv(&three).unwrap()), 5);
//! assert_eq!(f.to_string(&f.from_i64(-1)), "6");
//! assert_eq!(f.characteristic(), 7);
//! assert!(Zp::new(9).is_err()); // not a prime
//! ```

use super::{Field, Ring};
use crate::error::{Error, Result};
use rug::{Integer, Rational};
use std::fmt;

/// The largest modulus [`Zp`] accepts (exclusive): `2^62`, so that sums of two residues and
/// the Montgomery reduction stay inside a `u64`.
pub const ZP_MAX_MODULUS: u64 = 1 << 62;

/// The prime field Z/p for a prime `3 ≤ p < 2^62`, elements in Montgomery form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Zp {
    p: u64,
    /// −p^(−1) mod 2^64
    pinv: u64,
    /// 2^128 mod p: `to_mont(a) = a·2^128 / 2^64`
    r2: u64,
    /// 2^64 mod p: the Montgomery form of 1
    one: u64,
}

impl Zp {
    /// Z/p for a prime `p`.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when `p` is not an odd prime below 2^62.
    pub fn new(p: u64) -> Result<Self> {
        if !(3..ZP_MAX_MODULUS).contains(&p) || !is_prime(p) {
            return Err(Error::invalid(format!(
                "Z/p needs an odd prime p < 2^62, not {p}"
            )));
        }
        Ok(Self::new_prime(p))
    }

    /// Z/p for an `p` already known to be an odd prime below 2^62 (from [`word_primes`]).
    fn new_prime(p: u64) -> Self {
        // Newton iteration for p^(−1) mod 2^64 (each step doubles the correct bits)
        let mut inv: u64 = 1;
        for _ in 0..7 {
            inv = inv.wrapping_mul(2u64.wrapping_sub(p.wrapping_mul(inv)));
        }
        let one = ((1u128 << 64) % p as u128) as u64;
        let r2 = ((one as u128 * one as u128) % p as u128) as u64;
        Zp {
            p,
            pinv: inv.wrapping_neg(),
            r2,
            one,
        }
    }

    /// The modulus p.
    pub fn modulus(&self) -> u64 {
        self.p
    }

    #[inline(always)]
    fn redc(&self, t: u128) -> u64 {
        let m = (t as u64).wrapping_mul(self.pinv);
        let u = ((t + m as u128 * self.p as u128) >> 64) as u64;
        if u >= self.p { u - self.p } else { u }
    }

    /// `Σ a_i·b_i` over pairs of elements, with one Montgomery reduction per four products
    /// instead of one per product: four products of residues below `p < 2^62` add up to
    /// less than `4p² < p·2^64`, which one reduction brings below `2p`.
    #[inline]
    pub fn dot(&self, pairs: impl Iterator<Item = (u64, u64)>) -> u64 {
        let mut acc = 0u64;
        let mut t: u128 = 0;
        let mut n = 0;
        for (a, b) in pairs {
            t += a as u128 * b as u128;
            n += 1;
            if n == 4 {
                acc = self.add(&acc, &self.redc(t));
                (t, n) = (0, 0);
            }
        }
        if n > 0 {
            acc = self.add(&acc, &self.redc(t));
        }
        acc
    }

    /// The element with canonical residue `a mod p`.
    #[inline]
    pub fn from_u64(&self, a: u64) -> u64 {
        self.redc((a % self.p) as u128 * self.r2 as u128)
    }

    /// The canonical residue of `a`, in `[0, p)`.
    #[inline]
    pub fn to_u64(&self, a: &u64) -> u64 {
        self.redc(*a as u128)
    }

    /// The image of an integer.
    pub fn from_integer(&self, z: &Integer) -> u64 {
        if let Some(small) = z.to_i64() {
            return self.from_i64(small);
        }
        fn limb_bits<T>(_: &[T]) -> u32 {
            8 * std::mem::size_of::<T>() as u32
        }
        let limbs = z.as_limbs();
        let e = if limb_bits(limbs) == 64 {
            // |z| = Σ l_i·B^i with B = 2^64, by Montgomery reductions instead of 128-bit
            // divisions: a ← redc(a) + l_i from the lowest limb gives a ≡ |z|·B^−(n−1); then
            // one reduction and one product by B^(n+2) mod p (the Montgomery form of
            // B^(n+1), a power of the form `r2` of B) give the Montgomery form |z|·B
            let mut a: u128 = 0;
            for (i, &limb) in limbs.iter().enumerate() {
                #[allow(clippy::unnecessary_cast)] // limb_t is u64 here
                let limb = limb as u64;
                // a < p + 2^64 < p·2^64: a valid input of redc
                a = if i == 0 { 0 } else { u128::from(self.redc(a)) } + u128::from(limb);
            }
            let x = self.redc(a); // |z|·B^−n
            self.mul(&x, &self.pow(&self.r2, limbs.len() as u64 + 1))
        } else {
            // |z| mod p by Horner's rule over 32-bit limbs: r·2^32 + limb fits a u128
            let p = u128::from(self.p);
            let mut r: u128 = 0;
            for &limb in limbs.iter().rev() {
                #[allow(clippy::unnecessary_cast)] // limb_t is u32 on these targets
                let limb = limb as u64;
                r = ((r << limb_bits(limbs)) | u128::from(limb)) % p;
            }
            self.from_u64(r as u64)
        };
        if z.cmp0() == std::cmp::Ordering::Less && e != 0 {
            self.p - e
        } else {
            e
        }
    }

    /// The image of a rational `n/d`, `None` when p divides the denominator.
    pub fn from_rational(&self, q: &Rational) -> Option<u64> {
        if *q.denom() == 1 {
            // no inversion (the common case of integer coefficients)
            return Some(self.from_integer(q.numer()));
        }
        let d = self.from_integer(q.denom());
        let inv = self.try_inv(&d).ok()?;
        Some(self.mul(&self.from_integer(q.numer()), &inv))
    }

    /// `1/a` for a non-zero `a` (the kernels that have already found `a ≠ 0` use it; see
    /// [`Field::try_inv`] for the checked form).
    ///
    /// # Panics
    /// If `a` is zero (a programmer error).
    #[inline]
    pub fn inv(&self, a: &u64) -> u64 {
        self.try_inv(a)
            .unwrap_or_else(|e| panic!("Zp::inv of zero: {e}"))
    }

    /// The representative of `a` in `(−p/2, p/2]`, as an integer (for Chinese remaindering
    /// and rational reconstruction).
    pub fn to_symmetric(&self, a: &u64) -> i64 {
        let r = self.to_u64(a);
        if r > self.p / 2 {
            -((self.p - r) as i64)
        } else {
            r as i64
        }
    }
}

impl Ring for Zp {
    type Element = u64;

    fn name(&self) -> String {
        format!("zp:{}", self.p)
    }
    fn characteristic(&self) -> Integer {
        Integer::from(self.p)
    }
    #[inline]
    fn zero(&self) -> u64 {
        0
    }
    #[inline]
    fn one(&self) -> u64 {
        self.one
    }
    fn from_i64(&self, n: i64) -> u64 {
        let r = n.rem_euclid(self.p as i64) as u64;
        self.from_u64(r)
    }
    fn from_i128(&self, n: i128) -> u64 {
        self.from_u64(n.rem_euclid(self.p as i128) as u64)
    }
    #[inline(always)]
    fn add(&self, a: &u64, b: &u64) -> u64 {
        let s = a + b;
        if s >= self.p { s - self.p } else { s }
    }
    #[inline(always)]
    fn sub(&self, a: &u64, b: &u64) -> u64 {
        if a >= b { a - b } else { a + self.p - b }
    }
    #[inline(always)]
    fn mul(&self, a: &u64, b: &u64) -> u64 {
        self.redc(*a as u128 * *b as u128)
    }
    #[inline(always)]
    fn neg(&self, a: &u64) -> u64 {
        if *a == 0 { 0 } else { self.p - a }
    }
    #[inline(always)]
    fn add_assign(&self, a: &mut u64, b: &u64) {
        *a = self.add(a, b);
    }
    #[inline(always)]
    fn sub_assign(&self, a: &mut u64, b: &u64) {
        *a = self.sub(a, b);
    }
    #[inline(always)]
    fn mul_assign(&self, a: &mut u64, b: &u64) {
        *a = self.mul(a, b);
    }
    #[inline(always)]
    fn mul_add_assign(&self, acc: &mut u64, a: &u64, b: &u64) {
        *acc = self.add(acc, &self.mul(a, b));
    }
    fn pow(&self, a: &u64, mut n: u64) -> u64 {
        let mut r = self.one;
        let mut b = *a;
        while n > 0 {
            if n & 1 == 1 {
                r = self.mul(&r, &b);
            }
            n >>= 1;
            if n > 0 {
                b = self.mul(&b, &b);
            }
        }
        r
    }
    #[inline(always)]
    fn is_zero(&self, a: &u64) -> bool {
        *a == 0
    }
    #[inline(always)]
    fn is_one(&self, a: &u64) -> bool {
        *a == self.one
    }
    #[inline(always)]
    fn eq_exact(&self, a: &u64, b: &u64) -> bool {
        a == b
    }
    fn fmt_element(&self, a: &u64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.to_u64(a))
    }
    fn is_negative_for_display(&self, _a: &u64) -> bool {
        false
    }
}

impl Field for Zp {
    /// `1/a = a^(p−2)` (Fermat), in Montgomery form throughout: about 1.5·log2 p products
    /// and no division — faster than the extended Euclidean algorithm on 64-bit words, whose
    /// ~40 steps each need a 128-bit division.
    fn try_inv(&self, a: &u64) -> Result<u64> {
        if *a == 0 {
            return Err(Error::DivisionByZero(format!(" in Z/{}", self.p)));
        }
        Ok(self.pow(a, self.p - 2))
    }
}

/// True when `n` is prime (deterministic Miller–Rabin with the first twelve prime bases,
/// exact for every 64-bit `n`).
pub fn is_prime(n: u64) -> bool {
    const BASES: [u64; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    if n < 2 {
        return false;
    }
    for q in BASES {
        if n.is_multiple_of(q) {
            return n == q;
        }
    }
    let mulm = |a: u64, b: u64| ((a as u128 * b as u128) % n as u128) as u64;
    let powm = |mut b: u64, mut e: u64| {
        let mut r = 1u64;
        while e > 0 {
            if e & 1 == 1 {
                r = mulm(r, b);
            }
            b = mulm(b, b);
            e >>= 1;
        }
        r
    };
    let (mut d, mut s) = (n - 1, 0);
    while d % 2 == 0 {
        d /= 2;
        s += 1;
    }
    'witness: for a in BASES {
        let mut x = powm(a, d);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = mulm(x, x);
            if x == n - 1 {
                continue 'witness;
            }
        }
        return false;
    }
    true
}

/// The one supply of primes for the modular algorithms: the primes below 2^62 in decreasing
/// order (2^62 − 57, 2^62 − 87, …), each as its field [`Zp`]. Deterministic, so a modular
/// computation is reproducible; practically endless (about 2^62 / 43 primes).
///
/// ```
/// use hensel_lab::domain::word_primes;
/// let p: Vec<u64> = word_primes().take(2).map(|f| f.modulus()).collect();
/// assert_eq!(p, vec![(1u64 << 62) - 57, (1u64 << 62) - 87]);
/// ```
pub fn word_primes() -> impl Iterator<Item = Zp> {
    let cached = cached_word_primes();
    let after = cached
        .last()
        .map_or(ZP_MAX_MODULUS - 1, |f| f.modulus() - 2);
    cached.iter().copied().chain(primes_from(after))
}

/// How many of the largest word primes are found once and kept: enough for a Chinese
/// remaindering to `64 · 62` bits, so that the modular algorithms do not repeat the prime
/// search (a Miller–Rabin test per candidate) on every call.
const CACHED_WORD_PRIMES: usize = 64;

fn cached_word_primes() -> &'static [Zp] {
    static CACHE: std::sync::OnceLock<Vec<Zp>> = std::sync::OnceLock::new();
    CACHE.get_or_init(|| {
        primes_from(ZP_MAX_MODULUS - 1)
            .take(CACHED_WORD_PRIMES)
            .collect()
    })
}

/// The primes `≤ start` (odd `start`), decreasing, as fields.
fn primes_from(start: u64) -> impl Iterator<Item = Zp> {
    let mut n = start;
    std::iter::from_fn(move || {
        while n > 2 {
            let candidate = n;
            n -= 2;
            if is_prime(candidate) {
                return Some(Zp::new_prime(candidate));
            }
        }
        None
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn montgomery_products_match_u128_arithmetic() {
        let f = word_primes().next().unwrap();
        let p = f.modulus();
        for (a, b) in [
            (1u64, 1u64),
            (p - 1, p - 1),
            (123456789, 987654321),
            (p / 2, 3),
        ] {
            let want = ((a as u128 * b as u128) % p as u128) as u64;
            assert_eq!(f.to_u64(&f.mul(&f.from_u64(a), &f.from_u64(b))), want);
        }
        let x = f.from_u64(987654321);
        assert_eq!(f.to_u64(&f.mul(&x, &f.try_inv(&x).unwrap())), 1);
        assert!(f.try_inv(&0).is_err());
    }

    #[test]
    fn conversions_reduce_correctly() {
        let f = Zp::new(101).unwrap();
        assert_eq!(f.to_u64(&f.from_i64(-1)), 100);
        assert_eq!(f.to_u64(&f.from_i128(-(1i128 << 100))), {
            // 2^100 mod 101 by repeated doubling
            let mut r = 1u64;
            for _ in 0..100 {
                r = r * 2 % 101;
            }
            (101 - r) % 101
        });
        // 10^30 + 7 mod 101: 10^2 ≡ −1, so 10^30 = (10^2)^15 ≡ −1 and the sum is 6
        let big: Integer = Integer::from(Integer::u_pow_u(10, 30)) + 7;
        let direct = Integer::from(big.modulo_ref(&Integer::from(101)))
            .to_u64()
            .unwrap();
        assert_eq!(f.to_u64(&f.from_integer(&big)), direct);
        assert_eq!(direct, 6);
        assert_eq!(f.from_rational(&Rational::from((1, 101))), None);
        let third = f.from_rational(&Rational::from((1, 3))).unwrap();
        assert_eq!(f.to_u64(&f.mul(&third, &f.from_i64(3))), 1);
        assert_eq!(f.to_symmetric(&f.from_i64(-5)), -5);
        assert_eq!(f.to_symmetric(&f.from_i64(50)), 50);
    }

    #[test]
    fn big_integers_reduce_like_gmp() {
        // multi-limb values of both signs, with limbs at the top of their range, against GMP's
        // own remainder
        let p = word_primes().next().unwrap();
        let m = Integer::from(p.modulus());
        let two_to = |k: u32| -> Integer { Integer::from(1) << k };
        let mut values: Vec<Integer> = vec![
            Integer::from(u64::MAX),
            -Integer::from(u64::MAX),
            two_to(64) * &m,
            -(two_to(200) * &m),
        ];
        for k in [65u32, 127, 128, 129, 1000] {
            let x = two_to(k) - 1;
            values.push(-Integer::from(&x));
            values.push(x);
        }
        for x in values {
            let want = Integer::from(x.modulo_ref(&m)).to_u64().unwrap();
            assert_eq!(p.to_u64(&p.from_integer(&x)), want, "{x} mod {m}");
        }
    }

    #[test]
    fn primes_are_prime_and_decreasing() {
        // across the end of the cached prefix too
        let ps: Vec<u64> = word_primes()
            .take(CACHED_WORD_PRIMES + 8)
            .map(|f| f.modulus())
            .collect();
        assert!(ps.windows(2).all(|w| w[0] > w[1]));
        // no prime is skipped at the seam: every odd number strictly between two consecutive
        // entries is composite
        let seam = CACHED_WORD_PRIMES;
        assert!(
            (ps[seam] + 2..ps[seam - 1])
                .step_by(2)
                .all(|n| !is_prime(n))
        );
        for &p in &ps {
            // trial division by small primes and a Fermat check in another base
            assert!((3..2000u64).all(|q| p % q != 0));
            let f = Zp::new(p).unwrap();
            assert_eq!(f.to_u64(&f.pow(&f.from_i64(41), p - 1)), 1);
        }
        assert!(!is_prime(3_215_031_751)); // a strong pseudoprime to bases 2, 3, 5, 7
        assert!(is_prime((1u64 << 61) - 1));
    }
}
