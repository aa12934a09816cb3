//! The MPFR stage: only the roots whose discs failed are iterated, at a precision chosen from
//! their discs and condition numbers; the others stay where the floating-point stage (or an
//! earlier MPFR stage) left them. Horner and the iteration run on real MPFR parts with
//! temporaries allocated once per stage (no allocation in the inner loops).

use super::*;
use rug::ops::NegAssign;

/// The coefficients of the exact polynomial rounded once (correctly, per part) to `prec` bits.
pub(super) struct MpPoly {
    pub(super) re: Vec<Float>,
    pub(super) im: Vec<Float>,
    pub(super) real: bool,
    pub(super) prec: u32,
}

/// Temporaries of the MPFR evaluations (all at the working precision).
pub(super) struct Work {
    pub(super) br: Float,
    pub(super) bi: Float,
    dr: Float,
    di: Float,
    t1: Float,
    t2: Float,
    t3: Float,
    t4: Float,
}

impl Work {
    pub(super) fn new(prec: u32) -> Work {
        let f = || Float::new(prec);
        Work {
            br: f(),
            bi: f(),
            dr: f(),
            di: f(),
            t1: f(),
            t2: f(),
            t3: f(),
            t4: f(),
        }
    }
}

impl MpPoly {
    pub(super) fn new(p: &ExactPoly, prec: u32) -> MpPoly {
        MpPoly {
            re: p.re.iter().map(|a| Float::with_val(prec, a)).collect(),
            im: p.im.iter().map(|b| Float::with_val(prec, b)).collect(),
            real: p.real,
            prec,
        }
    }

    pub(super) fn degree(&self) -> usize {
        self.re.len() - 1
    }

    /// True when some rounded coefficient is not finite (beyond MPFR's exponent range).
    pub(super) fn overflowed(&self) -> bool {
        self.re.iter().chain(&self.im).any(|c| !c.is_finite())
    }

    /// `p(z)` into `w.br + i·w.bi` by Horner, each step `b ← b·z + a_k` with the real and
    /// imaginary parts of `b·z` rounded once each (`mpfr_fmma`/`mpfr_fmms`), then the
    /// addition rounded once: a complex operation correctly rounded per part. With
    /// `derivative`, `p'(z)` into `w.dr + i·w.di` as well. A real polynomial at a real point
    /// runs in real arithmetic (fused multiply–add).
    pub(super) fn eval(&self, zr: &Float, zi: &Float, w: &mut Work, derivative: bool) {
        let n = self.degree();
        let real_point = zi.is_zero();
        w.br.assign(&self.re[n]);
        w.bi.assign(&self.im[n]);
        w.dr.assign(0);
        w.di.assign(0);
        if self.real && real_point {
            w.bi.assign(0);
            for k in (0..n).rev() {
                if derivative {
                    w.dr.mul_add_mut(zr, &w.br);
                }
                w.br.mul_add_mut(zr, &self.re[k]);
            }
            return;
        }
        for k in (0..n).rev() {
            if derivative {
                w.t1.assign(w.dr.mul_sub_mul_ref(zr, &w.di, zi));
                w.t2.assign(w.dr.mul_add_mul_ref(zi, &w.di, zr));
                w.dr.assign(&w.t1 + &w.br);
                w.di.assign(&w.t2 + &w.bi);
            }
            w.t3.assign(w.br.mul_sub_mul_ref(zr, &w.bi, zi));
            w.t4.assign(w.br.mul_add_mul_ref(zi, &w.bi, zr));
            w.br.assign(&w.t3 + &self.re[k]);
            w.bi.assign(&w.t4 + &self.im[k]);
        }
    }
}

/// `|re + i·im|` as an (f64 mantissa, exponent) pair (approximate).
fn abs_parts_of(re: &Float, im: &Float) -> (f64, i64) {
    let part = |x: &Float| -> (f64, i64) {
        if x.is_zero() || !x.is_finite() {
            (0.0, i64::MIN / 2)
        } else {
            let (m, e) = x.to_f64_exp();
            (m.abs(), i64::from(e))
        }
    };
    let (a, ea) = part(re);
    let (b, eb) = part(im);
    let e = ea.max(eb);
    if a == 0.0 && b == 0.0 {
        return (0.0, 0);
    }
    let s = |m: f64, em: i64| {
        if m == 0.0 || e - em > 1000 {
            0.0
        } else {
            m * 2f64.powi((em - e) as i32)
        }
    };
    (s(a, ea).hypot(s(b, eb)), e)
}

/// What one root of the MPFR stage needs: its approximation at the working precision, its
/// extended-float copy (for the Aberth sum), and whether it is iterated on the real line.
pub(super) struct Moving<'a> {
    pub(super) z: &'a mut [Complex],
    pub(super) x: &'a mut [XComplex],
    pub(super) active: &'a [usize],
    pub(super) real_line: &'a [bool],
}

