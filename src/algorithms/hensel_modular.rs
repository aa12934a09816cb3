//! The Hensel construction over Z/p on dense arrays of residues, and over Q by word-size
//! primes: the lift modulo several primes, Chinese remaindering, rational reconstruction and
//! a proof that the reconstructed factors are the lift over Q.
//!
//! # Why
//! Over Q the construction of [`super::hensel`] computes with reduced fractions: every
//! product and sum reduces by a GCD, and its interpolation polynomials `Wi` carry numerators
//! and denominators of 60–100 bits even when the lifted factors have one-digit integer
//! coefficients. Modulo a word prime p the same steps are one Montgomery product each, on
//! flat arrays (one x-polynomial of fixed length per monomial in the parameters), with no
//! allocation in the inner loops.
//!
//! # The lift modulo p ([`hensel_lift_zp`])
//! The steps are those of [`super::hensel::hensel_lift`]: at step k the degree-k part of
//! `∏ Gj` (an incremental product of homogeneous parts: `P_m = G_0···G_m` at degree k is
//! `Σ_t P_(m−1),t · G_m,(k−t)`), `ΔF_k = F_k − (∏ Gj)_k`, and the corrections
//! `Gi,k = rem(Wi·ΔF_k, Gi⁽⁰⁾)`, applied as a precomputed `deg Gi⁽⁰⁾ × deg F` matrix. After the
//! corrections `P_m,k` is completed by `Σ_(i≤m) Gi,k · ∏_(j≤m, j≠i) Gj⁽⁰⁾` (univariate
//! products), not recomputed.
//!
//! # The lift over Q ([`hensel_lift_q_modular`])
//! For word primes p not dividing a denominator of F or of the images, nor their leading
//! coefficients, and for which the images stay coprime, the lift modulo p is the image of
//! the lift over Q (both are unique). The primes after the first are lifted in batches, in
//! parallel; the images of the corrections are combined by Chinese remaindering (a
//! subproduct tree per batch, then one step with the primes before it) and each coefficient
//! is recovered by rational reconstruction
//! (Wang's half-extended Euclid: `a ≡ n/d (mod M)` with `|n|, d ≤ √(M/2)`). The candidate
//! `Ci` is then **proven**, not trusted:
//! - its degree-0 parts are the images themselves and its corrections have degree < `deg Gi⁽⁰⁾`
//!   in X, by construction;
//! - with `Di` the common denominator of `Ci`, `d_F` that of F and `Δ = d_F·∏(Di·Ci) −
//!   (∏Di)·(d_F·F)` truncated at the order reached, every coefficient of the integer
//!   polynomial Δ is divisible by every prime used (each image satisfies the congruence of the
//!   lift modulo p) and so by their product M; if `M > d_F·∏‖Di·Ci‖₁ + (∏Di)·‖d_F·F‖∞`,
//!   which bounds `|Δ|`, then Δ = 0: `∏ Ci ≡ F` to that order over Q, and by uniqueness `Ci`
//!   is the lift over Q.
//!
//! The lift ends early, exactly, once the step k just taken is at least F's degree in the
//! parameters and at least the sum of the factors' degrees: every later `ΔF_j` is then
//! `F_j − (∏ Gi)_j = 0 − 0`, so every later correction is zero (an exact factorisation lifted
//! to an order above its degree). Over Q the bound then covers the whole product, and F's
//! degree over Q and the sum of the candidate's degrees are checked to be at most k, so that
//! `∏ Ci = F` exactly (modulo the first prime a coefficient may vanish and end the lift too
//! early: then it is done again to the full order).
//!
//! Reference for the approach (modular images, reconstruction, proof by a bound): K. O.
//! Geddes, S. R. Czapor, G. Labahn, *Algorithms for Computer Algebra*, ch. 5–6 (1992).

use super::factor::{bezout_if_coprime, mul_x_mod};
use super::hensel::HenselLift;
use crate::domain::{Magnitude, RationalField, Ring, Zp, word_primes};
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly, Vars, u_degree};
use rayon::prelude::*;
use rug::{Assign, Integer, Rational};
use std::collections::HashMap;

/// The largest number of parameter monomials (all monomials of total degree ≤ k in the
/// parameters, `C(k + l, l)` for l parameters) the dense lift modulo p allocates for. Above
/// it [`super::hensel::hensel_lift`] keeps its sparse construction over Q.
pub const MODULAR_LIFT_MAX_MONOMIALS: usize = 1 << 20;

/// The largest number of residues in one dense array of the lift modulo p (parameter
/// monomials × F's degree in X): 128 MiB. Above it the lift over Q keeps the sparse
/// construction and the lift over Z/p declines with an error.
pub const MODULAR_LIFT_MAX_CELLS: usize = 1 << 24;

/// How many word primes may be rejected (a denominator, a leading coefficient or the
/// resultant of two images divisible by p) before the lift over Q gives up on primes and
/// [`super::hensel::hensel_lift`] decides coprimality over Q itself. Each rejection divides
/// one of finitely many fixed integers, so a good input meets few.
pub const MAX_REJECTED_PRIMES: usize = 8;

/// Above this dense key range (`(k + 1)^l`) the monomial index is a hash map, not a table.
const DENSE_LOOKUP_MAX: u64 = 1 << 22;

/// All monomials in l parameters of total degree ≤ k, graded (degree by degree), with an
/// additive key `Σ e_j·(k + 1)^j` (the key of a product is the sum of the keys while its
/// degree stays ≤ k) and the index of each key.
struct ParamMonomials {
    params: usize,
    exps: Vec<u32>,
    keys: Vec<u64>,
    /// `start[d]..start[d + 1]`: the monomials of degree d.
    start: Vec<usize>,
    lookup: KeyLookup,
}

enum KeyLookup {
    Table(Vec<u32>),
    Hashed(HashMap<u64, u32>),
}

impl ParamMonomials {
    /// `None` when there are more than [`MODULAR_LIFT_MAX_MONOMIALS`] or the keys do not fit
    /// a `u64`.
    fn new(params: usize, order: usize) -> Option<Self> {
        let base = order as u64 + 1;
        let range = base.checked_pow(params as u32)?;
        let mut count: u128 = 1; // C(order + params, params)
        for j in 0..params as u128 {
            count = count * (order as u128 + j + 1) / (j + 1);
            if count > MODULAR_LIFT_MAX_MONOMIALS as u128 {
                return None;
            }
        }
        let mut exps = Vec::with_capacity(count as usize * params);
        let mut start = vec![0];
        let mut e = vec![0u32; params];
        for d in 0..=order {
            if params == 0 {
                // the constant monomial alone (an empty exponent vector)
                start.push(1);
                continue;
            }
            compositions(&mut e, 0, d as u32, &mut exps);
            start.push(exps.len() / params);
        }
        let n = start[order + 1];
        let keys: Vec<u64> = (0..n)
            .map(|i| {
                exps[i * params..(i + 1) * params]
                    .iter()
                    .rev()
                    .fold(0u64, |acc, &x| acc * base + u64::from(x))
            })
            .collect();
        let lookup = if range <= DENSE_LOOKUP_MAX {
            let mut t = vec![u32::MAX; range as usize];
            for (i, &k) in keys.iter().enumerate() {
                t[k as usize] = i as u32;
            }
            KeyLookup::Table(t)
        } else {
            KeyLookup::Hashed(
                keys.iter()
                    .enumerate()
                    .map(|(i, &k)| (k, i as u32))
                    .collect(),
            )
        };
        Some(ParamMonomials {
            params,
            exps,
            keys,
            start,
            lookup,
        })
    }

