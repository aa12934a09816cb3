//! Complex coefficients: the approximate GCD and the multiplicity structure at a noise level
//! over the complex fields, against independent references — the real-field computation of
//! a rotated input (`x → ω·x`, `|ω| = 1`, keeps every coefficient's modulus, so the ε-GCD
//! and its backward error are covariant), the closed-form distance of a pair to the pairs
//! with a common root, and a structured least-squares fit on the roots written here (complex
//! Gauss–Newton in 256-bit MPC with its own condition number).

#![allow(clippy::needless_range_loop)]

mod common;

use common::Lcg;

use hensel_lab::algorithms::approx_gcd::{ApproxGcdOptions, Weights, approx_gcd};
use hensel_lab::algorithms::sqf::{NoiseOptions, squarefree_at_noise_complex};
use hensel_lab::domain::{ComplexF64Field, ComplexMpfrField, F64Field, Magnitude};
use hensel_lab::poly::DensePoly;
use num_complex::Complex64 as C;
use proptest::prelude::*;
use rug::{Complex, Float};

/// The coefficients of `∏ (x − z)^m`, low degree first, in f64.
fn poly_of_roots(roots: &[(C, usize)]) -> Vec<C> {
    let mut c = vec![C::new(1.0, 0.0)];
    for &(z, m) in roots {
        for _ in 0..m {
            let mut next = vec![C::new(0.0, 0.0); c.len() + 1];
            for (i, a) in c.iter().enumerate() {
                next[i + 1] += a;
                next[i] -= a * z;
            }
            c = next;
        }
    }
    c
}

/// `Σ c_k x^k` at `z`.
fn eval(c: &[C], z: C) -> C {
    c.iter().rev().fold(C::new(0.0, 0.0), |acc, a| acc * z + a)
}

// ---------------------------------------------------------------------------------------
// the approximate GCD
// ---------------------------------------------------------------------------------------

/// `f(x/ω)` for the coefficient vector `f`: coefficient `k` times `ω^{−k}` (`|ω| = 1`).
fn rotate(f: &[f64], omega: C) -> Vec<C> {
    let inv = omega.inv();
    let mut w = C::new(1.0, 0.0);
    f.iter()
        .map(|&c| {
            let out = w * c;
            w *= inv;
            out
        })
        .collect()
}

proptest! {
    #![proptest_config(common::config(0.5))]

    /// Rotating the variable of a real pair (`x → ω·x`) rotates its ε-GCD: the complex run
    /// finds the degree of the real run, the backward error of the real run and the real
    /// GCD's roots times `ω`. The two runs share no arithmetic (real QR of the real data,
    /// the real form of the complex data).
    #[test]
    fn rotated_real_pairs_give_rotated_gcds(
        common_roots in prop::collection::vec(-3.0f64..3.0, 1..3),
        others_f in prop::collection::vec(-3.0f64..3.0, 1..3),
        others_g in prop::collection::vec(-3.0f64..3.0, 1..3),
        angle in 0.1f64..6.2,
        seed in 0u64..1000,
    ) {
        // the common roots and the others at least 0.3 apart, so that the GCD degree is clear
        let all: Vec<f64> = common_roots.iter().chain(&others_f).chain(&others_g).copied().collect();
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                prop_assume!((a - b).abs() > 0.3);
            }
        }
        let real = |rs: &[f64]| -> Vec<f64> {
            let rs: Vec<(C, usize)> = rs.iter().map(|&r| (C::new(r, 0.0), 1)).collect();
            poly_of_roots(&rs).iter().map(|c| c.re).collect()
        };
        let mut rng = Lcg(seed);
        let mut f = real(&[common_roots.clone(), others_f].concat());
        let mut g = real(&[common_roots.clone(), others_g].concat());
        for c in f.iter_mut().chain(g.iter_mut()) {
            *c *= 1.0 + 1e-9 * rng.next();
        }
        let opts = ApproxGcdOptions::new(1e-6);
        let r = approx_gcd(
            &DensePoly::new(F64Field, f.clone()),
            &DensePoly::new(F64Field, g.clone()),
            &opts,
        ).unwrap();
        let omega = C::from_polar(1.0, angle);
        let c = approx_gcd(
            &DensePoly::new(ComplexF64Field, rotate(&f, omega)),
            &DensePoly::new(ComplexF64Field, rotate(&g, omega)),
            &opts,
        ).unwrap();
        prop_assert_eq!(c.degree, common_roots.len());
        prop_assert_eq!(r.degree, c.degree);
        let (br, bc) = (r.backward_error.to_f64(), c.backward_error.to_f64());
        prop_assert!(bc <= 1e-6);
        // both are local minima of the same distance, to rounding (1e-16 of the data)
        prop_assert!((br - bc).abs() <= 1e-3 * br.max(bc) + 1e-13, "real {br:e}, complex {bc:e}");
        // every real GCD root, rotated, is a root of the complex GCD
        let uc = c.gcd.coeffs().to_vec();
        let scale: f64 = uc.iter().map(|a| a.norm()).fold(0.0, f64::max);
        for &z in &common_roots {
            let v = eval(&uc, omega * z).norm();
            prop_assert!(v <= 1e-6 * scale, "|u({})| = {v:e}", omega * z);
        }
    }
}

