//! What ATB prints after the input echo: the files used for the run, the
//! integrator's convergence failures, MAIN3D snapshot pages, harness results,
//! postprocessor (HIC/HSI/CSI) results, and the elapsed-CPU table with the
//! run's start and end stamps.

use serde::{Deserialize, Serialize};

use crate::cursor::{indexed_row, key_values, Cursor};
use crate::fortran::{field_real, numbers};
use crate::text::{Line, Span};

/// One announced range of time-history files, e.g. "Plane/segment force data
/// are in files with extensions .t31 through .t31".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnnouncedFiles {
    /// The kind as printed (`Plane/segment force`).
    pub kind: String,
    pub first_unit: u32,
    pub last_unit: u32,
    pub span: Span,
}

/// The "files used for this run" section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct RunFiles {
    pub directory: String,
    /// `None` when the name is blank (ATB writes NUL bytes for an unset name).
    pub input_file: Option<String>,
    /// How many NUL bytes stood where the input file name belongs.
    pub input_file_nul_bytes: usize,
    pub list_directed_file: Option<String>,
    pub standard_output: Option<String>,
    pub view_file: Option<String>,
    pub tape8_file: Option<String>,
    /// Base name of the `.tNN` companion files, when the run wrote them.
    pub time_history_base: Option<String>,
    pub time_history_files: Vec<AnnouncedFiles>,
    /// Other statements of the section, verbatim.
    pub notes: Vec<String>,
    pub span: Span,
}

impl RunFiles {
    /// Every announced unit number, in order.
    pub fn announced_units(&self) -> Vec<u32> {
        self.time_history_files
            .iter()
            .flat_map(|a| a.first_unit..=a.last_unit.min(a.first_unit.saturating_add(999)))
            .collect()
    }
}

/// A `DINTG Conv. Test` line with its `Test failed at time` line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConvergenceFailure {
    /// Time of the failed step, UNITT (from the `Test failed` line).
    pub time_s: f64,
    /// Time printed on the test line, ms.
    pub time_ms: f64,
    /// Integrator step H at failure, UNITT.
    pub step: f64,
    /// Segment symbol as printed (symbols can repeat; see `segment_index`).
    pub segment: String,
    /// The segment's index when the symbol names exactly one segment.
    pub segment_index: Option<i64>,
    /// `ANG VEL`, `ANG ACC`, `LIN VEL`, `LIN ACC`.
    pub quantity: String,
    /// The six printed numbers (magnitude, errors, tolerances).
    pub values: Vec<f64>,
    pub span: Span,
}

/// A row of a snapshot table: index, symbol and the numbers after them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SnapshotRow {
    pub index: i64,
    pub symbol: String,
    pub values: Vec<f64>,
    pub span: Span,
}

/// A table within a snapshot page, with the header lines that title it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SnapshotTable {
    pub heading: Vec<String>,
    pub rows: Vec<SnapshotRow>,
    /// Lines inside the table that are not rows (e.g. total kinetic energy).
    pub other_lines: Vec<(Span, String)>,
}

/// A MAIN3D print (segment kinematics, external accelerations, inertial
/// joint forces) or a harness-belt results print at one time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// `main3d` or `harness_belts`.
    pub kind: String,
    pub time_ms: f64,
    pub tables: Vec<SnapshotTable>,
    pub span: Span,
}

/// A value printed by the postprocessor (HIC, HSI, CSI, MSC).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LabelledValue {
    pub label: String,
    pub value: f64,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InjuryResults {
    pub values: Vec<LabelledValue>,
    pub lines: Vec<(Span, String)>,
    pub span: Span,
}

/// The numbers of a printed line (`HIC =  0.0431  Time duration =  1.500
/// TO  38.000 msec` → 0.0431, 1.5, 38).
fn numbers_in(text: &str) -> Vec<f64> {
    text.split(|c: char| c.is_whitespace() || c == '=')
        .filter_map(|w| w.parse::<f64>().ok())
        .collect()
}

/// The HIC ATB's postprocessor printed, with its window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PrintedHic {
    pub value: f64,
    pub start_ms: f64,
    pub end_ms: f64,
    pub span: Span,
}

