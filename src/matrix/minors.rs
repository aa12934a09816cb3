//! Characteristic polynomials of sparse matrices by expansion into minors.
//!
//! `det(x·I − A)` is the sum over permutations σ of `sgn σ · ∏ (x·I − A)[r, σ(r)]`. Taking
//! the rows one at a time, the partial sums that share the set `S` of columns used so far are
//! one polynomial — the minor on those rows and columns — so the expansion keeps one value
//! per reachable set `S` (a bitmask) and extends it by the non-zero entries of the next row
//! (Laplace expansion with memoisation, as in the sparse determinant of computer-algebra
//! systems). Its cost is the number of reachable sets times the row lengths; for a sparse
//! matrix that is far below the `n⁴/4` ring operations of Berkowitz's algorithm, for a dense
//! one it is `n·2ⁿ⁻¹` and far above. [`ExpansionPlan`] chooses the row order (greedily, on
//! the matrix or its transpose) and counts that cost before any arithmetic, so callers can
//! choose the method.
//!
//! * [`charpoly_minors`] — over any commutative ring (division-free).
//! * [`charpoly_minors_q`] — matrices over Q[t1..tk]: rows cleared of denominators, terms
//!   with packed monomials and `i128` (when a bound allows) or GMP integers, one division at
//!   the end. This is the fast path
//!   of [`super::charpoly::charpoly_q`].

use super::Matrix;
use super::charpoly::require_square;
use crate::domain::{RationalField, Ring};
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MonomialPacking, MultiPoly, MultiPolyRing};
use rug::{Integer, Rational};
use std::collections::HashMap;

/// The largest dimension the expansion handles (its column sets are bitmasks of a `u64`).
pub const MINORS_MAX_DIMENSION: usize = 64;

/// The most column sets an expansion may keep at one step; a plan that would need more is
/// not made (the matrix is too dense for this method).
pub const MINORS_MAX_STATES: usize = 1 << 16;

/// The order in which [`charpoly_minors`] takes the rows, and what it costs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExpansionPlan {
    /// Expand the transpose's rows (the matrix's columns) instead of the matrix's rows.
    pub transposed: bool,
    /// The rows (of the matrix, or of its transpose), in expansion order.
    pub order: Vec<usize>,
    /// The number of (column set, entry) extensions, summed over all steps.
    pub extensions: u64,
    /// The number of ring multiplications of the generic expansion: each extension of a
    /// minor on `k` rows multiplies its `k + 1` coefficients in `x` once.
    pub ring_multiplications: u64,
    /// The largest number of column sets alive at one step.
    pub max_states: usize,
}

impl ExpansionPlan {
    /// Plans the expansion of `det(x·I − A)` for the non-zero pattern `nonzero(i, j)` of an
    /// `n × n` matrix `A` (the diagonal of `x·I − A` is always non-zero). Both the rows and the
    /// columns are tried, each in a greedy order (next the row that brings the fewest columns
    /// not met before, then the shortest); the one with fewer extensions wins. `None` when
    /// `n` exceeds [`MINORS_MAX_DIMENSION`], or every order needs more than
    /// [`MINORS_MAX_STATES`] sets at some step or more than `max_extensions` extensions in
    /// all (planning stops there, so a dense matrix is rejected after a few steps).
    ///
    /// ```
    /// use hensel_lab::matrix::minors::ExpansionPlan;
    /// // a companion-like 4×4 pattern: super-diagonal and a full last row
    /// let nz = |i: usize, j: usize| j == i + 1 || i == 3;
    /// let plan = ExpansionPlan::new(4, nz, u64::MAX).unwrap();
    /// assert!(plan.extensions < 4 * 8); // a dense 4×4 needs n·2^(n−1) = 32
    /// assert!(ExpansionPlan::new(4, nz, 3).is_none());
    /// ```
    pub fn new(
        n: usize,
        nonzero: impl Fn(usize, usize) -> bool,
        max_extensions: u64,
    ) -> Option<Self> {
        if n > MINORS_MAX_DIMENSION {
            return None;
        }
        // bitmask of the non-zero entries of x·I − A along row i (or, transposed, column i)
        let line = |i: usize, entry: &dyn Fn(usize) -> bool| -> u64 {
            (0..n)
                .filter(|&k| k == i || entry(k))
                .fold(0, |m, k| m | 1 << k)
        };
        let rows: Vec<u64> = (0..n).map(|i| line(i, &|j| nonzero(i, j))).collect();
        let cols: Vec<u64> = (0..n).map(|j| line(j, &|i| nonzero(i, j))).collect();
        let by_rows = greedy_plan(&rows, false, max_extensions);
        let by_cols = greedy_plan(&cols, true, max_extensions);
        match (by_rows, by_cols) {
            (Some(r), Some(c)) => Some(if c.extensions < r.extensions { c } else { r }),
            (r, c) => r.or(c),
        }
    }
}

