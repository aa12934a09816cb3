//! Sparse multivariate polynomials with named variables.

use super::dense::DensePoly;
use super::display::{monomial_string, write_sum};
use crate::domain::{ConvertExact, Field, Magnitude, NumericRing, Ring, ZeroTest, convert};
use crate::error::{Error, Result};
use std::cmp::Ordering;
use std::fmt;
use std::sync::Arc;

/// An ordered list of variable names, shared cheaply between polynomials.
///
/// ```
/// use hensel_lab::poly::Vars;
/// let v = Vars::new(["X", "alpha_m0"]).unwrap();
/// assert_eq!(v.index_of("alpha_m0"), Some(1));
/// assert!(Vars::new(["x", "x"]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Vars(Arc<[String]>);

impl Vars {
    /// A variable list; names must be distinct identifiers.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] for a repeated or malformed name.
    pub fn new<S: AsRef<str>>(names: impl IntoIterator<Item = S>) -> Result<Self> {
        let names: Vec<String> = names.into_iter().map(|s| s.as_ref().to_string()).collect();
        for (i, n) in names.iter().enumerate() {
            let ok = n
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if !ok {
                return Err(Error::invalid(format!("'{n}' is not a variable name")));
            }
            if names[..i].contains(n) {
                return Err(Error::invalid(format!("variable '{n}' is listed twice")));
            }
        }
        Ok(Vars(names.into()))
    }

    /// No variables (constants only).
    pub fn empty() -> Self {
        Vars(Arc::from(Vec::<String>::new()))
    }

    /// The number of variables.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True when there are no variables.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The names.
    pub fn names(&self) -> &[String] {
        &self.0
    }

    /// The position of a variable.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.0.iter().position(|n| n == name)
    }

    /// The position of a variable, or an error naming it.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the variable is not in the list.
    pub fn require(&self, name: &str) -> Result<usize> {
        self.index_of(name).ok_or_else(|| {
            Error::invalid(format!(
                "unknown variable '{name}' (the variables are: {})",
                self.0.join(", ")
            ))
        })
    }

    /// The union: these variables, then those of `other` not already present.
    pub fn union(&self, other: &Vars) -> Vars {
        if self == other {
            return self.clone();
        }
        let mut names = self.0.to_vec();
        for n in other.0.iter() {
            if !names.contains(n) {
                names.push(n.clone());
            }
        }
        Vars(names.into())
    }
}

/// Bit fields for packing the exponent vectors of a product into one `u64`.
pub(crate) struct MonomialPacking {
    shifts: Vec<u32>,
    masks: Vec<u64>,
}

impl MonomialPacking {
    /// A packing wide enough for every exponent of `a·b`, if 64 bits suffice.
    fn for_product<R: Ring>(a: &MultiPoly<R>, b: &MultiPoly<R>) -> Option<Self> {
        Self::for_bounds(&MultiPoly::product_degree_bounds(a, b))
    }

    /// A packing whose field `k` holds every exponent up to `bounds[k]`, if 64 bits suffice.
    pub(crate) fn for_bounds(bounds: &[u64]) -> Option<Self> {
        let n = bounds.len();
        let mut shifts = Vec::with_capacity(n);
        let mut masks = Vec::with_capacity(n);
        let mut used = 0u32;
        for &bound in bounds {
            let bits = (64 - bound.leading_zeros()).max(1);
            if used + bits > 64 {
                return None;
            }
            shifts.push(used);
            masks.push(if bits == 64 {
                u64::MAX
            } else {
                (1u64 << bits) - 1
            });
            used += bits;
        }
        Some(MonomialPacking { shifts, masks })
    }

    /// The same packing if it is also wide enough for every exponent of `c`.
    fn covering<R: Ring>(self, c: &MultiPoly<R>) -> Option<Self> {
        for k in 0..self.shifts.len() {
            if c.degree_in(k).unwrap_or(0) as u64 > self.masks[k] {
                return None;
            }
        }
        Some(self)
    }

    /// The exponents `e` packed (fields beyond `e`'s length are zero).
    pub(crate) fn pack(&self, e: &[u32]) -> u64 {
        e.iter()
            .zip(&self.shifts)
            .fold(0u64, |acc, (&x, &s)| acc | ((x as u64) << s))
    }

    /// The exponents of the packed monomial `k`, into `out` (one per field).
    pub(crate) fn unpack(&self, k: u64, out: &mut [u32]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o = ((k >> self.shifts[i]) & self.masks[i]) as u32;
        }
    }
}

/// A fast hasher for packed monomials (a multiplicative hash of one `u64`).
#[derive(Clone, Copy, Default)]
struct PackedKeyHasher;

impl std::hash::BuildHasher for PackedKeyHasher {
    type Hasher = PackedKeyState;
    fn build_hasher(&self) -> PackedKeyState {
        PackedKeyState(0)
    }
}

struct PackedKeyState(u64);

impl std::hash::Hasher for PackedKeyState {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(8) ^ b as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = (x ^ (x >> 29)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
}

/// Graded lexicographic comparison of exponent vectors.
pub fn cmp_grlex(a: &[u32], b: &[u32]) -> Ordering {
    let da: u64 = a.iter().map(|&e| e as u64).sum();
    let db: u64 = b.iter().map(|&e| e as u64).sum();
    da.cmp(&db).then_with(|| a.cmp(b))
}

/// The degree in the parameters of a monomial whose variable 0 is the main variable `X`: the
/// sum of every exponent but the first (the *u-degree* by which the Hensel constructions
/// truncate). Summed in `u64`, so no exponent sum can wrap.
///
/// ```
/// assert_eq!(hensel_lab::poly::u_degree(&[5, 1, 2]), 3);
/// assert_eq!(hensel_lab::poly::u_degree(&[u32::MAX, u32::MAX, u32::MAX]), 2 * u32::MAX as u64);
/// ```
pub fn u_degree(exps: &[u32]) -> u64 {
    exps.iter().skip(1).map(|&d| d as u64).sum()
}

/// The largest exponent of one variable in a monomial: exponents are stored as `u32`.
///
/// Every operation that adds or multiplies exponents (products, powers, substitutions, the
/// packing of monomials into machine words) computes the resulting exponents in `u64` first
/// and refuses a result above this limit, so an exponent never wraps. The checked forms
/// ([`MultiPoly::try_mul`], [`MultiPoly::try_pow`], [`MultiPoly::try_substitute`]) return
/// [`Error::InvalidInput`]; the infallible ones (`mul`, `pow`, `substitute`, the
/// [`Ring`] operations of [`MultiPolyRing`]) panic with the same message instead.
pub const MAX_MONOMIAL_EXPONENT: u64 = u32::MAX as u64;

/// How much larger than the operands' term counts together the dense product of two
/// multivariate polynomials may be for [`MultiPoly::mul`] to take the dense (Kronecker)
/// path: above it the operands are sparse and the term-by-term product is cheaper.
pub const DENSE_PRODUCT_FILL: u64 = 8;

/// The fewest terms each operand needs for [`MultiPoly::mul`] to take the dense (Kronecker)
/// path: below it the term-by-term product (small integers in `i128`) is cheaper.
pub const DENSE_PRODUCT_MIN_TERMS: usize = 32;

/// The error of an exponent above [`MAX_MONOMIAL_EXPONENT`].
fn exponent_overflow(what: &str, var: &str, degree: u128) -> Error {
    Error::invalid(format!(
        "{what} would have degree {degree} in {var}; exponents are limited to {MAX_MONOMIAL_EXPONENT} \
         (hensel_lab::poly::MAX_MONOMIAL_EXPONENT, 32 bits)"
    ))
}

/// A sparse multivariate polynomial over `R`.
///
/// # Representation
///
/// Terms are stored as two flat parallel arrays — `coeffs[i]` and the exponent vector
/// `exps[i·n .. (i+1)·n]` for `n` variables — sorted strictly increasing in the
/// **graded lexicographic order** (total degree first, then lexicographic with the first
/// variable most significant). No stored coefficient is structurally zero. The flat layout
/// lets packed exponents replace the `u32` array later behind the same API.
///
/// Printing lists terms from the largest monomial down: `x^5 + 5/3*x^4 + … - x*y + …`.
///
/// Binary operations between polynomials over different variable lists first embed both in
/// the union of the lists (the left operand's variables first).
///
/// ```
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::{parse, MultiPoly};
/// let p: MultiPoly<_> = parse("(x + 1/3)^2 - x*y", &RationalField).unwrap();
/// assert_eq!(p.to_string(), "x^2 - x*y + 2/3*x + 1/9");
/// assert_eq!(p.total_degree(), Some(2));
/// ```
#[derive(Clone, Debug)]
pub struct MultiPoly<R: Ring> {
    ring: R,
    vars: Vars,
    exps: Vec<u32>,
    coeffs: Vec<R::Element>,
}

impl<R: Ring> MultiPoly<R> {
    /// The zero polynomial in the given variables.
    pub fn zero(ring: R, vars: Vars) -> Self {
        MultiPoly {
            ring,
            vars,
            exps: Vec::new(),
            coeffs: Vec::new(),
        }
    }