impl InjuryResults {
    fn line(&self, starts: &str) -> Option<(Span, Vec<f64>)> {
        self.lines
            .iter()
            .find(|(_, t)| t.trim_start().starts_with(starts))
            .map(|(s, t)| (*s, numbers_in(t.split_once('=').map(|x| x.1).unwrap_or(t))))
    }

    /// `HIC = v  Time duration = a TO b msec`.
    pub fn hic(&self) -> Option<PrintedHic> {
        let (span, v) = self.line("HIC =")?;
        match v.as_slice() {
            [value, start, end, ..] => Some(PrintedHic {
                value: *value,
                start_ms: *start,
                end_ms: *end,
                span,
            }),
            _ => None,
        }
    }

    /// `HSI = v`.
    pub fn hsi(&self) -> Option<(f64, Span)> {
        let (span, v) = self.line("HSI =")?;
        v.first().map(|x| (*x, span))
    }

    /// `Max  head resultant = v G's at t msec`: (G, ms, span).
    pub fn max_resultant(&self) -> Option<(f64, f64, Span)> {
        let (span, v) = self.line("Max")?;
        match v.as_slice() {
            [g, t, ..] => Some((*g, *t, span)),
            _ => None,
        }
    }

    /// `H.12  2  0  1` on the postprocessor control page: the H.1 point of
    /// HIC and HSI (1-based), the CSI point and the body number.
    pub fn controls(&self) -> Option<([i64; 3], Span)> {
        let (span, t) = self
            .lines
            .iter()
            .find(|(_, t)| t.trim_start().starts_with("H.12"))?;
        let v: Vec<i64> = t
            .split_whitespace()
            .skip(1)
            .filter_map(|w| w.parse().ok())
            .collect();
        match v.as_slice() {
            [a, b, c, ..] => Some(([*a, *b, *c], *span)),
            _ => None,
        }
    }
}

/// One row of the elapsed CPU table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CpuRow {
    pub routine: String,
    pub calls: i64,
    pub seconds: f64,
    pub percent: f64,
    pub span: Span,
}

/// "Elapsed CPU Time" page: the run finished and said so.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CpuTime {
    pub total_seconds: f64,
    pub rows: Vec<CpuRow>,
    pub started: Option<String>,
    pub ended: Option<String>,
    pub elapsed: Option<String>,
    pub span: Span,
}

pub(crate) fn is_run_files(l: &Line<'_>) -> bool {
    l.contains("The various files used for this run")
}

fn after<'a>(l: &Line<'a>, key: &str) -> Option<String> {
    let p = l.find(key)? + key.len();
    let t = l.text(p, l.bytes.len());
    (!t.is_empty()).then_some(t)
}

pub(crate) fn parse_run_files(cur: &mut Cursor<'_>) -> RunFiles {
    let head = cur.advance();
    let mut rf = RunFiles {
        span: head.map(|h| h.span()).unwrap_or_default(),
        ..RunFiles::default()
    };
    if let Some(d) = cur.peek().filter(|l| !l.is_blank() && !l.contains(":")) {
        rf.directory = d.to_text().trim().to_string();
        cur.advance();
    }
    loop {
        cur.skip_blank();
        let Some(l) = cur.peek() else { break };
        if l.starts_page() || l.contains("DINTG Conv. Test") {
            break;
        }
        if let Some(p) = l.find("The input file name for this run is:") {
            let raw = l.cols(p + 36, l.bytes.len());
            rf.input_file_nul_bytes = raw.iter().filter(|b| **b == 0).count();
            let name = crate::text::decode(crate::text::trim(raw));
            rf.input_file = (!name.is_empty()).then_some(name);
        } else if let Some(v) = after(&l, "The list-directed file name created is:") {
            rf.list_directed_file = Some(v);
        } else if let Some(v) = after(&l, "The standard output is in file:") {
            rf.standard_output = Some(v);
        } else if let Some(v) = after(&l, "Output data for VIEW are in structured file:") {
            rf.view_file = Some(v);
        } else if let Some(v) = after(&l, "Tape 8 output is saved in:") {
            rf.tape8_file = Some(v);
        } else if let Some(v) = after(&l, "Tabular time history data have the file name:") {
            rf.time_history_base = Some(v);
        } else if let (Some(d), Some(e)) = (
            l.find("data are in files with extensions"),
            l.find("through"),
        ) {
            let kind = l.text(1, d);
            let ext = |s: &str| s.trim().trim_start_matches(".t").parse::<u32>().ok();
            let first = ext(&l.text(d + 33, e));
            let last = ext(&l.text(e + 7, l.bytes.len()));
            match (first, last) {
                (Some(first_unit), Some(last_unit)) => rf.time_history_files.push(AnnouncedFiles {
                    kind,
                    first_unit,
                    last_unit,
                    span: l.span(),
                }),
                _ => rf.notes.push(l.to_text().trim().to_string()),
            }
        } else {
            let known = l.contains("There were no individual tabular time history files")
                || l.contains("There was no Tape 8 file")
                || l.contains("The range of the file name extension")
                || l.contains("file name")
                || l.contains("file:")
                || l.contains("files");
            if !known {
                break;
            }
            rf.notes.push(l.to_text().trim().to_string());
        }
        cur.advance();
    }
    rf
}

