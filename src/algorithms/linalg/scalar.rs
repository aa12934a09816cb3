//! The scalars of the least-squares algorithms: a real field, or a complex field over one
//! ([`LsqField`]); complex matrices are factored in their real form ([`LsqQr`]).
//!
//! A complex `m×n` matrix `A = B + iC` acts on `x = y + iz` as the real `2m×2n` matrix
//! `[[B, −C], [C, B]]` on `(y, z)`; the two have the same singular values (each complex one
//! twice), the same least-squares solutions and the same null vectors. [`LsqQr`] stores that
//! real form with the rows and the unknowns interleaved (row `2i` is the real part of row
//! `i`, row `2i + 1` its imaginary part; unknown `2j` the real part of `x_j`, `2j + 1` its
//! imaginary part), so a column may still grow between pushes, as an updated Sylvester
//! matrix needs, and the real [`Mgs`] does all the work. Over a real field it is [`Mgs`]
//! itself. The approximate GCD and the pejorative-manifold fit run over both this way.

use super::qr::{Mgs, Snap};
use crate::domain::{
    ComplexF64Field, ComplexField, ComplexMpfrField, ConvertExact, F64Field, Magnitude, MpfrField,
    NumericRing, RealField, Ring,
};
use rug::Float;

/// The element type of the real field under an [`LsqField`].
pub type RealOf<K> = <<K as LsqField>::Real as Ring>::Element;

/// A field whose matrices the real QR factorisation ([`Mgs`]) can factor: a real field (its
/// own real field), or a complex field over a real one, in real form.
///
/// Every [`RealField`] is one; so are [`ComplexF64Field`] and [`ComplexMpfrField`].
///
/// ```
/// use hensel_lab::algorithms::linalg::LsqField;
/// use hensel_lab::domain::{ComplexF64Field, F64Field};
/// use num_complex::Complex64;
/// assert!(!F64Field.is_complex());
/// assert_eq!(ComplexF64Field.abs2(&Complex64::new(3.0, 4.0)), 25.0);
/// assert_eq!(ComplexF64Field.modulus(&Complex64::new(3.0, 4.0)), 5.0);
/// ```
pub trait LsqField: ConvertExact {
    /// The field of the real and imaginary parts (the field itself when it is real).
    type Real: RealField;
    /// That real field.
    fn real_field(&self) -> Self::Real;
    /// True for a complex field.
    fn is_complex(&self) -> bool;
    /// The real and imaginary parts (`(x, 0)` over a real field, exactly as `x` is, balls
    /// included).
    fn parts(&self, x: &Self::Element) -> (RealOf<Self>, RealOf<Self>);
    /// `|x|²`, in the real field.
    fn abs2(&self, x: &Self::Element) -> RealOf<Self>;
    /// `acc += |x|²` (over a real field one fused `x·x`).
    fn add_abs2(&self, acc: &mut RealOf<Self>, x: &Self::Element);
    /// `|x|`, in the real field (a square root of [`LsqField::abs2`] for complex `x`,
    /// rounded once; exact `|x|` over a real field).
    fn modulus(&self, x: &Self::Element) -> RealOf<Self>;
    /// The complex conjugate (`x` itself over a real field).
    fn conj(&self, x: &Self::Element) -> Self::Element;
    /// The real number `r` as an element.
    fn from_real(&self, r: &RealOf<Self>) -> Self::Element;
    /// `a < b` between the real parts (for elements that are real, such as weights).
    fn real_lt(&self, a: &Self::Element, b: &Self::Element) -> bool;
    /// The real columns of the real form of the column `col` (one for a real field, two for
    /// a complex one: the images of the real and of the imaginary unit, rows interleaved).
    fn real_columns(&self, col: Vec<Self::Element>) -> Vec<Vec<RealOf<Self>>>;
    /// The real form of a right-hand side (the vector itself, or real and imaginary parts
    /// interleaved).
    fn real_vector(&self, v: Vec<Self::Element>) -> Vec<RealOf<Self>>;
    /// The vector whose real form is `v` (the inverse of [`LsqField::real_vector`]).
    fn from_real_vector(&self, v: Vec<RealOf<Self>>) -> Vec<Self::Element>;
    /// `x` rounded by `snap` (only real exact fields round; see [`Snap`]).
    fn snap(&self, snap: &Snap<Self::Real>, x: Self::Element) -> Self::Element;