/// The greedy row order for the row patterns `rows` (bitmasks of non-zero columns).
fn greedy_plan(rows: &[u64], transposed: bool, max_extensions: u64) -> Option<ExpansionPlan> {
    let n = rows.len();
    let mut states: Vec<u64> = vec![0];
    let mut left: Vec<usize> = (0..n).collect();
    let mut order = Vec::with_capacity(n);
    let (mut extensions, mut multiplications, mut max_states) = (0u64, 0u64, 1usize);
    let mut covered = 0u64;
    for level in 0..n {
        // next the row that brings the fewest new columns, then the shortest row
        let pos = (0..left.len())
            .min_by_key(|&p| {
                let r = rows[left[p]];
                ((r & !covered).count_ones(), r.count_ones())
            })
            .expect("a row is left");
        let row = left.remove(pos);
        let (next, ext) = extend(&states, rows[row]);
        if next.len() > MINORS_MAX_STATES {
            return None;
        }
        covered |= rows[row];
        order.push(row);
        extensions += ext;
        if extensions > max_extensions {
            return None;
        }
        multiplications += ext * (level as u64 + 1);
        max_states = max_states.max(next.len());
        states = next;
    }
    Some(ExpansionPlan {
        transposed,
        order,
        extensions,
        ring_multiplications: multiplications,
        max_states,
    })
}

/// The column sets reachable from `states` through a row with pattern `row`, sorted, and
/// the number of extensions made.
fn extend(states: &[u64], row: u64) -> (Vec<u64>, u64) {
    let mut next = Vec::with_capacity(states.len() * 2);
    let mut ext = 0u64;
    for &s in states {
        let mut free = row & !s;
        while free != 0 {
            let bit = free & free.wrapping_neg();
            next.push(s | bit);
            ext += 1;
            free ^= bit;
        }
    }
    next.sort_unstable();
    next.dedup();
    (next, ext)
}

/// Whether placing column `j` after the columns of `used` changes the permutation's sign
/// (one transposition per used column greater than `j`, so: whether there are an odd number).
fn placement_sign_negative(used: u64, j: usize) -> bool {
    (used >> j >> 1).count_ones() % 2 == 1
}

/// Whether the permutation `order` (a sequence of distinct indices) is odd.
fn is_odd_permutation(order: &[usize]) -> bool {
    let mut inversions = 0usize;
    for (k, &a) in order.iter().enumerate() {
        inversions += order[k + 1..].iter().filter(|&&b| b < a).count();
    }
    inversions % 2 == 1
}

fn plan_for<R: Ring>(a: &Matrix<R>) -> Result<ExpansionPlan> {
    let r = a.ring();
    ExpansionPlan::new(a.rows(), |i, j| !r.is_zero(a.get(i, j)), u64::MAX).ok_or_else(|| {
        Error::invalid(format!(
            "the {n}×{n} matrix is too dense (or too large) for the expansion into minors: \
             it would keep more than {MINORS_MAX_STATES} column sets (or exceed dimension \
             {MINORS_MAX_DIMENSION}); use Berkowitz's algorithm",
            n = a.rows()
        ))
    })
}

