//! Problem B on the paper's aircraft: the cluster splits of the characteristic polynomial,
//! their lifts at several precisions, and the branch points that bound their convergence.

use super::*;

/// The exact inputs of the aircraft study.
pub(super) struct AircraftInput {
    /// `C(X, am, e, f + 1/230)`, exact.
    pub(super) lat: MultiPoly<RationalField>,
    pub(super) lon: MultiPoly<RationalField>,
    /// `P_Q = s_Q⁸·C(X/s_Q, …)`, exact.
    pub(super) p: MultiPoly<RationalField>,
    pub(super) s: f64,
    /// Roots of P_Q(X, 0), scaled variable.
    pub(super) roots: Vec<[f64; 2]>,
}

pub(super) fn shift_f(p: &MultiPoly<RationalField>) -> Result<MultiPoly<RationalField>> {
    let fi = p.vars().require("f_plus")?;
    Ok(p.substitute_linear(fi, &RationalField.one(), &Rational::from((1, 230))))
}

pub(super) fn aircraft_input() -> Result<AircraftInput> {
    let m = build_model(&Aircraft::paper(), ConstantSet::Paper, false)?;
    let cp = model_charpoly(&m)?;
    let c = shift_f(&cp.c)?;
    let (mut lat, mut lon) = (None, None);
    for (idx, f) in &cp.factors {
        match crate::model::ModelCharpoly::factor_name(idx).as_str() {
            "Lat" => lat = Some(shift_f(f)?),
            "Lon" => lon = Some(shift_f(f)?),
            _ => {}
        }
    }
    let (Some(lat), Some(lon)) = (lat, lon) else {
        return Err(Error::internal(
            "the paper's C does not split into Lat and Lon",
        ));
    };
    let q = RationalField;
    let c6 = c.to_univariate(0).coeff(6).constant_term();
    let s = Float::with_val(256, Float::with_val(256, &c6).sqrt()).recip();
    let s = s.to_f64();
    let sq =
        Rational::from_f64(s).ok_or_else(|| Error::internal("the (4.13) scale is not finite"))?;
    let n = c.degree_in(0).unwrap_or(0) as u64;
    let p = c
        .substitute_linear(0, &q.try_inv(&sq)?, &q.zero())
        .scale(&q.pow(&sq, n));
    let p0 = p.univariate_at_zero(0);
    let roots = roots_exact_with(&p0, &RootOptions::new(20))?
        .roots
        .iter()
        .flat_map(|r| std::iter::repeat_n([r.re.to_f64(), r.im.to_f64()], r.multiplicity))
        .collect();
    Ok(AircraftInput {
        lat,
        lon,
        p,
        s,
        roots,
    })
}

pub(super) fn cdist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

pub(super) fn field_label(bits: Option<u32>) -> String {
    match bits {
        None => "f64".into(),
        Some(b) => format!("mpfr:{b}"),
    }
}

/// Runs `lift` on `f` rounded to f64 or MPFR(bits) and measures both factors against the
/// reference.
pub(super) fn measured_run(
    f: &MultiPoly<RationalField>,
    bits: Option<u32>,
    reference: &HenselLift<MpfrField>,
    from: u32,
    lift_f64: &dyn Fn(&MultiPoly<F64Field>) -> Result<HenselLift<F64Field>>,
    lift_mpfr: &dyn Fn(&MultiPoly<MpfrField>) -> Result<HenselLift<MpfrField>>,
) -> Result<PrecisionRun> {
    let order = reference.order;
    let t = Instant::now();
    let (factors_loss, u, b) = match bits {
        None => {
            let l = lift_f64(&f.change_field(&F64Field)?)?;
            let secs = t.elapsed().as_secs_f64();
            let u = F64Field.unit_roundoff();
            let a = digits_lost(&l.factors[0], &reference.factors[0], u, order)?;
            let c = digits_lost(&l.factors[1], &reference.factors[1], u, order)?;
            ((a, c, secs), u, 53)
        }
        Some(p) => {
            let fld = MpfrField::try_new(p)?;
            let l = lift_mpfr(&f.change_field(&fld)?)?;
            let secs = t.elapsed().as_secs_f64();
            let u = fld.unit_roundoff();
            let a = digits_lost(&l.factors[0], &reference.factors[0], u, order)?;
            let c = digits_lost(&l.factors[1], &reference.factors[1], u, order)?;
            ((a, c, secs), u, p)
        }
    };
    let (mut a, mut c, seconds) = factors_loss;
    refit(&mut a, from, order);
    refit(&mut c, from, order);
    Ok(PrecisionRun {
        field: field_label(bits),
        bits: b,
        unit_roundoff: u,
        seconds,
        cluster_factor: a,
        cofactor: c,
    })
}