    /// `‖a‖₂² = Σ |a_i|²` as a magnitude. Cost O(n).
    fn norm2(&self, a: &[Self::Element]) -> Magnitude {
        let real = self.real_field();
        let mut acc = real.zero();
        for x in a {
            self.add_abs2(&mut acc, x);
        }
        real.magnitude(&acc)
    }

    /// `‖W a‖₂² = Σ |w_i a_i|²` for real weights `w` (elements of this field). Cost O(n).
    fn weighted_norm2(&self, a: &[Self::Element], w: &[Self::Element]) -> Magnitude {
        let real = self.real_field();
        let mut acc = real.zero();
        for (x, y) in a.iter().zip(w) {
            self.add_abs2(&mut acc, &self.mul(x, y));
        }
        real.magnitude(&acc)
    }
}

impl<F: RealField> LsqField for F {
    type Real = F;
    fn real_field(&self) -> F {
        self.clone()
    }
    fn is_complex(&self) -> bool {
        false
    }
    fn parts(&self, x: &F::Element) -> (F::Element, F::Element) {
        (x.clone(), self.zero())
    }
    fn abs2(&self, x: &F::Element) -> F::Element {
        self.mul(x, x)
    }
    fn add_abs2(&self, acc: &mut F::Element, x: &F::Element) {
        self.mul_add_assign(acc, x, x);
    }
    fn modulus(&self, x: &F::Element) -> F::Element {
        self.abs(x)
    }
    fn conj(&self, x: &F::Element) -> F::Element {
        x.clone()
    }
    fn from_real(&self, r: &F::Element) -> F::Element {
        r.clone()
    }
    fn real_lt(&self, a: &F::Element, b: &F::Element) -> bool {
        self.lt(a, b)
    }
    fn real_columns(&self, col: Vec<F::Element>) -> Vec<Vec<F::Element>> {
        vec![col]
    }
    fn real_vector(&self, v: Vec<F::Element>) -> Vec<F::Element> {
        v
    }
    fn from_real_vector(&self, v: Vec<F::Element>) -> Vec<F::Element> {
        v
    }
    fn snap(&self, snap: &Snap<F>, x: F::Element) -> F::Element {
        snap.apply(x)
    }
}

/// The parts of a complex field that [`LsqField`] needs beyond [`ComplexField`]: the square
/// root of the real field.
trait ComplexParts: ComplexField {
    fn real_sqrt(&self, x: &RealElement<Self>) -> RealElement<Self>;
}

type RealElement<C> = <<C as ComplexField>::Real as Ring>::Element;

impl ComplexParts for ComplexF64Field {
    fn real_sqrt(&self, x: &f64) -> f64 {
        x.sqrt()
    }
}

impl ComplexParts for ComplexMpfrField {
    fn real_sqrt(&self, x: &Float) -> Float {
        Float::with_val(x.prec(), x.sqrt_ref())
    }
}

