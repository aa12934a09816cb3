//! The linear control model `U' = A·U + b`, `A = A0 + AF`, `b = b0 + bF` ((2.12), (3.11),
//! with the misprints of `docs/errata.md` corrected), over Q[alpha_m0, e_plus, f_plus].
//!
//! The entries are written below exactly as in `docs/model.md` §5, in the expression syntax,
//! with the constants as names; they are parsed once and the constants then either stay
//! symbols (`symbolic = true`, to check (4.3) symbolically) or are replaced by exact values.

use super::aircraft::{Aircraft, CONSTANT_NAMES, ModelConstants};
use super::constants::{DerivedConstants, derive_constants};
use crate::domain::{RationalField, Ring};
use crate::error::{Error, Result};
use crate::matrix::Matrix;
use crate::matrix::blocks::{
    BlockStructure, FactoredCharpoly, NamedFactor, charpoly_by_blocks_with,
};
use crate::matrix::charpoly::charpoly_q;
use crate::poly::{MultiPoly, MultiPolyRing, ParseOptions, Vars, parse_with};
use rug::Rational;

/// The state variables, in the order of U.
pub const STATE_NAMES: [&str; 9] = [
    "u_x",
    "u_y",
    "u_z",
    "phi",
    "theta",
    "psi",
    "omega_phi",
    "omega_theta",
    "omega_psi",
];
/// The characteristic variable.
pub const CHAR_VAR: &str = "X";
/// The parameters of the eigenvalue study.
pub const PARAMETERS: [&str; 3] = ["alpha_m0", "e_plus", "f_plus"];
/// The pilot variables that enter only the vector b.
pub const B_PARAMETERS: [&str; 5] = ["e_minus", "f_minus", "Qp_ai", "Qp_el", "Qp_ru"];
/// Constants of b (derived from the physical data in every constant set).
pub const B_CONSTANTS: [&str; 5] = ["Hphiac", "Hthetaac", "Hpsias", "Ttheta", "Tpsi"];

/// The non-zero entries of A (1-based row, column, expression). `T' = (2 + e_plus)·T2p` (3.13).
pub const A_ENTRIES: [(usize, usize, &str); 18] = [
    (1, 1, "-2*Dp"),
    (1, 5, "-alpha_m0*Lp - f_plus*Fac"),
    (2, 2, "-Dp - Pvp"),
    (2, 4, "-alpha_m0*Lp - f_plus*Fac"),
    (2, 6, "(2 + e_plus)*T2p + Pvp"),
    (3, 1, "2*alpha_m0*Lp"),
    (3, 3, "-Dp - Lp - Php"),
    (3, 5, "Lp + (2 + e_plus)*T2p + Php - f_plus*Fas"),
    (4, 7, "1"),
    (5, 8, "1"),
    (6, 9, "1"),
    (7, 2, "alpha_m0*Ap + Qvv"),
    (7, 6, "-alpha_m0*Ap - Qvv"),
    (7, 9, "-alpha_m0*Qo"),
    (8, 3, "Qh"),
    (8, 5, "-Qh"),
    (9, 2, "Qv"),
    (9, 6, "-Qv"),
];

/// The vector b = b0 + bF (level flight: L'_d = 0; T'_d = (2 + e_plus)·T2p − Dp).
pub const B_ENTRIES: [&str; 9] = [
    "(2 + e_plus)*T2p - Dp - f_plus*Fas",
    "0",
    "f_plus*Fac",
    "0",
    "0",
    "0",
    "Qp_ai - f_minus*Hphiac",
    "Qp_el - f_plus*Hthetaac + (2 + e_plus)*Ttheta",
    "Qp_ru - f_minus*Hpsias + e_minus*Tpsi",
];

/// Which constants drive the matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstantSet {
    /// The paper's printed, rounded constants (`[constants]`): reproduce the paper.
    Paper,
    /// Derived from the physical data (`docs/model.md` §3).
    Derived,
}

impl std::str::FromStr for ConstantSet {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "paper" => Ok(ConstantSet::Paper),
            "derived" => Ok(ConstantSet::Derived),
            _ => Err(Error::invalid(format!(
                "unknown constant set '{s}' (expected 'paper' or 'derived')"
            ))),
        }
    }
}