/// Below this much work per sweep — (active roots) × (degree) × (limbs of the precision),
/// about the limb operations of their Horner evaluations — or with a single active root,
/// [`refine_active`] sweeps in place (Gauss–Seidel: each correction sees the roots already
/// moved in the sweep); from it on, it computes every correction of a sweep from the same
/// iterate (Jacobi) on rayon's threads and applies them afterwards. The choice depends only on
/// the problem, so the result does not depend on the number of threads. Measured (release,
/// 2 cores) in docs/benchmarks.md, "Parallel speedup".
pub(super) const PARALLEL_REFINE_MIN_WORK: usize = 16384;

/// The MPFR temporaries of one root's correction.
struct Scratch {
    w: Work,
    nr: Float,
    ni: Float,
    sr: Float,
    si: Float,
    t1: Float,
    t2: Float,
    t3: Float,
    wr: Float,
    wi: Float,
}

impl Scratch {
    fn new(prec: u32) -> Scratch {
        let f = || Float::new(prec);
        Scratch {
            w: Work::new(prec),
            nr: f(),
            ni: f(),
            sr: f(),
            si: f(),
            t1: f(),
            t2: f(),
            t3: f(),
            wr: f(),
            wi: f(),
        }
    }
}

/// The polynomial of an MPFR stage and its stopping levels (see [`refine_active`]).
struct Levels<'a> {
    poly: &'a MpPoly,
    xpoly: &'a XPoly,
    residual: f64,
    u_log: i64,
    near: f64,
}

/// The Aberth (or, on the real line, Newton) correction of root `i` from the iterate `z`
/// (`x` its extended-float copies) into `s.nr + i·s.ni`; `None` when the root stops here (its
/// residual is at the rounding level, or `p'` vanishes or overflows). The flag says whether
/// the root is iterated on the real line.
fn correction(
    z: &[Complex],
    x: &[XComplex],
    i: usize,
    proved_real: bool,
    lv: &Levels<'_>,
    s: &mut Scratch,
) -> Option<bool> {
    let (poly, xpoly) = (lv.poly, lv.xpoly);
    let n = poly.degree();
    let (zr, zi) = (z[i].real(), z[i].imag());
    poly.eval(zr, zi, &mut s.w, true);
    let w = &s.w;
    // residual at the rounding level?
    let sum = xpoly.abs_sum(x[i]).abs_parts();
    let pv = abs_parts_of(&w.br, &w.bi);
    if pv.0 == 0.0 || le_scaled(pv, lv.residual, (sum.0, sum.1 + lv.u_log)) {
        return None;
    }
    // N = p/p' = p·conj(p')/|p'|²
    s.t1.assign(w.dr.mul_add_mul_ref(&w.dr, &w.di, &w.di));
    if s.t1.is_zero() || !s.t1.is_finite() {
        return None;
    }
    s.nr.assign(w.br.mul_add_mul_ref(&w.dr, &w.bi, &w.di));
    s.ni.assign(w.bi.mul_sub_mul_ref(&w.dr, &w.br, &w.di));
    s.nr /= &s.t1;
    s.ni /= &s.t1;
    let real_line = proved_real && poly.real && zi.is_zero();
    if real_line {
        s.ni.assign(0);
        return Some(true);
    }
    // S = Σ 1/(z_i − z_j): far terms in extended floats, near ones in MPFR
    let xi = x[i];
    let mut sx = XComplex::ZERO;
    s.sr.assign(0);
    s.si.assign(0);
    let scale = xi.abs_parts();
    for j in 0..n {
        if j == i {
            continue;
        }
        let d = xi.sub(x[j]);
        if !d.is_zero() && !le_scaled(d.abs_parts(), lv.near, scale) {
            if let Some(inv) = d.inv() {
                sx = sx.add(inv);
            }
            continue;
        }
        let (ar, ai) = (z[i].real(), z[i].imag());
        let (br, bi) = (z[j].real(), z[j].imag());
        s.t1.assign(ar - br);
        s.t2.assign(ai - bi);
        s.t3.assign(s.t1.mul_add_mul_ref(&s.t1, &s.t2, &s.t2));
        if s.t3.is_zero() {
            continue;
        }
        s.t1 /= &s.t3;
        s.t2 /= &s.t3;
        s.sr += &s.t1;
        s.si -= &s.t2;
    }
    // add the extended-float part
    let c = sx.to_complex(poly.prec);
    s.sr += c.real();
    s.si += c.imag();
    // den = 1 − N·S; w = N/den
    s.t1.assign(s.nr.mul_sub_mul_ref(&s.sr, &s.ni, &s.si));
    s.t2.assign(s.nr.mul_add_mul_ref(&s.si, &s.ni, &s.sr));
    s.t1 -= 1;
    s.t1.neg_assign();
    s.t2.neg_assign();
    s.t3.assign(s.t1.mul_add_mul_ref(&s.t1, &s.t2, &s.t2));
    if !s.t3.is_zero() && s.t3.is_finite() {
        // w = N·conj(den)/|den|²
        s.wr.assign(s.nr.mul_add_mul_ref(&s.t1, &s.ni, &s.t2));
        s.wi.assign(s.ni.mul_sub_mul_ref(&s.t1, &s.nr, &s.t2));
        s.wr /= &s.t3;
        s.wi /= &s.t3;
        std::mem::swap(&mut s.nr, &mut s.wr);
        std::mem::swap(&mut s.ni, &mut s.wi);
    }
    Some(false)
}

