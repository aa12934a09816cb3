//! Refinement of a candidate of degree `k` of [`approx_gcd`](super::approx_gcd): cofactors
//! from the Sylvester null vector (reweighted for non-normwise norms), the GCD by linear
//! least squares, then damped Gauss–Newton on `(u, v, w) ↦ (u·v − f, u·w − g, rᵀu − 1)`.

#![allow(clippy::needless_range_loop, clippy::type_complexity)]

use super::Weights;
use super::problem::{Candidate, GcdProblem};
use crate::algorithms::linalg::{LsqField, LsqQr, conv, dot};
use crate::domain::{Field, Magnitude, NumericRing, Ring};
use crate::error::Result;

impl<F: LsqField> GcdProblem<F> {
    /// The candidate of degree `k` from the null vector `x` of `S_k`, refined.
    pub(super) fn candidate(
        &self,
        k: usize,
        columns: &[(bool, usize)],
        x: &[F::Element],
    ) -> Result<Candidate<F>> {
        let fl = &self.field;
        let (m, n) = (self.m, self.n);
        // S_k (w, v') = f·w + g·v' = 0 with v' = −v
        let mut w = vec![fl.zero(); n - k + 1];
        let mut v = vec![fl.zero(); m - k + 1];
        for (c, xi) in columns.iter().zip(x) {
            if c.0 {
                w[c.1] = xi.clone();
            } else {
                v[c.1] = fl.neg(xi);
            }
        }
        // (x is normalised as a whole: v and w keep their common scale)
        if self.opts.weights != Weights::Normwise {
            for _ in 0..2 {
                if let Some((nv, nw)) = self.reweighted_null_vector(k, &v, &w) {
                    v = nv;
                    w = nw;
                }
            }
        }
        let u = self.least_squares_u(k, &v, &w);
        Ok(self.gauss_newton(u, v, w))
    }

    /// The null vector of the row-weighted `S_k`: row `i` (the coefficient of `x^i` in
    /// `f·w − g·v`) divided by the size a weighted perturbation of the data gives it,
    /// `Σ_j |w_{i−j}|/W_f,j + Σ_j |v_{i−j}|/W_g,j` (from the current cofactors). For
    /// coefficients of very different magnitudes this picks the null vector in the norm of
    /// the weights rather than the unweighted one.
    fn reweighted_null_vector(
        &self,
        k: usize,
        v: &[F::Element],
        w: &[F::Element],
    ) -> Option<(Vec<F::Element>, Vec<F::Element>)> {
        let fl = &self.field;
        let (m, n) = (self.m, self.n);
        let rows = m + n - k + 1;
        let inv = |x: &F::Element| fl.try_inv(x).unwrap_or_else(|_| fl.one());
        let sf: Vec<F::Element> = self.wf.iter().map(inv).collect();
        let sg: Vec<F::Element> = self.wg.iter().map(inv).collect();
        let mut scale = vec![fl.zero(); rows];
        for (i, a) in w.iter().enumerate() {
            let a = fl.from_real(&fl.modulus(a));
            for (j, b) in sf.iter().enumerate() {
                fl.mul_add_assign(&mut scale[i + j], &a, b);
            }
        }
        for (i, a) in v.iter().enumerate() {
            let a = fl.from_real(&fl.modulus(a));
            for (j, b) in sg.iter().enumerate() {
                fl.mul_add_assign(&mut scale[i + j], &a, b);
            }
        }
        let rw: Vec<F::Element> = scale
            .iter()
            .map(|c| fl.snap(&self.snap, fl.try_inv(c).unwrap_or_else(|_| fl.one())))
            .collect();
        let mut qr = LsqQr::new(fl.clone(), self.opts.exact_bits);
        let weighted = |p: &[F::Element], i: usize| -> Vec<F::Element> {
            let mut col = vec![fl.zero(); rows];
            for (j, c) in p.iter().enumerate() {
                col[i + j] = fl.mul(c, &rw[i + j]);
            }
            col
        };
        for i in 0..=(n - k) {
            qr.push(weighted(&self.fs, i));
        }
        for i in 0..=(m - k) {
            qr.push(weighted(&self.gs, i));
        }
        let (_, x) = qr.sigma_min(&self.snap);
        if x.len() != (n - k + 1) + (m - k + 1) {
            return None;
        }
        let nw: Vec<F::Element> = x[..=(n - k)].to_vec();
        let nv: Vec<F::Element> = x[(n - k + 1)..].iter().map(|c| fl.neg(c)).collect();
        Some((nv, nw))
    }