    /// The constant `c`.
    pub fn constant(ring: R, vars: Vars, c: R::Element) -> Self {
        let n = vars.len();
        Self::from_terms(ring, vars, vec![(vec![0; n], c)])
    }

    /// The variable `name` (which must be in `vars`).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when `name` is not one of `vars`.
    pub fn var(ring: R, vars: Vars, name: &str) -> Result<Self> {
        let i = vars.require(name)?;
        let mut e = vec![0; vars.len()];
        e[i] = 1;
        let one = ring.one();
        Ok(Self::from_terms(ring, vars, vec![(e, one)]))
    }

    /// Builds a polynomial from terms in any order; equal monomials are added, exact zeros
    /// dropped.
    ///
    /// # Panics
    /// If an exponent vector's length differs from the number of variables (a programmer
    /// error).
    pub fn from_terms(ring: R, vars: Vars, mut terms: Vec<(Vec<u32>, R::Element)>) -> Self {
        let n = vars.len();
        assert!(
            terms.iter().all(|(e, _)| e.len() == n),
            "exponent vector length differs from the number of variables"
        );
        terms.sort_by(|a, b| cmp_grlex(&a.0, &b.0));
        let mut exps = Vec::with_capacity(terms.len() * n);
        let mut coeffs: Vec<R::Element> = Vec::with_capacity(terms.len());
        let mut last: Option<Vec<u32>> = None;
        for (e, c) in terms {
            if last.as_ref() == Some(&e) {
                let acc = coeffs.last_mut().expect("a previous term");
                ring.add_assign(acc, &c);
            } else {
                exps.extend_from_slice(&e);
                coeffs.push(c);
                last = Some(e);
            }
        }
        let mut p = MultiPoly {
            ring,
            vars,
            exps,
            coeffs,
        };
        p.drop_zeros();
        p
    }

    fn drop_zeros(&mut self) {
        if self.coeffs.iter().all(|c| !self.ring.is_zero(c)) {
            return;
        }
        let n = self.vars.len();
        let mut exps = Vec::with_capacity(self.exps.len());
        let mut coeffs = Vec::with_capacity(self.coeffs.len());
        for (i, c) in std::mem::take(&mut self.coeffs).into_iter().enumerate() {
            if !self.ring.is_zero(&c) {
                exps.extend_from_slice(&self.exps[i * n..(i + 1) * n]);
                coeffs.push(c);
            }
        }
        self.exps = exps;
        self.coeffs = coeffs;
    }

    /// Checks the representation invariant (sorted, distinct, no stored zeros).
    pub fn is_valid(&self) -> bool {
        let n = self.vars.len();
        self.exps.len() == self.coeffs.len() * n
            && self.coeffs.iter().all(|c| !self.ring.is_zero(c))
            && (1..self.coeffs.len())
                .all(|i| cmp_grlex(self.exp(i - 1), self.exp(i)) == Ordering::Less)
    }

    /// The coefficient ring.
    pub fn ring(&self) -> &R {
        &self.ring
    }

    /// The variables.
    pub fn vars(&self) -> &Vars {
        &self.vars
    }

