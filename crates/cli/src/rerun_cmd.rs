//! `atb-audit counterfactual CASE.aou [--backrest K] [--rate-terms off]
//! [--k LIST --dv LIST | --table1] -o DIR [--atb PATH]` and
//! `atb-audit grid DIR [-o OUT]`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Duration;

use atb_rerun::counterfactual::Request;
use atb_rerun::grid::{ingest, RunStatus};
use atb_rerun::runner::{command_line, run_all, RunSpec};

use crate::dynamics::parse_stiffness;
use crate::Fatal;

#[derive(Clone, Copy, clap::ValueEnum, PartialEq, Eq)]
pub enum OnOff {
    On,
    Off,
}

pub struct Args<'a> {
    pub file: &'a Path,
    pub backrest: Option<&'a str>,
    pub rate_terms: Option<OnOff>,
    pub k: Option<&'a str>,
    pub dv: Option<&'a str>,
    pub table1: bool,
    pub planes: Option<&'a str>,
    pub output: &'a Path,
    pub format: crate::deck_cmd::FormatArg,
    pub atb: Option<&'a Path>,
    pub timeout_s: u64,
    pub jobs: usize,
    pub force: bool,
}

fn list(s: &str, f: fn(&str) -> Result<f64, Fatal>) -> Result<Vec<f64>, Fatal> {
    // A unit on the last value applies to all: `50,100,200lb/in`.
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let unit: String = parts
        .last()
        .map(|p| {
            p.trim_start_matches(|c: char| c.is_ascii_digit() || c == '.' || c == '-' || c == '+')
                .to_string()
        })
        .unwrap_or_default();
    parts
        .iter()
        .map(|p| {
            let bare = p
                .chars()
                .all(|c| c.is_ascii_digit() || c == '.' || c == '-' || c == '+');
            if bare {
                f(&format!("{p}{unit}"))
            } else {
                f(p)
            }
        })
        .collect()
}

fn mph(s: &str) -> Result<f64, Fatal> {
    atb_checks::units::parse_speed_m_s(s)
        .map(|v| v * atb_checks::units::MPH_PER_M_S)
        .map_err(Fatal)
}

pub fn counterfactual(a: Args<'_>, out: &mut dyn Write) -> Result<u8, Fatal> {
    let file = atb_aou::read_path(a.file)?;
    let (mut ks, mut dvs) = (Vec::new(), Vec::new());
    if a.table1 {
        ks = list(atb_report::rerun::TABLE1_K_LB_IN, parse_stiffness)?;
        dvs = list(atb_report::rerun::TABLE1_DV_MPH, mph)?;
    }
    if let Some(k) = a.k {
        ks = list(k, parse_stiffness)?;
    }
    if let Some(d) = a.dv {
        dvs = list(d, mph)?;
    }
    let planes = match a.planes {
        Some(p) => p
            .split(',')
            .map(|x| {
                x.trim()
                    .parse::<i64>()
                    .map_err(|_| Fatal(format!("--planes {p:?}: expected plane numbers, e.g. 2,3")))
            })
            .collect::<Result<Vec<_>, _>>()?,
        None => Vec::new(),
    };
    let req = Request {
        backrest_lb_in: a.backrest.map(parse_stiffness).transpose()?,
        rate_terms_off: a.rate_terms == Some(OnOff::Off),
        ks_lb_in: ks,
        dvs_mph: dvs,
        planes,
    };
    if req.backrest_lb_in.is_none()
        && req.ks_lb_in.is_empty()
        && req.dvs_mph.is_empty()
        && !req.rate_terms_off
    {
        return Err(Fatal("counterfactual: name what changes: --backrest, --rate-terms off, --k, --dv or --table1".into()));
    }
    let source = a
        .file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let t = atb_checks::Thresholds::default();
    let m = atb_rerun::write_decks(&file, &source, &req, a.format.into(), &t, a.output, a.force)?;
    let atb_name = a
        .atb
        .map(|p| p.display().to_string())
        .unwrap_or_else(|| "/path/to/atb".into());
    let script = run_script(&m);
    let script_path = a.output.join("run-all.sh");
    std::fs::write(&script_path, script)
        .map_err(|e| Fatal(format!("{}: {e}", script_path.display())))?;
    writeln!(
        out,
        "{}: {} deck(s) and manifest.json in {} (the regenerated original in {}; {} value(s) the echo does not show are listed in the manifest)",
        a.file.display(),
        m.runs.len(),
        a.output.display(),
        a.output.join(&m.original).display(),
        m.defaults.len()
    )?;
    for r in m.runs.iter().take(3) {
        writeln!(out, "  {}: {} change(s)", r.name, r.changes.len())?;
    }
    if m.runs.len() > 3 {
        writeln!(out, "  … and {} more", m.runs.len() - 3)?;
    }
    let Some(atb) = a.atb else {
        writeln!(
            out,
            "Run each deck with your ATB, each in its own directory, e.g.:"
        )?;
        if let Some(r) = m.runs.first() {
            writeln!(
                out,
                "  cd {} && {}",
                a.output.display(),
                command_line(&m, r, &atb_name)
            )?;
        }
        writeln!(
            out,
            "or all of them: ATB=/path/to/atb sh {}",
            script_path.display()
        )?;
        writeln!(out, "then: atb-audit grid {}", a.output.display())?;
        return Ok(0);
    };
    let spec = RunSpec {
        atb: atb.to_path_buf(),
        timeout: Duration::from_secs(a.timeout_s),
        jobs: a.jobs,
    };
    let bar = crate::progress(m.runs.len(), "ATB runs");
    let done = |r: &atb_rerun::manifest::Run,
                _: &Result<atb_rerun::runner::RunOutcome, atb_rerun::RerunError>| {
        if let Some(b) = &bar {
            b.set_message(r.name.clone());
            b.inc(1);
        }
    };
    let results = run_all(a.output, &m, &spec, a.force, &done);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    for (name, r) in &results {
        if let Err(e) = r {
            writeln!(out, "  {name}: {e}")?;
        }
    }
    grid(a.output, None, true, out)
}

/// `run-all.sh`: each deck in its own directory with ATB's five answers.
fn run_script(m: &atb_rerun::Manifest) -> String {
    let mut s = String::from("#!/bin/sh\n# Run every deck of this grid with ATB (set ATB to your executable), then: atb-audit grid .\nset -u\nATB=${ATB:-atb}\ncd \"$(dirname \"$0\")\"\n");
    for r in &m.runs {
        s += &format!("{}\n", command_line(m, r, "\"$ATB\""));
    }
    s
}

pub fn grid(
    dir: &Path,
    output: Option<&Path>,
    force: bool,
    out: &mut dyn Write,
) -> Result<u8, Fatal> {
    let g = ingest(dir)?;
    let target: PathBuf = output
        .map(Path::to_path_buf)
        .unwrap_or_else(|| dir.join("results"));
    let files = atb_report::rerun::grid_files(&g);
    atb_report::write_atomic(&target, &files, force || output.is_none())?;
    write!(out, "{}", atb_report::rerun::table_markdown(&g))?;
    for b in atb_report::rerun::marked(&g) {
        writeln!(out, "  {b}")?;
    }
    writeln!(out, "→ {}", target.join("index.html").display())?;
    let usable = g
        .runs
        .iter()
        .filter(|r| r.status != RunStatus::Failed && r.peak_shear_lb.is_some())
        .count();
    if usable == 0 {
        writeln!(out, "no run has a usable result yet")?;
    }
    Ok(0)
}
