//! `atb-audit rod`, `sweep` and `reconstruct`: the simplified dynamics.

use std::io::Write;
use std::path::Path;

use atb_checks::case_model::{backrest_contacts, mass_split};
use atb_checks::units::{parse_speed_m_s, MPH_PER_M_S};
use atb_dynamics::law::ContactLaw;
use atb_dynamics::model::RodModel;
use atb_dynamics::pulse::Pulse;
use atb_dynamics::sweep::{sweep, Drive, SweepSpec};
use serde::Serialize;

use crate::Fatal;

#[derive(Clone, Copy, clap::ValueEnum, PartialEq)]
pub enum OutFormat {
    Text,
    Json,
    Csv,
}

/// The rod model works in inches, pounds (force) and seconds, like the
/// corpus files; G converts weights to masses.
pub const G_IN_S2: f64 = 386.088;
const IN_PER_M: f64 = 1.0 / 0.0254;

fn split_unit(s: &str) -> (f64, String) {
    let t = s.trim();
    let at = t
        .find(|c: char| {
            !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')
        })
        .unwrap_or(t.len());
    (
        t[..at].trim().parse().unwrap_or(f64::NAN),
        t[at..].trim().to_ascii_lowercase().replace(' ', ""),
    )
}

/// `100lb/in`, `17500N/m`, `17.5N/mm` → lb/in.
pub fn parse_stiffness(s: &str) -> Result<f64, Fatal> {
    let (v, u) = split_unit(s);
    let f = match u.as_str() {
        "" | "lb/in" | "lbf/in" => 1.0,
        "n/m" => 1.0 / 175.126_835_2,
        "n/mm" => 1000.0 / 175.126_835_2,
        "kn/m" => 1000.0 / 175.126_835_2,
        _ => {
            return Err(Fatal(format!(
                "{s:?}: unknown stiffness unit (use lb/in, N/mm, N/m)"
            )))
        }
    };
    if !v.is_finite() || v <= 0.0 {
        return Err(Fatal(format!(
            "{s:?}: expected a positive stiffness, e.g. 100lb/in"
        )));
    }
    Ok(v * f)
}

/// `50lb`, `220N`, `22.7kg` (weight) → lb.
pub fn parse_weight(s: &str) -> Result<f64, Fatal> {
    let (v, u) = split_unit(s);
    let f = match u.as_str() {
        "" | "lb" | "lbs" | "lbf" => 1.0,
        "n" => 1.0 / 4.448_221_615_260_5,
        "kg" => 2.204_622_621_8,
        _ => return Err(Fatal(format!("{s:?}: unknown weight unit (use lb, N, kg)"))),
    };
    if !v.is_finite() || v < 0.0 {
        return Err(Fatal(format!("{s:?}: expected a weight, e.g. 50lb")));
    }
    Ok(v * f)
}

/// A speed → in/s.
pub fn parse_speed_in_s(s: &str) -> Result<f64, Fatal> {
    parse_speed_m_s(s).map(|v| v * IN_PER_M).map_err(Fatal)
}

/// `half-sine:100ms`, `triangle:80ms`.
pub fn parse_pulse(s: &str, dv: f64) -> Result<Pulse, Fatal> {
    let (kind, dur) = s.split_once(':').ok_or_else(|| {
        Fatal(format!(
            "--pulse {s:?}: expected half-sine:100ms or triangle:100ms"
        ))
    })?;
    let (v, u) = split_unit(dur);
    let d = match u.as_str() {
        "ms" => v / 1000.0,
        "s" => v,
        _ => return Err(Fatal(format!("--pulse {s:?}: duration needs ms or s"))),
    };
    match kind {
        "half-sine" | "halfsine" => Ok(Pulse::HalfSine { dv, duration: d }),
        "triangle" => Ok(Pulse::Triangle { dv, duration: d }),
        _ => Err(Fatal(format!(
            "--pulse {s:?}: unknown shape (half-sine, triangle)"
        ))),
    }
}

#[derive(Serialize)]
struct RodOut {
    k_lb_in: f64,
    dv_in_s: f64,
    dv_mph: f64,
    weights_lb: Vec<f64>,
    mu: f64,
    drive: String,
    coupled: bool,
    peak_total_contact_force: f64,
    c_max: f64,
    time_of_peak: f64,
    peak_joint_forces: Vec<atb_dynamics::model::JointPeak>,
    /// The appendix bound for the same inputs (closing speed, rigid).
    appendix_bound_f23: f64,
    step_s: f64,
}

