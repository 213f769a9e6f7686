//! Page 1 banner and Cards A: program version, date, run description,
//! units, gravity, integration control and the NPRT print-control array.

use serde::{Deserialize, Serialize};

use crate::Span;

/// The units printed on card A.3, as printed (trimmed): e.g. `IN.`, `LB.`, `SEC.`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Units {
    pub length: String,
    pub mass: String,
    pub time: String,
}

/// Banner and Cards A.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// Version from the banner line, e.g. `5.3.1`.
    pub program_version: String,
    /// The banner line as printed, e.g. `PROGRAM ATB  Version 5.3.1  (July 10, 2004    )`.
    pub program_line: String,
    pub program_span: Span,
    /// Card A.1 date field (12 characters, trimmed).
    pub date: String,
    /// The two run-description lines of card A.1.
    pub description: [String; 2],
    /// Lines of the two run-description lines.
    #[serde(default)]
    pub description_spans: [Span; 2],
    pub units: Units,
    /// Gravity vector in UNITL/UNITT².
    pub gravity: [f64; 3],
    /// G in UNITL/UNITT² (ATB sets it to |gravity| when the card gives 0).
    pub g: f64,
    pub ndint: i64,
    pub nsteps: i64,
    /// Output interval DT, in UNITT.
    pub dt: f64,
    /// Initial, largest and smallest integrator step, in UNITT.
    pub h0: f64,
    pub hmax: f64,
    pub hmin: f64,
    /// NPRT(1..=36) print-control array.
    pub nprt: Vec<i64>,
    /// Span of the `Cards A` line.
    pub span: Span,
    pub units_span: Span,
    pub integration_span: Span,
    pub nprt_span: Span,
}

impl Header {
    /// Run length NSTEPS·DT in UNITT.
    pub fn run_length(&self) -> f64 {
        self.nsteps as f64 * self.dt
    }

    /// NPRT(k), 1-based as in the ATB documentation.
    pub fn nprt(&self, k: usize) -> Option<i64> {
        k.checked_sub(1).and_then(|i| self.nprt.get(i)).copied()
    }
}

impl Units {
    /// Factor from the file's force unit (the unit of B.2 weights) to
    /// pounds-force, for thresholds stated in lb. `None` for a unit we do not know.
    pub fn force_to_lbf(&self) -> Option<f64> {
        force_n(&self.mass).map(|n| n / force_n("LB").unwrap_or(1.0))
    }

    /// Factor from the file's length unit to inches.
    pub fn length_to_in(&self) -> Option<f64> {
        length_m(&self.length).map(|m| m / 0.0254)
    }
}

/// Metres per unit of length, as ATB prints the unit (`IN.`, `FT.`, `M.`, `CM.`, `MM.`).
pub fn length_m(unit: &str) -> Option<f64> {
    match unit
        .trim()
        .trim_end_matches('.')
        .to_ascii_uppercase()
        .as_str()
    {
        "IN" | "INCH" | "INCHES" => Some(0.0254),
        "FT" | "FEET" => Some(0.3048),
        "M" | "METER" | "METERS" => Some(1.0),
        "CM" => Some(0.01),
        "MM" => Some(0.001),
        _ => None,
    }
}

/// Seconds per unit of time (`SEC.`, `MSEC.`).
pub fn time_s(unit: &str) -> Option<f64> {
    match unit
        .trim()
        .trim_end_matches('.')
        .to_ascii_uppercase()
        .as_str()
    {
        "SEC" | "S" => Some(1.0),
        "MSEC" | "MS" => Some(0.001),
        _ => None,
    }
}

/// Newtons per unit of force (ATB's UNITM is the force unit: `LB.`, `N.`).
pub fn force_n(unit: &str) -> Option<f64> {
    match unit
        .trim()
        .trim_end_matches('.')
        .to_ascii_uppercase()
        .as_str()
    {
        "LB" | "LBS" | "LBF" => Some(4.448_221_615_260_5),
        "N" => Some(1.0),
        "KN" => Some(1000.0),
        "KG" | "KGF" => Some(9.806_65),
        _ => None,
    }
}