    fn count(&self) -> usize {
        *self.start.last().unwrap_or(&0)
    }

    fn of_degree(&self, d: usize) -> std::ops::Range<usize> {
        self.start[d]..self.start[d + 1]
    }

    fn exps(&self, i: usize) -> &[u32] {
        &self.exps[i * self.params..(i + 1) * self.params]
    }

    /// The index of the monomial with this key (a monomial of degree ≤ k).
    #[inline]
    fn index(&self, key: u64) -> usize {
        match &self.lookup {
            KeyLookup::Table(t) => t[key as usize] as usize,
            KeyLookup::Hashed(h) => h[&key] as usize,
        }
    }

    /// The index of an exponent vector, `None` above degree k.
    fn index_of(&self, e: &[u32]) -> Option<usize> {
        let d: u64 = e.iter().map(|&x| u64::from(x)).sum();
        if d as usize + 1 >= self.start.len() {
            return None;
        }
        let base = self.start.len() as u64 - 1;
        Some(
            self.index(
                e.iter()
                    .rev()
                    .fold(0u64, |acc, &x| acc * base + u64::from(x)),
            ),
        )
    }
}

/// Appends every exponent vector with `e[..at]` fixed and `e[at..]` summing to `left`.
fn compositions(e: &mut [u32], at: usize, left: u32, out: &mut Vec<u32>) {
    if at + 1 >= e.len() {
        if let Some(last) = e.last_mut() {
            *last = left;
            out.extend_from_slice(e);
        }
        return;
    }
    for x in (0..=left).rev() {
        e[at] = x;
        compositions(e, at + 1, left - x, out);
    }
    e[at] = 0;
}

/// A polynomial in X and the parameters as one x-polynomial of fixed length per parameter
/// monomial of degree ≥ 1 (Montgomery residues), its degree-0 part apart (one longer), the
/// monomials of each degree whose polynomial is not zero, and each polynomial's length up to
/// its last nonzero coefficient (products skip the zero tails: on factors dense in total
/// degree, as the cluster factors and the benchmark's, the x-degree falls with the degree in
/// the parameters).
struct Graded {
    len: usize,
    zero: Vec<u64>,
    data: Vec<u64>,
    nonzero: Vec<Vec<u32>>,
    lens: Vec<u32>,
}

impl Graded {
    fn new(zero: Vec<u64>, len: usize, mons: &ParamMonomials) -> Self {
        Graded {
            len,
            zero,
            data: vec![0; mons.count() * len],
            nonzero: vec![Vec::new(); mons.start.len() - 1],
            lens: vec![0; mons.count()],
        }
    }

    #[inline]
    fn poly(&self, mono: usize) -> &[u64] {
        if mono == 0 {
            &self.zero
        } else {
            let at = mono * self.len;
            &self.data[at..at + self.lens[mono] as usize]
        }
    }

    fn poly_mut(&mut self, mono: usize) -> &mut [u64] {
        &mut self.data[mono * self.len..(mono + 1) * self.len]
    }

    /// The monomials of degree d (≥ 1) with a nonzero polynomial and their lengths, found
    /// again.
    fn rescan(&mut self, mons: &ParamMonomials, d: usize) {
        let len = self.len;
        let mut nonzero = std::mem::take(&mut self.nonzero[d]);
        nonzero.clear();
        for i in mons.of_degree(d) {
            let c = &self.data[i * len..(i + 1) * len];
            let l = c.iter().rposition(|&x| x != 0).map_or(0, |j| j + 1);
            self.lens[i] = l as u32;
            if l > 0 {
                nonzero.push(i as u32);
            }
        }
        self.nonzero[d] = nonzero;
    }

    /// The monomial indices of degree d with a nonzero polynomial (degree 0: the constant
    /// monomial).
    fn nonzero_of(&self, d: usize) -> &[u32] {
        if d == 0 { &[0] } else { &self.nonzero[d] }
    }

    /// The highest degree with a nonzero part.
    fn degree(&self) -> usize {
        (1..self.nonzero.len())
            .rev()
            .find(|&d| !self.nonzero[d].is_empty())
            .unwrap_or(0)
    }
}

/// `dst += a·b` over Z/p (schoolbook; `dst` is long enough). Dense operands go one
/// coefficient of the product at a time with [`Zp::dot`] (one reduction per four products);
/// an `a` with zeros (sparse factors) row by row, skipping them.
#[inline]
fn add_product(zp: &Zp, dst: &mut [u64], a: &[u64], b: &[u64]) {
    if a.is_empty() || b.is_empty() {
        return;
    }
    if a.contains(&0) {
        for (i, x) in a.iter().enumerate() {
            if *x == 0 {
                continue;
            }
            for (d, y) in dst[i..].iter_mut().zip(b) {
                *d = zp.add(d, &zp.mul(x, y));
            }
        }
        return;
    }
    for (c, d) in dst[..a.len() + b.len() - 1].iter_mut().enumerate() {
        let lo = c.saturating_sub(b.len() - 1);
        let hi = c.min(a.len() - 1);
        let s = zp.dot((lo..=hi).map(|i| (a[i], b[c - i])));
        *d = zp.add(d, &s);
    }
}

fn poly_mul(zp: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut out = vec![0; a.len() + b.len() - 1];
    add_product(zp, &mut out, a, b);
    out
}

/// One lift problem modulo p: F's parts of degree 1..k in the parameters (x-polynomials of
/// length n = deg F in X) and the images.
struct ModularInput<'a> {
    zp: Zp,
    mons: &'a ParamMonomials,
    /// F's degree in X.
    n: usize,
    /// `f_parts[mono·n + j]`: the coefficient of `X^j · mono`.
    f_parts: Vec<u64>,
    /// F's total degree in the parameters.
    f_param_degree: usize,
    images: Vec<Vec<u64>>,
}

/// The lifted factors modulo p: each a [`Graded`] (its degree-0 part is the image), and the
/// order the lift reached (below the order asked for when every later correction is zero).
struct ModularLift {
    factors: Vec<Graded>,
    reached: usize,
}