/// `det(x·I − A)`, monic of degree n, by expansion into minors along the plan of
/// [`ExpansionPlan::new`]: division-free, over any commutative ring; cost
/// [`ExpansionPlan::ring_multiplications`] ring multiplications.
///
/// ```
/// use hensel_lab::matrix::{charpoly::charpoly_berkowitz, minors::charpoly_minors, parse_matrix};
/// let m = parse_matrix("3 3\n0, 1, 0\n0, 0, 1\na, b, 2\n", Some("x")).unwrap();
/// let p = charpoly_minors(&m).unwrap();
/// assert!(p.eq_exact(&charpoly_berkowitz(&m).unwrap()));
/// ```
///
/// # Errors
/// When `a` is not square, or it is too dense or too large for the method (see
/// [`ExpansionPlan::new`]); [`Error::Interrupted`] when a progress sink stops it (it reports
/// each row, [`crate::progress`]).
pub fn charpoly_minors<R: Ring>(a: &Matrix<R>) -> Result<DensePoly<R>> {
    let n = require_square(a)?;
    let r = a.ring().clone();
    if n == 0 {
        return Ok(DensePoly::constant(r.clone(), r.one()));
    }
    let plan = plan_for(a)?;
    let entry = |row: usize, col: usize| {
        if plan.transposed {
            a.get(col, row)
        } else {
            a.get(row, col)
        }
    };
    // minor values: coefficients in x, low degree first
    let mut states: Vec<(u64, Vec<R::Element>)> = vec![(0, vec![r.one()])];
    for (level, &row) in plan.order.iter().enumerate() {
        crate::progress::report("charpoly (minors): row", level as u64, n as u64)?;
        let mut index: HashMap<u64, usize> = HashMap::with_capacity(states.len() * 2);
        let mut next: Vec<(u64, Vec<R::Element>)> = Vec::new();
        for (used, value) in &states {
            for j in 0..n {
                let e = entry(row, j);
                let e_nonzero = !r.is_zero(e);
                if used >> j & 1 == 1 || (row != j && !e_nonzero) {
                    continue;
                }
                let set = used | 1 << j;
                let k = *index.entry(set).or_insert_with(|| {
                    next.push((set, vec![r.zero(); level + 2]));
                    next.len() - 1
                });
                let target = &mut next[k].1;
                let negative = placement_sign_negative(*used, j);
                // the entry of x·I − A is −a (+ x on the diagonal)
                if e_nonzero {
                    for (t, c) in value.iter().enumerate() {
                        let p = r.mul(e, c);
                        if negative {
                            r.add_assign(&mut target[t], &p);
                        } else {
                            r.sub_assign(&mut target[t], &p);
                        }
                    }
                }
                if row == j {
                    for (t, c) in value.iter().enumerate() {
                        if negative {
                            r.sub_assign(&mut target[t + 1], c);
                        } else {
                            r.add_assign(&mut target[t + 1], c);
                        }
                    }
                }
            }
        }
        states = next;
    }
    let (_, mut coeffs) = states.pop().ok_or_else(|| {
        Error::Internal("the expansion into minors lost its last column set".into())
    })?;
    if is_odd_permutation(&plan.order) {
        coeffs = coeffs.iter().map(|c| r.neg(c)).collect();
    }
    Ok(DensePoly::new(r, coeffs))
}

/// A polynomial with packed monomials (the ring's variables, then the characteristic
/// variable, in the fields of a [`MonomialPacking`]) and integer coefficients, terms in
/// increasing monomial order, no zeros.
type PackedPoly<C = Integer> = Vec<(u64, C)>;