#[allow(clippy::too_many_arguments)]
pub fn rod(
    k: &str,
    dv: &str,
    masses: Option<&str>,
    mu: f64,
    pulse: Option<&str>,
    coupled: Option<&str>,
    format: OutFormat,
    out: &mut dyn Write,
) -> Result<u8, Fatal> {
    let k = parse_stiffness(k)?;
    let dv_in = parse_speed_in_s(dv)?;
    let weights: Vec<f64> = match masses {
        Some(m) => m.split(',').map(parse_weight).collect::<Result<_, _>>()?,
        None => vec![67.3, 6.2, 78.7],
    };
    if weights.len() < 2 {
        return Err(Fatal(
            "--masses needs at least two weights, top to bottom".into(),
        ));
    }
    let (pulse, closing, drive) = match pulse {
        Some(p) => (parse_pulse(p, dv_in)?, 0.0, p.to_string()),
        None => (Pulse::None, dv_in, "closing speed".to_string()),
    };
    let coupling = match coupled {
        Some(spec) => {
            let (ks, cs) = spec.split_once(',').unwrap_or((spec, "0"));
            let kj = parse_stiffness(ks)?;
            let cj: f64 = cs.trim().trim_end_matches("lb.s/in").parse().map_err(|_| {
                Fatal(format!(
                    "--coupled {spec:?}: expected STIFFNESS,DAMPING e.g. 5000lb/in,2"
                ))
            })?;
            Some(vec![(kj, cj); weights.len() - 1])
        }
        None => None,
    };
    let masses: Vec<f64> = weights.iter().map(|w| w / G_IN_S2).collect();
    let m = RodModel {
        masses: masses.clone(),
        laws: vec![ContactLaw::linear(k); weights.len()],
        mu,
        g: G_IN_S2,
        pulse,
        closing_speed: closing,
        coupling: coupling.clone(),
        t_end: 0.3,
        step: None,
    };
    let r = m.run();
    let mt: f64 = masses.iter().sum();
    let bound = atb_dynamics::closed_form::joint_force(
        1.0 / weights.len() as f64,
        masses.last().copied().unwrap_or(0.0) / mt,
        atb_dynamics::closed_form::peak_total_force(dv_in, k, mt, weights.len()),
        mt,
        G_IN_S2,
        mu,
    );
    let o = RodOut {
        k_lb_in: k,
        dv_in_s: dv_in,
        dv_mph: dv_in * 0.0254 * MPH_PER_M_S,
        weights_lb: weights,
        mu,
        drive,
        coupled: coupling.is_some(),
        peak_total_contact_force: r.peak_total_contact_force,
        c_max: r.c_max,
        time_of_peak: r.time_of_peak,
        peak_joint_forces: r.peak_joint_forces.clone(),
        appendix_bound_f23: bound,
        step_s: r.step,
    };
    match format {
        OutFormat::Json => {
            serde_json::to_writer_pretty(&mut *out, &o)?;
            writeln!(out)?;
        }
        OutFormat::Csv => {
            let nj = r.joint_force.len();
            write!(out, "time (s),deflection (in),total contact force (lb)")?;
            for j in 1..=nj {
                write!(out, ",joint {j} force (lb)")?;
            }
            writeln!(out)?;
            for (i, t) in r.time.iter().enumerate() {
                write!(
                    out,
                    "{t},{},{}",
                    r.deflection[0].get(i).copied().unwrap_or(0.0),
                    r.total_contact_force.get(i).copied().unwrap_or(0.0)
                )?;
                for j in &r.joint_force {
                    write!(out, ",{}", j.get(i).copied().unwrap_or(0.0))?;
                }
                writeln!(out)?;
            }
        }
        OutFormat::Text => {
            writeln!(out, "rigid-rod model{}: k = {} lb/in per mass, Δv = {:.2} in/s ({:.2} mph), {}, μ = {mu}", if o.coupled { " (coupled)" } else { "" }, k, dv_in, o.dv_mph, o.drive)?;
            writeln!(out, "  weights (lb, top to bottom): {:?}", o.weights_lb)?;
            writeln!(
                out,
                "  peak total contact force {:.2} lb at {:.4} s; largest deflection {:.4} in",
                r.peak_total_contact_force, r.time_of_peak, r.c_max
            )?;
            for p in &r.peak_joint_forces {
                writeln!(
                    out,
                    "  joint {} (masses {}–{}): peak force {:.2} lb at {:.4} s",
                    p.joint,
                    p.joint,
                    p.joint + 1,
                    p.value,
                    p.time
                )?;
            }
            writeln!(
                out,
                "  appendix bound for the lowest joint (closing speed, rigid): {:.2} lb",
                bound
            )?;
        }
    }
    Ok(0)
}

