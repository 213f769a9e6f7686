//! Reading a grid back: each run's output beside its deck, the peak lumbar
//! A-P shear it printed (H.9, the joint from LT to CT), whether it finished
//! and converged, and the rod model's prediction for the same point — the
//! paper's Table 1, its iso-shear contours and amplification, from ATB
//! itself.

use std::path::Path;

use atb_checks::checklist::fmt_num;
use atb_checks::checks::joint_lumbar_shear::peak_lumbar_shear;
use atb_dynamics::sweep::{contours, ContourLine, SweepCell, SweepSpec};
use serde::{Deserialize, Serialize};

use crate::counterfactual::mph_to_in_s;
use crate::manifest::{Manifest, Run};
use crate::runner::RunOutcome;
use crate::RerunError;

/// What became of one deck.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// The run printed its elapsed CPU time and no convergence failure.
    Completed,
    /// It completed, but the integrator reported convergence failures: its
    /// numbers need the step checked before they are quoted.
    NotConverged,
    /// It stopped early, timed out, or left no readable output.
    Failed,
    /// There is no output yet.
    NotRun,
}

impl RunStatus {
    pub fn label(self) -> &'static str {
        match self {
            RunStatus::Completed => "completed",
            RunStatus::NotConverged => "did not converge",
            RunStatus::Failed => "failed",
            RunStatus::NotRun => "not run",
        }
    }
}

/// One grid point's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridRun {
    pub name: String,
    pub k_lb_in: Option<f64>,
    pub dv_mph: Option<f64>,
    pub status: RunStatus,
    /// Why it failed, or what is odd about it.
    pub note: String,
    /// |peak| of the printed lumbar A-P force, lb.
    pub peak_shear_lb: Option<f64>,
    /// The signed printed value at the peak, in the file's force unit.
    pub printed_peak: Option<f64>,
    pub time_ms: Option<f64>,
    /// `k100-dv8/sledout.aou, page 35, line 1350`.
    pub cite: Option<String>,
    pub convergence_failures: usize,
    /// The rod model's peak shear at the same point (closing speed, no
    /// friction), lb.
    pub rod_shear_lb: Option<f64>,
}

/// The amplification of the shear of the stiffest grid column over each
/// stiffness, at each Δv: from ATB, and from the rod model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Amplification {
    pub k_lb_in: f64,
    pub dv_mph: f64,
    pub atb: Option<f64>,
    pub rod: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct GridResult {
    pub manifest: Manifest,
    pub runs: Vec<GridRun>,
    /// Grid axes, sorted (lb/in, mph).
    pub ks: Vec<f64>,
    pub dvs: Vec<f64>,
    pub reference_k: Option<f64>,
    pub amplification: Vec<Amplification>,
    /// Iso-shear lines (Δv in mph, k in lb/in) at `levels` (lb): from ATB
    /// only when every point has a value.
    pub levels: Vec<f64>,
    pub contours_atb: Vec<ContourLine>,
    pub contours_rod: Vec<ContourLine>,
    /// Why the ATB contours are missing, if they are.
    pub contours_atb_absent: Option<String>,
}

impl GridResult {
    pub fn at(&self, k: f64, dv: f64) -> Option<&GridRun> {
        self.runs
            .iter()
            .find(|r| r.k_lb_in == Some(k) && r.dv_mph == Some(dv))
    }
}

const LBF_N: f64 = 4.448_221_615_260_5;
const G_IN_S2: f64 = 386.088;

