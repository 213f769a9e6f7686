//! `atb-audit deck CASE.aou [-o CASE.LIN] [--format lin|ain]`: the input
//! deck regenerated from the `.aou` echo, with a side report of every value
//! the echo does not show (written as a default, never silently), the proof
//! that the deck reads back to the echo, and, when the real deck lies beside
//! the output, how the regenerated one differs from it and why.

use std::io::Write;
use std::path::{Path, PathBuf};

use atb_deck::echo::{explain, regenerate, EchoExtras, Regenerated, Why};
use atb_deck::DeckFormat;

use crate::Fatal;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum FormatArg {
    Lin,
    Ain,
}

impl From<FormatArg> for DeckFormat {
    fn from(f: FormatArg) -> Self {
        match f {
            FormatArg::Lin => DeckFormat::Lin,
            FormatArg::Ain => DeckFormat::Ain,
        }
    }
}

pub fn run(
    path: &Path,
    output: Option<&Path>,
    format: FormatArg,
    force: bool,
    out: &mut dyn Write,
) -> Result<u8, Fatal> {
    let file = atb_aou::read_path(path)?;
    let format = DeckFormat::from(format);
    let name = output
        .and_then(|o| o.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| format!("{}.{}", stem(path), format.extension()));
    let extras = EchoExtras {
        points: file.time_history_points(),
        postprocessor: file.postprocessor_controls(),
    };
    let r = regenerate(&file.cards, &extras, format, &name)?;
    let real = atb_deck::beside(path).and_then(|p| atb_deck::read_path(&p).ok());
    let report = side_report(path, &name, &r, real.as_ref());
    match output {
        Some(o) => {
            if o.exists() && !force {
                return Err(Fatal(format!(
                    "{} exists; use --force to replace it",
                    o.display()
                )));
            }
            write(o, r.text.as_bytes())?;
            let side = PathBuf::from(format!("{}.defaults.md", o.display()));
            write(&side, report.as_bytes())?;
            writeln!(
                out,
                "{} → {} ({} values the echo does not show are listed in {})",
                path.display(),
                o.display(),
                r.defaults.len(),
                side.display()
            )?;
            if !r.read_back.differences.is_empty() {
                writeln!(out, "warning: the written deck differs from the echo in {} values (see the side report)", r.read_back.differences.len())?;
            }
        }
        None => {
            out.write_all(r.text.as_bytes())?;
            eprint!("{report}");
        }
    }
    Ok(0)
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "case".into())
}

fn write(p: &Path, bytes: &[u8]) -> Result<(), Fatal> {
    if let Some(d) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| Fatal(format!("{}: {e}", d.display())))?;
    }
    std::fs::write(p, bytes).map_err(|e| Fatal(format!("{}: {e}", p.display())))
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// The side report in Markdown.
pub fn side_report(
    aou: &Path,
    name: &str,
    r: &Regenerated,
    real: Option<&atb_deck::Deck>,
) -> String {
    let mut s = format!("# {name}: regenerated from {}\n\n", aou.display());
    s.push_str(&format!(
        "Read back, the deck agrees with the echo in {} values ({} differences).\n\n",
        r.read_back.compared,
        r.read_back.differences.len()
    ));
    for d in &r.read_back.differences {
        s.push_str(&format!(
            "- DIFFERS: {} {}: deck {} echo {}\n",
            d.card, d.field, d.deck, d.echo
        ));
    }
    s.push_str("## Values the echo does not show, and what was written\n\n| card | field | written | why | echo |\n|---|---|---|---|---|\n");
    for d in &r.defaults {
        let at = if d.span.line > 0 {
            d.span.to_string()
        } else {
            String::new()
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            cell(&d.card),
            cell(&d.field),
            cell(&d.written),
            cell(&d.reason),
            at
        ));
    }
    if let Some(real) = real {
        let cmp = atb_deck::compare::regenerated_vs_deck(&real.cards, &r.cards);
        let why = explain(&cmp.differences, &r.defaults);
        let count = |f: fn(&Why) -> bool| why.iter().filter(|w| f(w)).count();
        s.push_str(&format!(
            "\n## Against the real deck {}\n\n{} values compared; {} differ: {} within the echo's print precision, {} defaults, {} unexplained.\n\n",
            real.name,
            cmp.compared,
            cmp.differences.len(),
            count(|w| *w == Why::EchoPrecision),
            count(|w| matches!(w, Why::Default(_))),
            count(|w| *w == Why::Unexplained),
        ));
        if !cmp.differences.is_empty() {
            s.push_str("| card | field | real deck | regenerated | why | real deck line |\n|---|---|---|---|---|---|\n");
            for (d, w) in cmp.differences.iter().zip(&why) {
                let w = match w {
                    Why::EchoPrecision => format!("echo precision (±{})", d.tolerance),
                    Why::Default(x) => format!("default: {x}"),
                    Why::Unexplained => "UNEXPLAINED".into(),
                };
                s.push_str(&format!(
                    "| {} | {} | {} | {} | {} | {} |\n",
                    cell(&d.card),
                    cell(&d.field),
                    cell(&d.deck),
                    cell(&d.echo),
                    cell(&w),
                    real.cite(d.deck_span.line)
                ));
            }
        }
    }
    s
}
