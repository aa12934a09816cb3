//! Characteristic polynomials `det(x·I − A)`.
//!
//! * [`charpoly_berkowitz`] — division-free, over any commutative ring (so directly over
//!   Q[alpha_m0, e_plus, f_plus]); O(n⁴) ring operations.
//! * [`charpoly_hessenberg`] — over a field: similarity reduction to upper Hessenberg form, then
//!   the Hessenberg recurrence; O(n³) field operations.
//! * [`charpoly_interpolation`] — for matrices over Q[t1..tk]: evaluate the parameters on a
//!   grid, take Hessenberg characteristic polynomials over Q there, interpolate. A method that
//!   shares no code path with Berkowitz, used to cross-check it.
//!
//! * [`charpoly_modular`] — for matrices over Q[t1..tk]: evaluation at integer points,
//!   Hessenberg modulo 62-bit primes, interpolation on a simplex grid, Chinese remaindering.
//!
//! * [`super::minors::charpoly_minors`] — sparse matrices: expansion into minors, whose cost
//!   is counted from the non-zero pattern before any arithmetic.
//!
//! [`charpoly`] chooses between Berkowitz and the expansion into minors by their counts of
//! ring multiplications; [`charpoly_q`], for matrices over Q[t1..tk], chooses between the
//! integer expansion into minors and the modular method.

use super::Matrix;
pub use super::modular::charpoly_modular;
use crate::domain::{NumericField, RationalField, Ring, ZeroTest};
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly, MultiPolyRing};
use rug::Rational;

/// Checks, before any product, that the exponents of `det(x·I − A)` for a matrix of
/// polynomials fit: its degree in every variable is at most `n · max_ij deg(a_ij)` (a sum of
/// products of `n` entries), which must stay within
/// [`crate::poly::MAX_MONOMIAL_EXPONENT`].
///
/// ```
/// use hensel_lab::matrix::{charpoly::check_charpoly_exponents, parse_matrix};
/// // 2 × 2 with an entry of degree 2^24: the determinant has degree at most 2^25
/// assert!(check_charpoly_exponents(&parse_matrix("2 2\n(t^4096)^4096, 1\n0, 1\n", None).unwrap()).is_ok());
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] naming the variable, the degree bound and the limit.
pub fn check_charpoly_exponents<R: Ring>(a: &Matrix<MultiPolyRing<R>>) -> Result<()> {
    let n = a.rows().max(a.cols()) as u128;
    let vars = a.ring().vars();
    let mut max = vec![0u64; vars.len()];
    for e in a.entries() {
        for (m, d) in max.iter_mut().zip(e.degrees()) {
            *m = (*m).max(d);
        }
    }
    for (k, &d) in max.iter().enumerate() {
        let bound = n * d as u128;
        if bound > crate::poly::MAX_MONOMIAL_EXPONENT as u128 {
            return Err(Error::invalid(format!(
                "the characteristic polynomial of this {n}×{n} matrix may have degree {bound} in {} \
                 (n × the largest entry degree {d}); exponents are limited to {} \
                 (hensel_lab::poly::MAX_MONOMIAL_EXPONENT, 32 bits)",
                vars.names()[k],
                crate::poly::MAX_MONOMIAL_EXPONENT
            )));
        }
    }
    Ok(())
}

/// The dimension of a square matrix; an error naming both dimensions otherwise.
pub(super) fn require_square<R: Ring>(a: &Matrix<R>) -> Result<usize> {
    if !a.is_square() {
        return Err(Error::invalid(format!(
            "the characteristic polynomial needs a square matrix, not {}×{}",
            a.rows(),
            a.cols()
        )));
    }
    Ok(a.rows())
}

/// The ring multiplications of [`charpoly_berkowitz`] on an `n × n` matrix (its loops
/// counted exactly: the products `R·M^j·C`, the powers `M^j·C` and the Toeplitz product), about
/// `n⁴/4`.
pub fn berkowitz_multiplications(n: usize) -> u64 {
    (1..n as u64)
        .map(|k| k * k + (k - 1) * k * k + (k + 1) * (k + 2) / 2 + (k + 1))
        .sum()
}

