//! `atb-audit report CASE.aou [-o DIR] [--claimed-dv V] [--config F] [--open] [--force]`
//! and the batch form `atb-audit report DIR_OR_FILES... -o OUT`.

use std::io::Write;
use std::path::{Path, PathBuf};

use atb_checks::{Options, Status, Value};
use atb_report::analysis::analyse;
use atb_report::{build, write_atomic, Files};
use maud::html;

use crate::Fatal;

pub struct Args<'a> {
    pub inputs: &'a [PathBuf],
    /// The input deck of a single case (else each case's deck beside it).
    pub deck: Option<&'a Path>,
    /// A counterfactual grid of this case, for the "Re-run it" section.
    pub grid: Option<&'a Path>,
    /// Cases at a time in a batch (0: one per core).
    pub jobs: usize,
    pub output: Option<&'a Path>,
    pub claimed_dv: Option<&'a str>,
    pub config: Option<&'a Path>,
    pub open: bool,
    pub force: bool,
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "case".into())
}

/// Read, audit and build one case's report files.
fn one(
    path: &Path,
    deck: Option<&Path>,
    grid: Option<&Path>,
    opts: &Options,
) -> Result<(Files, atb_checks::Checklist), Fatal> {
    let bytes = std::fs::read(path).map_err(|e| Fatal(format!("{}: {e}", path.display())))?;
    let mut file = atb_aou::read_path(path)?;
    let mut opts = opts.clone();
    crate::input_deck::attach(&mut file, &mut opts, path, deck)?;
    let opts = &opts;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut a = analyse(file, &bytes, &name, opts);
    if let Some(g) = grid {
        a.rerun.grid = Some(atb_rerun::grid::ingest(g)?);
    }
    Ok((build(&a), a.checklist))
}

