//! Everything a report shows, computed once: the checklist, the rod-model
//! sweep for the case's masses and backrest, and the reconstruction of every
//! printed contact force.

use atb_aou::AouFile;
use atb_checks::case_model::mass_split;
use atb_checks::{Checklist, Options};
use atb_dynamics::reconstruct::Reconstruction;
use atb_dynamics::sweep::{run_point, sweep, SweepResult, SweepSpec};

/// A printed contact force and its reconstruction.
pub struct ContactRecon {
    pub label: String,
    pub unit: u32,
    pub item: usize,
    pub time_ms: Vec<f64>,
    pub deflection: Vec<f64>,
    pub printed: Vec<f64>,
    pub result: Reconstruction,
}

/// The rod-model view of the case.
pub struct CaseSweep {
    pub weights: [f64; 3],
    pub sweep: SweepResult,
    pub modeled_k: Option<f64>,
    pub measured_k: Option<f64>,
    /// (Δv, amplification modeled/measured) over the sweep's Δv values.
    pub predicted: Vec<(f64, f64)>,
}

pub struct Analysis {
    /// File name as given (for titles).
    pub name: String,
    /// The file's lines as printed (for the cited-lines appendix).
    pub source_lines: Vec<String>,
    pub file: AouFile,
    pub checklist: Checklist,
    pub sweep: Option<CaseSweep>,
    /// How the crash is delivered (the case summary's line).
    pub delivery: atb_checks::case_kind::Delivery,
    /// Why there is no sweep, when there is none (said in the report).
    pub sweep_absent: Option<String>,
    pub reconstructions: Vec<ContactRecon>,
    /// "Re-run it": the counterfactual commands for this case and, when a
    /// grid directory was given, its results.
    pub rerun: Rerun,
}

/// What the report says about re-running the case in ATB.
#[derive(Debug, Clone, Default)]
pub struct Rerun {
    /// (what it does, the command line).
    pub commands: Vec<(String, String)>,
    /// Why some re-runs do not apply to this case.
    pub notes: Vec<String>,
    pub grid: Option<atb_rerun::grid::GridResult>,
}

/// The re-run commands that apply to this case.
pub fn rerun(file: &AouFile, name: &str, t: &atb_checks::Thresholds) -> Rerun {
    let mut r = Rerun::default();
    let backrest = !atb_rerun::counterfactual::seat_back(file, &[], t).is_empty();
    let severity = atb_rerun::counterfactual::severity(file);
    if !backrest {
        r.notes.push("no plane title names a seat back, so there is no backrest law to replace (name the planes with --planes if one is)".into());
    }
    match &severity {
        Ok(s) => r.notes.push(format!(
            "a Δv grid scales the crash through {} (the case's own {:.2} mph)",
            s.carried_by, s.dv_mph
        )),
        Err(e) => r.notes.push(format!("no Δv grid: {e}")),
    }
    r.commands = crate::rerun::commands(name, backrest, severity.is_ok());
    r
}

/// Inches, pounds, seconds: the rod model works in the corpus units; a case
/// in other units gets no sweep (said in the report).
fn is_in_lb_s(f: &AouFile) -> bool {
    let u = &f.header.units;
    u.length.starts_with("IN") && u.mass.starts_with("LB") && u.time.starts_with("SEC")
}

pub fn analyse(file: AouFile, source: &[u8], name: &str, opts: &Options) -> Analysis {
    let source_lines = atb_aou::text::split_lines(source)
        .iter()
        .map(|l| l.to_text())
        .collect();
    let checklist = atb_checks::audit(&file, opts);
    let reconstructions = reconstructions(&file);
    let conv = atb_checks::units::Conv::new(&file.header.units);
    let fit = if !is_in_lb_s(&file) {
        Err(
            "the rod model works in inches, pounds and seconds, and this file uses other units"
                .to_string(),
        )
    } else {
        atb_checks::case_model::rod_model_fit(&file, &opts.thresholds, &conv)
    };
    let delivery = atb_checks::case_kind::delivery(&file, &conv);
    let (sweep, sweep_absent) = match fit {
        Ok(()) => (case_sweep(&file, opts), None),
        Err(why) => (None, Some(why)),
    };
    let rerun = rerun(&file, name, &opts.thresholds);
    Analysis {
        name: name.to_string(),
        source_lines,
        file,
        checklist,
        delivery,
        sweep,
        sweep_absent,
        rerun,
        reconstructions,
    }
}

fn reconstructions(f: &AouFile) -> Vec<ContactRecon> {
    atb_checks::case_model::reconstruct_printed_contacts(f)
        .into_iter()
        .map(|(pc, result)| ContactRecon {
            label: pc.label,
            unit: pc.unit,
            item: pc.item,
            time_ms: pc.time_ms,
            deflection: pc.deflection,
            printed: pc.printed,
            result,
        })
        .collect()
}

const G: f64 = 386.088;

fn case_sweep(f: &AouFile, opts: &Options) -> Option<CaseSweep> {
    let (w, _) = mass_split(f);
    let weights = if w.iter().all(|x| *x > 0.0) {
        w
    } else {
        [67.3, 6.2, 78.7]
    };
    let t = &opts.thresholds;
    let spec = SweepSpec::paper_grid(weights.iter().map(|x| x / G).collect(), G);
    let result = sweep(&spec);
    let bs = atb_checks::case_model::backrest_stiffness(f, t);
    let (modeled, measured) = (bs.modeled, bs.measured);
    let predicted = match (modeled, measured) {
        (Some(a), Some(b)) if b > 0.0 => spec
            .dvs
            .iter()
            .map(|dv| {
                let sa = run_point(&spec, a, *dv).peak_shear;
                let sb = run_point(&spec, b, *dv).peak_shear;
                (*dv, if sb > 0.0 { sa / sb } else { f64::NAN })
            })
            .collect(),
        _ => Vec::new(),
    };
    Some(CaseSweep {
        weights,
        sweep: result,
        modeled_k: modeled,
        measured_k: measured,
        predicted,
    })
}
