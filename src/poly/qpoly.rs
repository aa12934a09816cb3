//! `Q[x]` as one integer polynomial over one common denominator: FLINT's `fmpq_poly` layout.
//!
//! A [`DensePoly`] over [`RationalField`] stores one reduced fraction per coefficient, so every
//! product or sum reduces every coefficient by its own GCD. [`QPoly`] stores `num / den` with
//! `num` an integer polynomial and `den > 0` one integer: a product is one integer polynomial
//! product (Kronecker substitution on GMP, [`mul_kronecker_z`]) and one multiplication of
//! denominators, and the representation is made canonical by one GCD chain over the content
//! that usually stops after a coefficient or two — not one GCD per coefficient.

use super::DensePoly;
use crate::domain::RationalField;
use crate::domain::kronecker::{KRONECKER_MIN_LEN, mul_kronecker_z};
use crate::error::{Error, Result};
use rug::{Integer, Rational};
use std::fmt;

/// A polynomial over Q as `num(x) / den`: an integer polynomial (low degree first) and a
/// positive common denominator.
///
/// Invariant (canonical form, kept by every operation): `num` has no trailing zeros,
/// `den > 0`, and `gcd(content(num), den) = 1`; the zero polynomial is `[] / 1`. Hence two
/// `QPoly` are equal exactly when their fields are (`==`).
///
/// ```
/// use hensel_lab::poly::{QPoly, parse_exact};
/// let a = QPoly::from_dense(&parse_exact("x/2 + 1/3").unwrap().univariate_at_zero(0));
/// let b = QPoly::from_dense(&parse_exact("3*x - 1/4").unwrap().univariate_at_zero(0));
/// let p = a.mul(&b); // 3/2 x^2 + 7/8 x - 1/12
/// assert_eq!(p.denom().to_string(), "24");
/// assert_eq!(p.to_string(), "3/2*x^2 + 7/8*x - 1/12");
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct QPoly {
    num: Vec<Integer>,
    den: Integer,
}

impl QPoly {
    /// The zero polynomial.
    pub fn zero() -> Self {
        QPoly {
            num: Vec::new(),
            den: Integer::from(1),
        }
    }

    /// The integer polynomial `c0 + c1·x + …` (denominator 1).
    pub fn from_integers(num: Vec<Integer>) -> Self {
        let mut p = QPoly {
            num,
            den: Integer::from(1),
        };
        p.strip();
        p
    }

    /// `num(x) / den`, made canonical.
    ///
    /// # Errors
    /// [`Error::DivisionByZero`] when `den` is zero.
    pub fn from_parts(num: Vec<Integer>, den: Integer) -> Result<Self> {
        if den == 0 {
            return Err(Error::DivisionByZero(
                ": the common denominator of a QPoly is 0".into(),
            ));
        }
        let mut p = QPoly { num, den };
        p.canonicalise();
        Ok(p)
    }

    /// The polynomial of a [`DensePoly`] over Q: the least common denominator of its
    /// coefficients and the scaled numerators.
    pub fn from_dense(p: &DensePoly<RationalField>) -> Self {
        let mut den = Integer::from(1);
        for c in p.coeffs() {
            if *c.denom() != 1 && *c.denom() != den {
                den.lcm_mut(c.denom());
            }
        }
        let num = p
            .coeffs()
            .iter()
            .map(|c| {
                if *c.denom() == den {
                    c.numer().clone()
                } else {
                    c.numer() * Integer::from(den.div_exact_ref(c.denom()))
                }
            })
            .collect();
        // the lcm of reduced fractions' denominators is coprime to the content: canonical
        QPoly { num, den }
    }

    /// The same polynomial with one reduced fraction per coefficient.
    pub fn to_dense(&self) -> DensePoly<RationalField> {
        let coeffs = if self.den == 1 {
            self.num.iter().cloned().map(Rational::from).collect()
        } else {
            self.num
                .iter()
                .map(|c| Rational::from((c.clone(), self.den.clone())))
                .collect()
        };
        DensePoly::new(RationalField, coeffs)
    }

    /// The integer numerator polynomial, low degree first.
    pub fn numer(&self) -> &[Integer] {
        &self.num
    }

