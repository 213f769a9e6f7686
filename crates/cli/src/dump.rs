//! `atb-audit dump FILE [--format json|text]`: an `.aou` listing, or an
//! input deck (`.LIN`, `.ain`), read into the same model and printed the
//! same way.

use std::io::Write;
use std::path::Path;

use atb_aou::{AouFile, Cards, FunctionPart, Span};

use crate::{DumpFormat, Fatal};

pub fn run(path: &Path, format: DumpFormat, out: &mut dyn Write) -> Result<u8, Fatal> {
    if is_deck(path) {
        let deck = atb_deck::read_path(path)?;
        match format {
            DumpFormat::Json => {
                serde_json::to_writer_pretty(&mut *out, &deck_json(&deck))?;
                writeln!(out)?;
            }
            DumpFormat::Text => deck_text(&deck, path, out)?,
        }
        return Ok(0);
    }
    let file = atb_aou::read_path(path)?;
    match format {
        DumpFormat::Json => {
            serde_json::to_writer_pretty(&mut *out, &file)?;
            writeln!(out)?;
        }
        DumpFormat::Text => text(&file, path, out)?,
    }
    Ok(0)
}

/// A deck by its extension (`.LIN`, `.ain`, any case), else by its first
/// line (a `.LIN` opens with a quoted date; an `.aou` with ATB's banner).
pub fn is_deck(path: &Path) -> bool {
    if path.is_dir() {
        return false;
    }
    let ext = path
        .extension()
        .map(|x| x.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "lin" | "ain" => true,
        "aou" => false,
        // Unreadable here: the `.aou` reader names the problem.
        _ => std::fs::read(path)
            .is_ok_and(|bytes| atb_deck::detect(&bytes, "") == Ok(atb_deck::DeckFormat::Lin)),
    }
}

/// The deck's JSON: its name, form, the cards (the same model as an `.aou`
/// dump's), the cards read with their lines, and whatever was not read.
fn deck_json(d: &atb_deck::Deck) -> serde_json::Value {
    serde_json::json!({
        "name": d.name,
        "format": d.format,
        "cards": d.cards,
        "records": d.records,
        "unparsed": d.unparsed,
        "warnings": d.warnings,
    })
}

fn deck_text(d: &atb_deck::Deck, path: &Path, out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(out, "{}", path.display())?;
    writeln!(
        out,
        "  input deck   {} ({} cards on {} lines)",
        match d.format {
            atb_deck::DeckFormat::Lin => "list-directed .LIN",
            atb_deck::DeckFormat::Ain => "fixed-format .ain",
        },
        d.records.len(),
        d.lines.len()
    )?;
    let cite = |s: Span| d.cite(s.line);
    let name = |k: i64| d.cards.card_segment_name(k);
    cards_text(&d.cards, &cite, &name, out)?;
    writeln!(
        out,
        "
diagnostics"
    )?;
    writeln!(out, "  warnings {}", d.warnings.len())?;
    for w in &d.warnings {
        writeln!(out, "    {}: {}", d.cite(w.span.line), w.message)?;
    }
    writeln!(out, "  cards kept verbatim {}", d.cards.extra.len())?;
    for e in &d.cards.extra {
        writeln!(
            out,
            "    {} ({}, after {})",
            e.card,
            d.cite(e.span.line),
            e.after
        )?;
    }
    writeln!(out, "  unparsed lines {}", d.unparsed.len())?;
    for (line, text) in &d.unparsed {
        writeln!(out, "    {}: {}", d.cite(*line), text.trim())?;
    }
    Ok(())
}

fn text(f: &AouFile, path: &Path, out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(out, "{}", path.display())?;
    let cite = |s: Span| s.to_string();
    let name = |k: i64| f.segment_name(k);
    cards_text(&f.cards, &cite, &name, out)?;
    echo_text(f, out)
}

