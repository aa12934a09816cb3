//! Characteristic polynomials of matrices over Q[t1..tk] by evaluation, interpolation and
//! Chinese remaindering over word-size primes.

use super::Matrix;
use super::charpoly::charpoly_berkowitz;
use crate::domain::{RationalField, Ring, Zp, word_primes};
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly, MultiPolyRing};
use rayon::prelude::*;
use rug::{Integer, Rational};

/// Grids larger than this many points fall back to Berkowitz.
const MAX_POINTS: usize = 2_000_000;

// ------------------------------------------------------------------------------------------
// the numeric kernel: det(x·I − M) mod p by Hessenberg reduction
// ------------------------------------------------------------------------------------------

/// Coefficients `c_0..c_n` (low degree first, `c_n = 1`) of `det(x·I − M)` over Z/p for the
/// square matrix `m` (destroyed: the kernel works in place, so a caller evaluating many
/// matrices reuses one buffer). Hessenberg reduction with exact pivots, then the Hessenberg
/// recurrence: O(n³) products in Z/p.
fn charpoly_hessenberg_mod(m: &mut Matrix<Zp>, out: &mut [u64]) {
    let f = *m.ring();
    let n = m.rows();
    let m = m.entries_mut();
    // similarity reduction to upper Hessenberg form
    for k in 0..n.saturating_sub(2) {
        let Some(piv) = (k + 1..n).find(|&i| m[i * n + k] != 0) else {
            continue;
        };
        if piv != k + 1 {
            for j in 0..n {
                m.swap(piv * n + j, (k + 1) * n + j);
            }
            for i in 0..n {
                m.swap(i * n + piv, i * n + k + 1);
            }
        }
        let inv = f.inv(&m[(k + 1) * n + k]);
        for i in k + 2..n {
            let t = m[i * n + k];
            if t == 0 {
                continue;
            }
            let u = f.mul(&t, &inv);
            // row_i −= u·row_(k+1)
            for j in k..n {
                let v = m[(k + 1) * n + j];
                if v != 0 {
                    m[i * n + j] = f.sub(&m[i * n + j], &f.mul(&u, &v));
                }
            }
            // col_(k+1) += u·col_i
            for r in 0..n {
                let v = m[r * n + i];
                if v != 0 {
                    m[r * n + k + 1] = f.add(&m[r * n + k + 1], &f.mul(&u, &v));
                }
            }
        }
    }
    // p_0 = 1; p_k = (x − h_kk) p_(k−1) − Σ_(i<k) h_ik (∏_(j=i+1..k) h_(j,j−1)) p_(i−1)
    // (1-based in the formula; polys stored low degree first in `polys[k]`)
    let one = f.one();
    let mut polys: Vec<Vec<u64>> = vec![vec![one]];
    for k in 0..n {
        let prev = &polys[k];
        let mut next = vec![0u64; k + 2];
        for (d, &c) in prev.iter().enumerate() {
            next[d + 1] = f.add(&next[d + 1], &c);
            next[d] = f.sub(&next[d], &f.mul(&m[k * n + k], &c));
        }
        let mut prod = one;
        for i in (0..k).rev() {
            prod = f.mul(&prod, &m[(i + 1) * n + i]);
            if prod == 0 {
                break;
            }
            let h = f.mul(&m[i * n + k], &prod);
            if h == 0 {
                continue;
            }
            for (d, &c) in polys[i].iter().enumerate() {
                next[d] = f.sub(&next[d], &f.mul(&h, &c));
            }
        }
        polys.push(next);
    }
    out.copy_from_slice(&polys[n]);
}

// ------------------------------------------------------------------------------------------
// the simplex grid and Newton interpolation on it
// ------------------------------------------------------------------------------------------

/// All exponent vectors of `k` variables with total degree ≤ `deg`, in a fixed order, and a
/// dense index `(deg+1)^k → position`.
struct Simplex {
    k: usize,
    deg: usize,
    points: Vec<Vec<u32>>,
    index: Vec<usize>,
}

