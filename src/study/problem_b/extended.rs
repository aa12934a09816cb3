//! The extended Hensel construction on the aircraft axis factor: Hensel series branches
//! against the generalized construction.

use super::*;

/// The 3-cluster factor of P along the alpha_m0 axis (e = f = 0), lifted in `field` to
/// u-degree `degree`, with the terms below `drop` removed.
pub(super) fn aircraft_axis_factor(
    input: &AircraftInput,
    field: &MpfrField,
    degree: u32,
    drop: f64,
) -> Result<(MultiPoly<MpfrField>, usize, f64)> {
    let f256 = MpfrField::new(256);
    let dec = paper_decompositions(&input.p.change_field(&f256)?.univariate_at_zero(0))?
        .into_iter()
        .find(|d| d.multiplicity == 3)
        .ok_or_else(|| Error::internal("the aircraft polynomial has no 3-fold decomposition"))?;
    let cq = Rational::from_f64(dec.centre.to_f64())
        .ok_or_else(|| Error::internal("the 3-fold centre is not finite"))?;
    let q = RationalField;
    let mut fq = input.p.substitute_linear(0, &q.one(), &cq);
    for name in ["e_plus", "f_plus"] {
        let i = fq.vars().require(name)?;
        fq = fq.eval_var(i, &q.zero());
    }
    let vars = Vars::new(["X", "alpha_m0"])?;
    let fq = fq.with_vars(&vars)?;
    let f = fq.change_field(field)?;
    // the paper's rule: drop the terms below `drop` from C̄ (all of degree ≤ 1 in (X, u)
    // and most of degree 2), then lift
    let small: Vec<f64> = f
        .terms()
        .map(|(_, a)| field.magnitude(a).to_f64())
        .filter(|m| *m < drop)
        .collect();
    let f = f.trim(&ZeroTest::absolute(Magnitude::from_f64(drop)));
    let lift = split_cluster(
        &f,
        "X",
        &["alpha_m0"],
        &field.zero(),
        3,
        degree,
        false,
        &ZeroTest::EXACT,
    )?;
    Ok((
        lift.factors[0].clone(),
        small.len(),
        small.iter().copied().fold(0.0, f64::max),
    ))
}

/// `|c_k|` of each branch at am = 1 (sqrt_am = 1): the coefficient of the homogeneous term.
pub(super) fn branch_values<F: crate::domain::SquareRoots + ConvertExact>(
    s: &crate::algorithms::extended_hensel::HenselSeries<F>,
) -> Result<Vec<Vec<Rational>>> {
    let mut out = Vec::new();
    for b in &s.branches {
        let ring = b.terms[0].numerator.ring().clone();
        let one = vec![ring.one(); b.vars.len()];
        let mut v = Vec::new();
        for t in &b.terms {
            let num = t.numerator.eval(&one)?;
            let den = t.denominator.eval(&one)?;
            let val = ring.try_div(&num, &den)?;
            v.push(ring.to_rational(&val)?);
        }
        out.push(v);
    }
    Ok(out)
}

