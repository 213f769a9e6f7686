//! The "Re-run it" material: the command lines of the paper's counterfactual
//! grid for this case, and the files of an ingested grid (`atb-audit grid`):
//! the Table 1 layout in Markdown and CSV, the figures, the JSON, and one
//! self-contained page.

use std::path::PathBuf;

use atb_checks::checklist::fmt_num;
use atb_rerun::grid::{GridResult, RunStatus};
use maud::{html, Markup, PreEscaped};

use crate::figures::{grid::figures, Figure};
use crate::Files;

/// The paper's grid (Table 1): seven stiffnesses, five Δv.
pub const TABLE1_K_LB_IN: &str = "50,100,150,200,250,500,1000lb/in";
pub const TABLE1_DV_MPH: &str = "2,4,6,8,10mph";

/// The commands an expert runs to re-run this case: one counterfactual deck
/// with a reasonable backrest and the rate terms off, the Table 1 grid (its
/// stiffness column alone when the case has no Δv to scale, its Δv row
/// alone when it has no seat back), and the ingest.
pub fn commands(case: &str, backrest: bool, severity: bool) -> Vec<(String, String)> {
    let atb = "--atb /path/to/atb";
    let mut v = Vec::new();
    if backrest {
        v.push((
            "The engineer's run with a linear 100 lb/in backrest and the rate terms off (the paper's first re-run)".to_string(),
            format!("atb-audit counterfactual {case} --backrest 100lb/in --rate-terms off -o rerun-100 {atb}"),
        ));
    }
    let grid = match (backrest, severity) {
        (true, true) => Some((
            "The Table 1 grid: 7 backrest stiffnesses × 5 Δv".to_string(),
            format!("atb-audit counterfactual {case} --k {TABLE1_K_LB_IN} --dv {TABLE1_DV_MPH} --rate-terms off -o grid {atb}"),
        )),
        (true, false) => Some((
            "Table 1's stiffness column at the case's own severity".to_string(),
            format!("atb-audit counterfactual {case} --k {TABLE1_K_LB_IN} --rate-terms off -o grid {atb}"),
        )),
        (false, true) => Some(("The case at Table 1's five severities".to_string(), format!("atb-audit counterfactual {case} --dv {TABLE1_DV_MPH} -o grid {atb}"))),
        (false, false) => None,
    };
    if let Some(g) = grid {
        v.push(g);
        v.push((
            "Read the grid's outputs back (Table 1, contours, amplification, the rod model alongside), and put them in this report".to_string(),
            format!("atb-audit grid grid && atb-audit report {case} --grid grid"),
        ));
    }
    v
}

fn cell(g: &GridResult, k: f64, dv: f64) -> String {
    match g.at(k, dv) {
        None => String::new(),
        Some(r) => {
            let rod = r
                .rod_shear_lb
                .map(|v| format!(" (rod {})", fmt_num(v)))
                .unwrap_or_default();
            match (r.status, r.peak_shear_lb) {
                (RunStatus::Completed, Some(v)) => format!("{}{rod}", fmt_num(v)),
                (RunStatus::NotConverged, Some(v)) => format!("{} †{rod}", fmt_num(v)),
                (RunStatus::Failed, _) => format!("failed{rod}"),
                (RunStatus::NotRun, _) => format!("not run{rod}"),
                (_, None) => format!("no H.9{rod}"),
            }
        }
    }
}