/// `det(x·I − A)` by the cheaper of Berkowitz's algorithm and the expansion into minors
/// ([`super::minors::charpoly_minors`]), compared by their counts of ring multiplications
/// ([`berkowitz_multiplications`], [`super::minors::ExpansionPlan::ring_multiplications`]):
/// sparse matrices (block-companion forms, the aircraft's blocks) expand into minors, dense
/// ones go to Berkowitz. Both are division-free, so this works over any commutative ring.
///
/// ```
/// use hensel_lab::matrix::{charpoly::{charpoly, charpoly_berkowitz}, parse_matrix};
/// let m = parse_matrix("3 3\n0, 1, 0\n0, 0, 1\n-a, -b, -c\n", Some("x")).unwrap();
/// assert_eq!(charpoly(&m).unwrap().coeffs().len(), 4);
/// assert!(charpoly(&m).unwrap().eq_exact(&charpoly_berkowitz(&m).unwrap()));
/// ```
///
/// # Errors
/// When `a` is not square; [`Error::Interrupted`] when a progress sink stops it (both
/// methods report each row).
pub fn charpoly<R: Ring>(a: &Matrix<R>) -> Result<DensePoly<R>> {
    let n = require_square(a)?;
    let r = a.ring();
    let berkowitz = berkowitz_multiplications(n);
    // an extension costs at least one ring multiplication
    match super::minors::ExpansionPlan::new(n, |i, j| !r.is_zero(a.get(i, j)), berkowitz) {
        Some(plan) if plan.ring_multiplications < berkowitz => super::minors::charpoly_minors(a),
        _ => charpoly_berkowitz(a),
    }
}

/// The integer expansion into minors may spend `points · n³ / MINORS_BUDGET_DIVISOR` products
/// of terms, where `points` is the number of evaluation points of the modular method, before
/// [`charpoly_q`] gives the case to the modular method. Measured on `data/bench/t4` (release
/// build): one term product costs about 27 ns, and the modular method about 0.6–0.7 term
/// products per point and per `n³` (3 ms for the 220 points of the dense 9×9, 60 ms for the
/// 969 of the dense 16×16), so the budget is about a fortieth of the modular method's time:
/// what a dense matrix loses by trying the expansion first. The sparse 9×9 needs 2,189 term
/// products against a budget of 2,505.
pub const MINORS_BUDGET_DIVISOR: u64 = 64;

/// `det(x·I − A)` for a matrix over Q[t1..tk]: the integer expansion into minors
/// ([`super::minors::charpoly_minors_q`]) when the matrix is sparse enough, else the modular
/// method ([`charpoly_modular`]). The expansion runs with a budget of term products
/// ([`MINORS_BUDGET_DIVISOR`]) and gives up to the modular method once it is spent, so a
/// dense matrix costs at most that budget more than the modular method alone.
///
/// ```
/// use hensel_lab::matrix::{charpoly::{charpoly_q, charpoly_berkowitz}, parse_matrix};
/// let m = parse_matrix("3 3\n0, 1, 0\n0, 0, 1\n-a/2, -b, -c^2\n", Some("x")).unwrap();
/// assert!(charpoly_q(&m).unwrap().eq_exact(&charpoly_berkowitz(&m).unwrap()));
/// ```
///
/// # Errors
/// When `a` is not square, or the exponents of the result would exceed
/// [`crate::poly::MAX_MONOMIAL_EXPONENT`] ([`check_charpoly_exponents`]).
pub fn charpoly_q(
    a: &Matrix<MultiPolyRing<RationalField>>,
) -> Result<DensePoly<MultiPolyRing<RationalField>>> {
    let n = require_square(a)?;
    check_charpoly_exponents(a)?;
    let n3 = (n as u64).saturating_pow(3);
    let images = super::modular::evaluation_points(a);
    let budget = images.saturating_mul(n3) / MINORS_BUDGET_DIVISOR;
    match super::minors::charpoly_minors_q(a, budget)? {
        Some(p) => Ok(p),
        None => charpoly_modular(a),
    }
}