pub(crate) fn is_convergence(l: &Line<'_>) -> bool {
    l.contains("DINTG Conv. Test")
}

/// A `DINTG Conv. Test` line and, when it follows, its `Test failed` line.
pub(crate) fn parse_convergence(cur: &mut Cursor<'_>) -> Option<ConvergenceFailure> {
    let l = cur.advance()?;
    let p = l.find("Conv. Test")? + "Conv. Test".len();
    // F10.3 time (ms), 2X, A4 symbol, 2X, A7 quantity, then numbers.
    let time_ms = field_real(l.cols(p, p + 10)).unwrap_or(f64::NAN);
    let segment = l.text(p + 12, p + 16);
    let quantity = l.text(p + 18, p + 25);
    let values = numbers(l.cols(p + 25, l.bytes.len())).unwrap_or_default();
    let mut f = ConvergenceFailure {
        time_s: time_ms / 1000.0,
        time_ms,
        step: f64::NAN,
        segment,
        segment_index: None,
        quantity,
        values,
        span: l.span(),
    };
    cur.skip_blank();
    if let Some(n) = cur.peek().filter(|n| n.contains("Test failed at time")) {
        let kv = key_values(n.bytes);
        if let Some(t) = kv.first() {
            f.time_s = t.1;
        }
        if let Some(h) = kv.get(1) {
            f.step = h.1;
        }
        cur.advance();
    } else {
        cur.warn(
            l.span(),
            "convergence test line without its `Test failed at time` line",
        );
    }
    Some(f)
}

pub(crate) fn is_snapshot(l: &Line<'_>) -> bool {
    l.starts_page()
        && (l.contains("MAIN3D Functions for Time=") || l.contains("Harness Belt Results for Time"))
}

/// A MAIN3D or harness-results print: its first page and the pages that
/// continue it (bare page headers), as tables of indexed rows.
pub(crate) fn parse_snapshot(cur: &mut Cursor<'_>) -> Option<Snapshot> {
    let head = cur.advance()?;
    let kind = if head.contains("MAIN3D") {
        "main3d"
    } else {
        "harness_belts"
    };
    let kv = key_values(head.bytes);
    let time_ms = kv.first().map(|k| k.1).unwrap_or(f64::NAN);
    let mut s = Snapshot {
        kind: kind.into(),
        time_ms,
        tables: Vec::new(),
        span: head.span(),
    };
    let mut heading: Vec<String> = Vec::new();
    loop {
        let Some(l) = cur.peek() else { break };
        if is_postprocessor_controls(cur) {
            break;
        }
        if l.is_blank() || crate::cursor::is_bare_page_header(&l, &[]) {
            cur.advance();
            continue;
        }
        if l.starts_page() || l.contains("DINTG Conv. Test") {
            break;
        }
        if let Some(r) = indexed_row(&l, 4, 8).filter(|r| !r.values.is_empty()) {
            if !heading.is_empty() || s.tables.is_empty() {
                s.tables.push(SnapshotTable {
                    heading: std::mem::take(&mut heading),
                    rows: Vec::new(),
                    other_lines: Vec::new(),
                });
            }
            if let Some(t) = s.tables.last_mut() {
                t.rows.push(SnapshotRow {
                    index: r.index,
                    symbol: r.symbol,
                    values: r.values,
                    span: r.span,
                });
            }
            cur.advance();
            continue;
        }
        // A numbers-only line right after rows belongs to the table (totals).
        let only_numbers = numbers(l.bytes).is_ok_and(|v| !v.is_empty());
        match s.tables.last_mut() {
            Some(t) if heading.is_empty() && only_numbers => t
                .other_lines
                .push((l.span(), l.to_text().trim().to_string())),
            _ => heading.push(l.to_text().trim().to_string()),
        }
        cur.advance();
    }
    if !heading.is_empty() {
        s.tables.push(SnapshotTable {
            heading,
            rows: Vec::new(),
            other_lines: Vec::new(),
        });
    }
    Some(s)
}