/// Read the grid in `dir`.
pub fn ingest(dir: &Path) -> Result<GridResult, RerunError> {
    let manifest = Manifest::read(dir)?;
    let t = atb_checks::Thresholds::default();
    let mut runs: Vec<GridRun> = manifest
        .runs
        .iter()
        .map(|r| read_run(dir, &manifest, r, &t))
        .collect();
    let mut ks: Vec<f64> = manifest.runs.iter().filter_map(|r| r.k_lb_in).collect();
    ks.sort_by(f64::total_cmp);
    ks.dedup();
    let mut dvs: Vec<f64> = manifest.runs.iter().filter_map(|r| r.dv_mph).collect();
    dvs.sort_by(f64::total_cmp);
    dvs.dedup();
    let reference_k = ks.last().copied();
    // The rod model on the same grid (in, lb, s).
    let w = manifest.rod_weights_lb;
    let rod = if w.iter().all(|x| *x > 0.0) && !ks.is_empty() && !dvs.is_empty() {
        let spec = SweepSpec {
            masses: w.iter().map(|x| x / G_IN_S2).collect(),
            ks: ks.clone(),
            dvs: dvs.iter().map(|d| mph_to_in_s(*d)).collect(),
            reference_k: reference_k.unwrap_or(1000.0),
            ..SweepSpec::paper_grid(vec![], G_IN_S2)
        };
        Some(atb_dynamics::sweep::sweep(&spec))
    } else {
        None
    };
    if let Some(rod) = &rod {
        for r in &mut runs {
            if let (Some(k), Some(dv)) = (r.k_lb_in, r.dv_mph) {
                let dv_in = mph_to_in_s(dv);
                r.rod_shear_lb = rod
                    .table
                    .iter()
                    .find(|c| c.k == k && (c.dv - dv_in).abs() < 1e-9)
                    .map(|c| c.peak_shear);
            }
        }
    }
    let value = |k: f64, dv: f64, rod: bool| {
        runs.iter()
            .find(|r| r.k_lb_in == Some(k) && r.dv_mph == Some(dv))
            .and_then(|r| {
                if rod {
                    r.rod_shear_lb
                } else {
                    r.peak_shear_lb.filter(|_| r.status != RunStatus::Failed)
                }
            })
    };
    let mut amplification = Vec::new();
    if let Some(kr) = reference_k {
        for &k in &ks {
            for &dv in &dvs {
                let ratio = |rod: bool| match (value(kr, dv, rod), value(k, dv, rod)) {
                    (Some(a), Some(b)) if b > 0.0 => Some(a / b),
                    _ => None,
                };
                amplification.push(Amplification {
                    k_lb_in: k,
                    dv_mph: dv,
                    atb: ratio(false),
                    rod: ratio(true),
                });
            }
        }
    }
    // Round levels over ATB's range and over the rod model's; each source
    // draws the levels inside its own range, and a level both reach compares
    // them directly.
    let atb_peaks: Vec<f64> = runs.iter().filter_map(|r| r.peak_shear_lb).collect();
    let rod_peaks: Vec<f64> = runs.iter().filter_map(|r| r.rod_shear_lb).collect();
    let mut levels = nice_levels(&atb_peaks);
    levels.extend(nice_levels(&rod_peaks));
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    let within = |cells: &[SweepCell]| -> Vec<f64> {
        let lo = cells
            .iter()
            .map(|c| c.peak_shear)
            .fold(f64::INFINITY, f64::min);
        let hi = cells.iter().map(|c| c.peak_shear).fold(0.0, f64::max);
        levels
            .iter()
            .copied()
            .filter(|l| *l > lo && *l < hi)
            .collect()
    };
    let cells = |rod: bool| -> Vec<SweepCell> {
        ks.iter()
            .flat_map(|k| dvs.iter().map(move |dv| (*k, *dv)))
            .filter_map(|(k, dv)| value(k, dv, rod).map(|s| cell(k, dv, s)))
            .collect()
    };
    let complete = cells(false).len() == ks.len() * dvs.len();
    let (contours_atb, contours_atb_absent) = if complete && ks.len() > 1 && dvs.len() > 1 {
        let c = cells(false);
        (contours(&dvs, &ks, &c, &within(&c)), None)
    } else if ks.len() < 2 || dvs.len() < 2 {
        (
            vec![],
            Some("contours need at least two stiffnesses and two Δv values".into()),
        )
    } else {
        let missing = ks.len() * dvs.len() - cells(false).len();
        (vec![], Some(format!("{missing} grid point(s) have no usable ATB result, so the ATB contours are not drawn")))
    };
    let contours_rod = if rod.is_some() {
        let c = cells(true);
        contours(&dvs, &ks, &c, &within(&c))
    } else {
        vec![]
    };
    Ok(GridResult {
        manifest,
        runs,
        ks,
        dvs,
        reference_k,
        amplification,
        levels,
        contours_atb,
        contours_rod,
        contours_atb_absent,
    })
}