/// `det(x·I − A)`, monic of degree n, by Berkowitz's division-free algorithm.
///
/// # Algorithm
/// With `A_r` the leading r×r block, `R` the next row's first r entries, `C` the next
/// column's first r entries and `a` the new diagonal entry, the coefficient vector of
/// `det(x·I − A_(r+1))` is the lower-triangular Toeplitz matrix with first column
/// `(1, −a, −R·C, −R·A_r·C, …, −R·A_r^(r−1)·C)` times that of `det(x·I − A_r)`
/// (Berkowitz 1984; Abdeljaoued–Lombardi). O(n⁴) ring operations, no division, so it works
/// over any commutative ring.
///
/// ```
/// use hensel_lab::domain::{RationalField, Ring};
/// use hensel_lab::matrix::{Matrix, charpoly::charpoly_berkowitz};
/// let q = RationalField;
/// let a = Matrix::from_rows(q, vec![vec![q.from_i64(2), q.from_i64(1)], vec![q.from_i64(1), q.from_i64(2)]]).unwrap();
/// assert_eq!(charpoly_berkowitz(&a).unwrap().to_string(), "x^2 - 4*x + 3");
/// ```
///
/// # Errors
/// When `a` is not square; [`Error::Interrupted`] when a progress sink stops it (it reports
/// each row, [`crate::progress`]).
pub fn charpoly_berkowitz<R: Ring>(a: &Matrix<R>) -> Result<DensePoly<R>> {
    let n = require_square(a)?;
    let r = a.ring().clone();
    if n == 0 {
        return Ok(DensePoly::constant(r.clone(), r.one()));
    }
    // coefficient vectors from the highest degree down
    let mut p = vec![r.one(), r.neg(a.get(0, 0))];
    for k in 1..n {
        crate::progress::report("charpoly (Berkowitz): row", k as u64, n as u64)?;
        // t = (1, −a_kk, −R·C, −R·M·C, …) with M = A[0..k, 0..k], R = A[k, 0..k], C = A[0..k, k]
        let mut t = Vec::with_capacity(k + 2);
        t.push(r.one());
        t.push(r.neg(a.get(k, k)));
        let mut v: Vec<R::Element> = (0..k).map(|i| a.get(i, k).clone()).collect(); // M^j · C
        for j in 0..k {
            let mut rv = r.zero();
            for (i, vi) in v.iter().enumerate() {
                r.mul_add_assign(&mut rv, a.get(k, i), vi);
            }
            t.push(r.neg(&rv));
            if j + 1 < k {
                v = (0..k)
                    .map(|i| {
                        let mut acc = r.zero();
                        for (l, vl) in v.iter().enumerate() {
                            r.mul_add_assign(&mut acc, a.get(i, l), vl);
                        }
                        acc
                    })
                    .collect();
            }
        }
        // q = T·p, T lower triangular Toeplitz (k+2)×(k+1) with first column t
        let q: Vec<R::Element> = (0..k + 2)
            .map(|i| {
                let mut acc = r.zero();
                for (j, pj) in p.iter().enumerate().take(i + 1) {
                    r.mul_add_assign(&mut acc, &t[i - j], pj);
                }
                acc
            })
            .collect();
        p = q;
    }
    p.reverse();
    Ok(DensePoly::new(r, p))
}

