//! Factoring over Z/p: a square-free monic polynomial into its monic irreducible factors by
//! distinct-degree factorisation and Cantor–Zassenhaus equal-degree splitting.
//!
//! # Algorithm
//! von zur Gathen–Gerhard, *Modern Computer Algebra* (3rd ed.), §14.2 (Algorithm 14.3,
//! distinct-degree factorisation) and §14.3 (Algorithm 14.8, equal-degree splitting, odd p).
//! The Frobenius map `g ↦ g^p mod f` is applied as a matrix (the rows `x^{ip} mod f`), so
//! `x^{p^d} mod f` for all `d` costs one power `x^p` plus `O(n)` matrix–vector products:
//! `O(n³ + n² log p)` operations in Z/p for degree `n`. The random elements of the splitting
//! come from a fixed-seed generator, so a factorisation is reproducible.

use crate::algorithms::gcd::gcd_euclid;
use crate::domain::{Ring, Zp};
use crate::error::{Error, Result};
use crate::poly::DensePoly;

/// A polynomial over Z/p.
pub(crate) type PolyP = DensePoly<Zp>;

/// `a mod m` for a non-zero `m`.
fn rem(a: &PolyP, m: &PolyP) -> Result<PolyP> {
    if a.degree() < m.degree() {
        return Ok(a.clone());
    }
    Ok(a.div_rem(m)?.1)
}

fn mul_mod(a: &PolyP, b: &PolyP, m: &PolyP) -> Result<PolyP> {
    rem(&a.mul(b), m)
}

/// `a^e mod m` by binary powering, `e` given by its bits (most significant first).
fn pow_mod_bits(a: &PolyP, bits: impl Iterator<Item = bool>, m: &PolyP) -> Result<PolyP> {
    let zp = *a.ring();
    let mut r = DensePoly::constant(zp, zp.one());
    for bit in bits {
        r = mul_mod(&r, &r, m)?;
        if bit {
            r = mul_mod(&r, a, m)?;
        }
    }
    Ok(r)
}

/// The bits of `e`, most significant first.
fn bits_of(e: u64) -> impl Iterator<Item = bool> {
    let n = 64 - e.leading_zeros();
    (0..n).rev().map(move |i| (e >> i) & 1 == 1)
}

/// `c ← X·c mod g` in place, for `c` of length `deg g` (`lc_inv` = 1/lc(g)): a shift, then the
/// top coefficient times g subtracted.
pub(crate) fn mul_x_mod(zp: &Zp, c: &mut [u64], g: &[u64], lc_inv: &u64) {
    let d = c.len();
    let top = zp.mul(&c[d - 1], lc_inv);
    for j in (1..d).rev() {
        c[j] = zp.sub(&c[j - 1], &zp.mul(&top, &g[j]));
    }
    c[0] = zp.neg(&zp.mul(&top, &g[0]));
}

/// The Frobenius map modulo `f`: `rows[i] = x^{ip} mod f` for `i < deg f`.
struct Frobenius {
    rows: Vec<PolyP>,
    modulus: PolyP,
}

impl Frobenius {
    fn new(f: &PolyP) -> Result<Self> {
        let zp = *f.ring();
        let n = f.degree().unwrap_or(0);
        let x = DensePoly::x(zp);
        let p = zp.modulus();
        let mut rows = Vec::with_capacity(n);
        if p < 2 * n as u64 && zp.is_one(&f.leading()) {
            // a small prime (the univariate factoriser's): x^{(i+1)p} from x^{ip} by p
            // multiplications by x modulo f, O(p·n) each instead of a product and a division
            // (O(n²)), for a monic f
            let fc = f.coeffs();
            let mut cur = vec![zp.zero(); n];
            cur[0] = zp.one();
            for _ in 0..n {
                rows.push(DensePoly::new(zp, cur.clone()));
                for _ in 0..p {
                    mul_x_mod(&zp, &mut cur, fc, &zp.one());
                }
            }
        } else {
            let xp = pow_mod_bits(&rem(&x, f)?, bits_of(p), f)?;
            let mut cur = DensePoly::constant(zp, zp.one());
            for _ in 0..n {
                rows.push(cur.clone());
                cur = mul_mod(&cur, &xp, f)?;
            }
        }
        Ok(Frobenius {
            rows,
            modulus: f.clone(),
        })
    }

    /// `g^p mod f` (= `g(x^p) mod f`, as the coefficients are fixed by Frobenius).
    fn apply(&self, g: &PolyP) -> Result<PolyP> {
        let zp = *g.ring();
        let g = rem(g, &self.modulus)?;
        let n = self.rows.len();
        let mut acc = vec![zp.zero(); n];
        for (gi, row) in g.coeffs().iter().zip(&self.rows) {
            if zp.is_zero(gi) {
                continue;
            }
            for (a, r) in acc.iter_mut().zip(row.coeffs()) {
                zp.mul_add_assign(a, gi, r);
            }
        }
        Ok(DensePoly::new(zp, acc))
    }
}

/// The distinct-degree factorisation of a monic square-free `f`: pairs `(g_d, d)` where
/// `g_d` is the product of all monic irreducible factors of degree `d` (only non-trivial
/// `g_d`, increasing `d`).
pub(crate) fn distinct_degree(f: &PolyP) -> Result<Vec<(PolyP, usize)>> {
    let zp = *f.ring();
    let mut out = Vec::new();
    let Some(n) = f.degree() else {
        return Err(Error::internal("distinct-degree factorisation of zero"));
    };
    if n == 0 {
        return Ok(out);
    }
    let frob = Frobenius::new(f)?;
    let x = DensePoly::x(zp);
    let mut h = rem(&x, f)?;
    let mut rest = f.clone();
    let mut d = 0;
    loop {
        d += 1;
        let dr = rest.degree().unwrap_or(0);
        if 2 * d > dr {
            if dr > 0 {
                out.push((rest, dr));
            }
            break;
        }
        h = frob.apply(&h)?;
        let g = gcd_euclid(&h.sub(&x), &rest)?;
        if g.degree().is_some_and(|k| k > 0) {
            rest = rest.div_rem(&g)?.0;
            out.push((g, d));
        }
    }
    Ok(out)
}