    /// The number of terms.
    pub fn len(&self) -> usize {
        self.coeffs.len()
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// True when there are no terms (the zero polynomial, as [`MultiPoly::is_zero`]).
    pub fn is_empty(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// The exponent vector of term `i` (terms in increasing grlex order).
    pub fn exp(&self, i: usize) -> &[u32] {
        let n = self.vars.len();
        &self.exps[i * n..(i + 1) * n]
    }

    /// The coefficients, in increasing grlex order of their monomials.
    pub fn coeffs(&self) -> &[R::Element] {
        &self.coeffs
    }

    /// Iterates over `(exponents, coefficient)` in increasing grlex order.
    pub fn terms(&self) -> impl DoubleEndedIterator<Item = (&[u32], &R::Element)> + '_ {
        (0..self.coeffs.len()).map(move |i| (self.exp(i), &self.coeffs[i]))
    }

    /// The coefficient of a monomial (zero if absent).
    pub fn coeff_of(&self, exps: &[u32]) -> R::Element {
        self.find(exps)
            .map(|i| self.coeffs[i].clone())
            .unwrap_or_else(|| self.ring.zero())
    }

    fn find(&self, exps: &[u32]) -> Option<usize> {
        let mut lo = 0usize;
        let mut hi = self.coeffs.len();
        while lo < hi {
            let mid = (lo + hi) / 2;
            match cmp_grlex(self.exp(mid), exps) {
                Ordering::Less => lo = mid + 1,
                Ordering::Greater => hi = mid,
                Ordering::Equal => return Some(mid),
            }
        }
        None
    }

    /// The variable in which a polynomial meant as univariate is univariate: `var` when given,
    /// else the one variable that occurs (with positive degree) outside `besides` — e.g.
    /// `besides = ["I"]` for Gaussian coefficients. A constant polynomial gets its first
    /// listed variable, or `x`.
    ///
    /// ```
    /// use hensel_lab::poly::parse_exact;
    /// let p = parse_exact("x^2 + 3*I*x - 1").unwrap();
    /// assert_eq!(p.univariate_variable(None, &["I"]).unwrap(), "x");
    /// assert!(p.univariate_variable(None, &[]).is_err()); // x and I
    /// assert!(parse_exact("x*y").unwrap().univariate_variable(Some("x"), &[]).is_err());
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when several variables occur and `var` is not given, or when a
    /// variable other than the chosen one (and `besides`) occurs.
    pub fn univariate_variable(&self, var: Option<&str>, besides: &[&str]) -> Result<String> {
        Self::common_univariate_variable(&[self], var, besides)
    }

    /// As [`MultiPoly::univariate_variable`] for several polynomials that must share their one
    /// variable (the inputs of a univariate GCD): the variables that occur in any of them count.
    ///
    /// ```
    /// use hensel_lab::poly::{MultiPoly, parse_exact};
    /// let (a, b) = (parse_exact("x^2 - 1").unwrap(), parse_exact("3").unwrap());
    /// assert_eq!(MultiPoly::common_univariate_variable(&[&a, &b], None, &[]).unwrap(), "x");
    /// let c = parse_exact("y + 1").unwrap();
    /// assert!(MultiPoly::common_univariate_variable(&[&a, &c], None, &[]).is_err());
    /// ```
    ///
    /// # Errors
    /// As [`MultiPoly::univariate_variable`].
    pub fn common_univariate_variable(
        polys: &[&Self],
        var: Option<&str>,
        besides: &[&str],
    ) -> Result<String> {
        let mut names: Vec<String> = Vec::new();
        let mut used: Vec<String> = Vec::new();
        for p in polys {
            for (k, n) in p.vars().names().iter().enumerate() {
                if besides.contains(&n.as_str()) {
                    continue;
                }
                if !names.contains(n) {
                    names.push(n.clone());
                }
                if p.degree_in(k).is_some_and(|d| d > 0) && !used.contains(n) {
                    used.push(n.clone());
                }
            }
        }
        let v = match (var, used.as_slice()) {
            (Some(v), _) => v.to_string(),
            (None, [one]) => one.clone(),
            (None, []) => names.first().cloned().unwrap_or_else(|| "x".into()),
            (None, many) => {
                return Err(Error::invalid(format!(
                    "the polynomial has several variables ({}); say which with --var",
                    many.join(", ")
                )));
            }
        };
        if let Some(other) = used.iter().find(|n| **n != v) {
            return Err(Error::invalid(format!(
                "the polynomial contains '{other}' besides the variable '{v}' (give it a value)"
            )));
        }
        Ok(v)
    }

    /// `F` with every variable but the `i`-th set to 0, as a dense polynomial in that one:
    /// `F(X, 0)` for `i = 0`.
    ///
    /// ```
    /// use hensel_lab::poly::parse_exact;
    /// let f = parse_exact("X^2 + X*u + 3 - u").unwrap();
    /// // X^2 + 3 (a dense polynomial prints its variable as x)
    /// assert_eq!(f.univariate_at_zero(0).to_string(), "x^2 + 3");
    /// ```
    pub fn univariate_at_zero(&self, i: usize) -> DensePoly<R> {
        self.to_univariate(i).at_params_zero()
    }

    /// The polynomial as a dense polynomial in its one variable
    /// ([`MultiPoly::univariate_variable`]: `var`, else the only one that occurs), with that
    /// variable's name; a constant is a constant dense polynomial.
    ///
    /// ```
    /// use hensel_lab::poly::parse_exact;
    /// let (p, v) = parse_exact("3*y^2 - 1").unwrap().to_dense(None).unwrap();
    /// assert_eq!((p.to_string().as_str(), v.as_str()), ("3*x^2 - 1", "y"));
    /// assert!(parse_exact("x*y").unwrap().to_dense(None).is_err());
    /// ```
    ///
    /// # Errors
    /// As [`MultiPoly::univariate_variable`].
    pub fn to_dense(&self, var: Option<&str>) -> Result<(DensePoly<R>, String)> {
        let v = self.univariate_variable(var, &[])?;
        let dense = match self.vars().index_of(&v) {
            Some(i) => self.univariate_at_zero(i),
            None => DensePoly::constant(self.ring.clone(), self.constant_term()),
        };
        Ok((dense, v))
    }

    /// The constant term.
    pub fn constant_term(&self) -> R::Element {
        self.coeff_of(&vec![0; self.vars.len()])
    }

    /// True when the polynomial is a constant (possibly zero).
    pub fn is_constant(&self) -> bool {
        self.coeffs.is_empty() || (self.coeffs.len() == 1 && self.exps.iter().all(|&e| e == 0))
    }

    /// The total degree, `None` for zero.
    pub fn total_degree(&self) -> Option<u64> {
        self.terms()
            .next_back()
            .map(|(e, _)| e.iter().map(|&x| x as u64).sum())
    }

    /// The degree in variable number `i`, `None` for zero.
    pub fn degree_in(&self, i: usize) -> Option<u32> {
        self.terms().map(|(e, _)| e[i]).max()
    }

    /// The leading term in grlex order: (exponents, coefficient).
    pub fn leading_term(&self) -> Option<(&[u32], &R::Element)> {
        self.terms().next_back()
    }

    /// Exact equality (same variables, monomials and coefficients).
    pub fn eq_exact(&self, other: &Self) -> bool {
        if self.vars != other.vars {
            let (a, b) = self.aligned(other);
            return a.eq_exact(&b);
        }
        self.exps == other.exps
            && self.coeffs.len() == other.coeffs.len()
            && self
                .coeffs
                .iter()
                .zip(&other.coeffs)
                .all(|(a, b)| self.ring.eq_exact(a, b))
    }

    /// The same polynomial over a variable list that contains all of this one's variables.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when a variable of `self` that occurs in a term is missing from
    /// `vars`.
    pub fn with_vars(&self, vars: &Vars) -> Result<Self> {
        if *vars == self.vars {
            return Ok(self.clone());
        }
        let n_old = self.vars.len();
        let map: Vec<Option<usize>> = self.vars.names().iter().map(|n| vars.index_of(n)).collect();
        let mut terms = Vec::with_capacity(self.len());
        for (e, c) in self.terms() {
            let mut ne = vec![0; vars.len()];
            for k in 0..n_old {
                match map[k] {
                    Some(j) => ne[j] = e[k],
                    None if e[k] == 0 => {}
                    None => {
                        return Err(Error::invalid(format!(
                            "variable '{}' occurs but is not in the new variable list",
                            self.vars.names()[k]
                        )));
                    }
                }
            }
            terms.push((ne, c.clone()));
        }
        Ok(Self::from_terms(self.ring.clone(), vars.clone(), terms))
    }

    fn aligned(&self, other: &Self) -> (Self, Self) {
        let u = self.vars.union(&other.vars);
        (
            self.with_vars(&u).expect("union contains all variables"),
            other.with_vars(&u).expect("union contains all variables"),
        )
    }

    fn combine(&self, other: &Self, negate_other: bool) -> Self {
        if self.vars != other.vars {
            let (a, b) = self.aligned(other);
            return a.combine(&b, negate_other);
        }
        let r = &self.ring;
        let n = self.vars.len();
        let mut exps = Vec::with_capacity(self.exps.len() + other.exps.len());
        let mut coeffs = Vec::with_capacity(self.len() + other.len());
        let (mut i, mut j) = (0, 0);
        while i < self.len() || j < other.len() {
            let ord = if i == self.len() {
                Ordering::Greater
            } else if j == other.len() {
                Ordering::Less
            } else {
                cmp_grlex(self.exp(i), other.exp(j))
            };
            match ord {
                Ordering::Less => {
                    exps.extend_from_slice(self.exp(i));
                    coeffs.push(self.coeffs[i].clone());
                    i += 1;
                }
                Ordering::Greater => {
                    exps.extend_from_slice(other.exp(j));
                    let c = &other.coeffs[j];
                    coeffs.push(if negate_other { r.neg(c) } else { c.clone() });
                    j += 1;
                }
                Ordering::Equal => {
                    let c = if negate_other {
                        r.sub(&self.coeffs[i], &other.coeffs[j])
                    } else {
                        r.add(&self.coeffs[i], &other.coeffs[j])
                    };
                    if !r.is_zero(&c) {
                        exps.extend_from_slice(self.exp(i));
                        coeffs.push(c);
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        debug_assert_eq!(exps.len(), coeffs.len() * n);
        MultiPoly {
            ring: r.clone(),
            vars: self.vars.clone(),
            exps,
            coeffs,
        }
    }

    /// `self + other`.
    pub fn add(&self, other: &Self) -> Self {
        self.combine(other, false)
    }

    /// `self - other`.
    pub fn sub(&self, other: &Self) -> Self {
        self.combine(other, true)
    }

    /// `-self`.
    pub fn neg(&self) -> Self {
        MultiPoly {
            ring: self.ring.clone(),
            vars: self.vars.clone(),
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|c| self.ring.neg(c)).collect(),
        }
    }

    /// `c · self`.
    pub fn scale(&self, c: &R::Element) -> Self {
        let mut p = MultiPoly {
            ring: self.ring.clone(),
            vars: self.vars.clone(),
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|a| self.ring.mul(a, c)).collect(),
        };
        p.drop_zeros();
        p
    }

    /// `self · other`, keeping only the products of `weight` at most `max`, where `weight` is
    /// an additive grading of monomials (`weight(e + f) = weight(e) + weight(f)`, such as the
    /// total or a weighted degree); truncated series use it to skip terms beyond their order.
    ///
    /// # Algorithm
    /// When the product's exponents fit, monomials are packed into one `u64` (bit fields sized
    /// by the operands' degrees), so a monomial product is one integer addition; products are
    /// accumulated in a hash table keyed by the packed monomial with fused multiply-adds, then
    /// unpacked and sorted once. Otherwise the same with exponent vectors as keys.
    ///
    /// # Panics
    /// When an exponent of the product would exceed [`MAX_MONOMIAL_EXPONENT`] (see
    /// [`MultiPoly::try_mul`] for the checked form).
    pub(crate) fn mul_truncated(
        &self,
        other: &Self,
        weight: impl Fn(&[u32]) -> u64,
        max: u64,
    ) -> Self {
        self.try_mul_truncated(other, weight, max)
            .unwrap_or_else(|e| panic!("{e}"))
    }

    /// [`MultiPoly::mul_truncated`], or [`Error::InvalidInput`] naming the variable and the
    /// limit when an exponent of the product would exceed [`MAX_MONOMIAL_EXPONENT`].
    pub(crate) fn try_mul_truncated(
        &self,
        other: &Self,
        weight: impl Fn(&[u32]) -> u64,
        max: u64,
    ) -> Result<Self> {
        if self.vars != other.vars {
            let (a, b) = self.aligned(other);
            return a.try_mul_truncated(&b, weight, max);
        }
        if self.is_zero() || other.is_zero() {
            return Ok(Self::zero(self.ring.clone(), self.vars.clone()));
        }
        let bounds = Self::product_degree_bounds(self, other);
        let wa: Vec<u64> = self.terms().map(|(e, _)| weight(e)).collect();
        let wb: Vec<u64> = other.terms().map(|(e, _)| weight(e)).collect();
        if bounds.iter().all(|&d| d <= MAX_MONOMIAL_EXPONENT)
            && let Some(pack) = MonomialPacking::for_bounds(&bounds)
        {
            return Ok(self.mul_packed(other, &pack, &wa, &wb, max));
        }
        // exponent vectors as keys; every kept exponent is checked (a truncation may keep
        // the product within the limit although the operands' degrees add up beyond it)
        self.mul_unpacked(other, &wa, &wb, max)
    }

    /// `deg_k a + deg_k b` for every variable `k`, in `u64` (the exponents of `a·b` are at
    /// most these).
    fn product_degree_bounds(a: &Self, b: &Self) -> Vec<u64> {
        let (da, db) = (a.degrees(), b.degrees());
        da.iter().zip(&db).map(|(x, y)| x + y).collect()
    }

    /// The degree in every variable, in variable order, in `u64` (all 0 for zero), in one
    /// pass over the terms.
    pub fn degrees(&self) -> Vec<u64> {
        let mut d = vec![0u64; self.vars.len()];
        for (e, _) in self.terms() {
            for (dk, &x) in d.iter_mut().zip(e) {
                *dk = (*dk).max(x as u64);
            }
        }
        d
    }

    fn mul_packed(
        &self,
        other: &Self,
        pack: &MonomialPacking,
        wa: &[u64],
        wb: &[u64],
        max: u64,
    ) -> Self {
        let r = &self.ring;
        let ka: Vec<u64> = self.terms().map(|(e, _)| pack.pack(e)).collect();
        let kb: Vec<u64> = other.terms().map(|(e, _)| pack.pack(e)).collect();
        // the second operand by ascending weight, so that each row stops at the truncation
        let mut order_b: Vec<usize> = (0..other.len()).collect();
        order_b.sort_by_key(|&j| wb[j]);
        if let Some(p) =
            self.mul_packed_small_integers(other, pack, &ka, &kb, wa, wb, &order_b, max)
        {
            return p;
        }
        let mut index: std::collections::HashMap<u64, usize, PackedKeyHasher> =
            std::collections::HashMap::with_capacity_and_hasher(
                self.len() + other.len(),
                PackedKeyHasher,
            );
        let mut keys: Vec<u64> = Vec::new();
        let mut acc: Vec<R::Element> = Vec::new();
        for (i, ca) in self.coeffs.iter().enumerate() {
            for &j in &order_b {
                if wa[i] + wb[j] > max {
                    break;
                }
                let cb = &other.coeffs[j];
                let k = ka[i] + kb[j];
                match index.entry(k) {
                    std::collections::hash_map::Entry::Occupied(o) => {
                        r.mul_add_assign(&mut acc[*o.get()], ca, cb);
                    }
                    std::collections::hash_map::Entry::Vacant(v) => {
                        v.insert(acc.len());
                        keys.push(k);
                        acc.push(r.mul(ca, cb));
                    }
                }
            }
        }
        let n = self.vars.len();
        let mut exps = vec![0u32; keys.len() * n];
        for (t, &k) in keys.iter().enumerate() {
            pack.unpack(k, &mut exps[t * n..(t + 1) * n]);
        }
        self.assemble_sorted(exps, acc)
    }

    /// The packed product when every coefficient is a machine integer ([`Ring::to_small_integer`])
    /// and no sum can overflow `i128`: products and sums in `i128`, monomials located through a
    /// direct table when the packed key space is small (else a hash table). `None` when the
    /// coefficients do not qualify.
    #[allow(clippy::too_many_arguments)]
    fn mul_packed_small_integers(
        &self,
        other: &Self,
        pack: &MonomialPacking,
        ka: &[u64],
        kb: &[u64],
        wa: &[u64],
        wb: &[u64],
        order_b: &[usize],
        max: u64,
    ) -> Option<Self> {
        let r = &self.ring;
        let ia: Vec<i64> = self
            .coeffs
            .iter()
            .map(|c| r.to_small_integer(c))
            .collect::<Option<_>>()?;
        let ib: Vec<i64> = other
            .coeffs
            .iter()
            .map(|c| r.to_small_integer(c))
            .collect::<Option<_>>()?;
        let bits = |v: &[i64]| {
            64 - v
                .iter()
                .map(|x| x.unsigned_abs())
                .max()
                .unwrap_or(0)
                .leading_zeros()
        };
        let terms = self.len().min(other.len()) as u64;
        if bits(&ia) + bits(&ib) + (64 - terms.leading_zeros()) > 126 {
            return None;
        }
        // every packed key of the product is at most the packing of all masks
        let key_space: u128 = pack
            .shifts
            .iter()
            .zip(&pack.masks)
            .map(|(&s, &m)| (m as u128) << s)
            .sum::<u128>()
            + 1;
        let mut keys: Vec<u64> = Vec::new();
        let mut acc: Vec<i128> = Vec::new();
        if key_space <= 1 << 22 {
            let mut slot = vec![u32::MAX; key_space as usize];
            for (i, &x) in ia.iter().enumerate() {
                let x = x as i128;
                for &j in order_b {
                    if wa[i] + wb[j] > max {
                        break;
                    }
                    let k = ka[i] + kb[j];
                    let s = &mut slot[k as usize];
                    if *s == u32::MAX {
                        *s = acc.len() as u32;
                        keys.push(k);
                        acc.push(x * ib[j] as i128);
                    } else {
                        acc[*s as usize] += x * ib[j] as i128;
                    }
                }
            }
        } else {
            let mut index: std::collections::HashMap<u64, usize, PackedKeyHasher> =
                std::collections::HashMap::with_capacity_and_hasher(
                    self.len() + other.len(),
                    PackedKeyHasher,
                );
            for (i, &x) in ia.iter().enumerate() {
                let x = x as i128;
                for &j in order_b {
                    if wa[i] + wb[j] > max {
                        break;
                    }
                    let k = ka[i] + kb[j];
                    match index.entry(k) {
                        std::collections::hash_map::Entry::Occupied(o) => {
                            acc[*o.get()] += x * ib[j] as i128;
                        }
                        std::collections::hash_map::Entry::Vacant(v) => {
                            v.insert(acc.len());
                            keys.push(k);
                            acc.push(x * ib[j] as i128);
                        }
                    }
                }
            }
        }
        let n = self.vars.len();
        let mut exps = vec![0u32; keys.len() * n];
        for (t, &k) in keys.iter().enumerate() {
            pack.unpack(k, &mut exps[t * n..(t + 1) * n]);
        }
        let coeffs = acc.into_iter().map(|c| r.from_i128(c)).collect();
        Some(self.assemble_sorted(exps, coeffs))
    }

    fn mul_unpacked(&self, other: &Self, wa: &[u64], wb: &[u64], max: u64) -> Result<Self> {
        let r = &self.ring;
        let n = self.vars.len();
        let mut index: std::collections::HashMap<Vec<u32>, usize> =
            std::collections::HashMap::with_capacity(self.len() + other.len());
        let mut exps: Vec<u32> = Vec::new();
        let mut acc: Vec<R::Element> = Vec::new();
        let mut e = vec![0u32; n];
        for (i, (ea, ca)) in self.terms().enumerate() {
            for (j, (eb, cb)) in other.terms().enumerate() {
                if wa[i] + wb[j] > max {
                    continue;
                }
                for k in 0..n {
                    let sum = ea[k] as u64 + eb[k] as u64;
                    e[k] = u32::try_from(sum).map_err(|_| {
                        exponent_overflow("the product", &self.vars.names()[k], sum as u128)
                    })?;
                }
                match index.get(e.as_slice()) {
                    Some(&slot) => r.mul_add_assign(&mut acc[slot], ca, cb),
                    None => {
                        index.insert(e.clone(), acc.len());
                        exps.extend_from_slice(&e);
                        acc.push(r.mul(ca, cb));
                    }
                }
            }
        }
        Ok(self.assemble_sorted(exps, acc))
    }

    /// Builds a polynomial from distinct monomials in any order (flat exponents).
    fn assemble_sorted(&self, exps: Vec<u32>, coeffs: Vec<R::Element>) -> Self {
        let n = self.vars.len();
        let mut order: Vec<usize> = (0..coeffs.len()).collect();
        order.sort_unstable_by(|&x, &y| {
            cmp_grlex(&exps[x * n..(x + 1) * n], &exps[y * n..(y + 1) * n])
        });
        let mut out_exps = Vec::with_capacity(exps.len());
        let mut out_coeffs = Vec::with_capacity(coeffs.len());
        let mut coeffs: Vec<Option<R::Element>> = coeffs.into_iter().map(Some).collect();
        for t in order {
            let c = coeffs[t].take().expect("each term once");
            if !self.ring.is_zero(&c) {
                out_exps.extend_from_slice(&exps[t * n..(t + 1) * n]);
                out_coeffs.push(c);
            }
        }
        MultiPoly {
            ring: self.ring.clone(),
            vars: self.vars.clone(),
            exps: out_exps,
            coeffs: out_coeffs,
        }
    }

    /// `self · other`.
    ///
    /// # Panics
    /// When an exponent of the product would exceed [`MAX_MONOMIAL_EXPONENT`]; use
    /// [`MultiPoly::try_mul`] where the degrees are not known to be small.
    pub fn mul(&self, other: &Self) -> Self {
        if let Some(p) = self.mul_dense_fast(other) {
            return p;
        }
        self.mul_truncated(other, |_| 0, 0)
    }

    /// `self · other`, checked: the exponents of the product are computed in `u64` first.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming the variable, the degree and the limit when an exponent
    /// of the product would exceed [`MAX_MONOMIAL_EXPONENT`].
    ///
    /// ```
    /// use hensel_lab::poly::{MAX_MONOMIAL_EXPONENT, parse_exact};
    /// let half = parse_exact("(x^4096)^4096").unwrap().pow(128); // x^(2^31)
    /// let below = half.try_mul(&parse_exact("(x^4096)^4096").unwrap().pow(127)).unwrap();
    /// assert_eq!(below.total_degree(), Some((1 << 31) + 127 * (1 << 24)));
    /// assert!(half.try_mul(&half).is_err()); // 2^32 > 2^32 - 1
    /// # assert_eq!(MAX_MONOMIAL_EXPONENT, (1 << 32) - 1);
    /// ```
    pub fn try_mul(&self, other: &Self) -> Result<Self> {
        if let Some(p) = self.mul_dense_fast(other) {
            return Ok(p);
        }
        self.try_mul_truncated(other, |_| 0, 0)
    }

    /// `self · other` through the ring's dense univariate product ([`Ring::mul_dense_fast`]:
    /// Kronecker substitution over Q and Z) when both operands are dense: the exponent
    /// vectors are packed into one index with the strides of the product's degree bounds
    /// (`i = Σ e_k · s_k`, no carries since every product exponent is within its bound), the
    /// two dense coefficient vectors are multiplied, and the nonzero coefficients are
    /// unpacked. `None` (the term-by-term product applies) when the variables differ, an
    /// operand has fewer than [`DENSE_PRODUCT_MIN_TERMS`] terms, the
    /// dense product would be more than [`DENSE_PRODUCT_FILL`] times the operands' term
    /// counts, an exponent would exceed [`MAX_MONOMIAL_EXPONENT`], or the ring has no fast
    /// dense product.
    fn mul_dense_fast(&self, other: &Self) -> Option<Self> {
        if !self.ring.has_dense_fast()
            || self.vars != other.vars
            || self.len().min(other.len()) < DENSE_PRODUCT_MIN_TERMS
        {
            return None;
        }
        let bounds = Self::product_degree_bounds(self, other);
        if bounds.iter().any(|&d| d > MAX_MONOMIAL_EXPONENT) {
            return None;
        }
        // strides: the last variable varies fastest
        let n = self.vars.len();
        let mut strides = vec![0u64; n];
        let mut size = 1u64;
        for k in (0..n).rev() {
            strides[k] = size;
            size = size.checked_mul(bounds[k] + 1)?;
        }
        let terms = (self.len() + other.len()) as u64;
        if size > DENSE_PRODUCT_FILL.saturating_mul(terms) {
            return None;
        }
        let index = |e: &[u32]| -> usize {
            e.iter()
                .zip(&strides)
                .map(|(&x, &s)| u64::from(x) * s)
                .sum::<u64>() as usize
        };
        let dense = |p: &Self| -> Vec<R::Element> {
            let len = p.terms().map(|(e, _)| index(e)).max().unwrap_or(0) + 1;
            let mut v = vec![p.ring.zero(); len];
            for (e, c) in p.terms() {
                v[index(e)] = c.clone();
            }
            v
        };
        let product = self.ring.mul_dense_fast(&dense(self), &dense(other))?;
        let mut exps = Vec::new();
        let mut coeffs = Vec::new();
        for (i, c) in product.into_iter().enumerate() {
            if self.ring.is_zero(&c) {
                continue;
            }
            let mut rest = i as u64;
            for &s in &strides {
                exps.push((rest / s) as u32);
                rest %= s;
            }
            coeffs.push(c);
        }
        Some(self.assemble_sorted(exps, coeffs))
    }

    /// `self += a · b`, accumulating the products directly into this polynomial's terms
    /// (no intermediate product polynomial, no copy of the terms already present).
    pub fn add_mul_assign(&mut self, a: &Self, b: &Self) {
        if a.vars != self.vars || b.vars != self.vars || self.vars.is_empty() {
            *self = self.add(&a.mul(b));
            return;
        }
        if a.is_zero() || b.is_zero() {
            return;
        }
        let n = self.vars.len();
        let Some(pack) = MonomialPacking::for_product(a, b).and_then(|p| p.covering(self)) else {
            *self = self.add(&a.mul(b));
            return;
        };
        let r = self.ring.clone();
        let mut index: std::collections::HashMap<u64, usize, PackedKeyHasher> =
            std::collections::HashMap::with_capacity_and_hasher(
                self.len() + a.len() * b.len(),
                PackedKeyHasher,
            );
        for (t, e) in self.exps.chunks_exact(n).enumerate() {
            index.insert(pack.pack(e), t);
        }
        let ka: Vec<u64> = a.terms().map(|(e, _)| pack.pack(e)).collect();
        let kb: Vec<u64> = b.terms().map(|(e, _)| pack.pack(e)).collect();
        let old_len = self.coeffs.len();
        let mut new_keys: Vec<u64> = Vec::new();
        for (i, ca) in a.coeffs.iter().enumerate() {
            for (j, cb) in b.coeffs.iter().enumerate() {
                let k = ka[i] + kb[j];
                match index.entry(k) {
                    std::collections::hash_map::Entry::Occupied(o) => {
                        r.mul_add_assign(&mut self.coeffs[*o.get()], ca, cb);
                    }
                    std::collections::hash_map::Entry::Vacant(v) => {
                        v.insert(self.coeffs.len());
                        new_keys.push(k);
                        self.coeffs.push(r.mul(ca, cb));
                    }
                }
            }
        }
        let mut exps = std::mem::take(&mut self.exps);
        exps.resize((old_len + new_keys.len()) * n, 0);
        for (t, &k) in new_keys.iter().enumerate() {
            pack.unpack(k, &mut exps[(old_len + t) * n..(old_len + t + 1) * n]);
        }
        let coeffs = std::mem::take(&mut self.coeffs);
        *self = self.assemble_sorted(exps, coeffs);
    }

    /// `self^n` by binary powering.
    ///
    /// # Panics
    /// When an exponent of the power would exceed [`MAX_MONOMIAL_EXPONENT`]; see
    /// [`MultiPoly::try_pow`].
    pub fn pow(&self, n: u64) -> Self {
        self.try_pow(n).unwrap_or_else(|e| panic!("{e}"))
    }

    /// `self^n`, checked: `n · deg_k self` is computed exactly before any product.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming the variable, the degree and the limit when an exponent
    /// of the power would exceed [`MAX_MONOMIAL_EXPONENT`].
    pub fn try_pow(&self, n: u64) -> Result<Self> {
        if !self.is_zero() && n > 0 {
            let bounds: Vec<u128> = self
                .degrees()
                .iter()
                .map(|&d| d as u128 * n as u128)
                .collect();
            if let Some(k) = bounds
                .iter()
                .position(|&d| d > MAX_MONOMIAL_EXPONENT as u128)
            {
                return Err(exponent_overflow(
                    &format!("the power {n}"),
                    &self.vars.names()[k],
                    bounds[k],
                ));
            }
        }
        Ok(self.pow_unchecked(n))
    }

    /// Binary powering once the degrees are known to fit.
    fn pow_unchecked(&self, mut n: u64) -> Self {
        let mut result = Self::constant(self.ring.clone(), self.vars.clone(), self.ring.one());
        let mut base = self.clone();
        while n > 0 {
            if n & 1 == 1 {
                result = result.mul(&base);
            }
            n >>= 1;
            if n > 0 {
                base = base.mul(&base);
            }
        }
        result
    }

    /// The value at a point (one value per variable, in variable order).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the point has the wrong number of coordinates.
    pub fn eval(&self, point: &[R::Element]) -> Result<R::Element> {
        if point.len() != self.vars.len() {
            return Err(Error::invalid(format!(
                "evaluation point has {} coordinates for {} variables",
                point.len(),
                self.vars.len()
            )));
        }
        let r = &self.ring;
        let mut sum = r.zero();
        // powers are cached per variable
        let mut powers: Vec<Vec<R::Element>> =
            point.iter().map(|x| vec![r.one(), x.clone()]).collect();
        for (e, c) in self.terms() {
            let mut t = c.clone();
            for (k, &ek) in e.iter().enumerate() {
                if ek == 0 {
                    continue;
                }
                let pk = &mut powers[k];
                while pk.len() <= ek as usize {
                    let next = r.mul(pk.last().expect("non-empty"), &point[k]);
                    pk.push(next);
                }
                r.mul_assign(&mut t, &pk[ek as usize]);
            }
            r.add_assign(&mut sum, &t);
        }
        Ok(sum)
    }

    /// Substitutes the value `x` for variable number `i` (the variable stays in the list
    /// with exponent zero everywhere).
    pub fn eval_var(&self, i: usize, x: &R::Element) -> Self {
        let r = &self.ring;
        let mut powers = vec![r.one()];
        let terms = self
            .terms()
            .map(|(e, c)| {
                while powers.len() <= e[i] as usize {
                    let next = r.mul(powers.last().expect("non-empty"), x);
                    powers.push(next);
                }
                let mut ne = e.to_vec();
                ne[i] = 0;
                (ne, r.mul(c, &powers[e[i] as usize]))
            })
            .collect();
        Self::from_terms(r.clone(), self.vars.clone(), terms)
    }

    /// Substitutes the polynomial `q` for variable number `i` (Horner in that variable).
    ///
    /// # Panics
    /// When an exponent of the result would exceed [`MAX_MONOMIAL_EXPONENT`]; see
    /// [`MultiPoly::try_substitute`].
    pub fn substitute(&self, i: usize, q: &Self) -> Self {
        self.try_substitute(i, q).unwrap_or_else(|e| panic!("{e}"))
    }

    /// [`MultiPoly::substitute`], checked: every exponent of the result is at most
    /// `deg_k self + deg_i self · deg_k q`, computed exactly before any product.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming the variable, the degree bound and the limit when it
    /// exceeds [`MAX_MONOMIAL_EXPONENT`].
    pub fn try_substitute(&self, i: usize, q: &Self) -> Result<Self> {
        if self.vars != q.vars {
            let (a, b) = self.aligned(q);
            let i = a.vars.require(&self.vars.names()[i])?;
            return a.try_substitute(i, &b);
        }
        let (ds, dq) = (self.degrees(), q.degrees());
        let di = ds.get(i).copied().unwrap_or(0) as u128;
        for k in 0..ds.len() {
            let bound = ds[k] as u128 + di * dq[k] as u128;
            if bound > MAX_MONOMIAL_EXPONENT as u128 {
                return Err(exponent_overflow(
                    &format!("substituting for {}", self.vars.names()[i]),
                    &self.vars.names()[k],
                    bound,
                ));
            }
        }
        let u = self.to_univariate(i);
        let mut acc = Self::zero(self.ring.clone(), self.vars.clone());
        for c in u.coeffs().iter().rev() {
            acc = acc.try_mul(q)?.add(c);
        }
        Ok(acc)
    }

    /// The substitution `x_i → a·x_i + b`.
    pub fn substitute_linear(&self, i: usize, a: &R::Element, b: &R::Element) -> Self {
        let xi = self.monomial_var(i);
        let lin = xi.scale(a).add(&Self::constant(
            self.ring.clone(),
            self.vars.clone(),
            b.clone(),
        ));
        self.substitute(i, &lin)
    }

    fn monomial_var(&self, i: usize) -> Self {
        let mut e = vec![0; self.vars.len()];
        e[i] = 1;
        Self::from_terms(
            self.ring.clone(),
            self.vars.clone(),
            vec![(e, self.ring.one())],
        )
    }

    /// The partial derivative with respect to variable number `i`.
    pub fn derivative(&self, i: usize) -> Self {
        let r = &self.ring;
        let terms = self
            .terms()
            .filter(|(e, _)| e[i] > 0)
            .map(|(e, c)| {
                let mut ne = e.to_vec();
                ne[i] -= 1;
                (ne, r.mul(c, &r.from_i64(e[i] as i64)))
            })
            .collect();
        Self::from_terms(r.clone(), self.vars.clone(), terms)
    }

    /// The terms of total degree exactly `d` (in all variables).
    pub fn homogeneous_part(&self, d: u64) -> Self {
        self.filter_terms(|e| e.iter().map(|&x| x as u64).sum::<u64>() == d)
    }

    /// The terms whose exponent vectors satisfy `keep`.
    pub fn filter_terms(&self, keep: impl Fn(&[u32]) -> bool) -> Self {
        let n = self.vars.len();
        let mut exps = Vec::new();
        let mut coeffs = Vec::new();
        for (e, c) in self.terms() {
            if keep(e) {
                exps.extend_from_slice(e);
                coeffs.push(c.clone());
            }
        }
        debug_assert_eq!(exps.len(), coeffs.len() * n);
        MultiPoly {
            ring: self.ring.clone(),
            vars: self.vars.clone(),
            exps,
            coeffs,
        }
    }

    /// The polynomial as a univariate polynomial in variable number `i` whose coefficients
    /// are polynomials in the same variable list (with exponent zero in variable `i`).
    pub fn to_univariate(&self, i: usize) -> DensePoly<MultiPolyRing<R>> {
        let ring = MultiPolyRing::new(self.ring.clone(), self.vars.clone());
        let deg = self.degree_in(i).map_or(0, |d| d as usize + 1);
        let mut buckets: Vec<Vec<(Vec<u32>, R::Element)>> = vec![Vec::new(); deg];
        for (e, c) in self.terms() {
            let mut ne = e.to_vec();
            ne[i] = 0;
            buckets[e[i] as usize].push((ne, c.clone()));
        }
        let coeffs = buckets
            .into_iter()
            .map(|t| Self::from_terms(self.ring.clone(), self.vars.clone(), t))
            .collect();
        DensePoly::new(ring, coeffs)
    }

    /// The inverse of [`MultiPoly::to_univariate`]: `Σ c_k · x_i^k`.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when a coefficient contains variable `i` or has another
    /// variable list.
    pub fn from_univariate(i: usize, u: &DensePoly<MultiPolyRing<R>>) -> Result<Self> {
        let ring = u.ring().base.clone();
        let vars = u.ring().vars.clone();
        let mut terms = Vec::new();
        for (k, c) in u.coeffs().iter().enumerate() {
            if c.vars != vars {
                return Err(Error::invalid("coefficient over a different variable list"));
            }
            for (e, a) in c.terms() {
                if e[i] != 0 {
                    return Err(Error::invalid(format!(
                        "coefficient of {}^{k} contains {}",
                        vars.names()[i],
                        vars.names()[i]
                    )));
                }
                let mut ne = e.to_vec();
                ne[i] = u32::try_from(k).map_err(|_| {
                    exponent_overflow("the polynomial", &vars.names()[i], k as u128)
                })?;
                terms.push((ne, a.clone()));
            }
        }
        Ok(Self::from_terms(ring, vars, terms))
    }

    /// Division by `b`, which must be monic in variable number `i`: `self = q·b + r` with
    /// `deg_i r < deg_i b`, over any coefficient ring.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when `b`'s leading coefficient in `x_i` is not 1;
    /// [`Error::DivisionByZero`] when `b` is zero.
    pub fn div_rem_monic_in(&self, i: usize, b: &Self) -> Result<(Self, Self)> {
        let (a, b) = if self.vars == b.vars {
            (self.clone(), b.clone())
        } else {
            self.aligned(b)
        };
        let (q, r) = a.to_univariate(i).div_rem_monic(&b.to_univariate(i))?;
        Ok((Self::from_univariate(i, &q)?, Self::from_univariate(i, &r)?))
    }

    /// Pseudo-division in variable number `i`:
    /// `lc_i(b)^(deg_i self − deg_i b + 1) · self = q·b + r` with `deg_i r < deg_i b`.
    ///
    /// # Errors
    /// [`Error::DivisionByZero`] when `b` is zero.
    pub fn pseudo_div_rem_in(&self, i: usize, b: &Self) -> Result<(Self, Self)> {
        let (a, b) = if self.vars == b.vars {
            (self.clone(), b.clone())
        } else {
            self.aligned(b)
        };
        let (q, r) = a.to_univariate(i).pseudo_div_rem(&b.to_univariate(i))?;
        Ok((Self::from_univariate(i, &q)?, Self::from_univariate(i, &r)?))
    }

    /// Converts the coefficients to another field (one correct rounding each).
    ///
    /// # Errors
    /// When a coefficient has no image in `to`.
    pub fn change_field<S: ConvertExact>(&self, to: &S) -> Result<MultiPoly<S>>
    where
        R: ConvertExact,
    {
        let mut terms = Vec::with_capacity(self.len());
        for (e, c) in self.terms() {
            terms.push((e.to_vec(), convert(&self.ring, to, c)?));
        }
        Ok(MultiPoly::from_terms(to.clone(), self.vars.clone(), terms))
    }

    /// Applies `f` to every coefficient.
    pub fn map<S: Ring>(&self, to: &S, f: impl Fn(&R::Element) -> S::Element) -> MultiPoly<S> {
        let terms = self.terms().map(|(e, c)| (e.to_vec(), f(c))).collect();
        MultiPoly::from_terms(to.clone(), self.vars.clone(), terms)
    }
}

/// The numerical side of a polynomial: sizes and explicit trimming by a [`ZeroTest`].
impl<R: NumericRing> MultiPoly<R> {
    /// Max-norm `max |c|` of the coefficients.
    pub fn norm_max(&self) -> Magnitude {
        self.coeffs
            .iter()
            .map(|c| self.ring.magnitude(c))
            .fold(Magnitude::ZERO, Magnitude::max)
    }

    /// Removes the terms that `test` finds negligible relative to `‖self‖∞`.
    pub fn trim(&self, test: &ZeroTest) -> Self {
        let norm = self.norm_max();
        let mut terms = Vec::new();
        for (e, c) in self.terms() {
            if !test.is_negligible(&self.ring, c, norm) {
                terms.push((e.to_vec(), c.clone()));
            }
        }
        Self::from_terms(self.ring.clone(), self.vars.clone(), terms)
    }
}

impl<R: Field + NumericRing> MultiPoly<R> {
    /// Exact division by `b` (multivariate division by leading terms in grlex order).
    /// Over inexact fields, remainder terms that `test` finds negligible relative to
    /// `‖self‖∞` are discarded.
    ///
    /// # Errors
    /// [`Error::NotDivisible`] when a non-negligible term is left over;
    /// [`Error::DivisionByZero`] when `b` is zero.
    pub fn exact_div(&self, b: &Self, test: &ZeroTest) -> Result<Self> {
        if self.vars != b.vars {
            let (a, b) = self.aligned(b);
            return a.exact_div(&b, test);
        }
        let r = &self.ring;
        let Some((lb_e, lb_c)) = b.leading_term() else {
            return Err(Error::DivisionByZero(": multivariate division by 0".into()));
        };
        let lb_e = lb_e.to_vec();
        let lb_inv = r.try_inv(lb_c)?;
        let norm = self.norm_max();
        let mut rem = self.clone();
        let mut quo_terms = Vec::new();
        while let Some((e, c)) = rem.leading_term() {
            let e = e.to_vec();
            if e.iter().zip(&lb_e).all(|(a, b)| a >= b) {
                let qe: Vec<u32> = e.iter().zip(&lb_e).map(|(a, b)| a - b).collect();
                let qc = r.mul(c, &lb_inv);
                let t =
                    Self::from_terms(r.clone(), self.vars.clone(), vec![(qe.clone(), qc.clone())]);
                rem = rem.sub(&t.mul(b));
                // the leading monomial cancels exactly in theory; remove rounding residue
                rem = rem.filter_terms(|m| m != e.as_slice());
                quo_terms.push((qe, qc));
            } else if test.is_negligible(r, c, norm) {
                rem = rem.filter_terms(|m| m != e.as_slice());
            } else {
                return Err(Error::NotDivisible(format!(
                    "the term {} is left over",
                    Self::from_terms(r.clone(), self.vars.clone(), vec![(e, c.clone())])
                )));
            }
        }
        Ok(Self::from_terms(r.clone(), self.vars.clone(), quo_terms))
    }
}

impl<R: Ring> DensePoly<MultiPolyRing<R>> {
    /// A polynomial in `X` with coefficients in the parameters, at parameters 0: `F(X, 0)`
    /// as a dense polynomial over the coefficient field (each coefficient's constant term).
    ///
    /// ```
    /// use hensel_lab::poly::parse_exact;
    /// let f = parse_exact("X^2 + X*u + 3 - u").unwrap();
    /// assert_eq!(f.to_univariate(0).at_params_zero().to_string(), "x^2 + 3");
    /// ```
    pub fn at_params_zero(&self) -> DensePoly<R> {
        DensePoly::new(
            self.ring().base().clone(),
            self.coeffs().iter().map(|c| c.constant_term()).collect(),
        )
    }
}

impl<R: Ring> fmt::Display for MultiPoly<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names = self.vars.names();
        write_sum(
            f,
            &self.ring,
            self.terms()
                .rev()
                .map(|(e, c)| (c, monomial_string(names, e))),
        )
    }
}

/// The ring `R[x1, …, xn]` of polynomials in a fixed variable list, as a [`Ring`] object, so
/// that generic algorithms (matrices, Berkowitz, univariate polynomials with polynomial
/// coefficients) run over it.
///
/// ```
/// use hensel_lab::domain::{RationalField, Ring};
/// use hensel_lab::poly::{MultiPolyRing, Vars};
/// let ring = MultiPolyRing::new(RationalField, Vars::new(["a", "b"]).unwrap());
/// let a = ring.var("a").unwrap();
/// let s = ring.mul(&ring.add(&a, &ring.one()), &a);
/// assert_eq!(ring.to_string(&s), "a^2 + a");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MultiPolyRing<R: Ring> {
    base: R,
    vars: Vars,
}

impl<R: Ring> MultiPolyRing<R> {
    /// The ring of polynomials over `base` in `vars`.
    pub fn new(base: R, vars: Vars) -> Self {
        MultiPolyRing { base, vars }
    }

