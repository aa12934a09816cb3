//! Truncated multivariate power series.
//!
//! A [`Series`] is a polynomial known modulo all monomials of (weighted) degree above its
//! *order* `N`: it represents `f mod (u)^(N+1)`. The degree of a monomial `u^e` is
//! `Σ w_i e_i` with weights `w_i` (all 1 by default: the total degree). Products compute only
//! the pairs of terms whose degrees add up to at most `N`.

use super::multi::{MultiPoly, Vars};
use crate::domain::{Field, Ring};
use crate::error::{Error, Result};
use std::sync::Arc;

/// A multivariate power series truncated at (weighted) degree `order`.
///
/// ```
/// use hensel_lab::domain::RationalField;
/// use hensel_lab::poly::{parse, Series};
/// let q = RationalField;
/// let one_minus_u = Series::new(parse("1 - u", &q).unwrap(), 3);
/// let inv = one_minus_u.inv().unwrap();          // 1 + u + u^2 + u^3
/// assert_eq!(inv.to_poly().to_string(), "u^3 + u^2 + u + 1");
/// ```
#[derive(Clone, Debug)]
pub struct Series<R: Ring> {
    poly: MultiPoly<R>,
    order: u32,
    weights: Option<Arc<[u32]>>,
}

impl<R: Ring> Series<R> {
    /// The series of a polynomial, truncated at total degree `order`.
    pub fn new(poly: MultiPoly<R>, order: u32) -> Self {
        let s = Series {
            poly,
            order,
            weights: None,
        };
        s.truncated()
    }

    /// The series of a polynomial, truncated at weighted degree `order` (`weights[i]` is the
    /// degree of variable `i`).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when the number of weights differs from the number of variables
    /// or a weight is zero.
    pub fn with_weights(poly: MultiPoly<R>, order: u32, weights: &[u32]) -> Result<Self> {
        if weights.len() != poly.vars().len() || weights.contains(&0) {
            return Err(Error::invalid(format!(
                "{} positive weights needed for the variables {}",
                poly.vars().len(),
                poly.vars().names().join(", ")
            )));
        }
        Ok(Series {
            poly,
            order,
            weights: Some(weights.into()),
        }
        .truncated())
    }

    /// The degree of a monomial under this series' grading.
    pub fn degree_of(&self, e: &[u32]) -> u64 {
        match &self.weights {
            None => e.iter().map(|&x| x as u64).sum(),
            Some(w) => e
                .iter()
                .zip(w.iter())
                .map(|(&x, &w)| x as u64 * w as u64)
                .sum(),
        }
    }

    fn truncated(self) -> Self {
        let order = self.order as u64;
        let poly = self.poly.filter_terms(|e| self.degree_of(e) <= order);
        Series { poly, ..self }
    }

    /// The truncation order `N`.
    pub fn order(&self) -> u32 {
        self.order
    }

    /// The variables.
    pub fn vars(&self) -> &Vars {
        self.poly.vars()
    }

    /// The coefficient ring.
    pub fn ring(&self) -> &R {
        self.poly.ring()
    }

    /// The known terms as a polynomial.
    pub fn to_poly(&self) -> MultiPoly<R> {
        self.poly.clone()
    }

    /// The same series known to a lower order.
    pub fn truncate(&self, order: u32) -> Self {
        Series {
            poly: self.poly.clone(),
            order: order.min(self.order),
            weights: self.weights.clone(),
        }
        .truncated()
    }

    /// The homogeneous part of (weighted) degree `d`.
    pub fn homogeneous_part(&self, d: u64) -> MultiPoly<R> {
        self.poly.filter_terms(|e| self.degree_of(e) == d)
    }

    fn like(&self, poly: MultiPoly<R>, order: u32) -> Self {
        Series {
            poly,
            order,
            weights: self.weights.clone(),
        }
        .truncated()
    }

    /// `self + other` (known to the smaller order).
    pub fn add(&self, other: &Self) -> Self {
        self.like(self.poly.add(&other.poly), self.order.min(other.order))
    }

    /// `self - other` (known to the smaller order).
    pub fn sub(&self, other: &Self) -> Self {
        self.like(self.poly.sub(&other.poly), self.order.min(other.order))
    }

    /// `-self`.
    pub fn neg(&self) -> Self {
        self.like(self.poly.neg(), self.order)
    }

    /// `c · self`.
    pub fn scale(&self, c: &R::Element) -> Self {
        self.like(self.poly.scale(c), self.order)
    }

    /// `self · other`, computing only the products of degree ≤ the common order.
    pub fn mul(&self, other: &Self) -> Self {
        let order = self.order.min(other.order) as u64;
        let prod = self
            .poly
            .mul_truncated(&other.poly, |e| self.degree_of(e), order);
        self.like(prod, order as u32)
    }

    /// `self^n`.
    pub fn pow(&self, mut n: u64) -> Self {
        let r = self.ring().clone();
        let mut result = self.like(
            MultiPoly::constant(r.clone(), self.vars().clone(), r.one()),
            self.order,
        );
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

    /// Exact equality of the known terms and the order.
    pub fn eq_exact(&self, other: &Self) -> bool {
        self.order == other.order && self.poly.eq_exact(&other.poly)
    }
}

impl<R: Field> Series<R> {
    /// The multiplicative inverse, by Newton iteration `g ← g·(2 − f·g)` with the order doubling
    /// each step (O(M(N)) overall).
    ///
    /// # Errors
    /// [`Error::DivisionByZero`] when the constant term is exactly zero;
    /// [`Error::InsufficientPrecision`] when it is a ball containing zero.
    pub fn inv(&self) -> Result<Self> {
        let r = self.ring().clone();
        let c0 = self.poly.constant_term();
        let g0 = r.try_inv(&c0).map_err(|e| match e {
            Error::DivisionByZero(_) => Error::DivisionByZero(
                ": a power series with zero constant term has no inverse".into(),
            ),
            // a ball constant term that contains zero: undecided, not a division by zero
            other => other,
        })?;
        let vars = self.vars().clone();
        let mut g = self.like(MultiPoly::constant(r.clone(), vars.clone(), g0), 0);
        let two = self.like(
            MultiPoly::constant(r.clone(), vars, r.from_i64(2)),
            self.order,
        );
        // with weights, degree 0 → min weight; doubling "known order + 1" stays valid
        let mut known: u32 = 0;
        while known < self.order {
            let next = ((known as u64 + 1) * 2 - 1).min(self.order as u64) as u32;
            let f = self.truncate(next);
            let g_ext = Series {
                order: next,
                ..g.clone()
            };
            let two_n = two.truncate(next);
            g = g_ext.mul(&two_n.sub(&f.mul(&g_ext)));
            known = next;
        }
        Ok(g)
    }
}