/// The closed form of the degree-1 problem: the pairs with the common root `z` nearest to
/// `(f, g)` are at distance `(|f(z)|²/‖Z_m‖² + |g(z)|²/‖Z_n‖²)^(1/2)` with
/// `Z_k = (1, z, …, z^k)` (the least-norm change of one coefficient vector that makes `z` a
/// root), so the ε-GCD of degree 1 minimises that over `z`. The minimum is found here by
/// Newton's method on the gradient (finite differences), independently of the engine.
#[test]
fn degree_one_gcd_is_the_nearest_common_root() {
    let f = poly_of_roots(&[
        (C::new(0.5, 1.0), 1),
        (C::new(-1.0, 0.5), 1),
        (C::new(2.0, -1.0), 1),
    ]);
    let a = C::new(0.5 + 3e-7, 1.0 - 2e-7);
    let g = poly_of_roots(&[(a, 1), (C::new(-2.0, -1.5), 1)]);
    let norm2 = |c: &[C]| -> f64 { c.iter().map(|x| x.norm_sqr()).sum() };
    let data = (norm2(&f) + norm2(&g)).sqrt();
    let distance = |z: C| -> f64 {
        let zk = |k: usize| -> f64 { (0..=k).map(|j| z.norm_sqr().powi(j as i32)).sum() };
        (eval(&f, z).norm_sqr() / zk(f.len() - 1) + eval(&g, z).norm_sqr() / zk(g.len() - 1)).sqrt()
            / data
    };
    // minimise the squared distance over (re, im) from the midpoint of the two close roots
    let obj = |x: f64, y: f64| distance(C::new(x, y)).powi(2);
    let (mut x, mut y) = ((0.5 + a.re) / 2.0, (1.0 + a.im) / 2.0);
    let h = 1e-5;
    for _ in 0..30 {
        let gx = (obj(x + h, y) - obj(x - h, y)) / (2.0 * h);
        let gy = (obj(x, y + h) - obj(x, y - h)) / (2.0 * h);
        let hxx = (obj(x + h, y) - 2.0 * obj(x, y) + obj(x - h, y)) / (h * h);
        let hyy = (obj(x, y + h) - 2.0 * obj(x, y) + obj(x, y - h)) / (h * h);
        let hxy = (obj(x + h, y + h) - obj(x + h, y - h) - obj(x - h, y + h) + obj(x - h, y - h))
            / (4.0 * h * h);
        let det = hxx * hyy - hxy * hxy;
        if det <= 0.0 {
            break;
        }
        x -= (hyy * gx - hxy * gy) / det;
        y -= (hxx * gy - hxy * gx) / det;
    }
    let z_ref = C::new(x, y);
    let beta_ref = distance(z_ref);
    for bits in [53u32, 128] {
        let opts = ApproxGcdOptions::new(1e-5);
        let (degree, beta, root) = if bits == 53 {
            let r = approx_gcd(
                &DensePoly::new(ComplexF64Field, f.clone()),
                &DensePoly::new(ComplexF64Field, g.clone()),
                &opts,
            )
            .unwrap();
            let u = r.gcd.coeffs();
            (r.degree, r.backward_error.to_f64(), -u[0] / u[1])
        } else {
            let k = ComplexMpfrField::new(bits);
            let lift = |c: &[C]| -> Vec<Complex> {
                c.iter()
                    .map(|z| Complex::with_val(bits, (z.re, z.im)))
                    .collect()
            };
            let r = approx_gcd(
                &DensePoly::new(k, lift(&f)),
                &DensePoly::new(k, lift(&g)),
                &opts,
            )
            .unwrap();
            let u = r.gcd.coeffs();
            let z = -Complex::with_val(bits, &u[0] / &u[1]);
            (
                r.degree,
                r.backward_error.to_f64(),
                C::new(z.real().to_f64(), z.imag().to_f64()),
            )
        };
        assert_eq!(degree, 1, "{bits} bits");
        assert!(
            (beta - beta_ref).abs() <= 1e-3 * beta_ref,
            "{bits} bits: β = {beta:e}, closed form {beta_ref:e}"
        );
        assert!(
            (root - z_ref).norm() <= 1e-8,
            "{bits} bits: root {root}, closed form {z_ref}"
        );
    }
    // below the distance there is no common root
    let none = approx_gcd(
        &DensePoly::new(ComplexF64Field, f.clone()),
        &DensePoly::new(ComplexF64Field, g.clone()),
        &ApproxGcdOptions::new(beta_ref / 10.0),
    )
    .unwrap();
    assert_eq!(none.degree, 0);
}

