//! The expansion into minors (`matrix::minors`) and the charpoly dispatchers: against
//! Berkowitz's algorithm (an independent method) on random sparse matrices over Q[a, b], Q and
//! Z/p, and against closed forms (companion matrices, cycles, triangular matrices, integer
//! coefficients beyond `i128`).

use hensel_lab::domain::{RationalField, Ring, Zp};
use hensel_lab::matrix::charpoly::{charpoly, charpoly_berkowitz, charpoly_modular, charpoly_q};
use hensel_lab::matrix::minors::{
    ExpansionPlan, MINORS_MAX_DIMENSION, charpoly_minors, charpoly_minors_q,
};
use hensel_lab::matrix::{Matrix, parse_matrix};
use hensel_lab::poly::{DensePoly, MultiPoly, MultiPolyRing, Vars};
use proptest::prelude::*;
use rug::{Integer, Rational};

/// A sparse `n × n` matrix over Q[x, a, b] (x the characteristic variable, absent from the
/// entries): each entry is zero with probability about 2/3, else `p/q + r·a + s·b`.
fn sparse_param_matrix() -> impl Strategy<Value = Matrix<MultiPolyRing<RationalField>>> {
    (1usize..=7).prop_flat_map(|n| {
        prop::collection::vec((0u8..3, -9i64..=9, 1i64..=5, -3i64..=3, -3i64..=3), n * n).prop_map(
            move |cells| {
                let vars = Vars::new(["x", "a", "b"]).unwrap();
                let ring = MultiPolyRing::new(RationalField, vars.clone());
                let data = cells
                    .into_iter()
                    .map(|(keep, p, q, r, s)| {
                        if keep != 0 {
                            return ring.zero();
                        }
                        MultiPoly::from_terms(
                            RationalField,
                            vars.clone(),
                            vec![
                                (vec![0, 0, 0], Rational::from((p, q))),
                                (vec![0, 1, 0], Rational::from(r)),
                                (vec![0, 0, 1], Rational::from(s)),
                            ],
                        )
                    })
                    .collect();
                Matrix::new(ring, n, n, data).unwrap()
            },
        )
    })
}