impl ModularInput<'_> {
    /// The correction matrices: column j of `M_i` is `rem(W_i·X^j, G_i)`, row-major
    /// (`m[row·n + j]`); `None` when the images are not coprime modulo p.
    fn correction_matrices(&self) -> Result<Option<Vec<Vec<u64>>>> {
        let zp = &self.zp;
        let n = self.n;
        let mut matrices = Vec::with_capacity(self.images.len());
        for (i, gi) in self.images.iter().enumerate() {
            let mut h = vec![zp.one()];
            for (j, gj) in self.images.iter().enumerate() {
                if j != i {
                    h = poly_mul(zp, &h, gj);
                }
            }
            // W_i = h^(−1) mod G_i, from s·(h mod G_i) + t·G_i = 1
            let poly = |c: &[u64]| DensePoly::new(*zp, c.to_vec());
            let g = poly(gi);
            let Some((w, _)) = bezout_if_coprime(&poly(&h).div_rem(&g)?.1, &g)? else {
                return Ok(None);
            };
            let d = gi.len() - 1;
            let mut col = w.into_coeffs();
            col.resize(d, 0);
            let lc_inv = zp.inv(&gi[d]);
            let mut m = vec![0u64; d * n];
            for j in 0..n {
                for (row, c) in col.iter().enumerate() {
                    m[row * n + j] = *c;
                }
                mul_x_mod(zp, &mut col, gi, &lc_inv);
            }
            matrices.push(m);
        }
        Ok(Some(matrices))
    }

    /// The lift modulo p to order `stop` (≤ k, the order the monomials were made for),
    /// reporting each step as `task` ([`crate::progress`]); `None` when the images are not
    /// coprime modulo p.
    fn lift(&self, stop: usize, task: &str) -> Result<Option<ModularLift>> {
        let zp = &self.zp;
        let mons = self.mons;
        let n = self.n;
        let r = self.images.len();
        let Some(matrices) = self.correction_matrices()? else {
            return Ok(None);
        };
        let degs: Vec<usize> = self.images.iter().map(|g| g.len() - 1).collect();
        // the partial products of the images and their cofactors ∏_(j≤m, j≠i) G_j
        let mut image_prefix = vec![self.images[0].clone()];
        for m in 1..r {
            let next = poly_mul(zp, &image_prefix[m - 1], &self.images[m]);
            image_prefix.push(next);
        }
        let cofactors: Vec<Vec<Vec<u64>>> = (0..r)
            .map(|m| {
                (0..=m)
                    .map(|i| {
                        let mut c = vec![zp.one()];
                        for j in (0..=m).filter(|&j| j != i) {
                            c = poly_mul(zp, &c, &self.images[j]);
                        }
                        c
                    })
                    .collect()
            })
            .collect();
        let mut factors: Vec<Graded> = (0..r)
            .map(|i| Graded::new(self.images[i].clone(), degs[i], mons))
            .collect();
        // partial[m] = G_0···G_m for m ≥ 1 (partial[0] would be factors[0])
        let mut partial: Vec<Graded> = (0..r)
            .map(|m| {
                let len = image_prefix[m].len() - 1;
                Graded::new(image_prefix[m].clone(), len, mons)
            })
            .collect();
        let mut delta = vec![0u64; n];
        let mut correction = vec![0u64; n];
        let mut reached = 0;
        for k in 1..=stop {
            crate::progress::report(task, k as u64 - 1, stop as u64)?;
            // the degree-k part of each partial product, before the corrections of step k
            for m in 1..r {
                let (done, rest) = partial.split_at_mut(m);
                let lower: &Graded = if m == 1 { &factors[0] } else { &done[m - 1] };
                let upper = &factors[m];
                let dst = &mut rest[0];
                for t in 0..=k {
                    for &a in lower.nonzero_of(t) {
                        let ka = mons.keys[a as usize];
                        let pa = lower.poly(a as usize);
                        for &b in upper.nonzero_of(k - t) {
                            let at = mons.index(ka + mons.keys[b as usize]);
                            add_product(zp, dst.poly_mut(at), pa, upper.poly(b as usize));
                        }
                    }
                }
                dst.rescan(mons, k);
            }
            // ∏ Gj at degree k before the corrections (one factor: zero)
            let product = if r == 1 { None } else { Some(&partial[r - 1]) };
            let mut corrected: Vec<usize> = Vec::new();
            for mono in mons.of_degree(k) {
                let f = &self.f_parts[mono * n..(mono + 1) * n];
                let p = product.map_or(&[][..], |p| p.poly(mono));
                let mut nonzero = false;
                for j in 0..n {
                    delta[j] = zp.sub(&f[j], p.get(j).unwrap_or(&0));
                    nonzero |= delta[j] != 0;
                }
                if !nonzero {
                    continue;
                }
                corrected.push(mono);
                for (gi, m) in factors.iter_mut().zip(&matrices) {
                    for (row, o) in gi.poly_mut(mono).iter_mut().enumerate() {
                        *o = zp.dot(
                            m[row * n..(row + 1) * n]
                                .iter()
                                .copied()
                                .zip(delta.iter().copied()),
                        );
                    }
                }
            }
            for gi in factors.iter_mut() {
                gi.rescan(mons, k);
            }
            // complete the partial products with the corrections (the last one is not read
            // again)
            for m in 1..r.saturating_sub(1) {
                let len = partial[m].len;
                for &mono in &corrected {
                    correction[..len].iter_mut().for_each(|c| *c = 0);
                    for (i, cofactor) in cofactors[m].iter().enumerate() {
                        add_product(zp, &mut correction[..len], factors[i].poly(mono), cofactor);
                    }
                    let dst = partial[m].poly_mut(mono);
                    for (d, c) in dst.iter_mut().zip(&correction[..len]) {
                        *d = zp.add(d, c);
                    }
                }
                partial[m].rescan(mons, k);
            }
            reached = k;
            // every later ΔF_j = F_j − (∏ Gi)_j is 0 − 0: the lift is complete
            if k >= self.f_param_degree && k >= factors.iter().map(Graded::degree).sum::<usize>() {
                break;
            }
        }
        Ok(Some(ModularLift { factors, reached }))
    }
}