/// The model's cards, whichever reader filled them.
fn cards_text(
    f: &Cards,
    cite: &dyn Fn(Span) -> String,
    segment_name: &dyn Fn(i64) -> Option<String>,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let h = &f.header;
    let u = &h.units;
    if !h.program_version.is_empty() {
        writeln!(
            out,
            "  program      {} ({})",
            h.program_version, h.program_line
        )?;
    }
    writeln!(out, "  date         {}", h.date)?;
    writeln!(out, "  description  {}", h.description[0])?;
    writeln!(out, "               {}", h.description[1])?;
    writeln!(
        out,
        "  units        length {}  mass {}  time {}",
        u.length, u.mass, u.time
    )?;
    writeln!(
        out,
        "  gravity      ({}, {}, {}) {}/{}²   G = {}",
        h.gravity[0], h.gravity[1], h.gravity[2], u.length, u.time, h.g
    )?;
    writeln!(
        out,
        "  integration  NSTEPS {}  DT {} {}  H0 {}  HMAX {}  HMIN {}  (run length {} {})",
        h.nsteps,
        h.dt,
        u.time,
        h.h0,
        h.hmax,
        h.hmin,
        h.run_length(),
        u.time
    )?;
    if let Some(b) = &f.subject {
        writeln!(
            out,
            "  model        {:?}: {} segments, {} joints ({})",
            b.title,
            b.segment_count,
            b.joint_count,
            cite(b.span)
        )?;
    }
    writeln!(
        out,
        "  bodies       {} (all segments {:.3} {})",
        f.bodies.list.len(),
        f.total_weight(),
        u.mass
    )?;
    for b in &f.bodies.list {
        let subject = if f.bodies.subject() == Some(b) {
            ", the subject"
        } else {
            ""
        };
        writeln!(
            out,
            "    {} {}: {}, {} {}{subject} ({})",
            b.number,
            b.name,
            b.segment_range(),
            atb_checks::checklist::fmt_num(b.weight),
            u.mass,
            cite(b.span)
        )?;
        if let Some(h) = &b.human {
            writeln!(
                out,
                "      human set of 15 segments {} {}{}",
                atb_checks::checklist::fmt_num(h.weight),
                u.mass,
                h.stature
                    .map(|s| format!(
                        ", standing stature {} {}",
                        atb_checks::checklist::fmt_num(s),
                        u.length
                    ))
                    .unwrap_or_default()
            )?;
            if !h.attached.is_empty() {
                writeln!(
                    out,
                    "      jointed to it, not counted: segments {:?}",
                    h.attached
                )?;
            }
        }
    }
    for v in &f.vehicle_segments.vehicles {
        writeln!(
            out,
            "  vehicle segment {} {} (C-card group {})",
            v.segment,
            v.name,
            v.vehicle + 1
        )?;
    }
    writeln!(out, "  ground segment  {} GRND", f.vehicle_segments.ground)?;
    for v in &f.vehicles {
        writeln!(
            out,
            "  vehicle      {:?}: {:?}, NATAB {}, {} table rows ({})",
            v.title,
            v.kind,
            v.params.natab,
            v.pulse.len(),
            cite(v.span)
        )?;
    }
    writeln!(out, "\nplanes ({})", f.planes.len())?;
    for p in &f.planes {
        let [a, b, c] = p.points;
        writeln!(
            out,
            "  {:3} {:20}  P1 {:?}  P2 {:?}  P3 {:?}  ({})",
            p.number,
            p.name,
            a,
            b,
            c,
            cite(p.span)
        )?;
    }
    writeln!(out, "\nfunctions ({})", f.functions.len())?;
    for func in &f.functions {
        let desc = match func.parts.first() {
            Some(FunctionPart::Constant { value, .. }) => format!("constant {value}"),
            Some(FunctionPart::Polynomial { coefficients, .. }) => {
                format!("polynomial {coefficients:?}")
            }
            Some(FunctionPart::Table { points, .. }) => format!("table of {} points", points.len()),
            None => "no parts".into(),
        };
        let second = if func.parts.len() > 1 {
            " + second part"
        } else {
            ""
        };
        writeln!(
            out,
            "  {:3} {:20}  D0 {} |D1| {}  {desc}{second}  ({})",
            func.number,
            func.title,
            func.d[0],
            func.d[1].abs(),
            cite(func.span)
        )?;
    }
    writeln!(out, "\nplane contacts ({})", f.plane_contacts.len())?;
    for c in &f.plane_contacts {
        writeln!(
            out,
            "  plane {:3} (on {:3}) vs segment {:3} {:4} ellipsoid {:4}  functions {:?}  NX {}  out {}  ({})",
            c.plane,
            c.attached_segment,
            c.contact_segment,
            segment_name(c.contact_segment).unwrap_or_default(),
            c.ellipsoid,
            c.functions,
            c.option,
            c.output,
            cite(c.span)
        )?;
    }
    writeln!(out, "\nsegment contacts ({})", f.segment_contacts.len())?;
    for c in &f.segment_contacts {
        writeln!(
            out,
            "  segment {:3} ell {:3} vs segment {:3} ell {:3}  functions {:?}  out {}  ({})",
            c.segment,
            c.ellipsoid,
            c.contact_segment,
            c.other_ellipsoid,
            c.functions,
            c.output,
            cite(c.span)
        )?;
    }
    Ok(())
}

/// What only an `.aou` holds: the run's files, diagnostics, time histories.
fn echo_text(f: &AouFile, out: &mut dyn Write) -> std::io::Result<()> {
    if let Some(rf) = &f.run_files {
        writeln!(out, "\nrun files ({})", rf.span)?;
        if let Some(b) = &rf.time_history_base {
            writeln!(out, "  time-history base {b}")?;
        }
        for a in &rf.time_history_files {
            writeln!(out, "  .t{}–.t{}  {}", a.first_unit, a.last_unit, a.kind)?;
        }
    }
    let d = &f.diagnostics;
    writeln!(out, "\ndiagnostics")?;
    writeln!(
        out,
        "  convergence failures {}",
        d.convergence_failures.len()
    )?;
    if let (Some(first), Some(last)) = (
        d.convergence_failures.first(),
        d.convergence_failures.last(),
    ) {
        writeln!(
            out,
            "    first at {} s on {} ({}), last at {} s",
            first.time_s, first.segment, first.span, last.time_s
        )?;
    }
    writeln!(out, "\ntime histories ({})", f.time_histories.len())?;
    for s in &f.time_histories {
        writeln!(
            out,
            "  unit {:3} {:50} {:4} rows  {} ({})",
            s.unit,
            s.title,
            s.time_ms.len(),
            s.source.file,
            s.source.span
        )?;
    }
    for c in f.companions.iter().filter(|c| !c.found) {
        writeln!(out, "  announced but not found: {}", c.file)?;
    }
    writeln!(out, "  warnings {}", d.warnings.len())?;
    for w in &d.warnings {
        writeln!(out, "    {w}")?;
    }
    writeln!(out, "  sections kept as rows {}", f.blocks.len())?;
    for b in &f.blocks {
        writeln!(
            out,
            "    {} ({}, {}): {:?}, {} rows",
            b.span,
            b.region,
            b.kind.as_str(),
            b.title,
            b.rows.len()
        )?;
    }
    writeln!(out, "  unparsed blocks {}", f.unparsed.len())?;
    for b in &f.unparsed {
        writeln!(
            out,
            "    {} ({}, {} lines): {}",
            b.span,
            b.region,
            b.lines.len(),
            b.lines.first().map(|s| s.trim()).unwrap_or("")
        )?;
    }
    Ok(())
}