pub(super) fn extended_study(
    input: &AircraftInput,
    opts: &ProblemBOptions,
) -> Result<ExtendedStudy> {
    let order = opts.extended_order;
    let from = (order as u32).div_ceil(2);
    // the first edge (3,0)–(1,1) has slope 1/2: term k needs u-degree ⌈(k + 3)/2⌉; the
    // second (1,1)–(0,2), slope 1: k + 2
    let degree = order as u32 + 2;
    let rf = MpfrField::try_new(opts.reference_bits)?;
    let (chat, dropped, dropped_max) = aircraft_axis_factor(input, &rf, degree, 1e-10)?;
    let ordinary = growth_of(&chat, degree, degree.div_ceil(2), &["alpha_m0"]);
    let reference = hensel_series(&chat, "X", &["alpha_m0"], order)?;
    let ref_vals = branch_values(&reference)?;
    // runs: the same input rounded, series recomputed
    let chat_q = {
        let terms = chat
            .terms()
            .map(|(e, c)| Ok((e.to_vec(), rf.to_rational(c)?)))
            .collect::<Result<Vec<_>>>()?;
        MultiPoly::from_terms(RationalField, chat.vars().clone(), terms)
    };
    let mut run_vals: Vec<(String, Magnitude, Vec<Vec<Rational>>)> = Vec::new();
    if opts.f64_run {
        let s = hensel_series(&chat_q.change_field(&F64Field)?, "X", &["alpha_m0"], order)?;
        run_vals.push(("f64".into(), F64Field.unit_roundoff(), branch_values(&s)?));
    }
    for &b in &opts.extended_bits {
        let fld = MpfrField::try_new(b)?;
        let s = hensel_series(&chat_q.change_field(&fld)?, "X", &["alpha_m0"], order)?;
        run_vals.push((
            field_label(Some(b)),
            fld.unit_roundoff(),
            branch_values(&s)?,
        ));
    }
    let lg = |r: &Rational| -> Option<f64> {
        if *r.numer() == 0 {
            None
        } else {
            Some(Magnitude::from_rational(r).log10())
        }
    };
    let mut branches = Vec::new();
    for (bi, b) in reference.branches.iter().enumerate() {
        let logs: Vec<Option<f64>> = ref_vals[bi].iter().map(lg).collect();
        let fit = fit_rate(&logs, 0, from, order as u32);
        let q = b.slope.1 as i32;
        let digits_lost = run_vals
            .iter()
            .filter(|(_, _, v)| v.len() == ref_vals.len())
            .map(|(name, u, v)| {
                let series = ref_vals[bi]
                    .iter()
                    .zip(&v[bi])
                    .map(|(r, c)| {
                        let d = Rational::from(c - r);
                        match (lg(&d), lg(r)) {
                            (Some(ld), Some(lr)) => Some(ld - lr - u.log10()),
                            _ => None,
                        }
                    })
                    .collect();
                (name.clone(), series)
            })
            .collect();
        branches.push(SeriesBranchGrowth {
            branch: bi,
            slope: b.slope,
            sign: b.sign,
            implied_radius: fit.as_ref().map(|f| f.rate.powi(-q)),
            log10_coefficients: logs,
            fit,
            digits_lost,
        });
    }
    // the cluster cut: the projected factor X² − u (η → 0) and its Hensel series
    let cut_j = 3u32;
    let eta = eta_of(cut_j);
    let eta_f = Float::with_val(53, &eta).to_f64();
    let proj = crate::poly::parse_exact("(X^2 - u)*(X - 2)")?;
    let proj_split = hensel_lift(
        &proj,
        "X",
        &["u"],
        &[
            DensePoly::monomial(RationalField, Rational::from(1), 2),
            DensePoly::new(RationalField, vec![Rational::from(-2), Rational::from(1)]),
        ],
        order as u32 + 2,
        &ZeroTest::EXACT,
    )?;
    let cut_series = hensel_series(&proj_split.factors[0], "X", &["u"], order)?;
    let cut_series_nonzero_terms = cut_series
        .branches
        .iter()
        .map(|b| b.terms.iter().filter(|t| !t.numerator.is_zero()).count())
        .collect();
    let cut_order = opts.synthetic_order;
    let (f, g) = synthetic_polynomial(Family::ClusterCut, &eta, cut_order)?;
    let gs = [g[0].change_field(&rf)?, g[1].change_field(&rf)?];
    let lift = hensel_lift(
        &f.change_field(&rf)?,
        "X",
        &["u"],
        &gs,
        cut_order,
        &ZeroTest::rounding(&rf, 64.0),
    )?;
    let g1 = &lift.factors[0];
    let mut cut_accuracy = Vec::new();
    for rho in [0.1, 0.5, 0.9, 2.0, 10.0, 100.0] {
        let u = Float::with_val(256, rho) * Float::with_val(256, &eta) * Float::with_val(256, &eta);
        // root of X − r(u): r = −(X⁰ coefficient)
        let mut r = Float::with_val(256, 0);
        for (e, c) in g1.terms() {
            if e[0] == 0 {
                r -= Float::with_val(256, c) * Float::with_val(256, rug::ops::Pow::pow(&u, e[1]));
            }
        }
        let e2 = Float::with_val(256, &eta) * Float::with_val(256, &eta);
        let exact = Float::with_val(256, &e2 + &u).sqrt();
        let ext = Float::with_val(256, u.sqrt_ref());
        let rel = |a: &Float| Float::with_val(256, a - &exact).abs().to_f64() / exact.to_f64();
        cut_accuracy.push(CutAccuracy {
            rho,
            ordinary_error: rel(&r),
            extended_error: rel(&ext),
        });
    }
    Ok(ExtendedStudy {
        order,
        aircraft_input_degree: degree,
        aircraft_dropped_terms: dropped,
        aircraft_dropped_max: dropped_max,
        aircraft_newton_vertices: reference.polygon.vertices.clone(),
        aircraft_ordinary_fit: ordinary.axes[0].fit.clone(),
        aircraft_branches: branches,
        cut_eta: eta_f,
        cut_series_nonzero_terms,
        cut_accuracy,
    })
}