/// Weights other than normwise work over the complex fields too: coefficientwise, the GCD
/// of a pair whose coefficients span eight orders of magnitude is still found, within the
/// tolerance in that norm.
#[test]
fn coefficientwise_weights_over_the_complex_field() {
    let s = 1e4;
    let f = poly_of_roots(&[(C::new(s, s), 1), (C::new(0.0, -1.0), 1)]);
    let mut g = poly_of_roots(&[(C::new(s, s), 1), (C::new(-3.0 * s, 0.5), 1)]);
    for (k, c) in g.iter_mut().enumerate() {
        *c *= C::new(1.0 + 1e-10 * (k as f64 + 1.0), 0.0);
    }
    let opts = ApproxGcdOptions::new(1e-8).with_weights(Weights::Coefficientwise);
    let r = approx_gcd(
        &DensePoly::new(ComplexF64Field, f),
        &DensePoly::new(ComplexF64Field, g),
        &opts,
    )
    .unwrap();
    assert_eq!(r.degree, 1);
    assert!(r.backward_error.to_f64() <= 1e-8);
    let u = r.gcd.coeffs();
    let z = -u[0] / u[1];
    assert!((z - C::new(s, s)).norm() <= 1e-4 * s, "{z}");
}

// ---------------------------------------------------------------------------------------
// the structure at a noise level
// ---------------------------------------------------------------------------------------

const BITS: u32 = 256;

fn mpc(z: C) -> Complex {
    Complex::with_val(BITS, (z.re, z.im))
}

/// The coefficients of `∏ (x − z_i)^{m_i}` in MPC.
fn mp_poly(roots: &[(Complex, usize)]) -> Vec<Complex> {
    let mut c = vec![Complex::with_val(BITS, 1)];
    for (z, m) in roots {
        for _ in 0..*m {
            let mut next = vec![Complex::new(BITS); c.len() + 1];
            for (i, a) in c.iter().enumerate() {
                next[i + 1] += a;
                next[i] -= Complex::with_val(BITS, a * z);
            }
            c = next;
        }
    }
    c
}

/// `|z|` in f64.
fn modulus(z: &Complex) -> f64 {
    Float::with_val(BITS, z.abs_ref()).to_f64()
}

