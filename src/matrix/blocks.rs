//! Block-triangular structure of a square matrix, and the factorisation of the characteristic
//! polynomial that it gives.
//!
//! Draw an edge `i → j` for every structurally non-zero off-diagonal entry `A[i][j]`. The
//! strongly connected components of that graph, listed so that every edge goes from an
//! earlier component to the same or a later one, are the diagonal blocks of a symmetric
//! permutation `P·A·Pᵀ` that is block upper triangular; then
//! `det(x·I − A) = ∏ det(x·I − A[B, B])` over the blocks B, exactly. For the aircraft matrix
//! this finds the lateral and longitudinal blocks, so `C = Lat · Lon`.

use super::Matrix;
use super::charpoly::{charpoly, charpoly_q};
use crate::domain::{RationalField, Ring};
use crate::error::Result;
use crate::poly::{DensePoly, MultiPoly, MultiPolyRing, substitute_values};
use rug::Rational;

/// The diagonal blocks of a block-triangular form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BlockStructure {
    /// The blocks (0-based state indices, increasing within a block), ordered so that the
    /// permuted matrix is block upper triangular.
    pub blocks: Vec<Vec<usize>>,
    /// True when no entry couples two different blocks (block diagonal, not just triangular).
    pub is_block_diagonal: bool,
}

impl BlockStructure {
    /// The permutation (new position → old index) that lists the blocks one after another.
    pub fn permutation(&self) -> Vec<usize> {
        self.blocks.iter().flatten().copied().collect()
    }
}

/// Finds the finest block-triangular structure (Tarjan's strongly connected components,
/// O(n²) for a dense pattern).
///
/// ```
/// use hensel_lab::domain::{RationalField, Ring};
/// use hensel_lab::matrix::{Matrix, blocks::block_structure};
/// let q = RationalField;
/// let (o, z) = (q.one(), q.zero());
/// // couples 0 ↔ 2 and 1 → 2 only: blocks {1}, {0, 2}
/// let a = Matrix::from_rows(q, vec![
///     vec![z.clone(), z.clone(), o.clone()],
///     vec![z.clone(), o.clone(), o.clone()],
///     vec![o.clone(), z.clone(), z.clone()],
/// ]).unwrap();
/// let s = block_structure(&a);
/// assert_eq!(s.blocks, vec![vec![1], vec![0, 2]]);
/// assert!(!s.is_block_diagonal);
/// ```
///
/// # Panics
/// If the matrix is not square (a programmer error).
pub fn block_structure<R: Ring>(a: &Matrix<R>) -> BlockStructure {
    assert!(a.is_square(), "block structure of a non-square matrix");
    let n = a.rows();
    let r = a.ring();
    let adj: Vec<Vec<usize>> = (0..n)
        .map(|i| {
            (0..n)
                .filter(|&j| j != i && !r.is_zero(a.get(i, j)))
                .collect()
        })
        .collect();
    let mut comps = tarjan(&adj);
    comps.reverse(); // Tarjan emits sinks first; edges must go from earlier to later blocks
    for c in &mut comps {
        c.sort_unstable();
    }
    let mut block_of = vec![0usize; n];
    for (b, c) in comps.iter().enumerate() {
        for &i in c {
            block_of[i] = b;
        }
    }
    let is_block_diagonal = (0..n).all(|i| adj[i].iter().all(|&j| block_of[i] == block_of[j]));
    BlockStructure {
        blocks: comps,
        is_block_diagonal,
    }
}