impl std::fmt::Display for ConstantSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ConstantSet::Paper => "paper",
            ConstantSet::Derived => "derived",
        })
    }
}

/// The model: A over Q[X, alpha_m0, e_plus, f_plus] (plus the 12 constant names when
/// symbolic), b over its own variables.
#[derive(Clone, Debug)]
pub struct ControlModel {
    /// The aircraft's name.
    pub aircraft: String,
    /// The constant set used.
    pub constant_set: ConstantSet,
    /// Whether the constants are kept as symbols.
    pub symbolic: bool,
    /// The numeric constants of the chosen set (also given in symbolic mode, for reference).
    pub constants: ModelConstants,
    /// The derived constants (always computed, shown beside the printed ones).
    pub derived: DerivedConstants,
    /// The printed constants of the file.
    pub printed: ModelConstants,
    /// The matrix A; its ring's first variable is `X` (absent from the entries).
    pub a: Matrix<MultiPolyRing<RationalField>>,
    /// The vector b.
    pub b: Vec<MultiPoly<RationalField>>,
}

/// The factorisation of `C(X) = det(X·I − A)/X` given by the block structure of A.
#[derive(Clone, Debug)]
pub struct ModelCharpoly {
    /// `C = det(X·I − A)/X`, expanded.
    pub c: MultiPoly<RationalField>,
    /// The factors of C, one per diagonal block of A (the block with the eigenvalue 0 has
    /// that factor X removed), with the block's state indices (0-based).
    pub factors: Vec<(Vec<usize>, MultiPoly<RationalField>)>,
    /// The block structure of A.
    pub structure: BlockStructure,
}

impl ModelCharpoly {
    /// C with its factors named ([`ModelCharpoly::factor_name`]) and their states, as
    /// `charpoly` reports them; the definition is `C = det(X*I - A)/X`.
    ///
    /// ```
    /// use hensel_lab::model::{Aircraft, ConstantSet, build_model, model_charpoly};
    /// let m = build_model(&Aircraft::paper(), ConstantSet::Paper, false).unwrap();
    /// let c = model_charpoly(&m).unwrap().factored();
    /// let names: Vec<&str> = c.factors.iter().map(|f| f.name.as_str()).collect();
    /// assert_eq!(names, ["Lat", "Lon"]);
    /// assert_eq!(c.factors[1].states, ["u_x", "u_z", "theta", "omega_theta"]);
    /// ```
    pub fn factored(&self) -> FactoredCharpoly<RationalField> {
        FactoredCharpoly {
            definition: format!("C = det({CHAR_VAR}*I - A)/{CHAR_VAR}"),
            poly: self.c.clone(),
            factors: self
                .factors
                .iter()
                .map(|(idx, p)| NamedFactor {
                    name: ModelCharpoly::factor_name(idx),
                    states: idx.iter().map(|&i| STATE_NAMES[i].to_string()).collect(),
                    poly: p.clone(),
                })
                .collect(),
        }
    }

    /// A name for a factor: `Lat` for the block of u_y, `Lon` for the block of u_x, else the
    /// state names.
    pub fn factor_name(indices: &[usize]) -> String {
        if indices == [1, 3, 5, 6, 8] {
            "Lat".into()
        } else if indices == [0, 2, 4, 7] {
            "Lon".into()
        } else {
            indices
                .iter()
                .map(|&i| STATE_NAMES[i])
                .collect::<Vec<_>>()
                .join(",")
        }
    }
}

fn symbol_vars(extra: &[&str]) -> Result<Vars> {
    Vars::new(
        std::iter::once(CHAR_VAR)
            .chain(PARAMETERS)
            .chain(extra.iter().copied())
            .chain(CONSTANT_NAMES),
    )
}

