//! The approximate square-free ladder as JSON (the fields of `hensel-lab sqf --approx
//! --json` inside its envelope; the Python module's `to_dict(strings=True)`): numbers that
//! may leave the f64 range are strings, field elements as their field encodes them.

use super::{ApproxSqf, Centre, NoiseSource, NoiseSqf, NoisyStructure, SqfStructure};
use crate::algorithms::linalg::LsqField;
use crate::domain::RealField;
use crate::encode::json::{self, JsonField};
use crate::encode::number::measure;
use crate::poly::DensePoly;
use serde_json::{Value, json};

/// One rung of the ladder: multiplicities, centres (input and scaled variable), cofactors,
/// tolerances, backward errors, refined centres and factors, condition, iterations.
pub fn structure_json<F: RealField + JsonField>(s: &SqfStructure<F>, var: &str) -> Value {
    let field = s.cofactor.ring();
    let centres = |v: &[Centre<F>]| -> Vec<Value> {
        v.iter()
            .map(|c| json!({"re": field.encode(&c.re), "im": field.encode(&c.im)}))
            .collect()
    };
    let factors = |v: &[(DensePoly<F>, usize)], name: &str| -> Vec<Value> {
        v.iter()
            .map(|(f, j)| json!({"multiplicity": j, "poly": json::dense_poly(f, name)}))
            .collect()
    };
    json!({
        "multiplicities": s.multiplicities,
        "structure": s.structure,
        "centres": centres(&s.centres),
        "centres_scaled": centres(&s.centres_scaled),
        "cofactor": json::dense_poly(&s.cofactor, var),
        "cofactor_scaled": json::dense_poly(&s.cofactor_scaled, "X"),
        "tolerance_remainder": measure(s.tolerance_remainder),
        "from_paper_method": s.from_paper_method,
        "backward_error": measure(s.backward_error),
        "paper_backward_error": s.paper_backward_error.map(measure),
        "refined_centres": centres(&s.refined_centres),
        "factors": factors(&s.factors, var),
        "condition": measure(s.condition),
        "iterations": s.iterations,
    })
}

/// The whole ladder in the variable `var`: degree, scaling (scale and its convention),
/// leading coefficient, working polynomial (in `X`), tolerance, weights, rounding floor,
/// candidates examined and the structures ([`structure_json`]).
pub fn ladder_json<F: RealField + JsonField>(ladder: &ApproxSqf<F>, var: &str) -> Value {
    let field = ladder.working.ring();
    let structures: Vec<Value> = ladder
        .structures
        .iter()
        .map(|s| structure_json(s, var))
        .collect();
    json!({
        "var": var,
        "degree": ladder.working.degree().unwrap_or(0),
        "scaled": ladder.scaled,
        "scale": field.encode(&ladder.scale),
        "scale_convention": "P(X) = s^n C(X/s), C = p/lc(p), X = s*x",
        "leading": field.encode(&ladder.leading),
        "working": json::dense_poly(&ladder.working, "X"),
        "tolerance": measure(ladder.tolerance),
        "weights": ladder.weights.short_name(),
        "norm": ladder.weights.name(),
        "rounding_floor": measure(ladder.rounding_floor),
        "candidates": ladder.candidates,
        "structures": structures,
    })
}

/// One structure fitted at a noise level: `structure`, `roots` (`{re, im, multiplicity}`),
/// `factors`, `leading`, `backward_error`, `condition` (relative, structure-preserving),
/// `condition_absolute`, `attainable_digits` (a decimal string, two places), `iterations`,
/// `source`.
pub fn noisy_structure_json<F>(s: &NoisyStructure<F>, var: &str) -> Value
where
    F: LsqField + JsonField,
    F::Real: JsonField,
{
    let field = s.factors.first().map(|(f, _)| f.ring().clone());
    let roots: Vec<Value> = s
        .roots
        .iter()
        .filter_map(|(z, m)| {
            field.as_ref().map(|f| {
                let r = f.real_field();
                json!({"re": r.encode(&z.re), "im": r.encode(&z.im), "multiplicity": m})
            })
        })
        .collect();
    let factors: Vec<Value> = s
        .factors
        .iter()
        .map(|(f, j)| json!({"multiplicity": j, "poly": json::dense_poly(f, var)}))
        .collect();
    json!({
        "structure": s.structure,
        "roots": roots,
        "factors": factors,
        "leading": field.as_ref().map(|f| f.encode(&s.leading)),
        "backward_error": measure(s.backward_error),
        "condition": measure(s.condition),
        "condition_absolute": measure(s.condition_absolute),
        "attainable_digits": format!("{:.2}", s.attainable_digits),
        "iterations": s.iterations,
        "source": s.source.name(),
    })
}

/// The structure at a noise level in the variable `var`: `var`, `degree`, `noise`,
/// `noise_source` (`given`, `decimal-digits`, `roundoff`), `weights`, `norm`,
/// `rounding_floor`, `candidates`, `answer` ([`noisy_structure_json`]), `also_within_noise`
/// (the structures of as many distinct roots within θ as well), `alternatives`,
/// and `ladder` ([`ladder_json`]) when it was computed.
pub fn noise_json<F: RealField + JsonField>(
    a: &NoiseSqf<F>,
    source: NoiseSource,
    var: &str,
) -> Value {
    let mut v = noise_answer_json(a, source, var);
    v["ladder"] = json!(a.ladder.as_ref().map(|l| ladder_json(l, var)));
    v
}

/// [`noise_json`] over any least-squares field, complex ones included, without the
/// tolerance ladder (`ladder` is `null`; the ladder is computed over the real fields only).
pub fn noise_answer_json<F>(a: &NoiseSqf<F>, source: NoiseSource, var: &str) -> Value
where
    F: LsqField + JsonField,
    F::Real: JsonField,
{
    let degree = a.working.degree().unwrap_or(0);
    json!({
        "var": var,
        "degree": degree,
        "exact": false,
        "noise": measure(a.noise),
        "noise_source": source.name(),
        "weights": a.weights.short_name(),
        "norm": a.weights.name(),
        "rounding_floor": measure(a.rounding_floor),
        "candidates": a.candidates,
        "answer": noisy_structure_json(&a.answer, var),
        "also_within_noise": a.also_within_noise,
        "alternatives": a.alternatives.iter().map(|s| noisy_structure_json(s, var)).collect::<Vec<_>>(),
        "ladder": null,
    })
}