/// The Hensel lift over Z/p: `F ≡ G1⁽ᵏ⁾···Gr⁽ᵏ⁾ (mod p, (u)^(k+1))` from `F(X, 0) = ∏ Gi⁽⁰⁾`,
/// on dense arrays of residues (module documentation). The same construction as
/// [`super::hensel::hensel_lift`], over a prime field.
///
/// ```
/// use hensel_lab::algorithms::hensel_modular::hensel_lift_zp;
/// use hensel_lab::domain::{Ring, Zp};
/// use hensel_lab::poly::{DensePoly, parse_exact};
/// let zp = Zp::new(101).unwrap();
/// // F = (X − 1 − u)(X + 1 + u^2) over Z/101
/// let f = parse_exact("(X - 1 - u)*(X + 1 + u^2)").unwrap();
/// let f = f.map(&zp, |c| zp.from_rational(c).unwrap());
/// let g1 = DensePoly::new(zp, vec![zp.from_i64(-1), zp.one()]);
/// let g2 = DensePoly::new(zp, vec![zp.one(), zp.one()]);
/// let lift = hensel_lift_zp(&f, "X", &["u"], &[g1, g2], 3).unwrap();
/// assert_eq!(lift[0].to_string(), "X + 100*u + 100");
/// assert_eq!(lift[1].to_string(), "u^2 + X + 1");
/// ```
///
/// # Errors
/// When a variable is neither X nor a parameter, F's leading coefficient in X is not a
/// constant or F's degree in X is not the sum of the factors' degrees, the factors do not
/// multiply to F(X, 0) or are not coprime modulo p, a factor is constant, or the order or
/// its cost is above the limits.
pub fn hensel_lift_zp(
    f: &MultiPoly<Zp>,
    x: &str,
    params: &[&str],
    factors: &[DensePoly<Zp>],
    order: u32,
) -> Result<Vec<MultiPoly<Zp>>> {
    crate::limits::check_series_work(
        "the Hensel lift",
        order.into(),
        params.len() as u64,
        factors.len() as u64,
    )?;
    let zp = *f.ring();
    let (vars, f) = super::hensel::in_main_and_params(f, x, params)?;
    let mut images = Vec::with_capacity(factors.len());
    for (i, g) in factors.iter().enumerate() {
        match g.degree() {
            Some(d) if d > 0 => images.push(g.coeffs().to_vec()),
            _ => return Err(Error::invalid(format!("factor {} is a constant", i + 1))),
        }
    }
    let mons = ParamMonomials::new(params.len(), order as usize).ok_or_else(|| {
        Error::invalid(format!(
            "the Hensel lift modulo p to order {order} in {} parameters needs more than {} monomials",
            params.len(),
            MODULAR_LIFT_MAX_MONOMIALS
        ))
    })?;
    let n: usize = images.iter().map(|g| g.len() - 1).sum();
    if mons.count().saturating_mul(n) > MODULAR_LIFT_MAX_CELLS {
        return Err(Error::invalid(format!(
            "the Hensel lift modulo p to order {order} needs {} monomials times degree {n} in X, above {MODULAR_LIFT_MAX_CELLS} residues per array",
            mons.count()
        )));
    }
    let mut f0 = vec![0u64; n + 1];
    for (e, c) in f.terms() {
        if u_degree(e) == 0 {
            let slot = f0.get_mut(e[0] as usize).ok_or_else(|| {
                Error::invalid(format!(
                    "F(X, 0) has degree {} and the initial factors' degrees add up to {n}",
                    e[0]
                ))
            })?;
            *slot = *c;
        }
    }
    let mut prod0 = vec![zp.one()];
    for g in &images {
        prod0 = poly_mul(&zp, &prod0, g);
    }
    if prod0 != f0 {
        return Err(Error::invalid(
            "the initial factors do not multiply to F(X, 0)".to_string(),
        ));
    }
    let terms = f
        .terms()
        .filter(|(e, _)| u_degree(e) > 0)
        .map(|(e, c)| (e, *c));
    let input = modular_input(zp, &mons, terms, images)?;
    let Some(lift) = input.lift(order as usize, "Hensel lift modulo p: order")? else {
        return Err(Error::invalid(
            "the initial factors are not coprime modulo p".to_string(),
        ));
    };
    Ok(lift
        .factors
        .iter()
        .map(|g| MultiPoly::from_terms(zp, vars.clone(), graded_terms(g, &mons, |c| *c)))
        .collect())
}

/// The lift problem modulo p from F's terms of positive degree in the parameters (residues)
/// and the images; F(X, 0) is taken to be their product. Terms above the monomials' order
/// are not used by the lift but count in F's degree.
///
/// # Errors
/// When a term has F's degree in X (the sum of the images' degrees) or more with a
/// coefficient that depends on the parameters.
fn modular_input<'a, 'b>(
    zp: Zp,
    mons: &'a ParamMonomials,
    terms: impl Iterator<Item = (&'b [u32], u64)>,
    images: Vec<Vec<u64>>,
) -> Result<ModularInput<'a>> {
    let n = images.iter().map(|g| g.len() - 1).sum::<usize>();
    let mut f_parts = vec![0u64; mons.count() * n];
    let mut f_param_degree = 0;
    for (e, c) in terms {
        if c == 0 {
            continue;
        }
        let dx = e[0] as usize;
        f_param_degree = f_param_degree.max(u_degree(e) as usize);
        if dx >= n {
            return Err(Error::invalid(format!(
                "F has a term of degree {dx} in X whose coefficient depends on the parameters; the initial factors' degrees add up to {n}, and the construction needs a constant leading coefficient"
            )));
        }
        if let Some(mono) = mons.index_of(&e[1..]) {
            f_parts[mono * n + dx] = c;
        }
    }
    Ok(ModularInput {
        zp,
        mons,
        n,
        f_parts,
        f_param_degree,
        images,
    })
}

/// A lifted factor's terms `(exponents, value)`, its degree-0 part first.
fn graded_terms<T>(
    g: &Graded,
    mons: &ParamMonomials,
    value: impl Fn(&u64) -> T,
) -> Vec<(Vec<u32>, T)> {
    let mut terms = Vec::new();
    let mut push = |mono: usize, c: &[u64]| {
        for (j, a) in c.iter().enumerate() {
            if *a != 0 {
                let mut e = Vec::with_capacity(mons.params + 1);
                e.push(j as u32);
                e.extend_from_slice(mons.exps(mono));
                terms.push((e, value(a)));
            }
        }
    };
    push(0, &g.zero);
    for d in 1..g.nonzero.len() {
        for &mono in &g.nonzero[d] {
            push(mono as usize, g.poly(mono as usize));
        }
    }
    terms
}

/// `n/d ≡ a (mod m)` with `|n| ≤ bound`, `0 < d ≤ bound` and `gcd(d, m) = 1`, when one exists
/// (Wang's algorithm: the extended Euclid on `(m, a)` stopped at the first remainder below
/// the bound; with `bound = ⌊√(m/2)⌋` the answer is unique). `a` is in `[0, m)`.
fn rational_reconstruction(a: &Integer, m: &Integer, bound: &Integer) -> Option<Rational> {
    if let (Some(a), Some(m), Some(bound)) = (a.to_u128(), m.to_u128(), bound.to_u128()) {
        return rational_reconstruction_u128(a, m, bound);
    }
    let mut r0 = m.clone();
    let mut r1 = a.clone();
    let (mut t0, mut t1) = (Integer::new(), Integer::from(1));
    let mut q = Integer::new();
    // in place: (r0, r1) ← (r1, r0 − q·r1), (t0, t1) ← (t1, t0 − q·t1), no allocation
    while r1 > *bound {
        q.assign(&r0 / &r1); // both positive: the floor
        r0 -= &q * &r1;
        t0 -= &q * &t1;
        std::mem::swap(&mut r0, &mut r1);
        std::mem::swap(&mut t0, &mut t1);
    }
    if t1 == 0 || Integer::from(t1.abs_ref()) > *bound || Integer::from(t1.gcd_ref(m)) != 1 {
        return None;
    }
    Some(Rational::from((r1, t1)))
}