pub fn run(args: Args<'_>, out: &mut dyn Write) -> Result<u8, Fatal> {
    let mut files: Vec<PathBuf> = Vec::new();
    let mut batch = args.inputs.len() > 1;
    for p in args.inputs {
        if p.is_dir() {
            batch = true;
            let mut v: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| Fatal(format!("{}: {e}", p.display())))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|q| q.extension().is_some_and(|x| x.eq_ignore_ascii_case("aou")))
                .collect();
            v.sort();
            files.extend(v);
        } else {
            files.push(p.clone());
        }
    }
    let opts = crate::check::options(
        files.first().map(|p| p.as_path()).unwrap_or(Path::new("")),
        args.claimed_dv,
        args.config,
    )?;
    if !batch {
        let path = files
            .first()
            .ok_or_else(|| Fatal("report: no input file".into()))?;
        let dir = args
            .output
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from(format!("{}-audit", stem(path))));
        let opts = Options {
            file_name: path.display().to_string(),
            ..opts
        };
        let (report, list) = one(path, args.deck, args.grid, &opts)?;
        write_atomic(&dir, &report, args.force)?;
        writeln!(
            out,
            "{}: {} fail, {} warn → {}",
            path.display(),
            list.count(Status::Fail),
            list.count(Status::Warn),
            dir.join("index.html").display()
        )?;
        if args.open {
            let _ = std::process::Command::new("xdg-open")
                .arg(dir.join("index.html"))
                .spawn();
        }
        return Ok(0);
    }
    if files.is_empty() {
        return Err(Fatal("report: no .aou files in the inputs".into()));
    }
    if args.deck.is_some() || args.grid.is_some() {
        return Err(Fatal("report: --deck and --grid belong to one case; a batch finds each case's deck beside it".into()));
    }
    let dir = args
        .output
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("audit-reports"));
    let bar = crate::progress(files.len(), "reports");
    // Names first (in order), then the cases in parallel, then the pages in
    // order: the output does not depend on which core finished first.
    let mut used_names: Vec<String> = Vec::new();
    for p in &files {
        let mut sub = format!("{}-audit", stem(p));
        while used_names.contains(&sub) {
            sub.push('_');
        }
        used_names.push(sub);
    }
    let work = || -> Vec<Result<(Files, atb_checks::Checklist), Fatal>> {
        use rayon::prelude::*;
        files
            .par_iter()
            .map(|p| {
                let o = Options {
                    file_name: p.display().to_string(),
                    ..opts.clone()
                };
                let r = one(p, None, None, &o);
                if let Some(b) = &bar {
                    b.set_message(p.display().to_string());
                    b.inc(1);
                }
                r
            })
            .collect()
    };
    let results = crate::with_jobs(args.jobs, work);
    let mut all = Files::default();
    let mut rows = Vec::new();
    for ((p, sub), r) in files.iter().zip(&used_names).zip(results) {
        match r {
            Ok((report, list)) => {
                for (rel, bytes) in report.0 {
                    all.0.push((PathBuf::from(sub).join(rel), bytes));
                }
                rows.push(Row::ok(p, sub, &list));
            }
            Err(Fatal(msg)) => rows.push(Row {
                file: p.display().to_string(),
                link: None,
                fails: 0,
                warns: 0,
                dv: String::new(),
                stiffness: String::new(),
                error: Some(msg),
            }),
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    all.0
        .push(("index.html".into(), batch_index(&rows).into_bytes()));
    write_atomic(&dir, &all, args.force)?;
    for r in &rows {
        match &r.error {
            Some(e) => writeln!(out, "{}: not audited: {e}", r.file)?,
            None => writeln!(out, "{}: {} fail, {} warn", r.file, r.fails, r.warns)?,
        }
    }
    writeln!(out, "→ {}", dir.join("index.html").display())?;
    Ok(0)
}

struct Row {
    file: String,
    link: Option<String>,
    fails: usize,
    warns: usize,
    dv: String,
    stiffness: String,
    error: Option<String>,
}

impl Row {
    fn ok(p: &Path, sub: &str, list: &atb_checks::Checklist) -> Row {
        let dv = list
            .item("pulse.delta_v")
            .and_then(|i| {
                i.evidence
                    .iter()
                    .find(|e| e.unit == "mph" && e.label.contains("Δv"))
            })
            .map(|e| format!("{} mph", e.value))
            .unwrap_or_default();
        let stiffness = list
            .item("contact.stiffness")
            .map(|i| {
                i.findings
                    .iter()
                    .filter(|f| f.status >= Status::Pass && f.status != Status::Info)
                    .flat_map(|f| {
                        f.evidence
                            .iter()
                            .filter(|e| e.label.starts_with("largest tangent stiffness"))
                    })
                    .filter_map(|e| match e.value {
                        Value::Number(x) => Some((x, e.unit.clone())),
                        _ => None,
                    })
                    .fold(None, |b: Option<(f64, String)>, x| {
                        if b.as_ref().is_none_or(|b| x.0 > b.0) {
                            Some(x)
                        } else {
                            b
                        }
                    })
            })
            .flatten()
            .map(|(x, u)| format!("{x:.0} {u}"))
            .unwrap_or_default();
        Row {
            file: p.display().to_string(),
            link: Some(format!("{sub}/index.html")),
            fails: list.count(Status::Fail),
            warns: list.count(Status::Warn),
            dv,
            stiffness,
            error: None,
        }
    }
}

fn batch_index(rows: &[Row]) -> String {
    html! {
        (maud::DOCTYPE)
        html lang="en" {
            head { meta charset="utf-8"; title { "ATB audits" } style { "body{font-family:Helvetica,Arial,sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.3em .6em}th{background:#eee}.err{color:#b00020}" } }
            body {
                h1 { "ATB audits (" (rows.len()) " files)" }
                table {
                    tr { th { "file" } th { "fail" } th { "warn" } th { "Δv" } th { "largest checked seat stiffness" } th { "report" } }
                    @for r in rows {
                        tr {
                            td { (r.file) }
                            @match &r.error {
                                Some(e) => { td colspan="4" class="err" { "not audited: " (e) } td { } }
                                None => {
                                    td { (r.fails) } td { (r.warns) } td { (r.dv) } td { (r.stiffness) }
                                    td { @if let Some(l) = &r.link { a href=(l) { "report" } } }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    .into_string()
}