/// Iterative Tarjan: strongly connected components in reverse topological order.
fn tarjan(adj: &[Vec<usize>]) -> Vec<Vec<usize>> {
    let n = adj.len();
    let mut index = vec![usize::MAX; n];
    let mut low = vec![0usize; n];
    let mut on_stack = vec![false; n];
    let mut stack = Vec::new();
    let mut comps = Vec::new();
    let mut counter = 0;
    for root in 0..n {
        if index[root] != usize::MAX {
            continue;
        }
        let mut call: Vec<(usize, usize)> = vec![(root, 0)];
        index[root] = counter;
        low[root] = counter;
        counter += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (v, ref mut next)) = call.last_mut() {
            if *next < adj[v].len() {
                let w = adj[v][*next];
                *next += 1;
                if index[w] == usize::MAX {
                    index[w] = counter;
                    low[w] = counter;
                    counter += 1;
                    stack.push(w);
                    on_stack[w] = true;
                    call.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                call.pop();
                if let Some(&(parent, _)) = call.last() {
                    low[parent] = low[parent].min(low[v]);
                }
                if low[v] == index[v] {
                    let mut comp = Vec::new();
                    loop {
                        let w = stack.pop().expect("v is on the stack");
                        on_stack[w] = false;
                        comp.push(w);
                        if w == v {
                            break;
                        }
                    }
                    comps.push(comp);
                }
            }
        }
    }
    comps
}

/// One diagonal block and its characteristic polynomial.
#[derive(Clone, Debug)]
pub struct BlockFactor<R: Ring> {
    /// The block's state indices (0-based).
    pub indices: Vec<usize>,
    /// `det(x·I − A[B, B])`.
    pub charpoly: DensePoly<R>,
}

/// The characteristic polynomial as the exact product of the blocks' characteristic
/// polynomials ([`charpoly`] on each block: Berkowitz, or the expansion into minors for
/// sparse blocks).
///
/// # Errors
/// When `a` is not square.
pub fn charpoly_by_blocks<R: Ring>(a: &Matrix<R>) -> Result<(BlockStructure, Vec<BlockFactor<R>>)> {
    charpoly_by_blocks_with(a, charpoly)
}