/// `det(x·I − A)` for a matrix over Q[t1..tk] by expansion into minors on integer
/// polynomials: each row of `x·I − A` is multiplied by the least common multiple `d_i` of its
/// denominators, the minors are kept as sorted lists of (packed monomial, integer) terms,
/// and the determinant is divided by `∏ d_i` once at the end. The coefficients of the result
/// (in `x`) are polynomials of `a`'s ring, as those of
/// [`super::charpoly::charpoly_berkowitz`].
///
/// `None` when the method does not apply: the plan fails ([`ExpansionPlan::new`]), the
/// monomials do not pack into 64 bits, or more than `max_term_products` products of terms
/// would be needed (the caller's budget, so that a dense case gives up early).
///
/// ```
/// use hensel_lab::matrix::{charpoly::charpoly_berkowitz, minors::charpoly_minors_q, parse_matrix};
/// let m = parse_matrix("3 3\n0, 1/2, 0\n0, 0, 1\na - 1/3, b^2, 2\n", Some("x")).unwrap();
/// let p = charpoly_minors_q(&m, u64::MAX).unwrap().unwrap();
/// assert!(p.eq_exact(&charpoly_berkowitz(&m).unwrap()));
/// ```
///
/// # Errors
/// When `a` is not square.
pub fn charpoly_minors_q(
    a: &Matrix<MultiPolyRing<RationalField>>,
    max_term_products: u64,
) -> Result<Option<DensePoly<MultiPolyRing<RationalField>>>> {
    let n = require_square(a)?;
    let ring = a.ring().clone();
    if n == 0 {
        return Ok(Some(DensePoly::constant(ring.clone(), ring.one())));
    }
    // each extension multiplies at least one pair of terms
    let Some(plan) = ExpansionPlan::new(n, |i, j| !a.get(i, j).is_zero(), max_term_products) else {
        return Ok(None);
    };
    let nv = ring.vars().len();
    // degree bounds: each row contributes at most its largest degree in each variable
    let mut bounds = vec![0u64; nv + 1];
    for i in 0..n {
        let mut row_max = vec![0u64; nv];
        for j in 0..n {
            for (m, d) in row_max.iter_mut().zip(a.get(i, j).degrees()) {
                *m = (*m).max(d);
            }
        }
        for (b, m) in bounds.iter_mut().zip(row_max) {
            *b += m;
        }
    }
    bounds[nv] = n as u64;
    let Some(packing) = MonomialPacking::for_bounds(&bounds) else {
        return Ok(None);
    };
    let mut x = vec![0u32; nv + 1];
    x[nv] = 1;
    let x = packing.pack(&x);
    // the rows of D·(x·I − A) as packed integer polynomials
    let mut scale = Integer::from(1);
    let mut rows: Vec<Vec<PackedPoly>> = Vec::with_capacity(n);
    for i in 0..n {
        let mut d = Integer::from(1);
        for j in 0..n {
            for c in a.get(i, j).coeffs() {
                if *c.denom() != 1 {
                    d.lcm_mut(c.denom());
                }
            }
        }
        let row = (0..n)
            .map(|j| {
                let mut terms: PackedPoly = a
                    .get(i, j)
                    .terms()
                    .map(|(e, c)| {
                        let z = -(c.numer() * Integer::from(d.div_exact_ref(c.denom())));
                        (packing.pack(e), z)
                    })
                    .collect();
                if i == j {
                    terms.push((x, d.clone()));
                }
                terms.sort_unstable_by_key(|t| t.0);
                terms
            })
            .collect();
        rows.push(row);
        scale *= d;
    }
    // every minor's coefficients sum in absolute value to at most the product of its rows'
    // 1-norms, so when the product over all rows fits, machine integers cannot overflow
    let mut bound = Integer::from(1);
    for row in &rows {
        let norm: Integer = row
            .iter()
            .flat_map(|e| e.iter().map(|(_, c)| Integer::from(c.abs_ref())))
            .sum();
        bound *= norm;
    }
    // (every entry's coefficient is below its row's norm, so the conversion succeeds)
    let small: Option<Vec<Vec<PackedPoly<i128>>>> = (bound.significant_bits() <= 126)
        .then(|| {
            rows.iter()
                .map(|row| {
                    row.iter()
                        .map(|e| e.iter().map(|(m, c)| Some((*m, c.to_i128()?))).collect())
                        .collect()
                })
                .collect()
        })
        .flatten();
    let det: PackedPoly = if let Some(small) = small {
        match expand(&plan, &small, max_term_products) {
            Some(d) => d.into_iter().map(|(m, c)| (m, Integer::from(c))).collect(),
            None => return Ok(None),
        }
    } else {
        match expand(&plan, &rows, max_term_products) {
            Some(d) => d,
            None => return Ok(None),
        }
    };
    if is_odd_permutation(&plan.order) {
        scale = -scale;
    }
    let mut by_degree: Vec<Vec<(Vec<u32>, Rational)>> = vec![Vec::new(); n + 1];
    let mut exps = vec![0u32; nv + 1];
    for (m, c) in det {
        packing.unpack(m, &mut exps);
        let k = exps[nv] as usize;
        by_degree[k].push((exps[..nv].to_vec(), Rational::from((c, scale.clone()))));
    }
    let coeffs = by_degree
        .into_iter()
        .map(|terms| MultiPoly::from_terms(RationalField, ring.vars().clone(), terms))
        .collect();
    Ok(Some(DensePoly::new(ring, coeffs)))
}