    /// The coefficient ring.
    pub fn base(&self) -> &R {
        &self.base
    }

    /// The variables.
    pub fn vars(&self) -> &Vars {
        &self.vars
    }

    /// The variable `name` as an element.
    ///
    /// # Errors
    /// When `name` is not one of the ring's variables.
    pub fn var(&self, name: &str) -> Result<MultiPoly<R>> {
        MultiPoly::var(self.base.clone(), self.vars.clone(), name)
    }

    /// A constant from the base ring.
    pub fn constant(&self, c: R::Element) -> MultiPoly<R> {
        MultiPoly::constant(self.base.clone(), self.vars.clone(), c)
    }
}

impl<R: Ring> Ring for MultiPolyRing<R> {
    type Element = MultiPoly<R>;

    fn name(&self) -> String {
        format!("{}[{}]", self.base.name(), self.vars.names().join(","))
    }
    fn zero(&self) -> MultiPoly<R> {
        MultiPoly::zero(self.base.clone(), self.vars.clone())
    }
    fn one(&self) -> MultiPoly<R> {
        self.constant(self.base.one())
    }
    fn from_i64(&self, n: i64) -> MultiPoly<R> {
        self.constant(self.base.from_i64(n))
    }
    fn from_i128(&self, n: i128) -> MultiPoly<R> {
        self.constant(self.base.from_i128(n))
    }
    fn characteristic(&self) -> rug::Integer {
        self.base.characteristic()
    }