/// `det(x·I − A)` over a field, by reduction to upper Hessenberg form.
///
/// # Algorithm
/// Gaussian similarity transformations (Wilkinson): for each column, a pivot below the
/// subdiagonal is chosen — the largest in magnitude, or for exact fields any non-zero one —
/// swapped up (with the matching column swap) and used to clear the entries below it; entries
/// that `test` finds negligible (relative to the column's max-norm) count as zero. Then the
/// recurrence `p_k = (x − h_kk)·p_(k−1) − Σ_i h_ik·∏ h_(j,j−1)·p_(i−1)`. O(n³).
///
/// # Errors
/// When `a` is not square.
pub fn charpoly_hessenberg<F: NumericField>(
    a: &Matrix<F>,
    test: &ZeroTest,
) -> Result<DensePoly<F>> {
    let n = require_square(a)?;
    let f = a.ring().clone();
    let mut h = a.clone();
    for col in 0..n.saturating_sub(2) {
        let norm = (col + 1..n).map(|i| f.magnitude(h.get(i, col))).fold(
            crate::domain::Magnitude::ZERO,
            crate::domain::Magnitude::max,
        );
        let pivot = (col + 1..n)
            .filter(|&i| !test.is_negligible(&f, h.get(i, col), norm))
            .max_by(|&i, &j| {
                f.magnitude(h.get(i, col))
                    .partial_cmp(&f.magnitude(h.get(j, col)))
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
        let Some(piv) = pivot else { continue };
        if piv != col + 1 {
            swap_rows(&mut h, piv, col + 1);
            swap_cols(&mut h, piv, col + 1);
        }
        let p = h.get(col + 1, col).clone();
        for i in col + 2..n {
            if f.is_zero(h.get(i, col)) {
                continue;
            }
            let m = f.try_div(h.get(i, col), &p)?;
            // row_i −= m·row_(col+1)
            for j in 0..n {
                let t = f.mul(&m, h.get(col + 1, j));
                let v = f.sub(h.get(i, j), &t);
                h.set(i, j, v);
            }
            h.set(i, col, f.zero());
            // col_(col+1) += m·col_i  (the inverse transformation on the right)
            for k in 0..n {
                let t = f.mul(&m, h.get(k, i));
                let v = f.add(h.get(k, col + 1), &t);
                h.set(k, col + 1, v);
            }
        }
    }
    // Hessenberg recurrence
    let x = DensePoly::x(f.clone());
    let mut polys: Vec<DensePoly<F>> = vec![DensePoly::constant(f.clone(), f.one())];
    for k in 0..n {
        let mut pk = x
            .sub(&DensePoly::constant(f.clone(), h.get(k, k).clone()))
            .mul(&polys[k]);
        let mut prod = f.one();
        for i in (0..k).rev() {
            f.mul_assign(&mut prod, h.get(i + 1, i));
            let c = f.mul(&prod, h.get(i, k));
            pk = pk.sub(&polys[i].scale(&c));
        }
        polys.push(pk);
    }
    Ok(polys.pop().expect("n+1 polynomials"))
}

fn swap_rows<R: Ring>(m: &mut Matrix<R>, a: usize, b: usize) {
    for j in 0..m.cols() {
        let x = m.get(a, j).clone();
        let y = m.get(b, j).clone();
        m.set(a, j, y);
        m.set(b, j, x);
    }
}

fn swap_cols<R: Ring>(m: &mut Matrix<R>, a: usize, b: usize) {
    for i in 0..m.rows() {
        let x = m.get(i, a).clone();
        let y = m.get(i, b).clone();
        m.set(i, a, y);
        m.set(i, b, x);
    }
}

/// `det(x·I − A)` for a matrix over Q[t1..tk] by evaluation and interpolation: an
/// independent cross-check of [`charpoly_berkowitz`]. The result is a polynomial in the
/// variable `var` (which must be in the ring's variable list and must not occur in `a`)
/// and the parameters.
///
/// # Algorithm
/// The degree of `det(x·I − A)` in a parameter `t` is at most the sum over the rows of the
/// row's largest degree in `t`. The parameters are set to the integer grid `0..=deg_t`, the
/// characteristic polynomial of each numeric matrix is computed over Q by
/// [`charpoly_hessenberg`], and each coefficient is interpolated one dimension at a time
/// (Newton divided differences). Cost: ∏(deg_t + 1) Hessenberg reductions.
///
/// # Errors
/// When `a` is not square, `var` is not a variable of the ring, or `var` occurs in `a`.
pub fn charpoly_interpolation(
    a: &Matrix<MultiPolyRing<RationalField>>,
    var: &str,
) -> Result<MultiPoly<RationalField>> {
    let n = require_square(a)?;
    let ring = a.ring().clone();
    let vars = ring.vars().clone();
    let xi = vars.require(var)?;
    if a.entries()
        .iter()
        .any(|e| e.degree_in(xi).is_some_and(|d| d > 0))
    {
        return Err(Error::invalid(format!(
            "the matrix entries contain the variable '{var}'"
        )));
    }
    let params: Vec<usize> = (0..vars.len()).filter(|&i| i != xi).collect();
    let bounds: Vec<usize> = params
        .iter()
        .map(|&v| {
            (0..n)
                .map(|i| {
                    (0..n)
                        .filter_map(|j| a.get(i, j).degree_in(v))
                        .max()
                        .unwrap_or(0) as usize
                })
                .sum()
        })
        .collect();
    let sizes: Vec<usize> = bounds.iter().map(|b| b + 1).collect();
    let total: usize = sizes.iter().product();
    if total > 1_000_000 {
        return Err(Error::invalid(format!(
            "interpolation grid of {total} points is too large"
        )));
    }
    let q = RationalField;
    // values[x-degree][grid index]
    let mut values: Vec<Vec<Rational>> = vec![vec![Rational::new(); total]; n + 1];
    let mut idx = vec![0usize; params.len()];
    for flat in 0..total {
        // decode the multi-index (last parameter fastest)
        let mut rem = flat;
        for d in (0..params.len()).rev() {
            idx[d] = rem % sizes[d];
            rem /= sizes[d];
        }
        let mut point = vec![Rational::new(); vars.len()];
        for (d, &v) in params.iter().enumerate() {
            point[v] = Rational::from(idx[d] as i64);
        }
        let numeric = Matrix::new(
            q,
            n,
            n,
            a.entries()
                .iter()
                .map(|e| e.eval(&point))
                .collect::<Result<Vec<_>>>()?,
        )?;
        let cp = charpoly_hessenberg(&numeric, &ZeroTest::EXACT)?;
        for (k, slot) in values.iter_mut().enumerate() {
            slot[flat] = cp.coeff(k);
        }
    }
    // interpolate each coefficient along each dimension in place
    let mut terms = Vec::new();
    for (k, vals) in values.iter_mut().enumerate() {
        for d in 0..params.len() {
            interpolate_dimension(vals, &sizes, d);
        }
        for (flat, c) in vals.iter().enumerate() {
            if *c.numer() == 0 {
                continue;
            }
            let mut e = vec![0u32; vars.len()];
            e[xi] = k as u32;
            let mut rem = flat;
            for d in (0..params.len()).rev() {
                e[params[d]] = (rem % sizes[d]) as u32;
                rem /= sizes[d];
            }
            terms.push((e, c.clone()));
        }
    }
    Ok(MultiPoly::from_terms(q, vars, terms))
}

/// Replaces the values on each line along dimension `d` (at the points 0, 1, …, m−1) by the
/// monomial coefficients of the interpolating polynomial.
fn interpolate_dimension(vals: &mut [Rational], sizes: &[usize], d: usize) {
    let m = sizes[d];
    let stride: usize = sizes[d + 1..].iter().product();
    let outer: usize = sizes[..d].iter().product();
    for o in 0..outer {
        for s in 0..stride {
            let base = o * m * stride + s;
            let line: Vec<Rational> = (0..m).map(|i| vals[base + i * stride].clone()).collect();
            let coeffs = newton_interpolate_integers(&line);
            for (i, c) in coeffs.into_iter().enumerate() {
                vals[base + i * stride] = c;
            }
        }
    }
}

/// Monomial coefficients of the polynomial of degree < m through (i, y_i), i = 0..m.
fn newton_interpolate_integers(y: &[Rational]) -> Vec<Rational> {
    let m = y.len();
    // divided differences on the nodes 0..m
    let mut dd = y.to_vec();
    for level in 1..m {
        for i in (level..m).rev() {
            dd[i] = Rational::from(&dd[i] - &dd[i - 1]) / Rational::from(level as i64);
        }
    }
    // expand Σ dd_k ∏_{j<k} (t − j) by Horner from the top
    let mut coeffs = vec![Rational::new(); m];
    for k in (0..m).rev() {
        // coeffs ← coeffs·(t − k) + dd_k
        for i in (0..m).rev() {
            let shifted = if i > 0 {
                coeffs[i - 1].clone()
            } else {
                Rational::new()
            };
            let v = shifted - Rational::from(&coeffs[i] * k as i64);
            coeffs[i] = v;
        }
        coeffs[0] += &dd[k];
    }
    coeffs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_interpolation_recovers_cubic() {
        // y = 2t^3 − t + 5 at t = 0..4
        let y: Vec<Rational> = (0..5i64)
            .map(|t| Rational::from(2 * t * t * t - t + 5))
            .collect();
        let c = newton_interpolate_integers(&y);
        let expected = [5, -1, 0, 2, 0];
        for (ci, e) in c.iter().zip(expected) {
            assert_eq!(*ci, Rational::from(e));
        }
    }

    #[test]
    fn berkowitz_of_companion_matrix() {
        // the companion matrix of x^3 − 2x^2 + 3x − 4
        let q = RationalField;
        let z = || q.zero();
        let o = || q.one();
        let a = Matrix::from_rows(
            q,
            vec![
                vec![z(), z(), q.from_i64(4)],
                vec![o(), z(), q.from_i64(-3)],
                vec![z(), o(), q.from_i64(2)],
            ],
        )
        .unwrap();
        assert_eq!(
            charpoly_berkowitz(&a).unwrap().to_string(),
            "x^3 - 2*x^2 + 3*x - 4"
        );
        assert_eq!(
            charpoly_hessenberg(&a, &ZeroTest::EXACT)
                .unwrap()
                .to_string(),
            "x^3 - 2*x^2 + 3*x - 4"
        );
    }
}