/// Builds the model of an aircraft.
///
/// ```
/// use hensel_lab::domain::Ring;
/// use hensel_lab::model::{Aircraft, ConstantSet, build_model};
/// let m = build_model(&Aircraft::paper(), ConstantSet::Paper, false).unwrap();
/// assert_eq!(m.a.ring().to_string(m.a.get(0, 0)), "-39/5000"); // −2D'
/// ```
///
/// # Errors
/// Only for internal inconsistencies (the entry table is fixed).
pub fn build_model(aircraft: &Aircraft, set: ConstantSet, symbolic: bool) -> Result<ControlModel> {
    let derived = derive_constants(aircraft);
    let constants = match set {
        ConstantSet::Paper => aircraft.printed.clone(),
        ConstantSet::Derived => derived.model.clone(),
    };
    let full_vars = symbol_vars(&[])?;
    let options = ParseOptions {
        vars: Some(full_vars.clone()),
        imaginary_unit: None,
    };
    let short_vars = if symbolic {
        full_vars.clone()
    } else {
        Vars::new(std::iter::once(CHAR_VAR).chain(PARAMETERS))?
    };
    let substitute =
        |p: MultiPoly<RationalField>, vars: &Vars| -> Result<MultiPoly<RationalField>> {
            if symbolic {
                return Ok(p);
            }
            let mut p = p;
            for (name, value) in constants.iter() {
                let i = p.vars().require(name)?;
                p = p.eval_var(i, value);
            }
            p.with_vars(vars)
        };
    let ring = MultiPolyRing::new(RationalField, short_vars.clone());
    let mut a = Matrix::zeros(ring.clone(), 9, 9);
    for (i, j, text) in A_ENTRIES {
        let p = parse_with(text, &RationalField, &options)?;
        a.set(i - 1, j - 1, substitute(p, &short_vars)?);
    }
    // b: its own variable list
    let b_extra: Vec<&str> = B_PARAMETERS
        .iter()
        .chain(B_CONSTANTS.iter())
        .copied()
        .collect();
    let b_full = symbol_vars(&b_extra)?;
    let b_opts = ParseOptions {
        vars: Some(b_full.clone()),
        imaginary_unit: None,
    };
    let b_short = if symbolic {
        b_full.clone()
    } else {
        Vars::new(PARAMETERS.iter().chain(B_PARAMETERS.iter()).copied())?
    };
    let mut b = Vec::with_capacity(9);
    for text in B_ENTRIES {
        let mut p = parse_with(text, &RationalField, &b_opts)?;
        if !symbolic {
            for (name, value) in &derived.b_constants {
                let i = p.vars().require(name)?;
                p = p.eval_var(i, value);
            }
        }
        b.push(substitute(p, &b_short)?);
    }
    Ok(ControlModel {
        aircraft: aircraft.name.clone(),
        constant_set: set,
        symbolic,
        constants,
        derived,
        printed: aircraft.printed.clone(),
        a,
        b,
    })
}

/// `C(X) = det(X·I − A)/X` with its block factorisation ([`charpoly_q`] on each block).
///
/// # Errors
/// [`Error::NotDivisible`] if `det(X·I − A)` has no factor X (impossible for this model's
/// structure, but a user's file could break it only by changing that structure).
pub fn model_charpoly(model: &ControlModel) -> Result<ModelCharpoly> {
    let (structure, blocks) = charpoly_by_blocks_with(&model.a, charpoly_q)?;
    let x = MultiPoly::var(RationalField, model.a.ring().vars().clone(), CHAR_VAR)?;
    let mut factors = Vec::with_capacity(blocks.len());
    let mut removed = false;
    for block in blocks {
        let mut p = MultiPoly::from_univariate(0, &block.charpoly)?;
        if !removed && p.eval_var(0, &Rational::new()).is_zero() {
            p = p.exact_div(&x, &crate::domain::ZeroTest::EXACT)?;
            removed = true;
        }
        factors.push((block.indices, p));
    }
    if !removed {
        return Err(Error::NotDivisible(
            "det(X·I − A) has no factor X, so C = det(X·I − A)/X is not a polynomial".into(),
        ));
    }
    let ring = model.a.ring();
    let c = factors.iter().fold(ring.one(), |acc, (_, f)| acc.mul(f));
    Ok(ModelCharpoly {
        c,
        factors,
        structure,
    })
}