/// The collisions of Lat and Lon (branch points and crossings within each factor) along the
/// axes, and the crossings between Lat and Lon along `crossing_axes`.
pub(super) fn aircraft_collisions(
    input: &AircraftInput,
    crossing_axes: &[usize],
) -> Result<Vec<(String, Collision)>> {
    let point = vec![Rational::new(); PARAMS.len()];
    let zero = Float::with_val(64, 0);
    let axes = axis_directions(PARAMS.len());
    let mut out = Vec::new();
    for (name, f) in [("Lat", &input.lat), ("Lon", &input.lon)] {
        for c in collisions(f, "X", &PARAMS, &point, (&zero, &zero), &axes, 6)? {
            out.push((name.to_string(), c));
        }
    }
    let dirs: Vec<Vec<Rational>> = crossing_axes
        .iter()
        .filter(|&&i| i < PARAMS.len())
        .map(|&i| axes[i].clone())
        .collect();
    if !dirs.is_empty() {
        for c in factor_crossings(
            &input.lat,
            &input.lon,
            "X",
            &PARAMS,
            &point,
            (&zero, &zero),
            &dirs,
            6,
        )? {
            out.push(("Lat·Lon".to_string(), c));
        }
    }
    Ok(out)
}

pub(super) fn classify(
    input: &AircraftInput,
    cluster: &[usize],
    factor: &str,
    c: &Collision,
) -> BranchPoint {
    let param = c
        .direction
        .iter()
        .position(|r| *r.numer() != 0)
        .map_or_else(|| "?".to_string(), |i| PARAMS[i].to_string());
    let pair = c
        .pair_start
        .map(|p| p.map(|(re, im)| [re * input.s, im * input.s]));
    let membership = match pair {
        None => "unknown".to_string(),
        Some(pr) => {
            let idx = |z: [f64; 2]| -> Option<usize> {
                let (i, d) = input
                    .roots
                    .iter()
                    .enumerate()
                    .map(|(i, r)| (i, cdist(*r, z)))
                    .min_by(|a, b| a.1.total_cmp(&b.1))?;
                (d <= 1e-9 * (1.0 + cdist(z, [0.0, 0.0]))).then_some(i)
            };
            match (idx(pr[0]), idx(pr[1])) {
                (Some(a), Some(b)) => match (cluster.contains(&a), cluster.contains(&b)) {
                    (true, true) => "cluster-cluster".into(),
                    (false, false) => "cofactor-cofactor".into(),
                    _ => "cluster-cofactor".into(),
                },
                _ => "unknown".into(),
            }
        }
    };
    BranchPoint {
        factor: factor.to_string(),
        param,
        s: [c.s.re.to_f64(), c.s.im.to_f64()],
        distance: c.distance,
        kind: match c.kind {
            CollisionKind::BranchPoint => "branch point".into(),
            CollisionKind::Crossing => "crossing".into(),
        },
        multiplicity: c.multiplicity,
        pair,
        membership,
    }
}

