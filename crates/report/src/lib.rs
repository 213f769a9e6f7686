//! # atb-report: the audit report
//!
//! [`analysis::analyse`] computes what the report shows (checklist, rod-model
//! sweep, contact-force reconstructions); [`build`] turns it into files —
//! `index.html` (self-contained), `report.md`, `checklist.json`,
//! `checklist.md`, `figures/*.svg`, `data/*.csv` — and [`write::write_atomic`]
//! puts them in place.
//!
//! ```
//! let bytes = include_bytes!("../../../fixtures/minimal.aou");
//! let file = atb_aou::read(bytes)?;
//! let a = atb_report::analysis::analyse(file, bytes, "minimal.aou", &Default::default());
//! let files = atb_report::build(&a);
//! assert!(files.0.iter().any(|(p, _)| p.ends_with("index.html")));
//! # Ok::<(), atb_aou::ReadError>(())
//! ```

pub mod analysis;
pub mod compare;
pub mod figures;
pub mod html;
pub mod markdown;
pub mod rerun;
pub mod write;

use std::path::PathBuf;

pub use write::{write_atomic, Files, WriteError};

/// Every file of the report, in memory.
pub fn build(a: &analysis::Analysis) -> Files {
    let figs = figures::all(a);
    let mut files = Files::default();
    files
        .0
        .push(("index.html".into(), html::page(a, &figs).into_bytes()));
    files
        .0
        .push(("report.md".into(), markdown::report(a, &figs).into_bytes()));
    files
        .0
        .push(("checklist.md".into(), markdown::checklist(a).into_bytes()));
    files.0.push((
        "data/peak-values.csv".into(),
        peak_values_csv(a).into_bytes(),
    ));
    let json = serde_json::to_vec_pretty(&a.checklist).unwrap_or_default();
    files.0.push(("checklist.json".into(), json));
    for f in &figs {
        files.0.push((
            PathBuf::from("figures").join(format!("{}.svg", f.id)),
            f.svg.clone().into_bytes(),
        ));
        files.0.push((
            PathBuf::from("data").join(format!("{}.csv", f.id)),
            f.csv.clone().into_bytes(),
        ));
    }
    files
}

/// Every printed channel's peak (`data/peak-values.csv`).
pub fn peak_values_csv(a: &analysis::Analysis) -> String {
    let q = |s: &str| {
        if s.contains([',', '"']) {
            format!("\"{}\"", s.replace('"', "\"\""))
        } else {
            s.to_string()
        }
    };
    let mut out =
        "unit,file,series,channel,unit of measure,peak magnitude,signed extreme,time (ms),source\n"
            .to_string();
    for s in &a.file.time_histories {
        for p in s.peaks() {
            out += &format!(
                "{},{},{},{},{},{},{},{},{}\n",
                s.unit,
                q(&s.source.file),
                q(s.title.trim()),
                q(&format!("{}: {}", p.item, p.column)),
                q(&p.unit),
                p.peak,
                p.signed,
                p.time_ms,
                q(&a.file.cite(p.span))
            );
        }
    }
    out
}
