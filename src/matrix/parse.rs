//! The matrix file format: first line `R C`, then R lines of C entries separated by `,`
//! (conventionally `, `), each entry in the expression syntax of [`crate::poly::parse`].
//! Blank lines and lines starting with `#` are ignored. Errors carry the line and column in
//! the file.

use super::Matrix;
use crate::domain::RationalField;
use crate::error::{Error, Result};
use crate::poly::{MultiPoly, MultiPolyRing, Vars, parse_exact};

/// Largest dimension a matrix file may ever declare; the limit in force, default 64, is
/// [`crate::limits::Limits::max_matrix_dim`] (`--max-matrix-dim`, `HENSEL_MAX_MATRIX_DIM`),
/// which can be raised up to this.
pub const MAX_DIMENSION: usize = 2000;

/// Parses a matrix file into a matrix over Q[x1..xk]; the ring's variables are `first`
/// (if given; e.g. the characteristic variable) followed by the names found, sorted.
///
/// ```
/// use hensel_lab::matrix::parse_matrix;
/// let m = parse_matrix("2 2\na, 1\n0, b + 1/2\n", Some("x")).unwrap();
/// assert_eq!(m.ring().vars().names(), &["x", "a", "b"]);
/// let e = parse_matrix("2 2\na, 1\n0, b +\n", None).unwrap_err().to_string();
/// assert!(e.contains("line 3, column 7"), "{e}");
/// ```
///
/// # Errors
/// [`Error::Parse`] with the position for malformed input, wrong entry counts, or `first`
/// occurring in an entry.
pub fn parse_matrix(
    text: &str,
    first: Option<&str>,
) -> Result<Matrix<MultiPolyRing<RationalField>>> {
    let mut lines = text
        .split('\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l.strip_suffix('\r').unwrap_or(l)))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (hline, header) = lines
        .next()
        .ok_or_else(|| Error::parse(1, 1, "empty matrix file; expected a first line 'R C'"))?;
    let dims: Vec<&str> = header.split_whitespace().collect();
    let parse_dim = |s: &str| -> Option<usize> { s.parse().ok().filter(|&d| d <= MAX_DIMENSION) };
    let (rows, cols) = match dims.as_slice() {
        [r, c] => match (parse_dim(r), parse_dim(c)) {
            (Some(r), Some(c)) => (r, c),
            _ => {
                return Err(Error::parse(
                    hline,
                    1,
                    format!(
                        "expected two dimensions 'R C' (each at most {MAX_DIMENSION}), found '{header}'"
                    ),
                ));
            }
        },
        _ => {
            return Err(Error::parse(
                hline,
                1,
                format!("expected the first line 'R C', found '{header}'"),
            ));
        }
    };
    let limit = crate::limits::current().max_matrix_dim;
    if rows.max(cols) as u64 > limit {
        return Err(Error::parse(
            hline,
            1,
            crate::limits::Limit::MatrixDim.message(
                &format!("the matrix dimension ({rows}×{cols})"),
                rows.max(cols),
                limit,
            ),
        ));
    }
    let mut entries: Vec<MultiPoly<RationalField>> = Vec::with_capacity(rows * cols);
    let mut last_line = hline;
    for r in 0..rows {
        let (ln, line) = lines.next().ok_or_else(|| {
            Error::parse(
                last_line + 1,
                1,
                format!("expected row {} of {rows}; the file ends", r + 1),
            )
        })?;
        last_line = ln;
        let mut col_start = 1usize; // 1-based column (characters) where the piece starts
        let pieces: Vec<&str> = line.split(',').collect();
        if pieces.len() != cols {
            return Err(Error::parse(
                ln,
                1,
                format!(
                    "row {} has {} entries, expected {cols}",
                    r + 1,
                    pieces.len()
                ),
            ));
        }
        for piece in pieces {
            let p = parse_exact(piece).map_err(|e| match e {
                Error::Parse {
                    column, message, ..
                } => Error::parse(ln, col_start + column - 1, message),
                other => other,
            })?;
            if let Some(v) = first
                && p.vars()
                    .index_of(v)
                    .is_some_and(|i| p.degree_in(i).is_some_and(|d| d > 0))
            {
                let offset = piece.find(v).unwrap_or(0);
                return Err(Error::parse(
                    ln,
                    col_start + piece[..offset].chars().count(),
                    format!("the entry contains the characteristic variable '{v}'"),
                ));
            }
            entries.push(p);
            col_start += piece.chars().count() + 1;
        }
    }
    if let Some((ln, _)) = lines.next() {
        return Err(Error::parse(
            ln,
            1,
            format!("more than the {rows} rows the first line announces"),
        ));
    }
    let mut names: Vec<String> = entries
        .iter()
        .flat_map(|e| e.vars().names().to_vec())
        .collect();
    names.sort();
    names.dedup();
    names.retain(|n| Some(n.as_str()) != first);
    let vars = Vars::new(first.into_iter().map(str::to_string).chain(names))?;
    let data = entries
        .iter()
        .map(|e| e.with_vars(&vars))
        .collect::<Result<Vec<_>>>()?;
    Matrix::new(MultiPolyRing::new(RationalField, vars), rows, cols, data)
}
