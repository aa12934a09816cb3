//! The ε-GCD problem of [`approx_gcd`](super::approx_gcd): the data, the scan over the
//! degrees with the Sylvester test (updated QR of `S_k`, weighted or not) and the assembly
//! of the answer.

#![allow(clippy::needless_range_loop)]

use super::{ApproxGcd, ApproxGcdOptions, GcdAttempt, Weights};
use crate::algorithms::linalg::{LsqField, LsqQr, Snap, rounding_floor};
use crate::domain::{Magnitude, NumericRing, Ring};
use crate::error::Result;
use crate::poly::DensePoly;

pub(super) struct GcdProblem<F: LsqField> {
    pub(super) field: F,
    pub(super) f: Vec<F::Element>,
    pub(super) g: Vec<F::Element>,
    /// `f`, `g` rounded for the linear algebra (the same as `f`, `g` for floating point)
    pub(super) fs: Vec<F::Element>,
    pub(super) gs: Vec<F::Element>,
    pub(super) wf: Vec<F::Element>,
    pub(super) wg: Vec<F::Element>,
    pub(super) m: usize,
    pub(super) n: usize,
    /// ‖(W_f f, W_g g)‖₂²
    pub(super) data2: Magnitude,
    /// ‖f‖₂², ‖g‖₂² (unweighted)
    pub(super) f2: Magnitude,
    pub(super) g2: Magnitude,
    /// max 1/w over both inputs (to turn a weighted tolerance into an unweighted bound)
    pub(super) inv_w_max: Magnitude,
    pub(super) opts: ApproxGcdOptions,
    pub(super) floor: Magnitude,
    pub(super) snap: Snap<F::Real>,
}

pub(super) struct Candidate<F: NumericRing> {
    pub(super) u: Vec<F::Element>,
    pub(super) v: Vec<F::Element>,
    pub(super) w: Vec<F::Element>,
    pub(super) beta: Magnitude,
    pub(super) beta_f: Magnitude,
    pub(super) beta_g: Magnitude,
    pub(super) condition: Magnitude,
    pub(super) iterations: usize,
}

impl<F: LsqField> GcdProblem<F> {
    pub(super) fn new(
        a: &DensePoly<F>,
        b: &DensePoly<F>,
        wf: Vec<F::Element>,
        wg: Vec<F::Element>,
        opts: &ApproxGcdOptions,
    ) -> Self {
        let field = a.ring().clone();
        let snap = Snap::new(&field.real_field(), opts.exact_bits);
        let f = a.coeffs().to_vec();
        let g = b.coeffs().to_vec();
        let fs: Vec<F::Element> = f.iter().map(|c| field.snap(&snap, c.clone())).collect();
        let gs: Vec<F::Element> = g.iter().map(|c| field.snap(&snap, c.clone())).collect();
        let wf: Vec<F::Element> = wf.into_iter().map(|c| field.snap(&snap, c)).collect();
        let wg: Vec<F::Element> = wg.into_iter().map(|c| field.snap(&snap, c)).collect();
        let m = f.len().saturating_sub(1);
        let n = g.len().saturating_sub(1);
        let data2 = field.weighted_norm2(&f, &wf) + field.weighted_norm2(&g, &wg);
        let f2 = field.norm2(&f);
        let g2 = field.norm2(&g);
        let inv_w_max = wf
            .iter()
            .chain(&wg)
            .map(|w| Magnitude::ONE.div(field.magnitude(w)))
            .fold(Magnitude::ZERO, Magnitude::max);
        let floor = rounding_floor(&field, opts.exact_bits, m + n + 2);
        GcdProblem {
            field,
            f,
            g,
            fs,
            gs,
            wf,
            wg,
            m,
            n,
            data2,
            f2,
            g2,
            inv_w_max,
            opts: *opts,
            floor,
            snap,
        }
    }

