//! Every threshold a check uses, in one place, with defaults; a TOML file
//! (`--config audit.toml`) overrides any of them. Stiffness limits are in
//! lb/in and rates in in/s; checks convert them to the file's units.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Thresholds {
    /// The subject's weight and stature against the description: pass
    /// within these fractions, warn beyond.
    pub subject_weight_tolerance: f64,
    pub subject_height_tolerance: f64,
    /// A contact open by less than this at t = 0 is listed with the
    /// deflected ones (in).
    pub initial_gap_in: f64,
    /// Claimed Δv: warn beyond this fraction of the claim, fail beyond `claimed_dv_fail`.
    pub claimed_dv_warn: f64,
    pub claimed_dv_fail: f64,
    /// Seat back, headrest and seat cushion stiffness limits (lb/in).
    pub stiffness_warn_lb_in: f64,
    pub stiffness_fail_lb_in: f64,
    /// Deflection range checked when no time history says what the run reached (in).
    pub stiffness_default_range_in: f64,
    /// A slope that grows by more than this factor from one table segment to
    /// the next marks a measured range followed by extrapolation.
    pub slope_jump_factor: f64,
    /// Rates at which the combined law is evaluated (in/s).
    pub rates_in_s: Vec<f64>,
    /// Deflections at which effective secant stiffness is reported (in).
    pub secant_deflections_in: Vec<f64>,
    /// Fail when the rate terms exceed the static term by this factor.
    pub rate_dominance_factor: f64,
    /// A rate factor peaks "at a low rate" below this rate (in/s) ...
    pub rate_shape_low_rate_in_s: f64,
    /// ... and "falls back to ~0" below this fraction of its peak.
    pub rate_shape_near_zero: f64,
    /// Warn above this many integrator convergence failures.
    pub convergence_warn: usize,
    /// Joint whose A-P force is the lumbar shear (B.3 index); default: the
    /// joint joining the first LT to the first CT.
    pub lumbar_joint: Option<i64>,
    /// Surface kinds by plane name (substring, case-insensitive), overriding
    /// the name rules: e.g. `"BACK PANEL" = "seat_back"`, `"FLOOR" = "rigid"`.
    pub surfaces: std::collections::BTreeMap<String, String>,
    /// Surface kinds whose stiffness is checked.
    pub checked_surfaces: Vec<String>,
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds {
            subject_weight_tolerance: 0.02,
            subject_height_tolerance: 0.02,
            initial_gap_in: 0.05,
            claimed_dv_warn: 0.10,
            claimed_dv_fail: 0.25,
            stiffness_warn_lb_in: 300.0,
            stiffness_fail_lb_in: 1000.0,
            stiffness_default_range_in: 2.0,
            slope_jump_factor: 3.0,
            rates_in_s: vec![0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 150.0, 200.0],
            secant_deflections_in: vec![0.25, 0.5, 0.9, 1.0, 2.0],
            rate_dominance_factor: 10.0,
            rate_shape_low_rate_in_s: 20.0,
            rate_shape_near_zero: 0.1,
            convergence_warn: 10,
            lumbar_joint: None,
            surfaces: Default::default(),
            checked_surfaces: vec!["seat_back".into(), "headrest".into(), "seat_cushion".into()],
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("{0}: {1}")]
    Io(String, String),
    #[error("{0}: {1}")]
    Toml(String, String),
}

impl Thresholds {
    pub fn from_toml(text: &str, name: &str) -> Result<Self, ConfigError> {
        toml::from_str(text)
            .map_err(|e| ConfigError::Toml(name.into(), e.to_string().replace('\n', " ")))
    }

    pub fn from_path(p: &std::path::Path) -> Result<Self, ConfigError> {
        let text = std::fs::read_to_string(p)
            .map_err(|e| ConfigError::Io(p.display().to_string(), e.to_string()))?;
        Self::from_toml(&text, &p.display().to_string())
    }
}
