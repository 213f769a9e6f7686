//! `atb-audit series FILE [--unit N] [--csv]`: one time-history series for
//! spreadsheet users. FILE is a `.aou` (its embedded tables and companion
//! `.tNN` files) or a `.tNN` file read on its own.

use std::io::Write;
use std::path::Path;

use atb_aou::{SeriesItem, TimeSeries};

use crate::Fatal;

pub fn load(path: &Path) -> Result<Vec<TimeSeries>, Fatal> {
    let is_tnn = path.extension().and_then(|e| e.to_str()).is_some_and(|e| {
        e.len() == 3
            && e.to_ascii_lowercase().starts_with('t')
            && e[1..].chars().all(|c| c.is_ascii_digit())
    });
    if is_tnn {
        let bytes = std::fs::read(path).map_err(|e| Fatal(format!("{}: {e}", path.display())))?;
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let (series, warnings) = atb_aou::read_time_histories(&bytes, &name);
        for w in warnings {
            eprintln!("atb-audit: warning: {}: {w}", path.display());
        }
        if series.is_empty() {
            return Err(Fatal(format!(
                "{}: no time-history table found",
                path.display()
            )));
        }
        Ok(series)
    } else {
        Ok(atb_aou::read_path(path)?.time_histories)
    }
}

pub fn item_label(item: &SeriesItem) -> String {
    item.label()
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

pub fn write_csv(s: &TimeSeries, out: &mut dyn Write) -> std::io::Result<()> {
    let mut header = vec!["time (ms)".to_string()];
    for c in &s.columns {
        let item = c.item.and_then(|i| s.items.get(i)).map(item_label);
        let unit = if c.unit.is_empty() {
            String::new()
        } else {
            format!(" ({})", c.unit)
        };
        header.push(match item {
            Some(i) => format!("{i}: {}{unit}", c.name),
            None => format!("{}{unit}", c.name),
        });
    }
    writeln!(
        out,
        "{}",
        header
            .iter()
            .map(|h| csv_field(h))
            .collect::<Vec<_>>()
            .join(",")
    )?;
    for (k, t) in s.time_ms.iter().enumerate() {
        let mut row = vec![format!("{t}")];
        for col in &s.values {
            row.push(col.get(k).map(|v| format!("{v}")).unwrap_or_default());
        }
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}

pub fn run(path: &Path, unit: Option<u32>, csv: bool, out: &mut dyn Write) -> Result<u8, Fatal> {
    let series = load(path)?;
    let chosen: Vec<&TimeSeries> = match unit {
        Some(u) => series.iter().filter(|s| s.unit == u).collect(),
        None if csv => series.first().into_iter().collect(),
        None => series.iter().collect(),
    };
    if chosen.is_empty() {
        let have: Vec<String> = series.iter().map(|s| s.unit.to_string()).collect();
        return Err(Fatal(format!(
            "{}: no time-history unit {} (units present: {})",
            path.display(),
            unit.map(|u| u.to_string()).unwrap_or_default(),
            if have.is_empty() {
                "none".into()
            } else {
                have.join(", ")
            }
        )));
    }
    for s in chosen {
        if csv {
            write_csv(s, out)?;
        } else {
            writeln!(
                out,
                "unit {} {:?} ({:?}) from {} ({}): {} rows {}–{} ms, {} columns",
                s.unit,
                s.title,
                s.kind,
                s.source.file,
                s.source.span,
                s.time_ms.len(),
                s.time_ms.first().copied().unwrap_or(f64::NAN),
                s.time_ms.last().copied().unwrap_or(f64::NAN),
                s.columns.len()
            )?;
            for (i, item) in s.items.iter().enumerate() {
                writeln!(out, "  item {i}: {}", item_label(item))?;
            }
        }
    }
    Ok(0)
}