pub(super) fn aircraft_split(
    input: &AircraftInput,
    m: usize,
    opts: &ProblemBOptions,
    found: &[(String, Collision)],
) -> Result<ClusterSplit> {
    let order = opts.order;
    let from = opts.fit_start(order);
    let f256 = MpfrField::new(256);
    let p0 = input.p.change_field(&f256)?.univariate_at_zero(0);
    let dec = paper_decompositions(&p0)?
        .into_iter()
        .find(|d| d.multiplicity == m)
        .ok_or_else(|| {
            Error::internal(format!(
                "the aircraft polynomial has no {m}-fold decomposition"
            ))
        })?;
    let centre = dec.centre.to_f64();
    let cq = Rational::from_f64(centre)
        .ok_or_else(|| Error::internal(format!("the {m}-fold centre is not finite")))?;
    let fq = input.p.substitute_linear(0, &RationalField.one(), &cq);
    // cluster membership at u = 0: the m roots nearest the centre
    let mut by_dist: Vec<usize> = (0..input.roots.len()).collect();
    by_dist.sort_by(|&a, &b| {
        cdist(input.roots[a], [centre, 0.0]).total_cmp(&cdist(input.roots[b], [centre, 0.0]))
    });
    let cluster: Vec<usize> = by_dist[..m].to_vec();
    let cluster_roots: Vec<[f64; 2]> = cluster.iter().map(|&i| input.roots[i]).collect();
    let cofactor_roots: Vec<[f64; 2]> = by_dist[m..].iter().map(|&i| input.roots[i]).collect();
    let separation = cluster_roots
        .iter()
        .flat_map(|a| cofactor_roots.iter().map(move |b| cdist(*a, *b)))
        .fold(f64::INFINITY, f64::min);

    let lift_mpfr = |f: &MultiPoly<MpfrField>| -> Result<HenselLift<MpfrField>> {
        let z = f.ring().zero();
        split_cluster(f, "X", &PARAMS, &z, m, order, false, &ZeroTest::EXACT)
    };
    let lift_f64 = |f: &MultiPoly<F64Field>| -> Result<HenselLift<F64Field>> {
        split_cluster(f, "X", &PARAMS, &0.0, m, order, false, &ZeroTest::EXACT)
    };
    let input_norm = fq
        .terms()
        .map(|(_, c)| Magnitude::from_rational(c))
        .fold(Magnitude::ZERO, Magnitude::max)
        .log10();
    let t = Instant::now();
    let rf = MpfrField::try_new(opts.reference_bits)?;
    let reference = lift_mpfr(&fq.change_field(&rf)?)?;
    let reference_seconds = t.elapsed().as_secs_f64();
    let mut cluster_factor = growth_of(&reference.factors[0], order, from, &PARAMS);
    let cofactor = growth_of(&reference.factors[1], order, from, &PARAMS);
    let mut runs = Vec::new();
    if opts.f64_run {
        runs.push(measured_run(
            &fq, None, &reference, from, &lift_f64, &lift_mpfr,
        )?);
    }
    for &b in &opts.mpfr_bits {
        runs.push(measured_run(
            &fq,
            Some(b),
            &reference,
            from,
            &lift_f64,
            &lift_mpfr,
        )?);
    }
    // d digits lost at p bits: relative error 10^d·u_p; the same d at the reference
    let log_u_ref = rf.unit_roundoff().log10();
    let reference_error = match runs.iter().max_by_key(|r| r.bits) {
        Some(r) => r
            .cluster_factor
            .normwise
            .iter()
            .map(|d| d.map(|x| x + log_u_ref))
            .collect(),
        None => Vec::new(),
    };
    let mut branch_points: Vec<BranchPoint> = found
        .iter()
        .map(|(name, c)| classify(input, &cluster, name, c))
        .collect();
    branch_points.sort_by(|a, b| a.distance.total_cmp(&b.distance));
    let nearest = |kind: &str, param: Option<&str>| -> Option<BranchPoint> {
        branch_points
            .iter()
            .filter(|b| {
                b.kind == kind
                    && b.membership == "cluster-cofactor"
                    && b.distance > 0.0
                    && param.is_none_or(|p| b.param == p)
            })
            .min_by(|a, b| a.distance.total_cmp(&b.distance))
            .cloned()
    };
    let correction = sqrt_branch_correction(from, order);
    let lifted_branch_points =
        lifted_collisions(&fq, m, centre, &cofactor_roots, &opts.lifted_axes)?;
    let nearest_lifted = |param: Option<&str>| {
        lifted_branch_points
            .iter()
            .filter(|b| {
                b.kind == "branch point"
                    && b.membership == "cluster-cofactor"
                    && param.is_none_or(|p| b.param == p)
            })
            .min_by(|a, b| a.distance.total_cmp(&b.distance))
            .cloned()
    };
    let nearest_lifted_branch_point = nearest_lifted(None);
    for ax in &mut cluster_factor.axes {
        ax.branch_point_distance = nearest("branch point", Some(&ax.param)).map(|b| b.distance);
        ax.predicted_rate = ax.branch_point_distance.map(|d| 1.0 / d);
        ax.predicted_fit_rate = ax.predicted_rate.map(|r| r * correction);
        ax.lifted_branch_point_distance = nearest_lifted(Some(&ax.param)).map(|b| b.distance);
        ax.lifted_predicted_fit_rate = ax.lifted_branch_point_distance.map(|d| correction / d);
        ax.crossing_distance = nearest("crossing", Some(&ax.param)).map(|b| b.distance);
    }
    Ok(ClusterSplit {
        multiplicity: m,
        centre,
        tolerance: dec.tolerance,
        cluster_roots,
        cofactor_roots,
        separation,
        cancellation: reference
            .step_norms
            .iter()
            .map(|n| (!n.is_zero()).then(|| n.log10() - input_norm))
            .collect(),
        log10_step_norms: reference
            .step_norms
            .iter()
            .map(|n| if n.is_zero() { None } else { Some(n.log10()) })
            .collect(),
        cluster_factor,
        cofactor,
        runs,
        reference_bits: opts.reference_bits,
        reference_error,
        reference_seconds,
        nearest_branch_point: nearest("branch point", None),
        nearest_crossing: nearest("crossing", None),
        branch_points,
        lifted_branch_points,
        nearest_lifted_branch_point,
    })
}