/// A fixed-seed generator (SplitMix64) for the random elements of the splitting.
pub(crate) struct SplitMix(u64);

impl SplitMix {
    pub(crate) fn new(seed: u64) -> Self {
        SplitMix(seed)
    }
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// Splits `g`, a monic product of distinct irreducible factors all of degree `d`, into
/// those factors (monic).
pub(crate) fn equal_degree(g: &PolyP, d: usize, rng: &mut SplitMix) -> Result<Vec<PolyP>> {
    let zp = *g.ring();
    let n = g.degree().unwrap_or(0);
    if n == d {
        return Ok(vec![g.clone()]);
    }
    if d == 0 || !n.is_multiple_of(d) {
        return Err(Error::internal(format!(
            "equal-degree splitting: degree {n} is not a multiple of {d}"
        )));
    }
    let frob = Frobenius::new(g)?;
    let half = (zp.modulus() - 1) / 2;
    let one = DensePoly::constant(zp, zp.one());
    for _ in 0..10_000 {
        let a = DensePoly::new(zp, (0..n).map(|_| zp.from_u64(rng.next_u64())).collect());
        if a.degree().is_none_or(|k| k == 0) {
            continue;
        }
        // the norm a^(1 + p + … + p^(d−1)), then to the power (p − 1)/2: a^((p^d − 1)/2)
        let mut conj = rem(&a, g)?;
        let mut norm = conj.clone();
        for _ in 1..d {
            conj = frob.apply(&conj)?;
            norm = mul_mod(&norm, &conj, g)?;
        }
        let b = pow_mod_bits(&norm, bits_of(half), g)?.sub(&one);
        let u = gcd_euclid(&b, g)?;
        let du = u.degree().unwrap_or(0);
        if du > 0 && du < n {
            let v = g.div_rem(&u)?.0;
            let mut out = equal_degree(&u, d, rng)?;
            out.extend(equal_degree(&v, d, rng)?);
            return Ok(out);
        }
    }
    Err(Error::internal(
        "equal-degree splitting found no split in 10000 random trials",
    ))
}

/// The monic irreducible factors of a monic square-free `f` over Z/p, ordered by degree and
/// then by coefficients (so the result does not depend on the random splitting).
pub(crate) fn factor_squarefree_mod_p(f: &PolyP) -> Result<Vec<PolyP>> {
    let mut rng = SplitMix::new(0x4845_4e53_454c);
    let mut out = Vec::new();
    for (g, d) in distinct_degree(f)? {
        out.extend(equal_degree(&g, d, &mut rng)?);
    }
    let zp = *f.ring();
    out.sort_by(|a, b| {
        a.degree().cmp(&b.degree()).then_with(|| {
            let ca: Vec<u64> = a.coeffs().iter().map(|c| zp.to_u64(c)).collect();
            let cb: Vec<u64> = b.coeffs().iter().map(|c| zp.to_u64(c)).collect();
            ca.cmp(&cb)
        })
    });
    Ok(out)
}

/// The degrees of the irreducible factors of a monic square-free `f` over Z/p, from the
/// distinct-degree factorisation alone (no splitting), ascending.
pub(crate) fn factor_degrees_mod_p(f: &PolyP) -> Result<Vec<usize>> {
    let mut out = Vec::new();
    for (g, d) in distinct_degree(f)? {
        let k = g.degree().unwrap_or(0) / d;
        out.extend(std::iter::repeat_n(d, k));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(zp: Zp, c: &[i64]) -> PolyP {
        DensePoly::new(zp, c.iter().map(|&k| zp.from_i64(k)).collect())
    }

    #[test]
    fn x_to_the_p_minus_x_splits_into_all_linear_factors() {
        // x^p − x = ∏_{a ∈ Z/p} (x + a): a closed form; sorted by the constant term
        for p in [3u64, 5, 7, 13] {
            let zp = Zp::new(p).unwrap();
            let mut c = vec![0i64; p as usize + 1];
            c[1] = -1;
            c[p as usize] = 1;
            let f = factor_squarefree_mod_p(&poly(zp, &c)).unwrap();
            assert_eq!(f.len(), p as usize);
            for (a, g) in f.iter().enumerate() {
                assert!(g.eq_exact(&poly(zp, &[a as i64, 1])), "p = {p}: {g}");
            }
        }
    }

    #[test]
    fn irreducible_counts_match_the_necklace_formula() {
        // x^(p^d) − x over Z/p is the product of all monic irreducibles of degree dividing d;
        // for p = 3, d = 2: 3 linear and (9 − 3)/2 = 3 quadratic ones
        let zp = Zp::new(3).unwrap();
        let mut c = vec![0i64; 10];
        c[1] = -1;
        c[9] = 1;
        let f = poly(zp, &c);
        assert_eq!(factor_degrees_mod_p(&f).unwrap(), vec![1, 1, 1, 2, 2, 2]);
        let factors = factor_squarefree_mod_p(&f).unwrap();
        let mut prod = DensePoly::constant(zp, zp.one());
        for g in &factors {
            prod = prod.mul(g);
        }
        assert!(prod.eq_exact(&f));
        // x^2 + 1 is irreducible mod 3
        assert!(factors.iter().any(|g| g.eq_exact(&poly(zp, &[1, 0, 1]))));
    }
}