/// [`rational_reconstruction`] for `m < 2^128`, on machine words.
fn rational_reconstruction_u128(a: u128, m: u128, bound: u128) -> Option<Rational> {
    let (mut r0, mut r1) = (m, a);
    // the cofactors alternate in sign: keep |t| and the parity
    let (mut t0, mut t1) = (0u128, 1u128);
    let mut negative = false;
    while r1 > bound {
        let q = r0 / r1;
        let r2 = r0 - q * r1;
        let t2 = t0.checked_add(q.checked_mul(t1)?)?;
        r0 = std::mem::replace(&mut r1, r2);
        t0 = std::mem::replace(&mut t1, t2);
        negative = !negative;
    }
    if t1 == 0 || t1 > bound || gcd_u128(t1, m) != 1 {
        return None;
    }
    let mut q = Rational::from((Integer::from(r1), Integer::from(t1)));
    if negative {
        q = -q;
    }
    Some(q)
}

fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// One prime's lift to order `stop`, from F's and the images' residues: `None` when p
/// divides a denominator or a leading coefficient, or the images share a root modulo p.
fn lift_modulo(
    zp: Zp,
    f: &MultiPoly<RationalField>,
    images: &[DensePoly<RationalField>],
    mons: &ParamMonomials,
    stop: usize,
    task: &str,
) -> Result<Option<ModularLift>> {
    let f_terms: Option<Vec<u64>> = f
        .terms()
        .filter(|(e, _)| u_degree(e) > 0)
        .map(|(_, c)| zp.from_rational(c))
        .collect();
    let g_images: Option<Vec<Vec<u64>>> = images
        .iter()
        .map(|g| {
            let c: Option<Vec<u64>> = g.coeffs().iter().map(|c| zp.from_rational(c)).collect();
            c.filter(|c| c.last() != Some(&0))
        })
        .collect();
    let (Some(f_terms), Some(g_images)) = (f_terms, g_images) else {
        return Ok(None);
    };
    let terms = f
        .terms()
        .filter(|(e, _)| u_degree(e) > 0)
        .map(|(e, _)| e)
        .zip(f_terms);
    modular_input(zp, mons, terms, g_images)?.lift(stop, task)
}

/// Below this much work (coefficients × limbs of the modulus) a Chinese remaindering, a check
/// or a reconstruction stays on the calling thread: handing a job to rayon's threads, and
/// freeing on the caller the integers they allocated, costs more than such a pass (one
/// prime's lift over Q of the T7 benchmark is a few hundred µs in all).
const PARALLEL_MIN_WORK: usize = 1 << 16;

/// Whether a pass over `coefficients` integers of about `limbs` limbs each goes to rayon.
fn in_parallel(coefficients: usize, limbs: usize) -> bool {
    coefficients.saturating_mul(limbs) >= PARALLEL_MIN_WORK
}

/// The limbs of an integer (at least one).
fn limbs(m: &Integer) -> usize {
    (m.significant_bits() as usize).div_ceil(64).max(1)
}

/// The Chinese remaindering of a batch of lifts modulo distinct primes: per factor, every
/// coefficient's value in `[0, P)`, with `P` the product of the batch's primes. One buffer
/// serves every batch (its integers keep their limbs; fresh arrays of this size would be
/// page faults on every call).
struct Remainders {
    values: Vec<Vec<Integer>>,
    modulus: Integer,
}

/// `a + m1·((b − a)·inv mod m2)`, written to `a`: the value in `[0, m1·m2)` that is ≡ a
/// (mod m1) and ≡ b (mod m2), for `a` in `[0, m1)`, `b` in `[0, m2)` and `inv = m1⁻¹ mod m2`.
/// `t` is scratch.
fn crt_pair(
    a: &mut Integer,
    m1: &Integer,
    b: &Integer,
    m2: &Integer,
    inv: &Integer,
    t: &mut Integer,
) {
    t.assign(b - &*a);
    t.modulo_mut(m2);
    *t *= inv;
    t.modulo_mut(m2);
    *t *= m1;
    *a += &*t;
}

/// The Chinese remaindering of the lifts by a subproduct tree: the primes are paired on
/// machine words (a value below p·q < 2^124), then the pairs' values are paired by
/// [`crt_pair`], level by level, so that one coefficient costs `O(M(s) log s)` for s primes
/// instead of the `O(s²)` of adding one prime at a time.
fn crt_batch(lifts: &[(Zp, ModularLift)], out: &mut Remainders) {
    // the first level: pairs of primes (p, q) with p⁻¹ mod q in q's Montgomery form
    let pairs: Vec<(Zp, Option<(Zp, u64)>)> = lifts
        .chunks(2)
        .map(|c| {
            let p = c[0].0;
            let q = c.get(1).map(|(q, _)| (*q, q.inv(&q.from_u64(p.modulus()))));
            (p, q)
        })
        .collect();
    let mut levels: Vec<Vec<Integer>> = vec![
        pairs
            .iter()
            .map(|(p, q)| {
                let m = Integer::from(p.modulus());
                match q {
                    Some((q, _)) => m * q.modulus(),
                    None => m,
                }
            })
            .collect(),
    ];
    // the higher levels' moduli, and each left modulus's inverse modulo its right neighbour
    let mut inverses: Vec<Vec<Integer>> = Vec::new();
    while levels.last().expect("a level").len() > 1 {
        let below = levels.last().expect("a level");
        let inv: Vec<Integer> = below
            .chunks(2)
            .filter(|c| c.len() == 2)
            .map(|c| {
                c[0].clone()
                    .invert(&c[1])
                    .expect("products of distinct primes are coprime")
            })
            .collect();
        let next: Vec<Integer> = below
            .chunks(2)
            .map(|c| c.iter().fold(Integer::from(1), |m, x| m * x))
            .collect();
        inverses.push(inv);
        levels.push(next);
    }
    // per thread: the residues of one coefficient, and the tree's values (combined in
    // place, level by level, so that their limbs are reused from one coefficient to the next)
    type Scratch = (Vec<u64>, Vec<Integer>, Integer);
    let value = |i: usize, c: usize, (residues, vals, t): &mut Scratch, out: &mut Integer| {
        // zero is 0 in Montgomery form too; most coefficients of sparse factors are zero
        if lifts.iter().all(|(_, l)| l.factors[i].data[c] == 0) {
            if out.cmp0() != std::cmp::Ordering::Equal {
                out.assign(0);
            }
            return;
        }
        if let [(zp, l)] = lifts {
            out.assign(zp.to_u64(&l.factors[i].data[c]));
            return;
        }
        residues.clear();
        residues.extend(lifts.iter().map(|(zp, l)| zp.to_u64(&l.factors[i].data[c])));
        vals.resize_with(pairs.len(), Integer::new);
        for ((r, (p, q)), v) in residues.chunks(2).zip(&pairs).zip(vals.iter_mut()) {
            match (r, q) {
                ([a, b], Some((q, inv))) => {
                    let t = q.to_u64(&q.mul(&q.sub(&q.from_u64(*b), &q.from_u64(*a)), inv));
                    v.assign(u128::from(*a) + u128::from(p.modulus()) * u128::from(t));
                }
                _ => v.assign(r[0]),
            }
        }
        // pair j of a level is combined into slot 2j and moved to slot j (the slots between
        // are already consumed); an odd last value moves up as it is
        let mut len = pairs.len();
        for (level, inv) in levels.iter().zip(&inverses) {
            let half = len / 2;
            for j in 0..half {
                let (left, right) = vals.split_at_mut(2 * j + 1);
                crt_pair(
                    &mut left[2 * j],
                    &level[2 * j],
                    &right[0],
                    &level[2 * j + 1],
                    &inv[j],
                    t,
                );
                vals.swap(j, 2 * j);
            }
            if len % 2 == 1 {
                vals.swap(half, len - 1);
            }
            len = len.div_ceil(2);
        }
        out.assign(&vals[0]);
    };
    for (i, v) in out.values.iter_mut().enumerate() {
        if in_parallel(v.len(), lifts.len()) {
            v.par_iter_mut()
                .enumerate()
                .for_each_init(Scratch::default, |scratch, (c, out)| {
                    value(i, c, scratch, out)
                });
        } else {
            let mut scratch = Scratch::default();
            v.iter_mut()
                .enumerate()
                .for_each(|(c, out)| value(i, c, &mut scratch, out));
        }
    }
    out.modulus = levels
        .pop()
        .expect("the root")
        .pop()
        .expect("the root's modulus");
}

