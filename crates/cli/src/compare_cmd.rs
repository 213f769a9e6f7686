//! `atb-audit compare A B [--format text|json|html] [-o FILE]`: two runs
//! (outputs or decks), their inputs by meaning and their outputs channel by
//! channel. Exit 0 when nothing differs, 1 when something does.

use std::io::Write;
use std::path::Path;

use atb_rerun::compare::{compare, text, Run};

use crate::Fatal;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum CompareFormat {
    Text,
    Json,
    Html,
}

pub fn run(
    a: &Path,
    b: &Path,
    format: CompareFormat,
    output: Option<&Path>,
    out: &mut dyn Write,
) -> Result<u8, Fatal> {
    let (ra, rb) = (Run::load(a)?, Run::load(b)?);
    let c = compare(&ra, &rb);
    let body = match format {
        CompareFormat::Text => text(&c),
        CompareFormat::Json => serde_json::to_string_pretty(&c)? + "\n",
        CompareFormat::Html => atb_report::compare::page(&c),
    };
    match output {
        Some(p) => std::fs::write(p, body).map_err(|e| Fatal(format!("{}: {e}", p.display())))?,
        None => out.write_all(body.as_bytes())?,
    }
    let differ = !c.inputs.is_empty()
        || c.channels.iter().any(|ch| ch.a_peak != ch.b_peak)
        || !c.only_a.is_empty()
        || !c.only_b.is_empty();
    Ok(u8::from(differ))
}
