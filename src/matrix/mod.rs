//! Dense matrices over any ring (multivariate polynomial rings included) and their
//! characteristic polynomials.
//!
//! * [`Matrix`] — row-major dense storage with the ring object carried along.
//! * [`charpoly`] — Berkowitz (division-free, any commutative ring), Hessenberg (fields),
//!   evaluation/interpolation (matrices over Q[t1..tk], an independent cross-check).
//! * [`blocks`] — block-triangular structure (strongly connected components of the
//!   non-zero pattern) and the factorisation of the characteristic polynomial it implies.

pub mod blocks;
pub mod charpoly;
pub mod minors;
pub(crate) mod modular;
mod parse;

pub use parse::{MAX_DIMENSION, parse_matrix};

use crate::domain::{ConvertExact, Ring, convert};
use crate::error::{Error, Result};
use std::fmt;

/// A dense `rows × cols` matrix over the ring `R`, row-major.
///
/// ```
/// use hensel_lab::domain::{RationalField, Ring};
/// use hensel_lab::matrix::Matrix;
/// let q = RationalField;
/// let m = Matrix::from_rows(q, vec![
///     vec![q.from_i64(1), q.from_i64(2)],
///     vec![q.from_i64(3), q.from_i64(4)],
/// ]).unwrap();
/// let sq = m.mul(&m).unwrap();
/// assert_eq!(q.to_string(sq.get(1, 1)), "22");
/// ```
#[derive(Clone, Debug)]
pub struct Matrix<R: Ring> {
    ring: R,
    rows: usize,
    cols: usize,
    data: Vec<R::Element>,
}

impl<R: Ring> Matrix<R> {
    /// A matrix from row-major data.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when `data.len() != rows·cols`.
    pub fn new(ring: R, rows: usize, cols: usize, data: Vec<R::Element>) -> Result<Self> {
        if data.len() != rows * cols {
            return Err(Error::invalid(format!(
                "a {rows}×{cols} matrix needs {} entries, got {}",
                rows * cols,
                data.len()
            )));
        }
        Ok(Matrix {
            ring,
            rows,
            cols,
            data,
        })
    }