impl Simplex {
    fn new(k: usize, deg: usize) -> Option<Self> {
        let side = deg + 1;
        let cube = side.checked_pow(k as u32)?;
        if cube > 8 * MAX_POINTS {
            return None;
        }
        let mut points = Vec::new();
        let mut index = vec![usize::MAX; cube];
        let mut e = vec![0u32; k];
        loop {
            let s: usize = e.iter().map(|&x| x as usize).sum();
            if s <= deg {
                index[Self::flat(&e, side)] = points.len();
                points.push(e.clone());
            }
            // next vector in the cube
            let mut i = 0;
            loop {
                if i == k {
                    return (points.len() <= MAX_POINTS).then_some(Simplex {
                        k,
                        deg,
                        points,
                        index,
                    });
                }
                e[i] += 1;
                if e[i] as usize <= deg {
                    break;
                }
                e[i] = 0;
                i += 1;
            }
        }
    }
    fn flat(e: &[u32], side: usize) -> usize {
        e.iter().rev().fold(0, |acc, &x| acc * side + x as usize)
    }
    fn pos(&self, e: &[u32]) -> usize {
        self.index[Self::flat(e, self.deg + 1)]
    }
}

/// In place: values at the simplex grid (nodes 0, 1, 2, … in every variable) → coefficients in
/// the monomial basis of the unique polynomial of total degree ≤ deg through them.
///
/// Newton divided differences one variable at a time on each grid line (the line through
/// `e` in variable `v` has `deg − Σ_(w≠v) e_w + 1` points; the `j`-th divided difference on
/// its first `j + 1` points only sees Newton basis terms of degree ≤ `j` in `v`, so the
/// triangular grid suffices), then Newton → monomial conversion the same way.
fn interpolate(f: &Zp, s: &Simplex, vals: &mut [u64], inv_small: &[u64]) {
    let mut line = Vec::with_capacity(s.deg + 1);
    let mut idx = Vec::with_capacity(s.deg + 1);
    let mut mono = Vec::with_capacity(s.deg + 1);
    // pass 0: divided differences in every variable (→ Newton tensor coefficients);
    // pass 1: Newton → monomial basis in every variable
    for pass in 0..2 {
        for v in 0..s.k {
            for e in &s.points {
                if e[v] != 0 {
                    continue;
                }
                let rest: usize = e.iter().map(|&x| x as usize).sum();
                let len = s.deg - rest + 1;
                idx.clear();
                let mut q = e.clone();
                for t in 0..len {
                    q[v] = t as u32;
                    idx.push(s.pos(&q));
                }
                line.clear();
                line.extend(idx.iter().map(|&i| vals[i]));
                if pass == 0 {
                    // nodes x_t = t: g_t ← (g_t − g_(t−1)) / j
                    for (j, &inv_j) in inv_small.iter().enumerate().take(len).skip(1) {
                        for t in (j..len).rev() {
                            line[t] = f.mul(&f.sub(&line[t], &line[t - 1]), &inv_j);
                        }
                    }
                    for (t, &i) in idx.iter().enumerate() {
                        vals[i] = line[t];
                    }
                } else {
                    // Horner: P = c_L; P ← P·(x − t) + c_t
                    mono.clear();
                    mono.resize(len, 0);
                    mono[0] = line[len - 1];
                    for (deg_p, t) in (0..len - 1).rev().enumerate() {
                        let tt = f.from_u64(t as u64);
                        for d in (0..=deg_p).rev() {
                            let c = mono[d];
                            mono[d + 1] = f.add(&mono[d + 1], &c);
                            mono[d] = f.sub(&0, &f.mul(&c, &tt));
                        }
                        mono[0] = f.add(&mono[0], &line[t]);
                    }
                    for (t, &i) in idx.iter().enumerate() {
                        vals[i] = mono[t];
                    }
                }
            }
        }
    }
}

// ------------------------------------------------------------------------------------------
// the driver
// ------------------------------------------------------------------------------------------