/// `acc ≡ acc (mod m)` and `≡ the batch's values (mod P)`, in `[0, m·P)` (with `m = 1`, the
/// batch's values: the buffers are swapped).
fn crt_merge(acc: &mut Vec<Vec<Integer>>, m: &Integer, batch: &mut Remainders) {
    if *m == 1 {
        std::mem::swap(acc, &mut batch.values);
        return;
    }
    let inv = m
        .clone()
        .invert(&batch.modulus)
        .expect("the batch's primes are new");
    let merge = |t: &mut Integer, (a, v): (&mut Integer, &Integer)| {
        if *a != 0 || *v != 0 {
            crt_pair(a, m, v, &batch.modulus, &inv, t);
        }
    };
    let size = limbs(m) + limbs(&batch.modulus);
    for (a, v) in acc.iter_mut().zip(&batch.values) {
        if in_parallel(a.len(), size) {
            a.par_iter_mut().zip(v).for_each_init(Integer::new, merge);
        } else {
            let mut t = Integer::new();
            a.iter_mut().zip(v).for_each(|x| merge(&mut t, x));
        }
    }
}

/// `len` zero integers, none allocated (`vec![Integer::new(); len]` clones, and GMP's
/// `mpz_init_set` allocates a limb even for zero).
fn zeros(len: usize) -> Vec<Integer> {
    (0..len).map(|_| Integer::new()).collect()
}

/// The Hensel lift over Q by word-size primes (module documentation): the same result as
/// [`super::hensel::hensel_lift`] over Q, proven. `f` is over `vars = [X, params…]` with a
/// constant leading coefficient in X (the caller's check); its part of degree 0 in the
/// parameters is not used (`initial_defect` is zero: the caller knows the defect
/// `F(X, 0) − ∏ images`).
///
/// The first prime is lifted alone (it finds how far the lift goes); the later ones in
/// batches, lifted in parallel on rayon's threads: a quarter more primes per batch (at least
/// one per thread) until the reconstruction succeeds, then as many as the proof still needs.
/// The result does not depend on the number of threads.
///
/// `Ok(None)` when the dense arrays would exceed [`MODULAR_LIFT_MAX_MONOMIALS`] monomials or
/// [`MODULAR_LIFT_MAX_CELLS`] residues, or
/// [`MAX_REJECTED_PRIMES`] primes were rejected (the caller then lifts over Q directly, which
/// also reports images that are not coprime).
///
/// # Errors
/// On an interruption ([`crate::progress`]), or a term of F of degree ≥ `Σ deg Gi⁽⁰⁾` in X
/// that depends on the parameters.
pub fn hensel_lift_q_modular(
    f: &MultiPoly<RationalField>,
    vars: &Vars,
    images: &[DensePoly<RationalField>],
    order: u32,
) -> Result<Option<HenselLift<RationalField>>> {
    let order = order as usize;
    let Some(mons) = ParamMonomials::new(vars.len() - 1, order) else {
        return Ok(None);
    };
    let degs: Vec<usize> = images.iter().map(|g| g.degree().unwrap_or(0)).collect();
    let n: usize = degs.iter().sum();
    if degs.contains(&0) || mons.count().saturating_mul(n) > MODULAR_LIFT_MAX_CELLS {
        return Ok(None);
    }
    // F's part of degree 0 in the parameters is replaced by ∏ Gi⁽⁰⁾ (call it F′): that part
    // is not lifted (a cluster split's defect F(X, 0) − ∏ Gi⁽⁰⁾ is reported by the caller),
    // and the proof below is of the congruence the lift satisfies
    let mut prod0 = DensePoly::constant(RationalField, Rational::from(1));
    for g in images {
        prod0 = prod0.mul(g);
    }
    let threads = rayon::current_num_threads().max(1);
    let mut primes = word_primes();
    // the Chinese remaindering of each factor's corrections: acc[i][mono·d_i + j]
    let mut acc: Vec<Vec<Integer>> = degs.iter().map(|&d| zeros(mons.count() * d)).collect();
    let mut remainders = Remainders {
        values: degs.iter().map(|&d| zeros(mons.count() * d)).collect(),
        modulus: Integer::new(),
    };
    let mut modulus = Integer::from(1);
    let mut rejected = 0;
    let mut used = 0usize;
    let mut stop = order;
    let mut batch_size = 1;
    let mut candidate: Option<Vec<Corrections>> = None;
    loop {
        // the first prime finds how far the lift goes; the others lift that far
        let (size, task) = if used == 0 {
            (1, "Hensel lift: order")
        } else {
            (batch_size, "Hensel lift: order, modulo another prime")
        };
        let batch: Vec<Zp> = primes.by_ref().take(size).collect();
        let lifts: Vec<Option<ModularLift>> = if size == 1 {
            vec![lift_modulo(batch[0], f, images, &mons, stop, task)?]
        } else {
            batch
                .par_iter()
                .map(|zp| lift_modulo(*zp, f, images, &mons, stop, task))
                .collect::<Result<_>>()?
        };
        let lifts: Vec<(Zp, ModularLift)> = batch
            .into_iter()
            .zip(lifts)
            .filter_map(|(zp, l)| l.map(|l| (zp, l)))
            .collect();
        // p divides a denominator or a leading coefficient, or the images share a root mod p
        rejected += size - lifts.len();
        if rejected > MAX_REJECTED_PRIMES {
            return Ok(None);
        }
        if lifts.is_empty() {
            continue;
        }
        if used == 0 {
            stop = lifts[0].1.reached;
        }
        used += lifts.len();
        crt_batch(&lifts, &mut remainders);
        drop(lifts);
        if candidate
            .as_ref()
            .is_some_and(|c| !agrees_with_batch(c, &remainders))
        {
            candidate = None;
        }
        crt_merge(&mut acc, &modulus, &mut remainders);
        modulus *= &remainders.modulus;
        if candidate.is_none() {
            // the next attempt after a quarter more primes (the reconstruction of every
            // coefficient costs about as much as the lifts; a probe of one coefficient
            // first keeps the failed attempts cheap)
            batch_size = threads.max(used.div_ceil(4));
            if !probe(&acc, &modulus) {
                continue;
            }
            candidate = reconstruct(&acc, &modulus);
        }
        let Some(c) = &candidate else {
            continue;
        };
        // a candidate is kept while every later prime agrees with it, until the primes'
        // product passes the bound
        let bound = identity_bound(f, &prod0, images, c, stop as u64);
        if modulus <= bound {
            // each prime is above 2^61: the primes the proof still needs, in one batch
            let missing = bound.significant_bits() + 1 - modulus.significant_bits();
            batch_size = (missing as usize).div_ceil(61).max(1);
            continue;
        }
        let candidate = factors_of(candidate.take().expect("a candidate"), images, &mons, vars);
        let degree =
            |p: &MultiPoly<RationalField>| p.terms().map(|(e, _)| u_degree(e)).max().unwrap_or(0);
        if stop < order
            && (degree(f) > stop as u64 || candidate.iter().map(degree).sum::<u64>() > stop as u64)
        {
            // ∏ Ci ≡ F′ to the order reached, but one side may go beyond it: the first
            // prime's F or factors had lower degrees than over Q (a coefficient ≡ 0 mod p),
            // so the lift may continue; start again, the next prime lifting to the full
            // order and deciding again how far the lift goes
            stop = order;
            acc.iter_mut()
                .for_each(|a| a.iter_mut().for_each(|c| *c = Integer::new()));
            modulus = Integer::from(1);
            used = 0;
            continue;
        }
        let step_norms = step_norms(&candidate, images, &mons, order);
        return Ok(Some(HenselLift {
            factors: candidate,
            order: order as u32,
            initial_defect: Magnitude::ZERO,
            step_norms,
            vars: vars.clone(),
        }));
    }
}