/// The integer coefficients of the expansion: GMP integers, or `i128` when an a-priori
/// bound shows that nothing overflows.
trait Coefficient: Clone {
    fn one() -> Self;
    fn product(a: &Self, b: &Self, negate: bool) -> Self;
    fn accumulate(acc: &mut Self, b: Self);
    fn is_zero(&self) -> bool;
}

impl Coefficient for i128 {
    fn one() -> Self {
        1
    }
    fn product(a: &Self, b: &Self, negate: bool) -> Self {
        if negate { -(a * b) } else { a * b }
    }
    fn accumulate(acc: &mut Self, b: Self) {
        *acc += b;
    }
    fn is_zero(&self) -> bool {
        *self == 0
    }
}

impl Coefficient for Integer {
    fn one() -> Self {
        Integer::from(1)
    }
    fn product(a: &Self, b: &Self, negate: bool) -> Self {
        let p = Integer::from(a * b);
        if negate { -p } else { p }
    }
    fn accumulate(acc: &mut Self, b: Self) {
        *acc += b;
    }
    fn is_zero(&self) -> bool {
        self.is_zero()
    }
}

/// The expansion of `det` of the matrix whose entries are `rows[i][j]` (packed polynomials),
/// along `plan`, without its permutation sign; `None` once more than `max_term_products`
/// products of terms would be needed.
fn expand<C: Coefficient>(
    plan: &ExpansionPlan,
    rows: &[Vec<PackedPoly<C>>],
    max_term_products: u64,
) -> Option<PackedPoly<C>> {
    let n = rows.len();
    let entry = |row: usize, col: usize| -> &PackedPoly<C> {
        if plan.transposed {
            &rows[col][row]
        } else {
            &rows[row][col]
        }
    };
    let mut budget = max_term_products;
    let mut states: Vec<(u64, PackedPoly<C>)> = vec![(0, vec![(0, C::one())])];
    let mut index: HashMap<u64, usize> = HashMap::new();
    for &row in &plan.order {
        index.clear();
        let mut next: Vec<(u64, PackedPoly<C>)> = Vec::new();
        for (used, value) in &states {
            for j in 0..n {
                let e = entry(row, j);
                if used >> j & 1 == 1 || e.is_empty() {
                    continue;
                }
                let products = value.len() as u64 * e.len() as u64;
                budget = budget.checked_sub(products)?;
                let set = used | 1 << j;
                let k = *index.entry(set).or_insert_with(|| {
                    next.push((set, Vec::new()));
                    next.len() - 1
                });
                let target = &mut next[k].1;
                let negative = placement_sign_negative(*used, j);
                target.reserve(value.len() * e.len());
                for (m1, c1) in value {
                    for (m2, c2) in e {
                        target.push((m1 + m2, C::product(c1, c2, negative)));
                    }
                }
            }
        }
        for (_, terms) in &mut next {
            *terms = collect_terms(std::mem::take(terms));
        }
        states = next;
    }
    states.pop().map(|(_, d)| d)
}

/// Sorts `terms` by monomial, adds equal monomials and drops zeros.
fn collect_terms<C: Coefficient>(mut terms: PackedPoly<C>) -> PackedPoly<C> {
    terms.sort_unstable_by_key(|t| t.0);
    let mut out: PackedPoly<C> = Vec::with_capacity(terms.len());
    for (m, c) in terms {
        match out.last_mut() {
            Some((last, acc)) if *last == m => C::accumulate(acc, c),
            _ => {
                if out.last().is_some_and(|(_, acc)| acc.is_zero()) {
                    out.pop();
                }
                out.push((m, c));
            }
        }
    }
    if out.last().is_some_and(|(_, c)| c.is_zero()) {
        out.pop();
    }
    out
}