/// The number of evaluation points [`charpoly_modular`] uses for `a` (the simplex grid of
/// total degree `n · max deg a_ij` in the variables that occur), each one Hessenberg
/// reduction per prime: the size of the modular method, for cost comparisons. Saturates at
/// `u64::MAX`.
pub(crate) fn evaluation_points(a: &Matrix<MultiPolyRing<RationalField>>) -> u64 {
    let (active, e_deg) = grid_shape(a);
    let deg = (a.rows() * e_deg) as u64;
    // C(deg + k, k), one factor at a time (each partial product is a binomial coefficient)
    let mut c: u128 = 1;
    for i in 1..=active.len() as u128 {
        c = c * (deg as u128 + i) / i;
        if c > u64::MAX as u128 {
            return u64::MAX;
        }
    }
    c as u64
}

/// The variables that occur in `a` (the grid's dimensions) and the largest total degree of an
/// entry, `e`: the coefficients of `det(y·I − A)` have total degree at most `n·e` (the grid's
/// degree).
fn grid_shape(a: &Matrix<MultiPolyRing<RationalField>>) -> (Vec<usize>, usize) {
    let active: Vec<usize> = (0..a.ring().vars().len())
        .filter(|&v| {
            a.entries()
                .iter()
                .any(|e| e.degree_in(v).is_some_and(|d| d > 0))
        })
        .collect();
    let e_deg = a
        .entries()
        .iter()
        .filter_map(|e| e.total_degree())
        .max()
        .unwrap_or(0) as usize;
    (active, e_deg)
}