    /// A matrix from its rows.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the rows have different lengths.
    pub fn from_rows(ring: R, rows: Vec<Vec<R::Element>>) -> Result<Self> {
        let n = rows.len();
        let m = rows.first().map_or(0, Vec::len);
        if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != m) {
            return Err(Error::invalid(format!(
                "row {} has {} entries, row 1 has {m}",
                i + 1,
                r.len()
            )));
        }
        Matrix::new(ring, n, m, rows.into_iter().flatten().collect())
    }

    /// The zero matrix.
    pub fn zeros(ring: R, rows: usize, cols: usize) -> Self {
        let data = vec![ring.zero(); rows * cols];
        Matrix {
            ring,
            rows,
            cols,
            data,
        }
    }

    /// The identity matrix.
    pub fn identity(ring: R, n: usize) -> Self {
        let mut m = Matrix::zeros(ring, n, n);
        for i in 0..n {
            m.data[i * n + i] = m.ring.one();
        }
        m
    }

    /// The ring of the entries.
    pub fn ring(&self) -> &R {
        &self.ring
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// True for a square matrix.
    pub fn is_square(&self) -> bool {
        self.rows == self.cols
    }

    /// Entry `(i, j)` (0-based).
    ///
    /// # Panics
    /// If the indices are out of range (a programmer error).
    pub fn get(&self, i: usize, j: usize) -> &R::Element {
        assert!(i < self.rows && j < self.cols, "matrix index out of range");
        &self.data[i * self.cols + j]
    }

    /// Sets entry `(i, j)` (0-based).
    ///
    /// # Panics
    /// If the indices are out of range (a programmer error).
    pub fn set(&mut self, i: usize, j: usize, value: R::Element) {
        assert!(i < self.rows && j < self.cols, "matrix index out of range");
        self.data[i * self.cols + j] = value;
    }

    /// The entries, row-major.
    pub fn entries(&self) -> &[R::Element] {
        &self.data
    }

    /// The entries, row by row, for in-place kernels (the shape cannot change).
    pub fn entries_mut(&mut self) -> &mut [R::Element] {
        &mut self.data
    }

    fn same_shape(&self, other: &Self, what: &str) -> Result<()> {
        if self.rows != other.rows || self.cols != other.cols {
            return Err(Error::invalid(format!(
                "{what} of a {}×{} and a {}×{} matrix",
                self.rows, self.cols, other.rows, other.cols
            )));
        }
        Ok(())
    }

    /// `self + other`.
    ///
    /// # Errors
    /// When the shapes differ.
    pub fn add(&self, other: &Self) -> Result<Self> {
        self.same_shape(other, "sum")?;
        let data = self
            .data
            .iter()
            .zip(&other.data)
            .map(|(a, b)| self.ring.add(a, b))
            .collect();
        Matrix::new(self.ring.clone(), self.rows, self.cols, data)
    }

    /// `self − other`.
    ///
    /// # Errors
    /// When the shapes differ.
    pub fn sub(&self, other: &Self) -> Result<Self> {
        self.same_shape(other, "difference")?;
        let data = self
            .data
            .iter()
            .zip(&other.data)
            .map(|(a, b)| self.ring.sub(a, b))
            .collect();
        Matrix::new(self.ring.clone(), self.rows, self.cols, data)
    }

    /// `c · self`.
    pub fn scale(&self, c: &R::Element) -> Self {
        Matrix {
            ring: self.ring.clone(),
            rows: self.rows,
            cols: self.cols,
            data: self.data.iter().map(|a| self.ring.mul(a, c)).collect(),
        }
    }

    /// The matrix product `self · other`.
    ///
    /// # Errors
    /// When `self.cols() != other.rows()`.
    pub fn mul(&self, other: &Self) -> Result<Self> {
        if self.cols != other.rows {
            return Err(Error::invalid(format!(
                "product of a {}×{} and a {}×{} matrix",
                self.rows, self.cols, other.rows, other.cols
            )));
        }
        let r = &self.ring;
        let mut data = vec![r.zero(); self.rows * other.cols];
        for i in 0..self.rows {
            for k in 0..self.cols {
                let a = &self.data[i * self.cols + k];
                if r.is_zero(a) {
                    continue;
                }
                for j in 0..other.cols {
                    r.mul_add_assign(
                        &mut data[i * other.cols + j],
                        a,
                        &other.data[k * other.cols + j],
                    );
                }
            }
        }
        Matrix::new(r.clone(), self.rows, other.cols, data)
    }

    /// The matrix-vector product.
    ///
    /// # Errors
    /// When the length of `v` differs from the number of columns.
    pub fn mul_vec(&self, v: &[R::Element]) -> Result<Vec<R::Element>> {
        if v.len() != self.cols {
            return Err(Error::invalid(format!(
                "a {}×{} matrix times a vector of length {}",
                self.rows,
                self.cols,
                v.len()
            )));
        }
        let r = &self.ring;
        Ok((0..self.rows)
            .map(|i| {
                let mut acc = r.zero();
                for (j, x) in v.iter().enumerate() {
                    r.mul_add_assign(&mut acc, &self.data[i * self.cols + j], x);
                }
                acc
            })
            .collect())
    }

    /// The transpose.
    pub fn transpose(&self) -> Self {
        let mut data = Vec::with_capacity(self.data.len());
        for j in 0..self.cols {
            for i in 0..self.rows {
                data.push(self.data[i * self.cols + j].clone());
            }
        }
        Matrix {
            ring: self.ring.clone(),
            rows: self.cols,
            cols: self.rows,
            data,
        }
    }

    /// The submatrix on the given rows and columns (in the order given).
    ///
    /// # Panics
    /// If an index is out of range (a programmer error).
    pub fn submatrix(&self, rows: &[usize], cols: &[usize]) -> Self {
        let mut data = Vec::with_capacity(rows.len() * cols.len());
        for &i in rows {
            for &j in cols {
                data.push(self.get(i, j).clone());
            }
        }
        Matrix {
            ring: self.ring.clone(),
            rows: rows.len(),
            cols: cols.len(),
            data,
        }
    }

    /// Exact equality of all entries.
    pub fn eq_exact(&self, other: &Self) -> bool {
        self.rows == other.rows
            && self.cols == other.cols
            && self
                .data
                .iter()
                .zip(&other.data)
                .all(|(a, b)| self.ring.eq_exact(a, b))
    }

    /// True when every entry is structurally zero.
    pub fn is_zero(&self) -> bool {
        self.data.iter().all(|a| self.ring.is_zero(a))
    }

    /// Applies `f` to every entry, producing a matrix over `to`.
    pub fn map<S: Ring>(&self, to: &S, f: impl Fn(&R::Element) -> S::Element) -> Matrix<S> {
        Matrix {
            ring: to.clone(),
            rows: self.rows,
            cols: self.cols,
            data: self.data.iter().map(f).collect(),
        }
    }

    /// Converts the entries to another field (one correct rounding each).
    ///
    /// # Errors
    /// When an entry has no image in `to`.
    pub fn change_field<S: ConvertExact>(&self, to: &S) -> Result<Matrix<S>>
    where
        R: ConvertExact,
    {
        let data = self
            .data
            .iter()
            .map(|a| convert(&self.ring, to, a))
            .collect::<Result<Vec<_>>>()?;
        Matrix::new(to.clone(), self.rows, self.cols, data)
    }
}

impl<R: Ring> fmt::Display for Matrix<R> {
    /// The matrix file format: first line `R C`, then one line per row, entries separated by
    /// `, ` in the expression syntax.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} {}", self.rows, self.cols)?;
        for i in 0..self.rows {
            for j in 0..self.cols {
                if j > 0 {
                    write!(f, ", ")?;
                }
                self.ring.fmt_element(self.get(i, j), f)?;
            }
            writeln!(f)?;
        }
        Ok(())
    }
}