fn cell(k: f64, dv: f64, s: f64) -> SweepCell {
    SweepCell {
        k,
        dv,
        peak_shear: s,
        peak_total_contact_force: 0.0,
        c_max: 0.0,
    }
}

/// Up to five round levels inside the range of `values`.
pub fn nice_levels(values: &[f64]) -> Vec<f64> {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(0.0, f64::max);
    if hi.is_nan() || hi <= 0.0 || !lo.is_finite() {
        return vec![];
    }
    let step = (hi - lo) / 5.0;
    if step <= 0.0 {
        return vec![hi];
    }
    let mag = 10f64.powf(step.log10().floor());
    let nice = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= step)
        .unwrap_or(10.0 * mag);
    let first = (lo / nice).ceil() * nice;
    (0..5)
        .map(|i| first + nice * i as f64)
        .filter(|l| *l < hi)
        .collect()
}

fn read_run(dir: &Path, m: &Manifest, run: &Run, t: &atb_checks::Thresholds) -> GridRun {
    let mut out = GridRun {
        name: run.name.clone(),
        k_lb_in: run.k_lb_in,
        dv_mph: run.dv_mph,
        status: RunStatus::NotRun,
        note: String::new(),
        peak_shear_lb: None,
        printed_peak: None,
        time_ms: None,
        cite: None,
        convergence_failures: 0,
        rod_shear_lb: None,
    };
    let rel = m.output(run);
    let path = dir.join(&rel);
    let outcome = RunOutcome::read(&dir.join(&run.dir));
    if !path.exists() {
        match outcome {
            Some(o) if o.timed_out => {
                out.status = RunStatus::Failed;
                out.note = format!(
                    "ATB was stopped after {} s (the time limit) and left no output",
                    fmt_num(o.seconds)
                );
            }
            Some(o) => {
                out.status = RunStatus::Failed;
                out.note = format!("ATB exited with {} and left no {rel}", o.exit_text());
            }
            None => out.note = format!("no output {rel} yet"),
        }
        return out;
    }
    let file = match atb_aou::read_path(&path) {
        Ok(f) => f,
        Err(e) => {
            out.status = RunStatus::Failed;
            out.note = format!("the output could not be read: {e}");
            return out;
        }
    };
    out.convergence_failures = file.diagnostics.convergence_failures.len();
    let to_lb = atb_checks::units::force_n(&file.header.units.mass).unwrap_or(LBF_N) / LBF_N;
    match peak_lumbar_shear(&file, t) {
        Ok(p) => {
            out.peak_shear_lb = Some(p.value.abs() * to_lb);
            out.printed_peak = Some(p.value);
            out.time_ms = Some(p.time_ms);
            out.cite = Some(format!("{rel}, {}", file.cite(p.span)));
        }
        Err(why) => out.note = why.to_string(),
    }
    let timed_out = outcome.as_ref().is_some_and(|o| o.timed_out);
    if file.cpu.is_none() || timed_out {
        out.status = RunStatus::Failed;
        let last = file
            .time_histories
            .iter()
            .filter_map(|s| s.time_ms.last())
            .copied()
            .fold(f64::NAN, f64::max);
        let why = if timed_out {
            "stopped at the time limit"
        } else {
            "no elapsed-CPU page: the run stopped early"
        };
        out.note = if last.is_finite() {
            format!("{why}; its histories end at {} ms", fmt_num(last))
        } else {
            why.to_string()
        };
    } else if out.convergence_failures > 0 {
        out.status = RunStatus::NotConverged;
        let first = file.diagnostics.convergence_failures.first();
        out.note = format!(
            "{} convergence failure(s){}",
            out.convergence_failures,
            first
                .map(|c| format!(
                    ", the first at {} s on {} ({})",
                    fmt_num(c.time_s),
                    c.segment,
                    file.cite(c.span)
                ))
                .unwrap_or_default()
        );
    } else {
        out.status = RunStatus::Completed;
    }
    out
}
