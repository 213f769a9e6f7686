//! `grid/manifest.json`: what a set of counterfactual decks is — the case it
//! came from, its seat-back contacts and severity, and for each deck its
//! parameters and the values it changes.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::counterfactual::{Change, Severity};
use crate::RerunError;

pub const FILE: &str = "manifest.json";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// `atb-audit 0.1.0`.
    pub tool: String,
    /// The `.aou` the decks were regenerated from.
    pub source: String,
    pub format: atb_deck::DeckFormat,
    /// The decks' file stem (ATB's answers 4 and 5: deck and output name).
    pub stem: String,
    /// Units of the case (A.3): length, force, time.
    pub units: [String; 3],
    /// The regenerated original deck, relative to the grid directory.
    pub original: String,
    /// The seat-back contacts whose law the decks replace.
    pub seat_back_contacts: Vec<String>,
    /// The case's own severity, when the grid varies it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub severity: Option<Severity>,
    /// The case's own backrest stiffnesses, lb/in (modelled, F1 alone, measured).
    pub backrest_lb_in: CaseBackrest,
    /// The rod model's three weights (lb, top to bottom), for the prediction.
    pub rod_weights_lb: [f64; 3],
    /// Whether the decks turn the seat-back rate terms off.
    pub rate_terms_off: bool,
    /// What the regenerated deck could not take from the echo.
    pub defaults: Vec<atb_deck::echo::Defaulted>,
    pub runs: Vec<Run>,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct CaseBackrest {
    pub modeled: Option<f64>,
    pub f1_only: Option<f64>,
    pub measured: Option<f64>,
}

/// One deck of the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Run {
    pub name: String,
    /// Its directory, relative to the grid directory.
    pub dir: String,
    /// The deck, relative to the grid directory.
    pub deck: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_lb_in: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dv_mph: Option<f64>,
    /// The factor applied to the crash's velocities (1 without a Δv).
    pub scale: f64,
    pub changes: Vec<Change>,
}

impl Manifest {
    pub fn read(dir: &Path) -> Result<Manifest, RerunError> {
        let p = dir.join(FILE);
        let text = std::fs::read_to_string(&p).map_err(|e| RerunError::io(&p, e))?;
        serde_json::from_str(&text).map_err(|e| RerunError::Manifest {
            file: p.display().to_string(),
            message: e.to_string(),
        })
    }

    /// The output a run writes (`dir/stem.aou`).
    pub fn output(&self, run: &Run) -> String {
        format!("{}/{}.aou", run.dir, self.stem)
    }
}
