//! The model constants (2.13), (3.12), (3.13) derived from the physical data.
//!
//! The formulas are those of `docs/model.md` §3 (no factor ½ in the dynamic pressure, lift
//! slope per degree converted to per radian, tail lift `P̃0 = (S_p/S_w)·L̃0`, level flight,
//! `T = D0 = (drag_to_lift)·gM`). They involve π, tan, sin and cos, so they are evaluated in
//! MPFR at [`DERIVATION_BITS`] bits and then rounded to [`DERIVED_DIGITS`] significant decimal
//! digits, which are used as exact rationals — far more digits than the physical data carry.

use super::aircraft::{Aircraft, CONSTANT_NAMES, ModelConstants};
use crate::domain::parse_decimal;
use rug::{Float, Rational};

/// Working precision of the derivation.
pub const DERIVATION_BITS: u32 = 256;
/// Significant decimal digits kept of each derived constant.
pub const DERIVED_DIGITS: usize = 15;

/// The derived constants with the intermediate quantities, for reports.
#[derive(Clone, Debug)]
pub struct DerivedConstants {
    /// The 12 matrix constants, rounded to [`DERIVED_DIGITS`] digits, exact rationals.
    pub model: ModelConstants,
    /// The same at [`DERIVATION_BITS`] bits.
    pub high_precision: [Float; 12],
    /// Constants of the vector b: (name, value) for `Hphiac`, `Hthetaac`, `Hpsias`,
    /// `Ttheta`, `Tpsi` (rounded like `model`).
    pub b_constants: Vec<(&'static str, Rational)>,
    /// Intermediate quantities: (name, value, description).
    pub intermediates: Vec<(&'static str, Float, &'static str)>,
}

fn q(x: &Rational) -> Float {
    Float::with_val(DERIVATION_BITS, x)
}

/// Rounds to [`DERIVED_DIGITS`] significant digits and reads the decimal exactly.
fn rounded(x: &Float) -> Rational {
    if x.is_zero() {
        return Rational::new();
    }
    let s = x.to_string_radix_round(10, Some(DERIVED_DIGITS), rug::float::Round::Nearest);
    let (neg, body) = match s.strip_prefix('-') {
        Some(b) => (true, b),
        None => (false, s.as_str()),
    };
    let v = parse_decimal(body).expect("MPFR prints decimal numbers");
    if neg { -v } else { v }
}

/// Derives the constants from an aircraft's physical data and flight condition.
///
/// ```
/// use hensel_lab::model::{Aircraft, derive_constants};
/// let d = derive_constants(&Aircraft::paper());
/// let lp = d.model.get("Lp").unwrap().to_f64();
/// assert!((lp - 1.10294).abs() < 1e-5); // printed: L' = 1.10
/// ```
pub fn derive_constants(aircraft: &Aircraft) -> DerivedConstants {
    let p = &aircraft.physical;
    let f = &aircraft.flight;
    let bits = DERIVATION_BITS;
    let pi = Float::with_val(bits, rug::float::Constant::Pi);
    let rho = q(&f.air_density);
    let v0 = q(&f.airspeed);
    let g = q(&f.gravity);
    let k = q(&f.drag_to_lift);
    let m = q(&p.mass);
    let sw = q(&p.wing_area);
    let sp = q(&p.tail_area);
    let slope_rad = Float::with_val(
        bits,
        q(&p.lift_slope_per_deg) * Float::with_val(bits, 180) / &pi,
    );
    let l0t = Float::with_val(bits, &rho * &v0) * &v0 * &sw * &slope_rad; // L̃0
    let p0 = Float::with_val(bits, &sp / &sw) * &l0t; // P̃_h0 = P̃_v0
    let mv = Float::with_val(bits, &m * &v0);
    let lift = Float::with_val(bits, &g * &m); // L0 = gM (level flight)
    let d0 = Float::with_val(bits, &k * &lift); // D0 = T
    let t2 = Float::with_val(bits, &d0 / 2u32); // T_2 per engine
    let lambda = Float::with_val(bits, q(&p.sweep_deg) * &pi / 180u32);
    let af = q(&p.flap_angle_rad);
    let flap_force = Float::with_val(bits, &af * &l0t) * q(&p.flap_area) / 2u32 / &sw; // α_F F̃
    let (sin_af, cos_af) = (
        Float::with_val(bits, af.sin_ref()),
        Float::with_val(bits, af.cos_ref()),
    );
    let i_phi = q(&p.inertia_roll);
    let i_theta = q(&p.inertia_pitch);
    let i_psi = q(&p.inertia_yaw);
    let lw = q(&p.wing_arm);
    let values: [Float; 12] = [
        Float::with_val(bits, &l0t / &mv), // Lp
        Float::with_val(bits, &d0 / &mv),  // Dp
        Float::with_val(bits, &t2 / &mv),  // T2p
        Float::with_val(bits, &p0 / &mv),  // Php
        Float::with_val(bits, &p0 / &mv),  // Pvp
        Float::with_val(bits, &lw * &l0t) * Float::with_val(bits, lambda.tan_ref()) / &i_phi, // Ap
        Float::with_val(bits, &lw * &lw) * 4u32 * &l0t / Float::with_val(bits, &v0 * &i_phi), // Qo
        Float::with_val(bits, q(&p.tail_arm) * &p0) / &i_theta, // Qh
        Float::with_val(bits, q(&p.tail_arm) * &p0) / &i_psi, // Qv
        Float::with_val(bits, q(&p.vertical_tail_arm) * &p0) / &i_phi, // Qvv
        Float::with_val(bits, &flap_force * &cos_af) / &mv, // Fac
        Float::with_val(bits, &flap_force * &sin_af) / &mv, // Fas
    ];
    debug_assert_eq!(values.len(), CONSTANT_NAMES.len());
    let model = ModelConstants {
        values: std::array::from_fn(|i| rounded(&values[i])),
    };
    let b_constants = vec![
        (
            "Hphiac",
            rounded(&(Float::with_val(bits, q(&p.flap_arm) * &flap_force) * &cos_af / &i_phi)),
        ),
        (
            "Hthetaac",
            rounded(
                &(Float::with_val(bits, q(&p.flap_pitch_arm) * &flap_force) * &cos_af / &i_theta),
            ),
        ),
        (
            "Hpsias",
            rounded(&(Float::with_val(bits, q(&p.flap_arm) * &flap_force) * &sin_af / &i_psi)),
        ),
        (
            "Ttheta",
            rounded(&(Float::with_val(bits, q(&p.drag_arm) * &t2) / &i_theta)),
        ),
        (
            "Tpsi",
            rounded(&(Float::with_val(bits, q(&p.engine_arm) * &t2) / &i_psi)),
        ),
    ];
    let alpha_m = Float::with_val(bits, &lift / &l0t);
    let intermediates = vec![
        (
            "Ltilde0",
            l0t,
            "wing lift per radian of attack, rho*V0^2*S_w*slope [N/rad]",
        ),
        (
            "Ptilde0",
            p0,
            "tail force per radian, (S_p/S_w)*Ltilde0 [N/rad]",
        ),
        ("L0", lift, "lift in level flight, g*M [N]"),
        ("D0", d0, "drag = thrust, drag_to_lift*L0 [N]"),
        (
            "alpha_m",
            alpha_m,
            "attack angle of level flight, L0/Ltilde0 [rad]",
        ),
        (
            "flap_force",
            flap_force,
            "full-extension lift of one flap, alpha_F*Ltilde0*(S_F/2)/S_w [N]",
        ),
    ];
    DerivedConstants {
        model,
        high_precision: values,
        b_constants,
        intermediates,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_to_fifteen_digits() {
        let x = Float::with_val(256, 2) / 3u32;
        assert_eq!(
            rounded(&x),
            Rational::from((666_666_666_666_667i64, 1_000_000_000_000_000i64))
        );
        assert_eq!(
            rounded(&Float::with_val(256, -1.5)),
            Rational::from((-3, 2))
        );
    }
}