    /// The positive common denominator.
    pub fn denom(&self) -> &Integer {
        &self.den
    }

    /// The degree, `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.num.len().checked_sub(1)
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.num.is_empty()
    }

    /// The coefficient of `x^i` as a reduced fraction (zero beyond the degree).
    pub fn coeff(&self, i: usize) -> Rational {
        match self.num.get(i) {
            Some(c) => Rational::from((c.clone(), self.den.clone())),
            None => Rational::new(),
        }
    }

    fn strip(&mut self) {
        while self.num.last().is_some_and(|c| *c == 0) {
            self.num.pop();
        }
        if self.num.is_empty() {
            self.den = Integer::from(1);
        }
    }

    /// Restores the invariant: trailing zeros removed, `den > 0`, and the common factor of
    /// `den` and the content of `num` divided out (one GCD chain that stops at 1).
    fn canonicalise(&mut self) {
        self.strip();
        if self.den < 0 {
            self.den = -std::mem::take(&mut self.den);
            for c in &mut self.num {
                *c = -std::mem::take(c);
            }
        }
        if self.den == 1 {
            return;
        }
        let g = content_gcd(&self.num, &self.den);
        if g == 1 {
            return;
        }
        for c in &mut self.num {
            c.div_exact_mut(&g);
        }
        self.den.div_exact_mut(&g);
    }

    /// `self + other`.
    pub fn add(&self, other: &Self) -> Self {
        if self.is_zero() {
            return other.clone();
        }
        if other.is_zero() {
            return self.clone();
        }
        let n = self.num.len().max(other.num.len());
        let mut num = Vec::with_capacity(n);
        let den = if self.den == other.den {
            for i in 0..n {
                num.push(sum(self.num.get(i), None, other.num.get(i), None));
            }
            self.den.clone()
        } else {
            // a/d1 + b/d2 = (a·(d2/g) + b·(d1/g)) / (d1·d2/g), g = gcd(d1, d2)
            let g = Integer::from(self.den.gcd_ref(&other.den));
            let sa = Integer::from(other.den.div_exact_ref(&g));
            let sb = Integer::from(self.den.div_exact_ref(&g));
            for i in 0..n {
                num.push(sum(self.num.get(i), Some(&sa), other.num.get(i), Some(&sb)));
            }
            Integer::from(&self.den * &sa)
        };
        let mut p = QPoly { num, den };
        p.canonicalise();
        p
    }

    /// `-self`.
    pub fn neg(&self) -> Self {
        QPoly {
            num: self.num.iter().map(|c| Integer::from(-c)).collect(),
            den: self.den.clone(),
        }
    }

    /// `self - other`.
    pub fn sub(&self, other: &Self) -> Self {
        self.add(&other.neg())
    }

    /// `c · self`.
    pub fn scale(&self, c: &Rational) -> Self {
        if *c.numer() == 0 {
            return QPoly::zero();
        }
        let mut p = QPoly {
            num: self
                .num
                .iter()
                .map(|x| Integer::from(x * c.numer()))
                .collect(),
            den: Integer::from(&self.den * c.denom()),
        };
        p.canonicalise();
        p
    }

    /// `self · other`.
    ///
    /// # Algorithm
    /// The numerators are multiplied as integer polynomials by Kronecker substitution
    /// ([`mul_kronecker_z`]: one GMP multiplication, Toom–Cook or FFT by size; the schoolbook
    /// product below [`KRONECKER_MIN_LEN`] coefficients), the denominators as integers.
    /// Cancellation happens before the product, on the operands (as FLINT's `fmpq_poly_mul`):
    /// with `g₁ = gcd(content(a), den b)` and `g₂ = gcd(content(b), den a)`, the product
    /// `(a/g₁)·(b/g₂) / ((den a/g₂)·(den b/g₁))` is already canonical — both operands are, and
    /// `x/gcd(x, y)` and `y/gcd(x, y)` are coprime — so no GCD runs over the longer
    /// coefficients of the product. Cost: one multiplication of integers of
    /// `(len a + len b)·(bits of the coefficients)` bits.
    pub fn mul(&self, other: &Self) -> Self {
        if self.is_zero() || other.is_zero() {
            return QPoly::zero();
        }
        let g1 = content_gcd(&self.num, &other.den);
        let g2 = content_gcd(&other.num, &self.den);
        let reduced = |p: &[Integer], g: &Integer| -> Option<Vec<Integer>> {
            (*g != 1).then(|| {
                p.iter()
                    .map(|c| Integer::from(c.div_exact_ref(g)))
                    .collect()
            })
        };
        let (ra, rb) = (reduced(&self.num, &g1), reduced(&other.num, &g2));
        let (a, b) = (
            ra.as_deref().unwrap_or(&self.num),
            rb.as_deref().unwrap_or(&other.num),
        );
        let num = if a.len().min(b.len()) >= KRONECKER_MIN_LEN {
            mul_kronecker_z(a, b)
        } else {
            schoolbook_z(a, b)
        };
        let den = Integer::from(self.den.div_exact_ref(&g2))
            * Integer::from(other.den.div_exact_ref(&g1));
        let mut p = QPoly { num, den };
        p.strip();
        p
    }

    /// `self^n` by binary powering.
    pub fn pow(&self, mut n: u64) -> Self {
        let mut result = QPoly::from_integers(vec![Integer::from(1)]);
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

    /// The derivative `d/dx`.
    pub fn derivative(&self) -> Self {
        let mut p = QPoly {
            num: self
                .num
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| Integer::from(c * k as u64))
                .collect(),
            den: self.den.clone(),
        };
        p.canonicalise();
        p
    }

    /// The value at `x` (Horner's rule on the integer numerator, one division at the end).
    pub fn eval(&self, x: &Rational) -> Rational {
        // num(p/q) = Σ c_i p^i q^(n−i) / q^n
        let (p, q) = (x.numer(), x.denom());
        let mut acc = Integer::new();
        let mut qpow = Integer::from(1);
        for c in self.num.iter().rev() {
            acc *= p;
            acc += Integer::from(c * &qpow);
            qpow *= q;
        }
        // acc = Σ c_i p^i q^(n−1−i) with n = len, and qpow = q^n
        let n = self.num.len();
        let qn = if n == 0 {
            Integer::from(1)
        } else {
            Integer::from(qpow.div_exact_ref(q))
        };
        Rational::from((acc, Integer::from(&qn * &self.den)))
    }

    /// The primitive integer polynomial with the same roots (content removed, positive leading
    /// coefficient; empty for zero).
    pub fn primitive_part(&self) -> Vec<Integer> {
        let mut content = Integer::new();
        for c in &self.num {
            content.gcd_mut(c);
            if content == 1 {
                break;
            }
        }
        if self.num.last().is_some_and(|c| *c < 0) {
            content = -content;
        }
        if content == 1 {
            return self.num.clone();
        }
        self.num
            .iter()
            .map(|c| Integer::from(c.div_exact_ref(&content)))
            .collect()
    }
}

/// `a·sa + b·sb` with missing terms zero and missing scales one.
fn sum(
    a: Option<&Integer>,
    sa: Option<&Integer>,
    b: Option<&Integer>,
    sb: Option<&Integer>,
) -> Integer {
    let term = |x: Option<&Integer>, s: Option<&Integer>| match (x, s) {
        (None, _) => Integer::new(),
        (Some(x), None) => x.clone(),
        (Some(x), Some(s)) => Integer::from(x * s),
    };
    term(a, sa) + term(b, sb)
}

fn schoolbook_z(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    let mut out = vec![Integer::new(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += Integer::from(x * y);
        }
    }
    out
}

impl fmt::Display for QPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.to_dense().fmt(f)
    }
}

impl From<&DensePoly<RationalField>> for QPoly {
    fn from(p: &DensePoly<RationalField>) -> Self {
        QPoly::from_dense(p)
    }
}

/// `gcd(content(p), d)`, stopping as soon as it is 1 (for `d = 1` at once).
fn content_gcd(p: &[Integer], d: &Integer) -> Integer {
    let mut g = d.clone();
    for c in p {
        if g == 1 {
            break;
        }
        if *c != 0 {
            g.gcd_mut(c);
        }
    }
    g
}