/// Table 1: rows are stiffnesses, columns Δv; ATB's peak shear with the rod
/// model's in brackets.
pub fn table_markdown(g: &GridResult) -> String {
    let mut s = String::from("| k (lb/in) |");
    for dv in &g.dvs {
        s += &format!(" {} mph |", fmt_num(*dv));
    }
    s += "\n|---:|";
    for _ in &g.dvs {
        s += "---:|";
    }
    s.push('\n');
    for k in &g.ks {
        s += &format!("| {} |", fmt_num(*k));
        for dv in &g.dvs {
            s += &format!(" {} |", cell(g, *k, *dv));
        }
        s.push('\n');
    }
    s
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

pub fn table_csv(g: &GridResult) -> String {
    let mut s = "run,k (lb/in),dv (mph),status,ATB peak lumbar shear (lb),time of peak (ms),rod peak shear (lb),source,note\n".to_string();
    let num = |x: Option<f64>| x.map(|v| format!("{v}")).unwrap_or_default();
    for r in &g.runs {
        s += &[
            csv_field(&r.name),
            num(r.k_lb_in),
            num(r.dv_mph),
            r.status.label().to_string(),
            num(r.peak_shear_lb),
            num(r.time_ms),
            num(r.rod_shear_lb),
            csv_field(r.cite.as_deref().unwrap_or("")),
            csv_field(&r.note),
        ]
        .join(",");
        s.push('\n');
    }
    s
}

/// Runs that failed, did not converge or have not run, one line each.
pub fn marked(g: &GridResult) -> Vec<String> {
    g.runs
        .iter()
        .filter(|r| r.status != RunStatus::Completed)
        .map(|r| format!("{}: {} — {}", r.name, r.status.label(), r.note))
        .collect()
}

fn summary(g: &GridResult) -> String {
    let n = g.runs.len();
    let done = g
        .runs
        .iter()
        .filter(|r| r.status == RunStatus::Completed)
        .count();
    let nc = g
        .runs
        .iter()
        .filter(|r| r.status == RunStatus::NotConverged)
        .count();
    let failed = g
        .runs
        .iter()
        .filter(|r| r.status == RunStatus::Failed)
        .count();
    let notrun = g
        .runs
        .iter()
        .filter(|r| r.status == RunStatus::NotRun)
        .count();
    format!("{n} runs: {done} completed, {nc} did not converge, {failed} failed, {notrun} not run")
}

/// The grid's section, for the case report and the grid page.
pub fn grid_section(g: &GridResult, figs: &[&Figure], figure_dir: &str) -> Markup {
    let m = &g.manifest;
    html! {
        p { "Grid of " (m.source) " (" (summary(g)) "). Seat-back contacts: " (m.seat_back_contacts.join("; ")) "."
            @if m.rate_terms_off { " Their rate terms are off." } }
        @if let Some(s) = &m.severity { p { "Δv scaled through " (s.carried_by) " (the case's own: " (fmt_num(s.dv_mph)) " mph)." } }
        p { "Peak lumbar A-P shear (lb) from ATB; the rod model's prediction in brackets; † the integrator reported convergence failures." }
        table {
            tr { th { "k (lb/in)" } @for dv in &g.dvs { th { (fmt_num(*dv)) " mph" } } }
            @for k in &g.ks { tr { td { (fmt_num(*k)) } @for dv in &g.dvs { td { (cell(g, *k, *dv)) } } } }
        }
        @let bad = marked(g);
        @if !bad.is_empty() { p { "Marked runs:" } ul { @for b in &bad { li { (b) } } } }
        @for f in figs {
            figure id={"fig-" (f.id)} { (PreEscaped(crate::html::strip_xml_decl(&f.svg))) figcaption { b { (f.title) } ". " (f.caption) " Data: " a href=(format!("{figure_dir}{}.csv", f.id)) { (f.id) ".csv" } } }
        }
    }
}

/// Every file `atb-audit grid` writes.
pub fn grid_files(g: &GridResult) -> Files {
    let figs = figures(g);
    let mut files = Files::default();
    let mut md = format!(
        "# Counterfactual grid of {}\n\n{}\n\n",
        g.manifest.source,
        summary(g)
    );
    md += "Peak lumbar A-P shear (lb) from ATB; the rod model's prediction in brackets; † convergence failures.\n\n";
    md += &table_markdown(g);
    let bad = marked(g);
    if !bad.is_empty() {
        md += "\nMarked runs:\n\n";
        for b in &bad {
            md += &format!("- {b}\n");
        }
    }
    md += "\n";
    for f in &figs {
        md += &format!("![{}](figures/{}.svg)\n\n{}\n\n", f.title, f.id, f.caption);
    }
    files.0.push(("table1.md".into(), md.into_bytes()));
    files
        .0
        .push(("table1.csv".into(), table_csv(g).into_bytes()));
    files.0.push((
        "grid.json".into(),
        serde_json::to_vec_pretty(g).unwrap_or_default(),
    ));
    let page = html! {
        (maud::DOCTYPE)
        html lang="en" {
            head { meta charset="utf-8"; title { "ATB grid: " (g.manifest.source) }
                style { "body{font-family:Helvetica,Arial,sans-serif;margin:2em;max-width:60em}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.3em .6em;text-align:right}th{background:#eee}figure{margin:1.5em 0}svg{max-width:100%;height:auto}" } }
            body { h1 { "Counterfactual grid: " (g.manifest.source) } (grid_section(g, &figs.iter().collect::<Vec<_>>(), "figures/")) }
        }
    };
    files
        .0
        .push(("index.html".into(), page.into_string().into_bytes()));
    for f in &figs {
        files.0.push((
            PathBuf::from("figures").join(format!("{}.svg", f.id)),
            f.svg.clone().into_bytes(),
        ));
        files.0.push((
            PathBuf::from("figures").join(format!("{}.csv", f.id)),
            f.csv.clone().into_bytes(),
        ));
    }
    files
}