    /// `u` minimising `‖W_f(u·v − f)‖² + ‖W_g(u·w − g)‖²`.
    fn least_squares_u(&self, k: usize, v: &[F::Element], w: &[F::Element]) -> Vec<F::Element> {
        let fl = &self.field;
        let (m, n) = (self.m, self.n);
        let mut qr = LsqQr::new(fl.clone(), self.opts.exact_bits);
        for i in 0..=k {
            let mut col = vec![fl.zero(); m + n + 2];
            for (j, vj) in v.iter().enumerate() {
                col[i + j] = fl.mul(vj, &self.wf[i + j]);
            }
            for (j, wj) in w.iter().enumerate() {
                col[m + 1 + i + j] = fl.mul(wj, &self.wg[i + j]);
            }
            qr.push(col);
        }
        let rhs = self.weighted_data();
        let (u, _) = qr.solve(&rhs);
        u
    }

    fn weighted_data(&self) -> Vec<F::Element> {
        let fl = &self.field;
        let mut rhs = Vec::with_capacity(self.m + self.n + 2);
        for (c, w) in self.fs.iter().zip(&self.wf) {
            rhs.push(fl.snap(&self.snap, fl.mul(c, w)));
        }
        for (c, w) in self.gs.iter().zip(&self.wg) {
            rhs.push(fl.snap(&self.snap, fl.mul(c, w)));
        }
        rhs
    }

    /// Weighted residuals `W_f(u·v − f)`, `W_g(u·w − g)` and their squared norms.
    fn residual(
        &self,
        u: &[F::Element],
        v: &[F::Element],
        w: &[F::Element],
    ) -> (Vec<F::Element>, Magnitude, Magnitude) {
        let fl = &self.field;
        let uv = conv(fl, u, v);
        let uw = conv(fl, u, w);
        let mut r = Vec::with_capacity(self.m + self.n + 2);
        let real = fl.real_field();
        let mut rf = real.zero();
        let mut rg = real.zero();
        for j in 0..=self.m {
            let d = fl.mul(&fl.sub(&uv[j], &self.f[j]), &self.wf[j]);
            fl.add_abs2(&mut rf, &d);
            r.push(d);
        }
        for j in 0..=self.n {
            let d = fl.mul(&fl.sub(&uw[j], &self.g[j]), &self.wg[j]);
            fl.add_abs2(&mut rg, &d);
            r.push(d);
        }
        (r, real.magnitude(&rf), real.magnitude(&rg))
    }