fn parse_list(s: &str, f: fn(&str) -> Result<f64, Fatal>) -> Result<Vec<f64>, Fatal> {
    s.split(',').map(|x| f(x.trim())).collect()
}

#[derive(Serialize)]
struct CaseSweep {
    file: String,
    weights_lb: [f64; 3],
    backrest_contacts: Vec<String>,
    /// Effective stiffness of the case's backrest law (peak secant over rates, in the first 2 in), lb/in.
    modeled_k_lb_in: Option<f64>,
    /// The measured stiffness: F1's measured range secant, or --measured-k, lb/in.
    measured_k_lb_in: Option<f64>,
    /// Predicted amplification of the peak shear: modeled over measured (closing-speed rod).
    predicted_amplification: Option<f64>,
    /// F1 alone (rate terms left out), lb/in, and the amplification modeled over it.
    f1_only_k_lb_in: Option<f64>,
    predicted_amplification_vs_f1_only: Option<f64>,
}

#[derive(Serialize)]
struct SweepOut {
    #[serde(flatten)]
    result: atb_dynamics::sweep::SweepResult,
    dv_unit: &'static str,
    k_unit: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    case: Option<CaseSweep>,
}

#[allow(clippy::too_many_arguments)]
pub fn sweep_cmd(
    file: Option<&Path>,
    ks: Option<&str>,
    dvs: Option<&str>,
    mu: f64,
    pulse: Option<&str>,
    measured_k: Option<&str>,
    format: OutFormat,
    out: &mut dyn Write,
) -> Result<u8, Fatal> {
    let ks = match ks {
        Some(s) => parse_list(s, parse_stiffness)?,
        None => vec![50.0, 75.0, 100.0, 150.0, 200.0, 250.0, 500.0, 1000.0],
    };
    let dvs = match dvs {
        Some(s) => parse_list(s, parse_speed_in_s)?,
        None => [2.0, 4.0, 6.0, 8.0, 10.0]
            .iter()
            .map(|m| m / (0.0254 * MPH_PER_M_S))
            .collect(),
    };
    let mut weights = [67.3, 6.2, 78.7];
    let mut case = None;
    if let Some(p) = file {
        let f = atb_aou::read_path(p)?;
        let (w, _) = mass_split(&f);
        if w.iter().all(|x| *x > 0.0) {
            weights = w;
        }
        let t = atb_checks::Thresholds::default();
        let contacts = backrest_contacts(&f, &t);
        let bs = atb_checks::case_model::backrest_stiffness(&f, &t);
        let (modeled, mut measured, f1_only) = (bs.modeled, bs.measured, bs.f1_only);
        if let Some(mk) = measured_k {
            measured = Some(parse_stiffness(mk)?);
        }
        // Peak shear at stiffness a over that at b, at the middle Δv of the grid.
        let spec = spec_of(&weights, mu, pulse, &[], &dvs)?;
        let dv_mid = dvs.get(dvs.len() / 2).copied().unwrap_or(0.0);
        let ratio = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) if b > 0.0 => {
                let sb = atb_dynamics::sweep::run_point(&spec, b, dv_mid).peak_shear;
                (sb > 0.0).then(|| atb_dynamics::sweep::run_point(&spec, a, dv_mid).peak_shear / sb)
            }
            _ => None,
        };
        let amp = ratio(modeled, measured);
        let amp_f1 = ratio(modeled, f1_only);
        case = Some(CaseSweep {
            file: p.display().to_string(),
            weights_lb: weights,
            backrest_contacts: contacts
                .iter()
                .filter_map(|(k, _)| f.plane_contacts.get(*k))
                .map(|c| {
                    format!(
                        "plane {} vs segment {} {}",
                        c.plane,
                        c.contact_segment,
                        f.segment_name(c.contact_segment).unwrap_or_default()
                    )
                })
                .collect(),
            modeled_k_lb_in: modeled,
            measured_k_lb_in: measured,
            predicted_amplification: amp,
            f1_only_k_lb_in: f1_only,
            predicted_amplification_vs_f1_only: amp_f1,
        });
    }
    let spec = spec_of(&weights, mu, pulse, &ks, &dvs)?;
    let result = sweep(&spec);
    let o = SweepOut {
        result,
        dv_unit: "in/s",
        k_unit: "lb/in",
        case,
    };
    match format {
        OutFormat::Json => {
            serde_json::to_writer_pretty(&mut *out, &o)?;
            writeln!(out)?;
        }
        OutFormat::Csv => {
            writeln!(out, "k (lb/in),dv (in/s),dv (mph),peak shear (lb),peak total contact force (lb),c max (in),amplification vs {} lb/in", o.result.reference_k)?;
            for c in &o.result.table {
                let a = o
                    .result
                    .amplification
                    .iter()
                    .find(|a| a.k == c.k && a.dv == c.dv)
                    .map(|a| a.factor)
                    .unwrap_or(f64::NAN);
                writeln!(
                    out,
                    "{},{},{},{},{},{},{}",
                    c.k,
                    c.dv,
                    c.dv * 0.0254 * MPH_PER_M_S,
                    c.peak_shear,
                    c.peak_total_contact_force,
                    c.c_max,
                    a
                )?;
            }
        }
        OutFormat::Text => {
            writeln!(out, "peak joint shear (lb) at the lowest joint, rigid-rod model, weights {:?} lb, μ = {mu}", weights)?;
            write!(out, "{:>12}", "Δv \\ k")?;
            for k in &ks {
                write!(out, "{:>10}", format!("{k} lb/in"))?;
            }
            writeln!(out)?;
            for dv in &dvs {
                write!(
                    out,
                    "{:>12}",
                    format!("{:.1} mph", dv * 0.0254 * MPH_PER_M_S)
                )?;
                for k in &ks {
                    let v = o
                        .result
                        .table
                        .iter()
                        .find(|c| c.k == *k && c.dv == *dv)
                        .map(|c| c.peak_shear)
                        .unwrap_or(f64::NAN);
                    write!(out, "{v:>10.1}")?;
                }
                writeln!(out)?;
            }
            if let Some(c) = &o.case {
                writeln!(
                    out,
                    "\ncase {}: backrest contacts {:?}",
                    c.file, c.backrest_contacts
                )?;
                if let Some(m) = c.modeled_k_lb_in {
                    writeln!(out, "  modeled effective backrest stiffness {m:.0} lb/in (combined law, peak over rates, first 2 in)")?;
                }
                if let Some(m) = c.measured_k_lb_in {
                    writeln!(
                        out,
                        "  measured stiffness {m:.0} lb/in (F1's measured range, or --measured-k)"
                    )?;
                }
                if let Some(a) = c.predicted_amplification {
                    writeln!(out, "  predicted amplification of the lumbar shear, modeled over measured: {a:.2}×")?;
                }
                if let (Some(k), Some(a)) =
                    (c.f1_only_k_lb_in, c.predicted_amplification_vs_f1_only)
                {
                    writeln!(out, "  F1 alone (rate terms left out): {k:.0} lb/in; amplification modeled over F1 alone: {a:.2}×")?;
                }
            }
        }
    }
    Ok(0)
}