/// `det(x·I − A)` for a matrix over Q[t1..tk] (the same result as
/// [`charpoly_berkowitz`](super::charpoly::charpoly_berkowitz)), by evaluation at integer
/// points, characteristic polynomials of word-size matrices modulo 62-bit primes,
/// interpolation and Chinese remaindering.
///
/// # Algorithm
/// 1. The entries are brought to Z\[t\] by the common denominator `d` of all coefficients:
///    `det(x·I − A) = d^(−n) · det(y·I − d·A)` at `y = d·x`.
/// 2. With `e` the largest total degree of an entry, the coefficient of `y^(n−i)` has total
///    degree ≤ `i·e ≤ n·e = D`; it is determined by its values on the simplex grid
///    `{t ∈ {0..D}^k : Σ t ≤ D}` (C(D + k, k) points).
/// 3. Every coefficient of `det(y·I − d·A)` is bounded by `B = ∏_rows (1 + Σ_j ‖d·A_ij‖₁)`
///    (the 1-norm of a product is at most the product of the 1-norms, and the permanent of
///    the matrix of norms is at most the product of its row sums); primes are used until
///    their product exceeds `2B`.
/// 4. For each prime: the integer matrix is evaluated at every grid point (in parallel on
///    rayon), `det(y·I − M)` mod p by Hessenberg reduction (O(n³) Montgomery products), each
///    coefficient interpolated on the simplex (Newton divided differences, one variable at a
///    time), then the images are combined by CRT in the symmetric range and divided by
///    `d^(n−i)`.
///
/// Every step is exact, so the result is exactly Berkowitz's. Falls back to Berkowitz when
/// the grid would exceed two million points.
///
/// ```
/// use hensel_lab::matrix::{charpoly::{charpoly_berkowitz, charpoly_modular}, parse_matrix};
/// let m = parse_matrix("2 2\na, 1/2\nb - 1, 3*a + b\n", Some("x")).unwrap();
/// assert!(charpoly_modular(&m).unwrap().eq_exact(&charpoly_berkowitz(&m).unwrap()));
/// ```
///
/// # Errors
/// When `a` is not square, or the exponents of the result would exceed
/// [`crate::poly::MAX_MONOMIAL_EXPONENT`] ([`super::charpoly::check_charpoly_exponents`]).
pub fn charpoly_modular(
    a: &Matrix<MultiPolyRing<RationalField>>,
) -> Result<DensePoly<MultiPolyRing<RationalField>>> {
    if !a.is_square() {
        return Err(Error::invalid(format!(
            "the characteristic polynomial needs a square matrix, not {}×{}",
            a.rows(),
            a.cols()
        )));
    }
    super::charpoly::check_charpoly_exponents(a)?;
    let n = a.rows();
    let ring = a.ring().clone();
    let vars = ring.vars().clone();
    if n == 0 {
        return charpoly_berkowitz(a);
    }
    // active variables, the grid's degree and the common denominator
    let (active, e_deg) = grid_shape(a);
    let k = active.len();
    let mut den = Integer::from(1);
    for e in a.entries() {
        for c in e.coeffs() {
            if *c.denom() != 1 {
                den.lcm_mut(c.denom());
            }
        }
    }
    let deg = n * e_deg;
    let Some(simplex) = Simplex::new(k, deg) else {
        return charpoly_berkowitz(a);
    };
    // integer entries: terms (exponents in the active variables, integer coefficient)
    let entries: Vec<Vec<(Vec<u32>, Integer)>> = a
        .entries()
        .iter()
        .map(|e| {
            e.terms()
                .map(|(ex, c)| {
                    let z = c.numer() * Integer::from(den.div_exact_ref(c.denom()));
                    (active.iter().map(|&v| ex[v]).collect(), z)
                })
                .collect()
        })
        .collect();
    // the coefficient bound and the number of primes
    let mut bound = Integer::from(1);
    for i in 0..n {
        let mut row = Integer::from(1);
        for j in 0..n {
            for (_, z) in &entries[i * n + j] {
                row += Integer::from(z.abs_ref());
            }
        }
        bound *= row;
    }
    let need = bound.significant_bits() as usize + 2;
    let ps: Vec<Zp> = word_primes().take(need.div_ceil(61)).collect();
    // images: per prime, per coefficient index i (of y^i, i < n), per grid point
    let npts = simplex.points.len();
    let images: Vec<Vec<u64>> = ps
        .iter()
        .map(|f| image_mod(f, &simplex, &entries, n))
        .collect();
    // CRT (Garner with a running modulus), symmetric range, divide by d^(n−i)
    let mut coeffs: Vec<MultiPoly<RationalField>> = Vec::with_capacity(n + 1);
    let den_pows: Vec<Integer> = (0..=n)
        .map(|j| {
            use rug::ops::Pow;
            Integer::from((&den).pow(j as u32))
        })
        .collect();
    let mut modulus = Integer::from(1);
    let mut moduli = Vec::with_capacity(ps.len());
    for f in &ps {
        moduli.push(modulus.clone());
        modulus *= f.modulus();
    }
    let half = Integer::from(&modulus >> 1);
    struct Crt {
        f: Zp,
        pz: Integer,
        inv_m: u64,
    }
    let crts: Vec<Crt> = ps
        .iter()
        .zip(&moduli)
        .map(|(&f, m)| {
            let pz = Integer::from(f.modulus());
            let mm = Integer::from(m.modulo_ref(&pz)).to_u64().expect("reduced");
            Crt {
                f,
                pz,
                inv_m: f.inv(&f.from_u64(mm)),
            }
        })
        .collect();
    for i in 0..n {
        let max_deg = (n - i) * e_deg;
        let mut terms = Vec::new();
        for (pt, e) in simplex.points.iter().enumerate() {
            if e.iter().map(|&x| x as usize).sum::<usize>() > max_deg {
                continue;
            }
            let mut x = Integer::new();
            for (pi, crt) in crts.iter().enumerate() {
                let r = crt.f.to_u64(&images[pi][i * npts + pt]);
                // x ← x + M·((r − x) / M mod p)
                let x_mod = Integer::from(x.modulo_ref(&crt.pz))
                    .to_u64()
                    .expect("reduced");
                let p = crt.f.modulus();
                let diff = crt.f.from_u64((r + p - x_mod) % p);
                let t = crt.f.to_u64(&crt.f.mul(&diff, &crt.inv_m));
                x += Integer::from(&moduli[pi] * t);
            }
            if x > half {
                x -= &modulus;
            }
            if x != 0 {
                let mut ex = vec![0u32; vars.len()];
                for (j, &v) in active.iter().enumerate() {
                    ex[v] = e[j];
                }
                terms.push((ex, Rational::from((x, den_pows[n - i].clone()))));
            }
        }
        coeffs.push(MultiPoly::from_terms(RationalField, vars.clone(), terms));
    }
    coeffs.push(MultiPoly::constant(
        RationalField,
        vars.clone(),
        Rational::from(1),
    ));
    Ok(DensePoly::new(ring, coeffs))
}

