//! `atb-audit check FILE [--claimed-dv V] [--config F] [--deck D] [--format text|json|md]`.

use std::io::{IsTerminal, Write};
use std::path::Path;

use atb_checks::{Checklist, Options, Status, Thresholds};

use crate::Fatal;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum CheckFormat {
    Text,
    Json,
    Md,
}

pub fn options(
    path: &Path,
    claimed_dv: Option<&str>,
    config: Option<&Path>,
) -> Result<Options, Fatal> {
    let thresholds = match config {
        Some(c) => Thresholds::from_path(c)?,
        None => Thresholds::default(),
    };
    let claimed_dv_m_s = claimed_dv
        .map(atb_checks::units::parse_speed_m_s)
        .transpose()
        .map_err(|e| Fatal(format!("--claimed-dv {e}")))?;
    Ok(Options {
        thresholds,
        claimed_dv_m_s,
        file_name: path.display().to_string(),
        ..Options::default()
    })
}

/// Read, attach the deck, audit: one file's checklist (and the file, for
/// citing its lines).
pub fn audit_one(
    path: &Path,
    claimed_dv: Option<&str>,
    config: Option<&Path>,
    deck: Option<&Path>,
) -> Result<(Checklist, atb_aou::AouFile), Fatal> {
    let mut opts = options(path, claimed_dv, config)?;
    let mut file = atb_aou::read_path(path)?;
    crate::input_deck::attach(&mut file, &mut opts, path, deck)?;
    let list = atb_checks::audit(&file, &opts);
    Ok((list, file))
}

/// Print a checklist; 1 when an item failed.
pub fn print(
    list: &Checklist,
    file: &atb_aou::AouFile,
    format: CheckFormat,
    out: &mut dyn Write,
) -> Result<u8, Fatal> {
    match format {
        CheckFormat::Json => {
            serde_json::to_writer_pretty(&mut *out, list)?;
            writeln!(out)?;
        }
        CheckFormat::Md => markdown(list, file, out)?,
        CheckFormat::Text => text(list, out, std::io::stdout().is_terminal())?,
    }
    Ok(if list.count(Status::Fail) > 0 { 1 } else { 0 })
}

fn badge(s: Status, colour: bool) -> String {
    let (label, code) = match s {
        Status::Pass => ("PASS", "32"),
        Status::Warn => ("WARN", "33"),
        Status::Fail => ("FAIL", "31;1"),
        Status::Info => ("INFO", "36"),
        Status::NotApplicable => ("N/A ", "2"),
    };
    if colour {
        format!("\x1b[{code}m{label}\x1b[0m")
    } else {
        label.to_string()
    }
}

fn text(list: &Checklist, out: &mut dyn Write, colour: bool) -> std::io::Result<()> {
    writeln!(out, "{}", list.file)?;
    for item in &list.items {
        writeln!(
            out,
            "{}  {:30} {}",
            badge(item.status, colour),
            item.id,
            item.summary
        )?;
        for f in item
            .findings
            .iter()
            .filter(|f| f.status >= Status::Warn && item.findings.len() > 1)
        {
            writeln!(
                out,
                "        {} {}: {}",
                badge(f.status, colour),
                f.subject,
                f.summary
            )?;
        }
    }
    writeln!(
        out,
        "\n{} fail, {} warn, {} pass, {} info, {} not applicable",
        list.count(Status::Fail),
        list.count(Status::Warn),
        list.count(Status::Pass),
        list.count(Status::Info),
        list.count(Status::NotApplicable)
    )
}

/// Markdown: every item with its evidence and where it came from.
pub fn markdown(
    list: &Checklist,
    file: &atb_aou::AouFile,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    writeln!(out, "# Audit checklist: {}\n", list.file)?;
    writeln!(out, "| status | check | summary |\n|---|---|---|")?;
    for i in &list.items {
        writeln!(
            out,
            "| {} | `{}` | {} |",
            i.status.as_str(),
            i.id,
            md_cell(&i.summary)
        )?;
    }
    for i in &list.items {
        writeln!(
            out,
            "\n## `{}` — {} ({})\n\n{}\n\n*Why:* {}\n",
            i.id,
            i.title,
            i.status.as_str(),
            i.summary,
            i.rationale
        )?;
        if !i.evidence.is_empty() {
            writeln!(
                out,
                "| evidence | value | unit | source |\n|---|---:|---|---|"
            )?;
            for e in &i.evidence {
                writeln!(
                    out,
                    "| {} | {} | {} | {} |",
                    md_cell(&e.label),
                    md_cell(&e.value.to_string()),
                    md_cell(&e.unit),
                    file.cite(e.span)
                )?;
            }
        }
    }
    Ok(())
}

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}