    fn add(&self, a: &MultiPoly<R>, b: &MultiPoly<R>) -> MultiPoly<R> {
        a.add(b)
    }
    fn sub(&self, a: &MultiPoly<R>, b: &MultiPoly<R>) -> MultiPoly<R> {
        a.sub(b)
    }
    fn mul(&self, a: &MultiPoly<R>, b: &MultiPoly<R>) -> MultiPoly<R> {
        a.mul(b)
    }
    fn neg(&self, a: &MultiPoly<R>) -> MultiPoly<R> {
        a.neg()
    }
    fn mul_add_assign(&self, acc: &mut MultiPoly<R>, a: &MultiPoly<R>, b: &MultiPoly<R>) {
        acc.add_mul_assign(a, b);
    }
    fn is_zero(&self, a: &MultiPoly<R>) -> bool {
        a.is_zero()
    }
    fn is_one(&self, a: &MultiPoly<R>) -> bool {
        a.is_constant() && a.len() == 1 && self.base.is_one(&a.coeffs[0])
    }
    fn eq_exact(&self, a: &MultiPoly<R>, b: &MultiPoly<R>) -> bool {
        a.eq_exact(b)
    }
    fn fmt_element(&self, a: &MultiPoly<R>, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{a}")
    }
    fn is_negative_for_display(&self, a: &MultiPoly<R>) -> bool {
        a.len() == 1 && self.base.is_negative_for_display(&a.coeffs[0])
    }
    fn is_atomic_for_display(&self, a: &MultiPoly<R>) -> bool {
        a.len() <= 1
            && a.coeffs
                .first()
                .is_none_or(|c| self.base.is_atomic_for_display(c))
    }
}

impl<R: NumericRing> NumericRing for MultiPolyRing<R> {
    fn is_exact(&self) -> bool {
        self.base.is_exact()
    }
    fn unit_roundoff(&self) -> Magnitude {
        self.base.unit_roundoff()
    }
    fn from_rational(&self, q: &rug::Rational) -> MultiPoly<R> {
        self.constant(self.base.from_rational(q))
    }
    fn magnitude(&self, a: &MultiPoly<R>) -> Magnitude {
        a.norm_max()
    }
    fn error_radius(&self, a: &MultiPoly<R>) -> Magnitude {
        a.coeffs
            .iter()
            .map(|c| self.base.error_radius(c))
            .fold(Magnitude::ZERO, Magnitude::max)
    }
    fn precision_bits(&self) -> Option<u32> {
        self.base.precision_bits()
    }
}