/// Whether one coefficient (the last nonzero one: of highest degree in the last factor,
/// typically among the largest) has a rational reconstruction modulo `modulus`.
fn probe(acc: &[Vec<Integer>], modulus: &Integer) -> bool {
    let Some(c) = acc
        .iter()
        .rev()
        .find_map(|a| a.iter().rev().find(|c| **c != 0))
    else {
        return true;
    };
    let bound = Integer::from(modulus >> 1).sqrt();
    rational_reconstruction(c, modulus, &bound).is_some()
}

/// One candidate factor's reconstructed corrections: `(index, n/d)` for the nonzero
/// coefficients, in increasing index `mono·d_i + j` (the coefficient of `X^j·mono`) of the
/// accumulated residues.
type Corrections = Vec<(usize, Rational)>;

/// Whether the candidate's coefficients are congruent to a batch's values modulo its
/// primes: `n ≡ d·v (mod P)` where the candidate has `n/d`, and `v = 0` elsewhere. A
/// denominator divisible by one of the primes is a disagreement: the lift over Q is
/// p-integral for every prime the lift modulo p accepts.
fn agrees_with_batch(candidate: &[Corrections], batch: &Remainders) -> bool {
    let agrees = |(at, q): &(usize, Rational), v: &[Integer]| {
        let t = q.numer() - Integer::from(q.denom() * &v[*at]);
        t.is_divisible(&batch.modulus)
    };
    let size = limbs(&batch.modulus);
    candidate.iter().zip(&batch.values).all(|(c, v)| {
        // no value outside the candidate's support: as many nonzero values as on it
        let nonzero = v.iter().filter(|x| **x != 0).count();
        let on_support = c.iter().filter(|(at, _)| v[*at] != 0).count();
        nonzero == on_support
            && if in_parallel(c.len(), size) {
                c.par_iter().all(|e| agrees(e, v))
            } else {
                c.iter().all(|e| agrees(e, v))
            }
    })
}

/// The rational reconstruction of every accumulated coefficient, aligned with them (the
/// degree-0 parts, the images, are zero here: they are exact); `None` when a coefficient has
/// no reconstruction yet.
fn reconstruct(acc: &[Vec<Integer>], modulus: &Integer) -> Option<Vec<Corrections>> {
    let bound = Integer::from(modulus >> 1).sqrt();
    // the lcm of the denominators found so far (in this chunk): most coefficients are t/den
    // with a small t ≡ c·den, found by one product instead of a Euclid
    let chunk = |c: &[Integer], start: usize, den: &mut Integer| -> Option<Corrections> {
        let mut scaled = Integer::new();
        c.iter()
            .enumerate()
            .filter(|(_, c)| **c != 0)
            .map(|(at, c)| {
                if let Some(q) = reconstruct_with_denominator(c, modulus, &bound, den, &mut scaled)
                {
                    return Some((start + at, q));
                }
                let q = rational_reconstruction(c, modulus, &bound)?;
                // the denominators are typically powers of a few factors: the lcm stays near
                // the largest
                let lcm = Integer::from(den.lcm_ref(q.denom()));
                if lcm <= bound {
                    *den = lcm;
                }
                Some((start + at, q))
            })
            .collect()
    };
    let mut den = Integer::from(1);
    acc.iter()
        .map(|a| {
            if !in_parallel(a.len(), limbs(modulus)) {
                return chunk(a, 0, &mut den);
            }
            // a few chunks per thread, each finding its own denominators
            let size = a.len().div_ceil(4 * rayon::current_num_threads()).max(1);
            let parts: Option<Vec<Corrections>> = a
                .par_chunks(size)
                .enumerate()
                .map(|(k, c)| chunk(c, k * size, &mut Integer::from(1)))
                .collect();
            parts.map(|p| p.into_iter().flatten().collect())
        })
        .collect()
}

/// The candidate factors as polynomials: each image (the degree-0 part) and the
/// reconstructed corrections ([`Corrections`]).
fn factors_of(
    coeffs: Vec<Corrections>,
    images: &[DensePoly<RationalField>],
    mons: &ParamMonomials,
    vars: &Vars,
) -> Vec<MultiPoly<RationalField>> {
    coeffs
        .into_iter()
        .zip(images)
        .map(|(a, g)| {
            let d = g.degree().unwrap_or(0);
            let mut terms: Vec<(Vec<u32>, Rational)> = Vec::new();
            for (j, c) in g.coeffs().iter().enumerate() {
                if *c != 0 {
                    let mut e = vec![0u32; mons.params + 1];
                    e[0] = j as u32;
                    terms.push((e, c.clone()));
                }
            }
            for (idx, q) in a {
                let mut e = Vec::with_capacity(mons.params + 1);
                e.push((idx % d) as u32);
                e.extend_from_slice(mons.exps(idx / d));
                terms.push((e, q));
            }
            MultiPoly::from_terms(RationalField, vars.clone(), terms)
        })
        .collect()
}