/// [`charpoly_by_blocks`] with the given method for each block's `det(x·I − A[B, B])` (for
/// example [`charpoly_q`] for matrices over Q[t1..tk]).
///
/// # Errors
/// When `a` is not square, and the method's errors.
pub fn charpoly_by_blocks_with<R: Ring>(
    a: &Matrix<R>,
    block_charpoly: impl Fn(&Matrix<R>) -> Result<DensePoly<R>>,
) -> Result<(BlockStructure, Vec<BlockFactor<R>>)> {
    if !a.is_square() {
        return Err(crate::Error::invalid(format!(
            "the characteristic polynomial needs a square matrix, not {}×{}",
            a.rows(),
            a.cols()
        )));
    }
    let s = block_structure(a);
    let factors = s
        .blocks
        .iter()
        .map(|b| {
            Ok(BlockFactor {
                indices: b.clone(),
                charpoly: block_charpoly(&a.submatrix(b, b))?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok((s, factors))
}

/// A factor of a characteristic polynomial, named, with the rows (states) of its block.
#[derive(Clone, Debug)]
pub struct NamedFactor<R: Ring> {
    /// `block 1`, `block 2`, … (or the model's `Lat`, `Lon`).
    pub name: String,
    /// The block's rows: 1-based row numbers, or the model's state names.
    pub states: Vec<String>,
    /// The factor, in the characteristic variable and the parameters.
    pub poly: MultiPoly<R>,
}

/// A characteristic polynomial with the factors its block structure gives — what the
/// command line's `charpoly` and the Python module's `charpoly` report.
#[derive(Clone, Debug)]
pub struct FactoredCharpoly<R: Ring> {
    /// What `poly` is, e.g. `det(x*I - A)`.
    pub definition: String,
    /// The characteristic polynomial, the exact product of the factors.
    pub poly: MultiPoly<R>,
    /// The factors, one per diagonal block, in block order.
    pub factors: Vec<NamedFactor<R>>,
}

/// `det(x·I − A)` of a matrix over a polynomial ring whose first variable `x` is the
/// characteristic variable (absent from the entries), factored by the block structure
/// ([`charpoly_by_blocks`]); the blocks are named `block 1`, `block 2`, … with their 1-based
/// rows.
///
/// ```
/// use hensel_lab::matrix::{blocks::charpoly_factored, parse_matrix};
/// let m = parse_matrix("3 3\na, 1, 0\n0, 2, 0\n0, 0, 3\n", Some("x")).unwrap();
/// let c = charpoly_factored(&m).unwrap();
/// assert_eq!(c.definition, "det(x*I - A)");
/// assert_eq!(c.factors.len(), 3);
/// // (x - a)(x - 2)(x - 3), the blocks in block-triangular order: row 3 comes first
/// assert_eq!(c.factors[0].states, ["3"]);
/// assert_eq!(c.factors[0].poly.to_string(), "x - 3");
/// assert_eq!(c.poly.to_string(), "x^3 - x^2*a - 5*x^2 + 5*x*a + 6*x - 6*a");
/// ```
///
/// # Errors
/// When `a` is not square, its ring has no variables, or the exponents of the result would
/// exceed the limit ([`super::charpoly::check_charpoly_exponents`]).
pub fn charpoly_factored<R: Ring>(a: &Matrix<MultiPolyRing<R>>) -> Result<FactoredCharpoly<R>> {
    factored_with(a, charpoly)
}

/// [`charpoly_factored`] for a matrix over Q[x, t1..tk], each block by [`charpoly_q`] (the
/// integer expansion into minors for sparse blocks, the modular method for dense ones): what
/// the command line's `charpoly --matrix` runs.
///
/// ```
/// use hensel_lab::matrix::{blocks::{charpoly_factored, charpoly_factored_q}, parse_matrix};
/// let m = parse_matrix("3 3\na, 1/2, 0\n0, 2, b\n1, 0, 3\n", Some("x")).unwrap();
/// assert!(charpoly_factored_q(&m).unwrap().poly.eq_exact(&charpoly_factored(&m).unwrap().poly));
/// ```
///
/// # Errors
/// As [`charpoly_factored`].
pub fn charpoly_factored_q(
    a: &Matrix<MultiPolyRing<RationalField>>,
) -> Result<FactoredCharpoly<RationalField>> {
    factored_with(a, charpoly_q)
}

fn factored_with<R: Ring>(
    a: &Matrix<MultiPolyRing<R>>,
    block_charpoly: impl Fn(&Matrix<MultiPolyRing<R>>) -> Result<DensePoly<MultiPolyRing<R>>>,
) -> Result<FactoredCharpoly<R>> {
    let ring = a.ring().clone();
    let Some(var) = ring.vars().names().first().cloned() else {
        return Err(crate::Error::invalid(
            "the matrix's ring has no variable for the characteristic polynomial",
        ));
    };
    super::charpoly::check_charpoly_exponents(a)?;
    let (_, blocks) = charpoly_by_blocks_with(a, block_charpoly)?;
    let mut product = ring.one();
    let mut factors = Vec::with_capacity(blocks.len());
    for (k, block) in blocks.into_iter().enumerate() {
        let poly = MultiPoly::from_univariate(0, &block.charpoly)?;
        product = product.mul(&poly);
        factors.push(NamedFactor {
            name: format!("block {}", k + 1),
            states: block.indices.iter().map(|i| format!("{}", i + 1)).collect(),
            poly,
        });
    }
    Ok(FactoredCharpoly {
        definition: format!("det({var}*I - A)"),
        poly: product,
        factors,
    })
}

impl FactoredCharpoly<RationalField> {
    /// The polynomial and its factors with values substituted for variables
    /// (`name = value`, in order).
    ///
    /// # Errors
    /// [`crate::Error::InvalidInput`] for a name that is not a variable.
    pub fn at(&self, values: &[(String, Rational)]) -> Result<Self> {
        let factors = self
            .factors
            .iter()
            .map(|f| {
                Ok(NamedFactor {
                    name: f.name.clone(),
                    states: f.states.clone(),
                    poly: substitute_values(&f.poly, values)?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(FactoredCharpoly {
            definition: self.definition.clone(),
            poly: substitute_values(&self.poly, values)?,
            factors,
        })
    }
}