    pub(super) fn solve(&self) -> Result<ApproxGcd<F>> {
        let (m, n) = (self.m, self.n);
        if self.f.is_empty() || self.g.is_empty() || m == 0 || n == 0 {
            return Ok(self.trivial_or_zero());
        }
        let tol = self.opts.tolerance.max(self.floor);
        // unweighted absolute size of an allowed perturbation
        let eps_abs2 = (tol * tol) * self.data2 * self.inv_w_max * self.inv_w_max;
        let mut sylv = LsqQr::new(self.field.clone(), self.opts.exact_bits);
        let mut columns = Vec::new();
        let mut attempts = Vec::new();
        let weighted = self.opts.weights != Weights::Normwise;
        let mut failed = 0usize;
        for k in (1..=m.min(n)).rev() {
            crate::progress::report(
                "approximate GCD: degree",
                (m.min(n) - k) as u64,
                m.min(n) as u64,
            )?;
            let cols = (n - k + 1).max(m - k + 1);
            let (sigma2, x, frob2, bound2) = if weighted {
                // row-scaled S_k (see `weighted_sylvester`): a fresh QR per degree
                let (qr, frob2) = self.weighted_sylvester(k, &mut columns);
                let (sigma2, x) = qr.sigma_min(&self.snap);
                let slack = self.floor * self.floor * frob2 * Magnitude::from_f64(64.0);
                let bound2 = Magnitude::from_f64(cols as f64) * (tol * tol) * self.data2 + slack;
                (sigma2, x, frob2, bound2)
            } else {
                self.extend_sylvester(&mut sylv, &mut columns, k);
                let (sigma2, x) = sylv.sigma_min(&self.snap);
                let frob2 = self.sylvester_frobenius2(k);
                let slack = self.floor * self.floor * frob2 * Magnitude::from_f64(64.0);
                let bound2 = Magnitude::from_f64(cols as f64) * eps_abs2 + slack;
                (sigma2, x, frob2, bound2)
            };
            let sigma = sigma2.div(frob2).sqrt();
            if sigma2 > bound2 {
                attempts.push(GcdAttempt {
                    degree: k,
                    sigma,
                    backward_error: None,
                });
                continue;
            }
            let cand = self.candidate(k, &columns, &x)?;
            attempts.push(GcdAttempt {
                degree: k,
                sigma,
                backward_error: Some(cand.beta),
            });
            if cand.beta <= tol {
                return Ok(self.finish(cand, attempts));
            }
            failed += 1;
            if failed >= self.opts.max_candidates.max(1) {
                let mut out = self.trivial(attempts);
                out.exhausted = k > 1;
                return Ok(out);
            }
        }
        Ok(self.trivial(attempts))
    }

    /// The answer for degree 0, or when one input is zero (the other one is the GCD).
    fn trivial_or_zero(&self) -> ApproxGcd<F> {
        let fl = &self.field;
        if self.f.is_empty() || self.g.is_empty() {
            let other = if self.f.is_empty() { &self.g } else { &self.f };
            let p = DensePoly::new(fl.clone(), other.clone());
            let lc = p.leading();
            let u = p.monic().unwrap_or_else(|_| p.clone());
            let lcp = DensePoly::constant(fl.clone(), lc);
            let zero = DensePoly::zero(fl.clone());
            let (v, w) = if self.f.is_empty() {
                (zero, lcp)
            } else {
                (lcp, zero)
            };
            let deg = u.degree().unwrap_or(0);
            return ApproxGcd {
                perturbed: (u.mul(&v), u.mul(&w)),
                gcd: u,
                cofactors: (v, w),
                backward_error: Magnitude::ZERO,
                backward_errors: (Magnitude::ZERO, Magnitude::ZERO),
                condition: Magnitude::ONE,
                degree: deg,
                tolerance: self.opts.tolerance,
                rounding_floor: self.floor,
                attempts: Vec::new(),
                iterations: 0,
                exhausted: false,
                precision_bits: fl.precision_bits(),
            };
        }
        self.trivial(Vec::new())
    }

    pub(super) fn trivial(&self, attempts: Vec<GcdAttempt>) -> ApproxGcd<F> {
        let fl = &self.field;
        let one = DensePoly::constant(fl.clone(), fl.one());
        let v = DensePoly::new(fl.clone(), self.f.clone());
        let w = DensePoly::new(fl.clone(), self.g.clone());
        ApproxGcd {
            gcd: one,
            perturbed: (v.clone(), w.clone()),
            cofactors: (v, w),
            backward_error: Magnitude::ZERO,
            backward_errors: (Magnitude::ZERO, Magnitude::ZERO),
            condition: Magnitude::ONE,
            degree: 0,
            tolerance: self.opts.tolerance,
            rounding_floor: self.floor,
            attempts,
            iterations: 0,
            exhausted: false,
            precision_bits: fl.precision_bits(),
        }
    }