/// The reconstruction of `c (mod m)` as `t/den` when the symmetric residue `t` of `c·den` is at
/// most `bound` in absolute value (and `den ≤ bound`): the rational with numerator and
/// denominator ≤ `bound = ⌊√(m/2)⌋` congruent to c is unique, so this is
/// [`rational_reconstruction`]'s answer, found by one product. `scratch` is reused.
fn reconstruct_with_denominator(
    c: &Integer,
    m: &Integer,
    bound: &Integer,
    den: &Integer,
    scratch: &mut Integer,
) -> Option<Rational> {
    if den > bound {
        return None;
    }
    scratch.assign(c * den);
    *scratch %= m;
    if *scratch > *bound {
        *scratch -= m;
        if scratch.cmp_abs(bound) == std::cmp::Ordering::Greater {
            return None;
        }
    }
    if *den == 1 {
        return Some(Rational::from(scratch.clone()));
    }
    Some(Rational::from((scratch.clone(), den.clone())))
}

/// The lcm of the denominators of some rationals.
fn common_denominator<'a>(qs: impl Iterator<Item = &'a Rational>) -> Integer {
    let mut den = Integer::from(1);
    for q in qs {
        if *q.denom() != 1 {
            den.lcm_mut(q.denom());
        }
    }
    den
}

/// `|q|·den` for a `den` that `q`'s denominator divides.
fn scaled_abs(q: &Rational, den: &Integer) -> Integer {
    let mut a = scaled(q, den);
    a.abs_mut();
    a
}

/// `‖den·q‖∞` and `‖den·q‖₁` over some rationals whose denominators divide `den`.
fn scaled_norms<'a>(qs: impl Iterator<Item = &'a Rational>, den: &Integer) -> (Integer, Integer) {
    let (mut max, mut sum) = (Integer::new(), Integer::new());
    for q in qs {
        if *q.denom() == 1 && *den == 1 {
            // no allocation: compare and add the numerators themselves
            if q.numer().cmp_abs(&max) == std::cmp::Ordering::Greater {
                max.assign(q.numer().abs_ref());
            }
            if q.numer().cmp0() == std::cmp::Ordering::Less {
                sum -= q.numer();
            } else {
                sum += q.numer();
            }
        } else {
            let a = scaled_abs(q, den);
            sum += &a;
            if a > max {
                max = a;
            }
        }
    }
    (max, sum)
}

/// `q·den` for a `den` that `q`'s denominator divides.
fn scaled(q: &Rational, den: &Integer) -> Integer {
    if *q.denom() == 1 {
        Integer::from(q.numer() * den)
    } else {
        q.numer() * Integer::from(den / q.denom())
    }
}

/// The bound of the module documentation, `d_F·∏‖Di·Ci‖₁ + (∏Di)·‖d_F·F′‖∞` over F′'s terms
/// of degree ≤ `order` in the parameters (F′: F with its degree-0 part `prod0`; Ci: the
/// image and the candidate's corrections): a product of primes above it proves that
/// `∏ Ci ≡ F′` to that order over Q.
fn identity_bound(
    f: &MultiPoly<RationalField>,
    prod0: &DensePoly<RationalField>,
    images: &[DensePoly<RationalField>],
    candidate: &[Corrections],
    order: u64,
) -> Integer {
    let kept = || {
        f.terms()
            .filter(move |(e, _)| (1..=order).contains(&u_degree(e)))
            .map(|(_, c)| c)
            .chain(prod0.coeffs())
    };
    let d_f = common_denominator(kept());
    let (f_max, _) = scaled_norms(kept(), &d_f);
    let mut product_norm = d_f;
    let mut dens = Integer::from(1);
    for (c, g) in candidate.iter().zip(images) {
        let coeffs = || g.coeffs().iter().chain(c.iter().map(|(_, q)| q));
        let den = common_denominator(coeffs());
        let (_, norm) = scaled_norms(coeffs(), &den);
        product_norm *= norm;
        dens *= den;
    }
    product_norm + dens * f_max
}

/// `‖ΔF_k‖∞` for k = 1..order from the proven lift: `ΔF_k = Σ_i Gi,k·∏_(j≠i) Gj⁽⁰⁾` (the
/// equation each step solves; zero above the order reached), on integers over one common
/// denominator.
fn step_norms(
    candidate: &[MultiPoly<RationalField>],
    images: &[DensePoly<RationalField>],
    mons: &ParamMonomials,
    order: usize,
) -> Vec<Magnitude> {
    let n: usize = images.iter().map(|g| g.degree().unwrap_or(0)).sum();
    // cofactor i = ∏_(j≠i) Gj⁽⁰⁾, and every factor's corrections, over the common
    // denominator L: ΔF_k·L = Σ_i (L·Gi,k)·cofactor_i
    let cofactors: Vec<Vec<Rational>> = (0..images.len())
        .map(|i| {
            let mut c = DensePoly::constant(RationalField, Rational::from(1));
            for (j, g) in images.iter().enumerate() {
                if j != i {
                    c = c.mul(g);
                }
            }
            c.into_coeffs()
        })
        .collect();
    let den_c = common_denominator(cofactors.iter().flatten());
    let den_g = common_denominator(candidate.iter().flat_map(|c| c.coeffs().iter()));
    let cof: Vec<Vec<Integer>> = cofactors
        .iter()
        .map(|c| c.iter().map(|q| scaled(q, &den_c)).collect())
        .collect();
    let mut delta = zeros(mons.count() * n);
    for (c, cofactor) in candidate.iter().zip(&cof) {
        for (e, q) in c.terms() {
            if u_degree(e) == 0 {
                continue;
            }
            let Some(mono) = mons.index_of(&e[1..]) else {
                continue;
            };
            let a = scaled(q, &den_g);
            let slot = &mut delta[mono * n..(mono + 1) * n];
            for (s, b) in slot[e[0] as usize..].iter_mut().zip(cofactor) {
                *s += &a * b;
            }
        }
    }
    let den = Integer::from(&den_c * &den_g);
    (1..=order)
        .map(|k| {
            let max = if k < mons.start.len() - 1 {
                let part = &delta[mons.start[k] * n..mons.start[k + 1] * n];
                part.iter()
                    .max_by(|a, b| a.cmp_abs(b))
                    .map(|c| Integer::from(c.abs_ref()))
                    .unwrap_or_default()
            } else {
                Integer::new()
            };
            Magnitude::from_rational(&Rational::from((max, den.clone())))
        })
        .collect()
}