/// `A x = b` for a small dense complex system, Gaussian elimination with partial pivoting.
fn solve(mut a: Vec<Vec<Complex>>, mut b: Vec<Complex>) -> Vec<Complex> {
    let n = b.len();
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| modulus(&a[i][k]).total_cmp(&modulus(&a[j][k])))
            .unwrap();
        a.swap(k, p);
        b.swap(k, p);
        for i in (k + 1)..n {
            let f = Complex::with_val(BITS, &a[i][k] / &a[k][k]);
            for j in k..n {
                let t = Complex::with_val(BITS, &f * &a[k][j]);
                a[i][j] -= t;
            }
            let t = Complex::with_val(BITS, &f * &b[k]);
            b[i] -= t;
        }
    }
    let mut x = vec![Complex::new(BITS); n];
    for k in (0..n).rev() {
        let mut s = b[k].clone();
        for j in (k + 1)..n {
            s -= Complex::with_val(BITS, &a[k][j] * &x[j]);
        }
        x[k] = Complex::with_val(BITS, &s / &a[k][k]);
    }
    x
}

/// The reference structured fit: Gauss–Newton on the distinct roots `z_i` (complex
/// unknowns) of `min ‖W(∏(x − z_i)^{m_i} − p̂)‖₂`, `p̂ = p/lc(p)` monic, coefficientwise
/// weights `1/|p̂_k|`, normal equations in 256-bit MPC, started from `start`. Returns the
/// roots and the relative condition number `‖(WJ)⁺‖₂·‖W p̂‖₂/‖z‖₂` (the smallest
/// eigenvalue of `(WJ)ᴴ(WJ)` by inverse iteration).
fn reference_fit(p: &[Complex], start: &[(Complex, usize)]) -> (Vec<Complex>, f64) {
    let n = p.len() - 1;
    let lc = p[n].clone();
    let ph: Vec<Complex> = p.iter().map(|c| Complex::with_val(BITS, c / &lc)).collect();
    let w: Vec<Float> = ph
        .iter()
        .map(|c| Float::with_val(BITS, 1) / Float::with_val(BITS, c.abs_ref()))
        .collect();
    let mult: Vec<usize> = start.iter().map(|(_, m)| *m).collect();
    let mut z: Vec<Complex> = start.iter().map(|(z, _)| z.clone()).collect();
    let jacobian = |z: &[Complex]| -> Vec<Vec<Complex>> {
        // column i: −m_i·∏(x − z_l)^{m_l} / (x − z_i), weighted
        (0..z.len())
            .map(|i| {
                let mut roots: Vec<(Complex, usize)> =
                    z.iter().cloned().zip(mult.iter().copied()).collect();
                roots[i].1 -= 1;
                let h = mp_poly(&roots);
                (0..n)
                    .map(|k| {
                        let v = h.get(k).cloned().unwrap_or_else(|| Complex::new(BITS));
                        -(Complex::with_val(BITS, &v * mult[i] as u32) * &w[k])
                    })
                    .collect()
            })
            .collect()
    };
    let normal = |j: &[Vec<Complex>]| -> Vec<Vec<Complex>> {
        let d = j.len();
        (0..d)
            .map(|a| {
                (0..d)
                    .map(|b| {
                        let mut s = Complex::new(BITS);
                        for k in 0..n {
                            s += Complex::with_val(BITS, j[a][k].conj_ref()) * &j[b][k];
                        }
                        s
                    })
                    .collect()
            })
            .collect()
    };
    for _ in 0..40 {
        let roots: Vec<(Complex, usize)> = z.iter().cloned().zip(mult.iter().copied()).collect();
        let q = mp_poly(&roots);
        let r: Vec<Complex> = (0..n)
            .map(|k| Complex::with_val(BITS, &q[k] - &ph[k]) * &w[k])
            .collect();
        let j = jacobian(&z);
        let rhs: Vec<Complex> = j
            .iter()
            .map(|col| {
                let mut s = Complex::new(BITS);
                for k in 0..n {
                    s += Complex::with_val(BITS, col[k].conj_ref()) * &r[k];
                }
                s
            })
            .collect();
        let delta = solve(normal(&j), rhs);
        for (zi, d) in z.iter_mut().zip(delta) {
            *zi -= d;
        }
    }
    // κ: the smallest eigenvalue λ of JᴴJ by inverse iteration, ‖J⁺‖₂ = 1/√λ
    let g = normal(&jacobian(&z));
    let mut x: Vec<Complex> = (0..z.len())
        .map(|i| Complex::with_val(BITS, (1.0 + i as f64, 0.5)))
        .collect();
    let mut lambda = 0.0;
    for _ in 0..60 {
        let y = solve(g.clone(), x.clone());
        let ny: f64 = y.iter().map(|c| modulus(c).powi(2)).sum::<f64>().sqrt();
        let nx: f64 = x.iter().map(|c| modulus(c).powi(2)).sum::<f64>().sqrt();
        lambda = nx / ny;
        x = y.into_iter().map(|c| c / ny).collect();
    }
    let wp: f64 = (0..=n)
        .map(|k| modulus(&Complex::with_val(BITS, &ph[k] * &w[k])).powi(2))
        .sum::<f64>()
        .sqrt();
    let zn: f64 = z.iter().map(|c| modulus(c).powi(2)).sum::<f64>().sqrt();
    (z, wp / lambda.sqrt() / zn)
}