/// The branch points along alpha_m0 of `F̃ = F − R` (F in the shifted variable, R its part
/// of u-degree 0 and X-degree < m), classified by the position of the pair at `s0`.
pub(super) fn lifted_collisions(
    fq: &MultiPoly<RationalField>,
    m: usize,
    centre: f64,
    cofactor_roots: &[[f64; 2]],
    lifted_axes: &[usize],
) -> Result<Vec<BranchPoint>> {
    let axes = axis_directions(PARAMS.len());
    let dirs: Vec<Vec<Rational>> = lifted_axes
        .iter()
        .filter(|&&i| i < PARAMS.len())
        .map(|&i| axes[i].clone())
        .collect();
    if dirs.is_empty() {
        return Ok(Vec::new());
    }
    let ft = fq.filter_terms(|e| !(u_degree(e) == 0 && (e[0] as usize) < m));
    let zero = Float::with_val(64, 0);
    let point = vec![Rational::new(); PARAMS.len()];
    let radius = 0.5
        * cofactor_roots
            .iter()
            .map(|r| cdist(*r, [centre, 0.0]))
            .fold(f64::INFINITY, f64::min);
    let found =
        collisions_tracked_from(&ft, "X", &PARAMS, &point, (&zero, &zero), &dirs, 12, 1e-6)?;
    Ok(found
        .iter()
        .filter(|c| c.distance > 0.0)
        .map(|c| {
            let membership = match c.pair_start {
                None => "unknown".to_string(),
                Some(p) => {
                    let inside = |z: (f64, f64)| z.0.hypot(z.1) < radius;
                    match (inside(p[0]), inside(p[1])) {
                        (true, true) => "cluster-cluster".into(),
                        (false, false) => "cofactor-cofactor".into(),
                        _ => "cluster-cofactor".into(),
                    }
                }
            };
            BranchPoint {
                factor: "F − R".into(),
                param: c
                    .direction
                    .iter()
                    .position(|r| *r.numer() != 0)
                    .map_or_else(|| "?".to_string(), |i| PARAMS[i].to_string()),
                s: [c.s.re.to_f64(), c.s.im.to_f64()],
                distance: c.distance,
                kind: match c.kind {
                    CollisionKind::BranchPoint => "branch point".into(),
                    CollisionKind::Crossing => "crossing".into(),
                },
                multiplicity: c.multiplicity,
                pair: c.pair_start.map(|p| p.map(|(re, im)| [re, im])),
                membership,
            }
        })
        .collect())
}