fn spec_of(
    weights: &[f64; 3],
    mu: f64,
    pulse: Option<&str>,
    ks: &[f64],
    dvs: &[f64],
) -> Result<SweepSpec, Fatal> {
    let drive = match pulse {
        Some(p) => match parse_pulse(p, 1.0)? {
            Pulse::HalfSine { duration, .. } => Drive::HalfSine { duration },
            _ => {
                return Err(Fatal(
                    "sweep: only half-sine:DURATION pulses are supported".into(),
                ))
            }
        },
        None => Drive::ClosingSpeed,
    };
    Ok(SweepSpec {
        masses: weights.iter().map(|w| w / G_IN_S2).collect(),
        mu,
        g: G_IN_S2,
        ks: ks.to_vec(),
        dvs: dvs.to_vec(),
        drive,
        joint: 2,
        levels: vec![50.0, 100.0, 200.0, 300.0],
        reference_k: 1000.0,
        t_end: 0.3,
    })
}

#[derive(Serialize)]
struct ReconOut {
    file: String,
    contacts: Vec<ReconContact>,
}

#[derive(Serialize)]
struct ReconContact {
    unit: u32,
    plane: i64,
    segment: i64,
    segment_name: String,
    functions: [i64; 5],
    peak_printed: f64,
    rms_error: f64,
    max_error: f64,
    rms_fraction: f64,
    rms_error_beyond_rounding: f64,
    max_error_beyond_rounding: f64,
    rms_fraction_beyond_rounding: f64,
    max_error_loading: f64,
    rms_fraction_inferred_peaks: f64,
    inferred_peaks: usize,
    max_error_loading_inferred: f64,
    samples_compared: usize,
    /// Over the compared samples; none for a contact that never closed.
    rating: Option<atb_dynamics::iso18571::Rating>,
    #[serde(skip)]
    rows: Vec<(f64, f64, f64, f64, f64, f64, f64)>,
}

