//! [`AouFile`]: one `.aou` read — the input cards as echoed ([`Cards`], in
//! the model crate) and what the run printed after them.

use serde::{Deserialize, Serialize};

use crate::blocks::NamedBlock;
use crate::cards::c::VehiclePath;
use crate::cards::g::HarnessPlay;
use crate::cursor::Warning;
use crate::document::{Companion, Diagnostics, UnparsedBlock};
use crate::run::{CpuTime, InjuryResults, RunFiles, Snapshot};
use crate::text::{split_lines, Span};
use crate::th::{self, TablePage, TimeSeries};
use atb_model::Cards;

/// An ATB `.aou` file read into typed structures. Field names and shapes are
/// the JSON contract documented in `docs/model.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AouFile {
    /// The input cards as echoed (flattened into the JSON: `header`,
    /// `segments`, `planes`, …). `AouFile` dereferences to them, so a card
    /// field reads directly: `file.segments`.
    #[serde(flatten)]
    pub cards: Cards,
    /// "Vehicle Paths to Ground", printed after the C cards.
    pub vehicle_paths: Vec<VehiclePath>,
    pub run_files: Option<RunFiles>,
    pub snapshots: Vec<Snapshot>,
    pub injury: Vec<InjuryResults>,
    pub cpu: Option<CpuTime>,
    /// HBPLAY harness-belt diagnostics printed during the run.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub run_harness_play: Vec<HarnessPlay>,
    /// Sections kept as rows: known by title but not read field by field, or
    /// unfamiliar (see [`crate::blocks`]).
    #[serde(default)]
    pub blocks: Vec<NamedBlock>,
    /// Time-history pages printed inside the `.aou` (`Page: NN.pp`), as read;
    /// their rows are in `time_histories`.
    #[serde(skip)]
    pub table_pages: Vec<TablePage>,
    /// Every time-history series: those printed inside the `.aou` and those
    /// of the companion `.tNN` files found beside it.
    pub time_histories: Vec<TimeSeries>,
    /// Companion files the run announced, and whether they were found.
    pub companions: Vec<Companion>,
    pub diagnostics: Diagnostics,
    pub unparsed: Vec<UnparsedBlock>,
    /// Line number of the first line after the input echo (the run-files
    /// section), 0 when not found.
    pub echo_end_line: u32,
}

impl AouFile {
    /// The series of time-history unit `unit`.
    pub fn series(&self, unit: u32) -> Option<&TimeSeries> {
        self.time_histories.iter().find(|s| s.unit == unit)
    }

    /// Look for the companion `.tNN` files announced by the run-files section
    /// in `dir`, read those present, attach their series, and warn once about
    /// those missing (a user often receives the `.aou` alone).
    pub fn attach_companions(&mut self, dir: &std::path::Path) {
        let Some(rf) = &self.run_files else { return };
        let Some(base) = rf.time_history_base.clone() else {
            return;
        };
        let units = rf.announced_units();
        let span = rf.span;
        let mut missing = Vec::new();
        let first_new = self.time_histories.len();
        for unit in units {
            let name = format!("{base}.t{unit}");
            let candidates = [name.clone(), format!("{base}.T{unit}")];
            let found = candidates.iter().map(|n| dir.join(n)).find(|p| p.is_file());
            match found.map(|p| std::fs::read(&p)) {
                Some(Ok(bytes)) => {
                    let k = u16::try_from(self.companions.len()).unwrap_or(u16::MAX);
                    let (series, w) = th::read_time_histories(&bytes, &name);
                    for mut s in series {
                        s.source.span = s.source.span.in_file(k);
                        for r in s.rows.iter_mut().chain(s.pages.iter_mut()) {
                            *r = r.in_file(k);
                        }
                        if s.unit != unit {
                            self.warn(
                                s.source.span,
                                format!("{name} holds unit {} (expected {unit})", s.unit),
                            );
                        }
                        self.time_histories.push(s);
                    }
                    for x in w {
                        self.warn(x.span.in_file(k), format!("{name}: {}", x.message));
                    }
                    let lines = split_lines(&bytes).iter().map(|l| l.to_text()).collect();
                    self.companions.push(Companion {
                        unit,
                        file: name,
                        found: true,
                        lines,
                    });
                }
                Some(Err(e)) => {
                    self.warn(span, format!("{name}: cannot be read: {e}"));
                    self.companions.push(Companion {
                        unit,
                        file: name,
                        found: false,
                        lines: Vec::new(),
                    });
                }
                None => {
                    missing.push(name.clone());
                    self.companions.push(Companion {
                        unit,
                        file: name,
                        found: false,
                        lines: Vec::new(),
                    });
                }
            }
        }
        if !missing.is_empty() {
            self.warn(
                span,
                format!(
                    "{} announced time-history file(s) not found beside the .aou: {}",
                    missing.len(),
                    missing.join(", ")
                ),
            );
        }
        crate::resolve::link_series(self, first_new);
    }