/// Moves root `z` (extended-float copy `x`) by `−(nr + i·ni)`; true when it stops here (the
/// step overflowed and was not taken, or it is below `4u|z|`).
fn apply_step(
    z: &mut Complex,
    x: &mut XComplex,
    nr: &Float,
    ni: &Float,
    real_line: bool,
    u_log: i64,
    prev: &mut Complex,
) -> bool {
    prev.assign(&*z);
    {
        let (re, im) = z.as_mut_real_imag();
        *re -= nr;
        if !real_line {
            *im -= ni;
        }
    }
    if !z.real().is_finite() || !z.imag().is_finite() {
        // a step that overflows is never taken
        z.assign(&*prev);
        return true;
    }
    *x = XComplex::from_parts(z.real(), z.imag());
    let step = abs_parts_of(nr, ni);
    let size = x.abs_parts();
    le_scaled(step, 4.0, (size.0, size.1 + u_log))
}

/// Iterates the `active` roots at the precision of `poly` (`z` must be at that precision
/// for them): Aberth–Ehrlich with the others fixed, or Newton on the real line for a root of
/// a real polynomial that is proved real and isolated. Returns the sweeps performed.
///
/// # Algorithm
/// `N = p(z_i)/p'(z_i)` in MPFR; the Aberth sum `Σ_{j≠i} 1/(z_i − z_j)` only enters the
/// correction as `N·Σ`, so it is summed in extended floats from the copies `x_j`, except for
/// the near neighbours (`|x_i − x_j| < 2^-40 |x_i|`), whose terms are computed in MPFR; the
/// fixed points are still exactly the roots of `p`. A root stops when its residual is at the
/// rounding level `4(n+1)u·Σ|a_k||z|^k` or its correction is below `4u|z_i|`. Sweeps are in
/// place below [`PARALLEL_REFINE_MIN_WORK`] and parallel (Jacobi) from it on.
pub(super) fn refine_active(
    poly: &MpPoly,
    xpoly: &XPoly,
    m: Moving<'_>,
    max_iterations: usize,
) -> Result<usize> {
    use rayon::prelude::*;
    let prec = poly.prec;
    let n = poly.degree();
    let lv = Levels {
        poly,
        xpoly,
        residual: 4.0 * (n as f64 + 1.0),
        u_log: -(i64::from(prec)),
        near: 2f64.powi(-40),
    };
    let limbs = (prec as usize).div_ceil(64);
    let parallel = m.active.len() >= 2
        && m.active.len().saturating_mul(n).saturating_mul(limbs) >= PARALLEL_REFINE_MIN_WORK;
    let mut frozen = vec![false; m.active.len()];
    let mut scratch = Scratch::new(prec);
    let mut prev = Complex::new(prec);
    let mut sweeps = 0;
    while sweeps < max_iterations && frozen.iter().any(|f| !f) {
        crate::progress::report("Aberth sweep (MPFR)", sweeps as u64, max_iterations as u64)?;
        sweeps += 1;
        if parallel {
            let (z, x): (&[Complex], &[XComplex]) = (m.z, m.x);
            let steps: Vec<Option<(Float, Float, bool)>> = (0..m.active.len())
                .into_par_iter()
                .map_init(
                    || Scratch::new(prec),
                    |s, slot| {
                        if frozen[slot] {
                            return None;
                        }
                        let i = m.active[slot];
                        correction(z, x, i, m.real_line[i], &lv, s)
                            .map(|real_line| (s.nr.clone(), s.ni.clone(), real_line))
                    },
                )
                .collect();
            for (slot, step) in steps.into_iter().enumerate() {
                if frozen[slot] {
                    continue;
                }
                let i = m.active[slot];
                frozen[slot] = match step {
                    None => true,
                    Some((nr, ni, real_line)) => apply_step(
                        &mut m.z[i],
                        &mut m.x[i],
                        &nr,
                        &ni,
                        real_line,
                        lv.u_log,
                        &mut prev,
                    ),
                };
            }
            continue;
        }
        for (slot, &i) in m.active.iter().enumerate() {
            if frozen[slot] {
                continue;
            }
            frozen[slot] = match correction(m.z, m.x, i, m.real_line[i], &lv, &mut scratch) {
                None => true,
                Some(real_line) => apply_step(
                    &mut m.z[i],
                    &mut m.x[i],
                    &scratch.nr,
                    &scratch.ni,
                    real_line,
                    lv.u_log,
                    &mut prev,
                ),
            };
        }
    }
    Ok(sweeps)
}

/// `a ≤ k·b` for (mantissa, exponent) magnitudes (approximate; for stopping tests).
fn le_scaled(a: (f64, i64), k: f64, b: (f64, i64)) -> bool {
    if a.0 == 0.0 {
        return true;
    }
    if b.0 == 0.0 {
        return false;
    }
    let d = a.1 - b.1;
    if d > 60 {
        return false;
    }
    if d < -900 {
        return true;
    }
    a.0 * 2f64.powi(d as i32) <= k * b.0
}
