//! # atb-checks: the audit of an ATB run
//!
//! [`audit`] takes a file read by `atb-aou` and returns a [`Checklist`]:
//! ordered [`Item`]s with a stable `id`, a [`Status`], a summary, the
//! [`Evidence`] they rest on (values with units and the page/line they came
//! from) and a rationale. One module per check under [`checks`]; every
//! threshold is in [`Thresholds`] (defaults, or a TOML file).
//!
//! ```
//! let bytes = include_bytes!("../../../fixtures/minimal.aou");
//! let file = atb_aou::read(bytes)?;
//! let list = atb_checks::audit(&file, &atb_checks::Options::default());
//! let dv = list.item("pulse.delta_v").expect("pulse check");
//! assert_eq!(dv.status, atb_checks::Status::Pass);
//! assert!(dv.evidence.iter().all(|e| e.span.line > 0));
//! # Ok::<(), atb_aou::ReadError>(())
//! ```

pub mod case_kind;
pub mod case_model;
pub mod checklist;
pub mod checks;
pub mod fingerprint;
pub mod surface;
pub mod thresholds;
pub mod units;

pub use checklist::{Checklist, Evidence, Finding, Item, Status, Value};
pub use thresholds::{ConfigError, Thresholds};

use atb_aou::AouFile;

/// What the user tells the audit beyond the file.
#[derive(Debug, Clone, Default)]
pub struct Options {
    pub thresholds: Thresholds,
    /// The Δv the case claims, in m/s (parse with [`units::parse_speed_m_s`]).
    pub claimed_dv_m_s: Option<f64>,
    /// File name for the checklist.
    pub file_name: String,
}

/// Everything a check may look at.
pub struct Ctx<'a> {
    pub file: &'a AouFile,
    pub t: &'a Thresholds,
    pub conv: units::Conv,
    pub claimed_dv_m_s: Option<f64>,
}

/// Run every check, in checklist order.
pub fn audit(file: &AouFile, opts: &Options) -> Checklist {
    let ctx = Ctx {
        file,
        t: &opts.thresholds,
        conv: units::Conv::new(&file.header.units),
        claimed_dv_m_s: opts.claimed_dv_m_s,
    };
    let items = checks::ALL
        .iter()
        .map(|check| {
            let mut item = check(&ctx);
            item.shorten(checklist::SUMMARY_MAX);
            item
        })
        .collect();
    Checklist {
        file: opts.file_name.clone(),
        companion_files: file.companions.iter().map(|c| c.file.clone()).collect(),
        items,
        thresholds: opts.thresholds.clone(),
    }
}