    /// The points of the H.1–H.3 requests as the time-history headings print
    /// them (the echo's summary of H cards does not): `(card, item index,
    /// point)`, for a deck regenerated from this file.
    pub fn time_history_points(&self) -> Vec<(String, usize, [f64; 3])> {
        let mut out = Vec::new();
        for s in &self.time_histories {
            let Some(card) = s
                .requested_by
                .iter()
                .map(|r| r.card.as_str())
                .find(|c| matches!(*c, "H.1" | "H.2" | "H.3"))
            else {
                continue;
            };
            for (k, item) in s.items.iter().enumerate() {
                if let crate::th::SeriesItem::Point { point, .. } = item {
                    if !out
                        .iter()
                        .any(|(c, j, _): &(String, usize, [f64; 3])| c == card && *j == k)
                    {
                        out.push((card.to_string(), k, *point));
                    }
                }
            }
        }
        out
    }

    /// The "Postprocessor Control Parameters" the echo prints for the H.12
    /// card (`H.12  2  0  1`), as one line, with its place.
    pub fn postprocessor_controls(&self) -> Option<(String, Span)> {
        self.injury
            .iter()
            .flat_map(|r| r.lines.iter())
            .find(|(_, text)| text.starts_with("H.12"))
            .map(|(span, text)| (text.split_whitespace().collect::<Vec<_>>().join(" "), *span))
    }

    /// Keep the lines of the input deck this run is compared with, so that a
    /// span into the deck (`span.in_file(k)`) cites `deck.LIN, line 8`.
    /// Returns `k`; a deck attached twice keeps its first index.
    pub fn attach_deck(&mut self, name: &str, lines: Vec<String>) -> u16 {
        if let Some(k) = self.companions.iter().position(|c| c.file == name) {
            return u16::try_from(k).unwrap_or(u16::MAX);
        }
        self.companions.push(Companion {
            unit: 0,
            file: name.to_string(),
            found: true,
            lines,
        });
        u16::try_from(self.companions.len() - 1).unwrap_or(u16::MAX)
    }

    /// Where a span points, for a reader: `page 13, line 407` in the `.aou`,
    /// or `2657_4.t31, line 61` in a companion file.
    pub fn cite(&self, span: Span) -> String {
        match span.file.and_then(|k| self.companions.get(usize::from(k))) {
            Some(c) => format!("{}, line {}", c.file, span.line),
            None => format!("page {}, line {}", span.page, span.line),
        }
    }

    pub(crate) fn warn(&mut self, span: Span, message: String) {
        let w = Warning { message, span };
        self.diagnostics.warnings.push(w.to_string());
        self.diagnostics.warning_details.push(w);
    }

    /// Name of segment `index`: a body segment's symbol, `VEH`, `VEH1`… for
    /// vehicle segments, `GRND` for the ground.
    pub fn segment_name(&self, index: i64) -> Option<String> {
        if let Some(n) = self.cards.card_segment_name(index) {
            return Some(n);
        }
        self.snapshots
            .iter()
            .flat_map(|s| s.tables.iter())
            .flat_map(|t| t.rows.iter())
            .find(|r| r.index == index)
            .map(|r| r.symbol.clone())
    }
}

impl std::ops::Deref for AouFile {
    type Target = Cards;
    fn deref(&self) -> &Cards {
        &self.cards
    }
}

impl std::ops::DerefMut for AouFile {
    fn deref_mut(&mut self) -> &mut Cards {
        &mut self.cards
    }
}