/// For one prime: the interpolated monomial coefficients of every `y^i`, `i < n`, laid out
/// as `[i * npts + point]` (Montgomery form).
fn image_mod(f: &Zp, s: &Simplex, entries: &[Vec<(Vec<u32>, Integer)>], n: usize) -> Vec<u64> {
    let k = s.k;
    // the distinct monomials of the entries, and every entry as (monomial id, coefficient)
    // terms in one flat array
    let mut monos: Vec<Vec<u32>> = Vec::new();
    let mut offsets = Vec::with_capacity(entries.len() + 1);
    let mut flat: Vec<(u32, u64)> = Vec::new();
    offsets.push(0);
    for t in entries {
        for (e, z) in t {
            let id = match monos.iter().position(|m| m == e) {
                Some(id) => id,
                None => {
                    monos.push(e.clone());
                    monos.len() - 1
                }
            };
            flat.push((id as u32, f.from_integer(z)));
        }
        offsets.push(flat.len());
    }
    // powers of the node values: pw[t][e] = t^e (Montgomery)
    let maxe = monos.iter().flatten().copied().max().unwrap_or(0) as usize;
    let pw: Vec<Vec<u64>> = (0..=s.deg)
        .map(|t| {
            let b = f.from_u64(t as u64);
            let mut v = vec![f.one(); maxe + 1];
            for e in 1..=maxe {
                v[e] = f.mul(&v[e - 1], &b);
            }
            v
        })
        .collect();
    let npts = s.points.len();
    let mut per_point = vec![0u64; npts * n];
    per_point
        .par_chunks_mut(n)
        .zip(s.points.par_iter())
        .for_each_init(
            || {
                (
                    Matrix::zeros(*f, n, n),
                    vec![0u64; n + 1],
                    vec![0u64; monos.len()],
                )
            },
            |(m, out, mv), (dst, pt)| {
                for (val, mono) in mv.iter_mut().zip(&monos) {
                    let mut t = f.one();
                    for j in 0..k {
                        if mono[j] != 0 {
                            t = f.mul(&t, &pw[pt[j] as usize][mono[j] as usize]);
                        }
                    }
                    *val = t;
                }
                for (slot, w) in m.entries_mut().iter_mut().zip(offsets.windows(2)) {
                    let mut acc = 0u64;
                    for &(id, c) in &flat[w[0]..w[1]] {
                        acc = f.add(&acc, &f.mul(&c, &mv[id as usize]));
                    }
                    *slot = acc;
                }
                charpoly_hessenberg_mod(m, out);
                dst.copy_from_slice(&out[..n]);
            },
        );
    let inv_small: Vec<u64> = (0..=s.deg.max(1))
        .map(|j| {
            if j == 0 {
                0
            } else {
                f.inv(&f.from_u64(j as u64))
            }
        })
        .collect();
    let mut all = vec![0u64; n * npts];
    for i in 0..n {
        let vals = &mut all[i * npts..(i + 1) * npts];
        for (pt, v) in per_point.chunks(n).enumerate() {
            vals[pt] = v[i];
        }
    }
    all.par_chunks_mut(npts)
        .for_each(|vals| interpolate(f, s, vals, &inv_small));
    all
}