/// The [`LsqField`] methods of a complex field, written once over [`ComplexParts`].
macro_rules! complex_lsq_field {
    ($field:ty, $real:ty) => {
        impl LsqField for $field {
            type Real = $real;
            fn real_field(&self) -> $real {
                ComplexField::real_field(self)
            }
            fn is_complex(&self) -> bool {
                true
            }
            fn parts(&self, x: &Self::Element) -> (RealOf<Self>, RealOf<Self>) {
                (self.re(x), self.im(x))
            }
            fn abs2(&self, x: &Self::Element) -> RealOf<Self> {
                let r = ComplexField::real_field(self);
                let mut acc = r.zero();
                self.add_abs2(&mut acc, x);
                acc
            }
            fn add_abs2(&self, acc: &mut RealOf<Self>, x: &Self::Element) {
                let r = ComplexField::real_field(self);
                r.mul_add_assign(acc, &self.re(x), &self.re(x));
                r.mul_add_assign(acc, &self.im(x), &self.im(x));
            }
            fn modulus(&self, x: &Self::Element) -> RealOf<Self> {
                self.real_sqrt(&LsqField::abs2(self, x))
            }
            fn conj(&self, x: &Self::Element) -> Self::Element {
                ComplexField::conj(self, x)
            }
            fn from_real(&self, r: &RealOf<Self>) -> Self::Element {
                let real = ComplexField::real_field(self);
                self.from_parts(r, &real.zero())
            }
            fn real_lt(&self, a: &Self::Element, b: &Self::Element) -> bool {
                ComplexField::real_field(self).lt(&self.re(a), &self.re(b))
            }
            fn real_columns(&self, col: Vec<Self::Element>) -> Vec<Vec<RealOf<Self>>> {
                let real = ComplexField::real_field(self);
                let mut first = Vec::with_capacity(2 * col.len());
                let mut second = Vec::with_capacity(2 * col.len());
                for c in &col {
                    let (re, im) = (self.re(c), self.im(c));
                    second.push(real.neg(&im));
                    second.push(re.clone());
                    first.push(re);
                    first.push(im);
                }
                vec![first, second]
            }
            fn real_vector(&self, v: Vec<Self::Element>) -> Vec<RealOf<Self>> {
                let mut out = Vec::with_capacity(2 * v.len());
                for c in &v {
                    out.push(self.re(c));
                    out.push(self.im(c));
                }
                out
            }
            fn from_real_vector(&self, v: Vec<RealOf<Self>>) -> Vec<Self::Element> {
                v.chunks(2)
                    .map(|p| match p {
                        [re, im] => self.from_parts(re, im),
                        [re] => LsqField::from_real(self, re),
                        _ => unreachable!("chunks(2) yields one or two entries"),
                    })
                    .collect()
            }
            fn snap(&self, _snap: &Snap<$real>, x: Self::Element) -> Self::Element {
                x
            }
        }
    };
}

complex_lsq_field!(ComplexF64Field, F64Field);
complex_lsq_field!(ComplexMpfrField, MpfrField);

/// A QR factorisation over an [`LsqField`]: [`Mgs`] of the real form of the matrix (rows and
/// unknowns interleaved: row `2i` is the real part of row `i`, row `2i + 1` its imaginary part),
/// with columns, right-hand sides and solutions in the field itself.
///
/// ```
/// use hensel_lab::algorithms::linalg::{LsqQr, Snap};
/// use hensel_lab::domain::{ComplexF64Field, F64Field};
/// use num_complex::Complex64 as C;
/// // fit y = c·t through t = (1, i) with y = (2i, −2): c = 2i exactly
/// let mut qr = LsqQr::new(ComplexF64Field, 64);
/// qr.push(vec![C::new(1.0, 0.0), C::new(0.0, 1.0)]);
/// let (c, r2) = qr.solve(&[C::new(0.0, 2.0), C::new(-2.0, 0.0)]);
/// assert!((c[0] - C::new(0.0, 2.0)).norm() < 1e-15 && r2.to_f64() < 1e-28);
/// let (s2, _) = qr.sigma_min(&Snap::new(&F64Field, 64));
/// assert!((s2.to_f64() - 2.0).abs() < 1e-12); // ‖(1, i)‖₂² = 2
/// ```
pub struct LsqQr<K: LsqField> {
    field: K,
    qr: Mgs<K::Real>,
    columns: usize,
}

impl<K: LsqField> LsqQr<K> {
    /// An empty factorisation; `exact_bits` as in [`Mgs::new`].
    pub fn new(field: K, exact_bits: u32) -> Self {
        let qr = Mgs::new(field.real_field(), exact_bits);
        LsqQr {
            field,
            qr,
            columns: 0,
        }
    }

    /// The number of columns pushed (complex columns count once).
    pub fn len(&self) -> usize {
        self.columns
    }

    /// True before the first push.
    pub fn is_empty(&self) -> bool {
        self.columns == 0
    }