/// `c·(1 + θ·ε)` with `ε` uniform in the unit disc (seeded), every coefficient.
fn with_noise(p: &[Complex], theta: f64, rng: &mut Lcg) -> Vec<Complex> {
    p.iter()
        .map(|c| {
            let (mut a, mut b);
            loop {
                a = rng.next();
                b = rng.next();
                if a * a + b * b <= 1.0 {
                    break;
                }
            }
            Complex::with_val(
                BITS,
                c * Complex::with_val(BITS, (1.0 + theta * a, theta * b)),
            )
        })
        .collect()
}

/// One family at one noise level and seed: the structure is recovered when the reference
/// fit leaves ≥ 3 digits, with every root within 2 digits of the reference's attainable
/// accuracy `κθ` (relative to `max(1, |z|)`), and the engine's condition within a factor
/// 10 of the reference's.
fn check_family(name: &str, roots: &[(C, usize)], theta: f64, seed: u64) {
    let exact: Vec<(Complex, usize)> = roots.iter().map(|&(z, m)| (mpc(z), m)).collect();
    let p = with_noise(&mp_poly(&exact), theta, &mut Lcg(seed));
    let (z_ref, kappa) = reference_fit(&p, &exact);
    let digits = -(kappa * theta).log10();
    if digits < 3.0 {
        return;
    }
    let k = ComplexMpfrField::new(128);
    let data: Vec<Complex> = p.iter().map(|c| Complex::with_val(128, c)).collect();
    let a = squarefree_at_noise_complex(
        &DensePoly::new(k, data),
        &NoiseOptions::new(Magnitude::from_f64(theta)),
    )
    .unwrap();
    let mut want: Vec<usize> = roots.iter().map(|r| r.1).collect();
    want.sort_unstable_by(|a, b| b.cmp(a));
    assert_eq!(
        a.answer.structure,
        want,
        "{name}, θ = {theta:e}, seed {seed}: {:?}",
        a.alternatives
            .iter()
            .map(|s| (s.structure.clone(), s.backward_error.to_f64()))
            .collect::<Vec<_>>()
    );
    assert!(a.answer.backward_error.to_f64() <= theta);
    let ratio = a.answer.condition.to_f64() / kappa;
    assert!(
        (0.1..=10.0).contains(&ratio),
        "{name}: condition {} against the reference {kappa:e}",
        a.answer.condition
    );
    for ((zr, m), zt) in exact.iter().zip(&z_ref) {
        let (got, _) = a
            .answer
            .roots
            .iter()
            .filter(|(_, mm)| mm == m)
            .map(|(c, mm)| {
                let g = Complex::with_val(BITS, (&c.re, &c.im));
                (modulus(&Complex::with_val(BITS, &g - zt)), *mm)
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .unwrap();
        let scale = modulus(zr).max(1.0);
        let allowed = 100.0 * kappa * theta * scale;
        assert!(
            got <= allowed,
            "{name}, θ = {theta:e}, seed {seed}: root near {zr} off the reference by {got:e} > {allowed:e}"
        );
    }
}

fn families() -> Vec<(&'static str, Vec<(C, usize)>)> {
    vec![
        (
            "(x − i)⁵(x − 2 − i/2)³(x + 1)²",
            vec![
                (C::new(0.0, 1.0), 5),
                (C::new(2.0, 0.5), 3),
                (C::new(-1.0, 0.0), 2),
            ],
        ),
        (
            "(x − i)⁴(x + i)⁴(x − 1 − i)",
            vec![
                (C::new(0.0, 1.0), 4),
                (C::new(0.0, -1.0), 4),
                (C::new(1.0, 1.0), 1),
            ],
        ),
        (
            "(x − e^{iπ/3})⁶(x − 3e^{2iπ/3})³(x − 1/11 − 3i/11)²",
            vec![
                (C::from_polar(1.0, std::f64::consts::FRAC_PI_3), 6),
                (C::from_polar(3.0, 2.0 * std::f64::consts::FRAC_PI_3), 3),
                (C::new(1.0 / 11.0, 3.0 / 11.0), 2),
            ],
        ),
        (
            "(x − i)⁸(x − 1 − i)⁶(x + 1 − i/2)⁴(x − 2 + i)²",
            vec![
                (C::new(0.0, 1.0), 8),
                (C::new(1.0, 1.0), 6),
                (C::new(-1.0, 0.5), 4),
                (C::new(2.0, -1.0), 2),
            ],
        ),
        (
            "(x − i)⁵(x − 1/20 − i)³(x + 1)², close roots",
            vec![
                (C::new(0.0, 1.0), 5),
                (C::new(0.05, 1.0), 3),
                (C::new(-1.0, 0.0), 2),
            ],
        ),
    ]
}

#[test]
fn complex_multiple_roots_at_1e_12_and_1e_8() {
    let seeds = if common::cases() > 64 { 1..=5 } else { 1..=2 };
    for (name, roots) in families() {
        for theta in [1e-12, 1e-8] {
            for seed in seeds.clone() {
                check_family(name, &roots, theta, seed);
            }
        }
    }
}

/// The reference itself: on exact data the fit converges to the construction's roots from
/// a nearby start, and its condition number matches the closed form for two simple roots.
#[test]
fn reference_fit_is_exact_on_exact_data() {
    let exact = vec![(mpc(C::new(0.0, 1.0)), 3), (mpc(C::new(2.0, -1.0)), 2)];
    let p = mp_poly(&exact);
    let start: Vec<(Complex, usize)> = exact
        .iter()
        .map(|(z, m)| {
            (
                Complex::with_val(BITS, z + Complex::with_val(BITS, (1e-3, 2e-3))),
                *m,
            )
        })
        .collect();
    let (z, kappa) = reference_fit(&p, &start);
    for ((zt, _), zf) in exact.iter().zip(&z) {
        let d = modulus(&Complex::with_val(BITS, zt - zf));
        assert!(d < 1e-60, "{d:e}");
    }
    assert!(kappa.is_finite() && kappa > 0.0);
    // p̂ = x² − 4x + 3 = (x − 1)(x − 3): the Jacobian of (z1, z2) ↦ (z1 z2, −(z1 + z2)) at
    // (1, 3) with the weights (1/3, 1/4) has the rows (z2/3, z1/3) = (1, 1/3) and
    // (−1/4, −1/4); ‖W p̂‖ = ‖(1, 1, 1)‖ = √3, ‖z‖ = √10.
    let simple = vec![(mpc(C::new(1.0, 0.0)), 1), (mpc(C::new(3.0, 0.0)), 1)];
    let (_, kappa) = reference_fit(&mp_poly(&simple), &simple);
    // JᵀJ = [[1 + 1/16, 1/3 + 1/16], [1/3 + 1/16, 1/9 + 1/16]]
    let (a, b, d): (f64, f64, f64) = (
        1.0 + 1.0 / 16.0,
        1.0 / 3.0 + 1.0 / 16.0,
        1.0 / 9.0 + 1.0 / 16.0,
    );
    let lmin = (a + d) / 2.0 - (((a - d) / 2.0).powi(2) + b * b).sqrt();
    let wp = (1.0f64 + 1.0 + 1.0).sqrt(); // |W p̂| = (1, 1, 1)
    let expected = wp / lmin.sqrt() / 10f64.sqrt();
    assert!(
        (kappa - expected).abs() <= 1e-9 * expected,
        "{kappa} vs {expected}"
    );
}