/// The postprocessor control page (the H.12 echo): its title on the
/// page-start line or alone on a line, or a bare page header before it.
pub(crate) fn is_postprocessor_controls(cur: &Cursor<'_>) -> bool {
    const TITLE: &str = "Postprocessor Control Parameters";
    match (cur.peek(), cur.peek_at(1)) {
        (Some(l), _) if l.contains(TITLE) && (l.starts_page() || l.to_text().trim() == TITLE) => {
            true
        }
        (Some(l), Some(n)) => crate::cursor::is_bare_page_header(&l, &[]) && n.contains(TITLE),
        _ => false,
    }
}

pub(crate) fn is_injury(l: &Line<'_>) -> bool {
    l.starts_page() && l.contains("HIC, HSI, CSI")
}

/// HIC/HSI/CSI/MSC results (or the postprocessor control page): every
/// `label = value` with its span, and the lines verbatim.
pub(crate) fn parse_injury(cur: &mut Cursor<'_>) -> Option<InjuryResults> {
    let head = cur.advance()?;
    let mut r = InjuryResults {
        values: Vec::new(),
        lines: Vec::new(),
        span: head.span(),
    };
    loop {
        let Some(l) = cur.peek() else { break };
        if l.starts_page() || l.contains("DINTG Conv. Test") {
            break;
        }
        if !l.is_blank() {
            let text = l.to_text().trim().to_string();
            for (label, value) in key_values(l.bytes) {
                r.values.push(LabelledValue {
                    label,
                    value,
                    span: l.span(),
                });
            }
            r.lines.push((l.span(), text));
        }
        cur.advance();
    }
    Some(r)
}

pub(crate) fn is_cpu(l: &Line<'_>) -> bool {
    l.starts_page() && l.contains("Elapsed CPU Time =")
}

pub(crate) fn parse_cpu(cur: &mut Cursor<'_>) -> Option<CpuTime> {
    let head = cur.advance()?;
    let kv = key_values(head.bytes);
    let mut c = CpuTime {
        total_seconds: kv.first().map(|k| k.1).unwrap_or(f64::NAN),
        rows: Vec::new(),
        started: None,
        ended: None,
        elapsed: None,
        span: head.span(),
    };
    loop {
        let Some(l) = cur.peek() else { break };
        if l.starts_page() {
            break;
        }
        let body = crate::text::decode(l.body());
        if l.is_blank() || body.starts_with("Sub ") {
        } else if let Some(v) = after(&l, "The run started at:") {
            c.started = Some(v);
        } else if let Some(v) = after(&l, "The run ended at:") {
            c.ended = Some(v);
        } else if let Some(v) = after(&l, "Elapsed CPU time:") {
            c.elapsed = Some(v);
        } else {
            let mut words = body.split_whitespace();
            let routine = words.next().unwrap_or("").to_string();
            let rest: Vec<f64> = words.filter_map(|w| w.parse().ok()).collect();
            match rest.as_slice() {
                [calls, secs, pct] => c.rows.push(CpuRow {
                    routine,
                    calls: *calls as i64,
                    seconds: *secs,
                    percent: *pct,
                    span: l.span(),
                }),
                [secs, pct] if routine == "Total" => c.rows.push(CpuRow {
                    routine,
                    calls: 0,
                    seconds: *secs,
                    percent: *pct,
                    span: l.span(),
                }),
                _ => break,
            }
        }
        cur.advance();
    }
    Some(c)
}