    fn gauss_newton(
        &self,
        mut u: Vec<F::Element>,
        mut v: Vec<F::Element>,
        mut w: Vec<F::Element>,
    ) -> Candidate<F> {
        let fl = &self.field;
        let (m, n) = (self.m, self.n);
        let k = u.len() - 1;
        // scaling equation rᵀu = 1 with r = conj(u0)/‖u0‖²
        let real = fl.real_field();
        let mut uu = real.zero();
        for c in &u {
            fl.add_abs2(&mut uu, c);
        }
        let r: Vec<F::Element> = match real.try_inv(&uu) {
            Ok(inv) => {
                let inv = fl.from_real(&inv);
                u.iter().map(|c| fl.mul(&fl.conj(c), &inv)).collect()
            }
            Err(_) => {
                let mut e = vec![fl.zero(); k + 1];
                e[k] = fl.one();
                e
            }
        };
        let (mut res, mut rf2, mut rg2) = self.residual(&u, &v, &w);
        let mut iterations = 0;
        let mut last_qr: Option<LsqQr<F>> = None;
        let mut stalls = 0;
        while iterations < self.opts.max_iterations {
            let cur = rf2 + rg2;
            if cur.is_zero() {
                break;
            }
            // Jacobian, weighted rows: [scaling; f rows; g rows]
            let rows = 1 + m + 1 + n + 1;
            let mut qr = LsqQr::new(fl.clone(), self.opts.exact_bits);
            for i in 0..=k {
                let mut col = vec![fl.zero(); rows];
                col[0] = r[i].clone();
                for (j, vj) in v.iter().enumerate() {
                    col[1 + i + j] = fl.mul(vj, &self.wf[i + j]);
                }
                for (j, wj) in w.iter().enumerate() {
                    col[2 + m + i + j] = fl.mul(wj, &self.wg[i + j]);
                }
                qr.push(col);
            }
            for i in 0..=(m - k) {
                let mut col = vec![fl.zero(); rows];
                for (j, uj) in u.iter().enumerate() {
                    col[1 + i + j] = fl.mul(uj, &self.wf[i + j]);
                }
                qr.push(col);
            }
            for i in 0..=(n - k) {
                let mut col = vec![fl.zero(); rows];
                for (j, uj) in u.iter().enumerate() {
                    col[2 + m + i + j] = fl.mul(uj, &self.wg[i + j]);
                }
                qr.push(col);
            }
            let mut rhs = Vec::with_capacity(rows);
            rhs.push(fl.sub(&dot(fl, &r, &u), &fl.one()));
            rhs.extend(res.iter().map(|c| fl.snap(&self.snap, c.clone())));
            let (delta, _) = qr.solve(&rhs);
            last_qr = Some(qr);
            // damped step: halve until the residual decreases
            let mut step = fl.one();
            let half = fl.from_rational(&rug::Rational::from((1, 2)));
            let mut accepted = false;
            for _ in 0..4 {
                let upd = |x: &[F::Element], off: usize| -> Vec<F::Element> {
                    x.iter()
                        .enumerate()
                        .map(|(i, c)| {
                            fl.snap(&self.snap, fl.sub(c, &fl.mul(&step, &delta[off + i])))
                        })
                        .collect()
                };
                let nu = upd(&u, 0);
                let nv = upd(&v, k + 1);
                let nw = upd(&w, k + 1 + m - k + 1);
                let (nres, nrf, nrg) = self.residual(&nu, &nv, &nw);
                if nrf + nrg < cur {
                    u = nu;
                    v = nv;
                    w = nw;
                    res = nres;
                    rf2 = nrf;
                    rg2 = nrg;
                    accepted = true;
                    break;
                }
                step = fl.mul(&step, &half);
            }
            iterations += 1;
            if !accepted {
                break;
            }
            let new = rf2 + rg2;
            // stop when the residual no longer decreases markedly
            if new > cur * Magnitude::from_f64(0.25) {
                stalls += 1;
                if stalls >= 2 {
                    break;
                }
            } else {
                stalls = 0;
            }
        }
        let beta = (rf2 + rg2).div(self.data2).sqrt();
        let wf2 = fl.weighted_norm2(&self.f, &self.wf);
        let wg2 = fl.weighted_norm2(&self.g, &self.wg);
        let beta_f = rf2.div(wf2).sqrt();
        let beta_g = rg2.div(wg2).sqrt();
        let condition = match &last_qr {
            Some(qr) => {
                let (s2, _) = qr.sigma_min(&self.snap);
                let z2 = fl.norm2(&u) + fl.norm2(&v) + fl.norm2(&w);
                (self.data2.div(s2.mul_up(z2))).sqrt()
            }
            None => Magnitude::ONE,
        };
        Candidate {
            u,
            v,
            w,
            beta,
            beta_f,
            beta_g,
            condition,
            iterations,
        }
    }
}