/// A sparse `n × n` matrix over Z/p with entries zero with probability about 1/2.
fn sparse_zp_matrix() -> impl Strategy<Value = Matrix<Zp>> {
    (1usize..=9).prop_flat_map(|n| {
        prop::collection::vec((0u8..2, 0u64..1_000_003), n * n).prop_map(move |cells| {
            let f = Zp::new(1_000_003).unwrap();
            let data = cells
                .into_iter()
                .map(|(keep, v)| {
                    if keep == 0 {
                        f.from_i64(v as i64)
                    } else {
                        f.zero()
                    }
                })
                .collect();
            Matrix::new(f, n, n, data).unwrap()
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn minors_agree_with_berkowitz_over_q_ab(m in sparse_param_matrix()) {
        let reference = charpoly_berkowitz(&m).unwrap();
        prop_assert!(charpoly_minors(&m).unwrap().eq_exact(&reference));
        prop_assert!(charpoly_minors_q(&m, u64::MAX).unwrap().unwrap().eq_exact(&reference));
        prop_assert!(charpoly_q(&m).unwrap().eq_exact(&reference));
        prop_assert!(charpoly(&m).unwrap().eq_exact(&reference));
    }

    #[test]
    fn minors_agree_with_berkowitz_over_zp(m in sparse_zp_matrix()) {
        let reference = charpoly_berkowitz(&m).unwrap();
        prop_assert!(charpoly_minors(&m).unwrap().eq_exact(&reference));
        prop_assert!(charpoly(&m).unwrap().eq_exact(&reference));
    }
}

fn q_matrix(text: &str) -> Matrix<MultiPolyRing<RationalField>> {
    parse_matrix(text, Some("x")).unwrap()
}

/// The coefficients of `p` (in x, low degree first) as text.
fn coefficient_texts(p: &DensePoly<MultiPolyRing<RationalField>>) -> Vec<String> {
    p.coeffs().iter().map(|c| c.to_string()).collect()
}

#[test]
fn companion_matrix_gives_its_polynomial() {
    // the companion matrix of x^4 + c3 x^3 + c2 x^2 + c1 x + c0 (last row −c0 … −c3)
    let m = q_matrix("4 4\n0, 1, 0, 0\n0, 0, 1, 0\n0, 0, 0, 1\n-a, -b^2, -1/2, -3*a*b\n");
    let expected = ["a", "b^2", "1/2", "3*a*b", "1"];
    assert_eq!(coefficient_texts(&charpoly_minors(&m).unwrap()), expected);
    assert_eq!(
        coefficient_texts(&charpoly_minors_q(&m, u64::MAX).unwrap().unwrap()),
        expected
    );
    assert_eq!(coefficient_texts(&charpoly_q(&m).unwrap()), expected);
}

#[test]
fn cycle_permutation_gives_x_to_the_n_minus_one() {
    // A = the n-cycle e_i ↦ e_(i+1): det(x·I − A) = x^n − 1 for every n, with an odd or even
    // permutation sign by the parity of n
    for n in [2usize, 5, 8, 13] {
        let mut text = format!("{n} {n}\n");
        for i in 0..n {
            let row: Vec<&str> = (0..n)
                .map(|j| if j == (i + 1) % n { "1" } else { "0" })
                .collect();
            text += &row.join(", ");
            text += "\n";
        }
        let m = q_matrix(&text);
        let mut expected = vec!["-1".to_string()];
        expected.extend((1..n).map(|_| "0".to_string()));
        expected.push("1".into());
        assert_eq!(
            coefficient_texts(&charpoly_minors(&m).unwrap()),
            expected,
            "n = {n}"
        );
        assert_eq!(
            coefficient_texts(&charpoly_minors_q(&m, u64::MAX).unwrap().unwrap()),
            expected,
            "n = {n}"
        );
    }
}

#[test]
fn triangular_matrix_gives_the_product_of_its_diagonal_factors() {
    // (x − a)(x − 2b)(x + 1/3) with fill above the diagonal that must not contribute
    let m = q_matrix("3 3\na, 7, b\n0, 2*b, a^3\n0, 0, -1/3\n");
    let p = charpoly_q(&m).unwrap();
    assert_eq!(
        coefficient_texts(&p),
        // roots a, 2b, −1/3: e1 = a + 2b − 1/3, e2 = 2ab − a/3 − 2b/3, e3 = −2ab/3
        ["2/3*a*b", "2*a*b - 1/3*a - 2/3*b", "-a - 2*b + 1/3", "1"]
    );
}

#[test]
fn coefficients_beyond_i128_take_the_gmp_path() {
    // companion matrix with c0 = 2^200 + 1/7: the row norms' product exceeds 2^126, so the
    // expansion runs on GMP integers; the closed form is the companion's polynomial
    let big = (Integer::from(1) << 200u32) * 7 + 1;
    let m = q_matrix(&format!("3 3\n0, 1, 0\n0, 0, 1\n-{big}/7, -a, 0\n"));
    let p = charpoly_minors_q(&m, u64::MAX).unwrap().unwrap();
    assert_eq!(
        coefficient_texts(&p),
        [format!("{big}/7"), "a".into(), "0".into(), "1".into()]
    );
    assert!(p.eq_exact(&charpoly_berkowitz(&m).unwrap()));
}

#[test]
fn dense_plan_counts_n_times_two_to_the_n_minus_one() {
    // a dense n × n: every column set is reachable, C(n, k)·(n − k) extensions at step k
    for n in [1usize, 4, 7, 10] {
        let plan = ExpansionPlan::new(n, |_, _| true, u64::MAX).unwrap();
        assert_eq!(plan.extensions, n as u64 * (1u64 << (n - 1)), "n = {n}");
        assert_eq!(plan.order.len(), n);
    }
    // planning stops at the cap
    assert!(ExpansionPlan::new(10, |_, _| true, 1000).is_none());
    assert!(ExpansionPlan::new(MINORS_MAX_DIMENSION + 1, |i, j| i == j, u64::MAX).is_none());
    // a diagonal matrix: one column set per step
    let diag = ExpansionPlan::new(MINORS_MAX_DIMENSION, |i, j| i == j, u64::MAX).unwrap();
    assert_eq!(diag.extensions, MINORS_MAX_DIMENSION as u64);
    assert_eq!(diag.max_states, 1);
}

#[test]
fn budget_and_density_limits_are_answers_not_panics() {
    let dense = q_matrix("3 3\na, 1, 2\n3, b, 4\n5, 6, a + b\n");
    // a budget too small to finish: no answer, and the dispatcher still gives the right one
    assert!(charpoly_minors_q(&dense, 3).unwrap().is_none());
    assert!(
        charpoly_q(&dense)
            .unwrap()
            .eq_exact(&charpoly_modular(&dense).unwrap())
    );
    // a dense 20 × 20 keeps C(20, 10) > 2^16 column sets at once: refused by name
    let f = Zp::new(101).unwrap();
    let data = (0..400).map(|k| f.from_i64(k % 7 + 1)).collect();
    let big = Matrix::new(f, 20, 20, data).unwrap();
    let err = charpoly_minors(&big).unwrap_err().to_string();
    assert!(err.contains("too dense"), "{err}");
    // the dispatcher sends it to Berkowitz
    assert_eq!(charpoly(&big).unwrap().coeffs().len(), 21);
    // non-square and empty
    let rect = Matrix::zeros(RationalField, 2, 3);
    assert!(charpoly_minors(&rect).is_err());
    let empty = Matrix::zeros(RationalField, 0, 0);
    assert_eq!(charpoly_minors(&empty).unwrap().coeffs().len(), 1);
}