    /// Appends the column `a` (of any length, as [`Mgs::push`]). Cost O(len a · columns),
    /// four times that of a real column for a complex one.
    pub fn push(&mut self, a: Vec<K::Element>) {
        for col in self.field.real_columns(a) {
            self.qr.push(col);
        }
        self.columns += 1;
    }

    /// Least squares `min ‖A x − b‖₂`, as [`Mgs::solve`]: `(x, ‖A x − b‖₂²)`.
    pub fn solve(&self, b: &[K::Element]) -> (Vec<K::Element>, Magnitude) {
        let (x, r2) = self.qr.solve(&self.field.real_vector(b.to_vec()));
        (self.field.from_real_vector(x), r2)
    }

    /// `σ_min(A)²` and a right singular vector estimate, as [`Mgs::sigma_min`] on the real
    /// form (whose smallest singular value is that of `A`).
    pub fn sigma_min(&self, snap: &Snap<K::Real>) -> (Magnitude, Vec<K::Element>) {
        let (s2, x) = self.qr.sigma_min(snap);
        (s2, self.field.from_real_vector(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    /// A complex least-squares problem against its closed form: `min |a·c − b|` for one
    /// column `a` is `c = aᴴb/aᴴa`.
    #[test]
    fn one_complex_column_solves_by_the_normal_equation() {
        let a = vec![
            Complex64::new(1.0, 2.0),
            Complex64::new(-0.5, 0.25),
            Complex64::new(3.0, -1.0),
        ];
        let b = vec![
            Complex64::new(0.3, -0.7),
            Complex64::new(2.0, 1.0),
            Complex64::new(-1.0, 0.5),
        ];
        let aha: f64 = a.iter().map(|z| z.norm_sqr()).sum();
        let ahb: Complex64 = a.iter().zip(&b).map(|(x, y)| x.conj() * y).sum();
        let expected = ahb / aha;
        let mut qr = LsqQr::new(ComplexF64Field, 64);
        qr.push(a.clone());
        let (c, r2) = qr.solve(&b);
        assert!((c[0] - expected).norm() < 1e-15, "{c:?} vs {expected}");
        let res: f64 = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x * expected - y).norm_sqr())
            .sum();
        assert!((r2.to_f64() - res).abs() < 1e-14 * res.max(1.0));
    }

    /// A complex rank-one 2×2 matrix has a null vector; the real form finds it and
    /// `σ_min = 0` (to rounding).
    #[test]
    fn complex_null_vector() {
        let i = Complex64::new(0.0, 1.0);
        let one = Complex64::new(1.0, 0.0);
        // columns (1, i) and (i, −1) = i·(1, i): null vector (i, −1)·t
        let mut qr = LsqQr::new(ComplexF64Field, 64);
        qr.push(vec![one, i]);
        qr.push(vec![i, -one]);
        let (s2, x) = qr.sigma_min(&Snap::new(&F64Field, 64));
        assert!(s2.to_f64() < 1e-28, "{s2}");
        let r0 = x[0] + x[1] * i;
        let r1 = x[0] * i - x[1];
        assert!(r0.norm() < 1e-14 && r1.norm() < 1e-14, "{x:?}");
        assert!(x[0].norm() > 0.1);
    }

    /// Over a real field `LsqQr` is `Mgs`: the same solution, bit for bit.
    #[test]
    fn real_fields_pass_through() {
        let mut a = LsqQr::new(F64Field, 64);
        let mut b = Mgs::new(F64Field, 64);
        for col in [vec![1.0, 2.0, 3.0], vec![0.5, -1.0, 4.0]] {
            a.push(col.clone());
            b.push(col);
        }
        let rhs = [1.0, 0.0, -2.0];
        assert_eq!(a.solve(&rhs).0, b.solve(&rhs).0);
    }

    #[test]
    fn mpfr_modulus_is_rounded_once() {
        let c = ComplexMpfrField::new(100);
        let z = c.from_parts(&Float::with_val(100, 3), &Float::with_val(100, 4));
        assert_eq!(c.modulus(&z), 5);
    }
}