    pub(super) fn finish(&self, c: Candidate<F>, attempts: Vec<GcdAttempt>) -> ApproxGcd<F> {
        let fl = &self.field;
        let mut u = DensePoly::new(fl.clone(), c.u);
        let mut v = DensePoly::new(fl.clone(), c.v);
        let mut w = DensePoly::new(fl.clone(), c.w);
        let lc = u.leading();
        if let Ok(inv) = fl.try_inv(&lc) {
            u = u.scale(&inv);
            v = v.scale(&lc);
            w = w.scale(&lc);
        }
        let degree = u.degree().unwrap_or(0);
        ApproxGcd {
            perturbed: (u.mul(&v), u.mul(&w)),
            gcd: u,
            cofactors: (v, w),
            backward_error: c.beta,
            backward_errors: (c.beta_f, c.beta_g),
            condition: c.condition,
            degree,
            tolerance: self.opts.tolerance,
            rounding_floor: self.floor,
            attempts,
            iterations: c.iterations,
            exhausted: false,
            precision_bits: fl.precision_bits(),
        }
    }

    pub(super) fn sylvester_frobenius2(&self, k: usize) -> Magnitude {
        Magnitude::from_f64((self.n - k + 1) as f64) * self.f2
            + Magnitude::from_f64((self.m - k + 1) as f64) * self.g2
    }

    /// The QR of `D·S_k` and `‖D·S_k‖_F²`, with the row scaling `d_r` the smallest weight of
    /// any coefficient of `f` or `g` that the Sylvester matrix places in row `r`. Then for
    /// perturbations `(δf, δg)`, `‖D·S_k(δf, δg)‖_F² ≤ max(m, n)−k+1 times
    /// ‖(W_f δf, W_g δg)‖₂²`, so a weighted ε-GCD of degree `k` forces
    /// `σ_min(D·S_k(f, g)) ≤ √(max(m, n) − k + 1)·ε·‖(W_f f, W_g g)‖₂`: a necessary test in the
    /// weighted norm, much sharper than the unweighted one when the weights vary a lot.
    /// `columns` is reset to the column order of the factorisation.
    fn weighted_sylvester(
        &self,
        k: usize,
        columns: &mut Vec<(bool, usize)>,
    ) -> (LsqQr<F>, Magnitude) {
        let fl = &self.field;
        let (m, n) = (self.m, self.n);
        let rows = m + n - k + 1;
        let mut d: Vec<Option<F::Element>> = vec![None; rows];
        let mut lower = |r: usize, w: &F::Element| {
            let keep = match &d[r] {
                Some(x) => fl.real_lt(w, x),
                None => true,
            };
            if keep {
                d[r] = Some(w.clone());
            }
        };
        for shift in 0..=(n - k) {
            for (i, w) in self.wf.iter().enumerate() {
                lower(i + shift, w);
            }
        }
        for shift in 0..=(m - k) {
            for (i, w) in self.wg.iter().enumerate() {
                lower(i + shift, w);
            }
        }
        let d: Vec<F::Element> = d
            .into_iter()
            .map(|x| x.unwrap_or_else(|| fl.one()))
            .collect();
        let mut qr = LsqQr::new(fl.clone(), self.opts.exact_bits);
        columns.clear();
        let real = fl.real_field();
        let mut frob = real.zero();
        let mut push = |p: &[F::Element], shift: usize, is_f: bool, qr: &mut LsqQr<F>| {
            let mut col = vec![fl.zero(); rows];
            for (j, c) in p.iter().enumerate() {
                let t = fl.mul(c, &d[shift + j]);
                fl.add_abs2(&mut frob, &t);
                col[shift + j] = t;
            }
            qr.push(col);
            columns.push((is_f, shift));
        };
        for i in 0..=(n - k) {
            push(&self.fs, i, true, &mut qr);
        }
        for i in 0..=(m - k) {
            push(&self.gs, i, false, &mut qr);
        }
        (qr, real.magnitude(&frob))
    }

    /// Adds the columns of `S_k` that `S_{k+1}` lacks (all of them at the first call).
    /// `columns` records which shift of which polynomial each QR column is.
    pub(super) fn extend_sylvester(
        &self,
        qr: &mut LsqQr<F>,
        columns: &mut Vec<(bool, usize)>,
        k: usize,
    ) {
        let (m, n) = (self.m, self.n);
        let want_f = n - k + 1; // columns x^i f, i ≤ n − k
        let want_g = m - k + 1; // columns x^i g, i ≤ m − k
        let have_f = columns.iter().filter(|c| c.0).count();
        let have_g = columns.len() - have_f;
        for i in have_f..want_f {
            qr.push(shifted(&self.field, &self.fs, i));
            columns.push((true, i));
        }
        for i in have_g..want_g {
            qr.push(shifted(&self.field, &self.gs, i));
            columns.push((false, i));
        }
    }
}

/// `x^i · p` as a coefficient vector of length `len(p) + i`.
fn shifted<F: NumericRing>(f: &F, p: &[F::Element], i: usize) -> Vec<F::Element> {
    let mut col = vec![f.zero(); i];
    col.extend(p.iter().cloned());
    col
}