pub fn reconstruct_cmd(
    path: &Path,
    contact: Option<&str>,
    format: OutFormat,
    out: &mut dyn Write,
) -> Result<u8, Fatal> {
    let f = atb_aou::read_path(path)?;
    let want: Option<(i64, i64)> = match contact {
        Some(c) => {
            let (p, s) = c.split_once(':').ok_or_else(|| {
                Fatal(format!("--contact {c:?}: expected PLANE:SEGMENT, e.g. 2:8"))
            })?;
            Some((
                p.trim()
                    .parse()
                    .map_err(|_| Fatal(format!("--contact {c:?}: bad plane")))?,
                s.trim()
                    .parse()
                    .map_err(|_| Fatal(format!("--contact {c:?}: bad segment")))?,
            ))
        }
        None => None,
    };
    let mut contacts = Vec::new();
    for (pc, r) in atb_checks::case_model::reconstruct_printed_contacts(&f) {
        let Some(c) = f.plane_contacts.get(pc.contact) else {
            continue;
        };
        if want.is_some_and(|w| w != (c.plane, c.contact_segment)) {
            continue;
        }
        let rows = (0..pc.time_ms.len())
            .map(|j| {
                let g = |v: &[f64]| v.get(j).copied().unwrap_or(f64::NAN);
                (
                    g(&pc.time_ms),
                    g(&pc.deflection),
                    g(&pc.printed),
                    g(&r.reconstructed),
                    g(&r.lower),
                    g(&r.upper),
                    g(&r.rate),
                )
            })
            .collect();
        contacts.push(ReconContact {
            unit: pc.unit,
            plane: c.plane,
            segment: c.contact_segment,
            segment_name: f.segment_name(c.contact_segment).unwrap_or_default(),
            functions: c.functions,
            peak_printed: r.peak_printed,
            rms_error: r.rms_error,
            max_error: r.max_error,
            rms_fraction: r.rms_fraction,
            rms_error_beyond_rounding: r.rms_error_beyond_rounding,
            max_error_beyond_rounding: r.max_error_beyond_rounding,
            rms_fraction_beyond_rounding: r.rms_fraction_beyond_rounding,
            max_error_loading: r.max_error_loading,
            rms_fraction_inferred_peaks: r.rms_fraction_inferred_peaks,
            inferred_peaks: r.inferred_peaks,
            max_error_loading_inferred: r.max_error_loading_inferred,
            samples_compared: r.samples_compared,
            rating: r.rating,
            rows,
        });
    }
    if contacts.is_empty() {
        return Err(Fatal(format!("{}: no printed plane-contact force to reconstruct (needs an F.1 Output = 1 contact and its .tNN table)", path.display())));
    }
    let o = ReconOut {
        file: path.display().to_string(),
        contacts,
    };
    match format {
        OutFormat::Json => {
            serde_json::to_writer_pretty(&mut *out, &o)?;
            writeln!(out)?;
        }
        OutFormat::Csv => {
            writeln!(out, "unit,plane,segment,time (ms),deflection (in),printed normal force (lb),reconstructed normal force (lb),rounding band low (lb),rounding band high (lb),rate used (in/s)")?;
            for c in &o.contacts {
                for r in &c.rows {
                    writeln!(
                        out,
                        "{},{},{},{},{},{},{},{},{},{}",
                        c.unit, c.plane, c.segment, r.0, r.1, r.2, r.3, r.4, r.5, r.6
                    )?;
                }
            }
        }
        OutFormat::Text => {
            for c in &o.contacts {
                writeln!(
                    out,
                    "unit {} plane {} vs segment {} {}: peak printed {:.2} lb; RMS error {:.2} lb ({:.1} %), max {:.2} lb; beyond rounding RMS {:.2} lb ({:.2} %), max {:.2} lb; loading branch max {:.2} lb; with {} inferred unprinted peaks RMS {:.2} %; {}",
                    c.unit, c.plane, c.segment, c.segment_name, c.peak_printed, c.rms_error, c.rms_fraction * 100.0, c.max_error,
                    c.rms_error_beyond_rounding, c.rms_fraction_beyond_rounding * 100.0, c.max_error_beyond_rounding, c.max_error_loading, c.inferred_peaks, c.rms_fraction_inferred_peaks * 100.0,
                    match &c.rating {
                        Some(x) => format!("ISO/TS 18571 {:.3} ({}) over the {} samples where either force is non-zero", x.overall, x.grade, c.samples_compared),
                        None => "never closed: no sample to rate".to_string(),
                    }
                )?;
            }
        }
    }
    Ok(0)
}
