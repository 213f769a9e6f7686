//! # atb-deck: ATB V.3 input decks, read and written
//!
//! An ATB input deck comes in two forms: the list-directed `.LIN` of the
//! Windows front end (one READ a line, values blank-separated, a trailing
//! `CARD X.Y` label that the program never reads, FORMAT.md §7) and the
//! fixed-format `.ain` of ATB's own example (Fortran columns, §1). Both are
//! read here into the same model the echo reader fills from an `.aou`
//! ([`atb_model::Cards`]), and written back from it: the card grammar in
//! [`cards`] is written once, its read half against a [`Source`], its write
//! half against a [`Sink`].
//!
//! Principal types: [`Deck`] (the cards, every line with its label, the
//! cards read), [`DeckFormat`], [`DeckError`]; [`read`], [`write`];
//! [`echo`] turns an echo's cards into writable ones, listing what the echo
//! cannot show; [`compare`] lists the differences of two sets of cards
//! within the echo's print precision.
//!
//! ```
//! let lin = "\"1/1/26\"    CARD A.1.a\n\"DEMO\"    CARD A.1.b\n\"\"    CARD A.1.c\n";
//! // A deck that stops after card A.1 is an error naming the card it needed.
//! let err = atb_deck::read(lin.as_bytes(), "demo.LIN").unwrap_err();
//! assert!(err.to_string().contains("A.3"));
//! ```

pub mod cards;
pub mod compare;
pub mod echo;
pub mod error;
pub mod format;
pub mod sink;
pub mod source;

use std::path::{Path, PathBuf};

use atb_model::{Cards, Warning};
use serde::{Deserialize, Serialize};

pub use error::DeckError;
pub use sink::{AinSink, LinSink, Sink};
pub use source::{DeckCursor, DeckLine, FixedSource, ListSource, Record, Source};

/// Which form a deck is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DeckFormat {
    /// List-directed (`.LIN`).
    Lin,
    /// Fixed format (`.ain`).
    Ain,
}

impl DeckFormat {
    pub fn extension(self) -> &'static str {
        match self {
            DeckFormat::Lin => "LIN",
            DeckFormat::Ain => "ain",
        }
    }
}

/// A deck read into the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Deck {
    pub name: String,
    pub format: DeckFormat,
    pub cards: Cards,
    /// Every line, with its label.
    pub lines: Vec<DeckLine>,
    /// Every card read: label, first line, number of lines.
    pub records: Vec<Record>,
    /// Non-blank lines after the last card the grammar knows (none for a
    /// well-formed deck), with their line numbers.
    pub unparsed: Vec<(u32, String)>,
    /// Cross-reference warnings (atb_model::xref).
    pub warnings: Vec<Warning>,
}

impl std::ops::Deref for Deck {
    type Target = Cards;
    fn deref(&self) -> &Cards {
        &self.cards
    }
}

impl Deck {
    /// `2657_4.LIN, line 8 (CARD B.2.a)`.
    pub fn cite(&self, line: u32) -> String {
        match self
            .lines
            .iter()
            .find(|l| l.number == line)
            .and_then(|l| l.label.clone())
        {
            Some(label) => format!("{}, line {line} (card {label})", self.name),
            None => format!("{}, line {line}", self.name),
        }
    }
}

/// Which form `bytes` are in: a `.LIN` starts with a quoted date; an `.aou`
/// listing (its ATB banner) is not a deck.
pub fn detect(bytes: &[u8], name: &str) -> Result<DeckFormat, DeckError> {
    let text = String::from_utf8_lossy(bytes.get(..bytes.len().min(4096)).unwrap_or(bytes));
    let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
    if text.contains("Articulated Total Body") && first.starts_with('1') {
        return Err(DeckError::NotADeck {
            file: name.into(),
            reason: "this is an ATB output listing (.aou), not an input deck".into(),
        });
    }
    if bytes.is_empty() || first.is_empty() {
        return Err(DeckError::NotADeck {
            file: name.into(),
            reason: "the file is empty".into(),
        });
    }
    if bytes.iter().take(4096).filter(|b| **b < 0x09).count() > 16 {
        return Err(DeckError::NotADeck {
            file: name.into(),
            reason: "the file is binary".into(),
        });
    }
    let t = first.trim_start();
    if t.starts_with('"') || t.starts_with('\'') {
        Ok(DeckFormat::Lin)
    } else {
        Ok(DeckFormat::Ain)
    }
}

/// Read a deck from its bytes; `name` names the file in errors and citations.
pub fn read(bytes: &[u8], name: &str) -> Result<Deck, DeckError> {
    let format = detect(bytes, name)?;
    let fixed = format == DeckFormat::Ain;
    let lines = source::lines(bytes, fixed);
    let mut src: Box<dyn Source> = if fixed {
        Box::new(FixedSource::new(lines.clone(), name))
    } else {
        Box::new(ListSource::new(lines.clone(), name))
    };
    let (header, a_extra) = cards::a::read(src.as_mut())?;
    let mut c = Cards::new(header);
    c.extra.extend(a_extra);
    cards::b::read(src.as_mut(), &mut c)?;
    cards::c::read(src.as_mut(), &mut c)?;
    cards::d::read(src.as_mut(), &mut c)?;
    cards::e::read(src.as_mut(), &mut c)?;
    cards::f::read(src.as_mut(), &mut c)?;
    cards::g::read(src.as_mut(), &mut c)?;
    cards::h::read(src.as_mut(), &mut c)?;
    c.derive();
    let warnings = atb_model::xref::cross_check(&c);
    let records = src.records().to_vec();
    let used: std::collections::BTreeSet<u32> = records
        .iter()
        .flat_map(|r| r.line..r.line + r.lines)
        .collect();
    let unparsed = lines
        .iter()
        .filter(|l| !l.text.trim().is_empty() && !l.text.trim_start().starts_with('#'))
        .filter(|l| !used.contains(&l.number))
        .map(|l| (l.number, l.text.clone()))
        .collect();
    Ok(Deck {
        name: name.to_string(),
        format,
        cards: c,
        lines,
        records,
        unparsed,
        warnings,
    })
}

const EXTENSIONS: [&str; 2] = ["lin", "ain"];

/// The deck beside output `aou` with its stem: `case.LIN`, `case.lin`,
/// `case.ain` (any case). ATB's own example names its output `sledout.aou`
/// after `sled.ain`, so a stem with a trailing `out` is tried next.
pub fn beside(aou: &Path) -> Option<PathBuf> {
    let dir = aou
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let stem = aou.file_stem()?.to_string_lossy().to_ascii_lowercase();
    let stems: Vec<String> = match stem.strip_suffix("out") {
        Some(s) if !s.is_empty() => vec![stem.clone(), s.to_string()],
        _ => vec![stem.clone()],
    };
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            let ext = p.extension().map(|x| x.to_string_lossy().to_ascii_lowercase());
            let s = p.file_stem().map(|x| x.to_string_lossy().to_ascii_lowercase());
            matches!((ext, s), (Some(e), Some(s)) if EXTENSIONS.contains(&e.as_str()) && stems.contains(&s))
        })
        .collect();
    found.sort();
    // The exact stem before the `…out` one.
    found.sort_by_key(|p| {
        p.file_stem()
            .map(|x| x.to_string_lossy().to_ascii_lowercase())
            != Some(stem.clone())
    });
    found.into_iter().next()
}

/// Read a deck from disk.
pub fn read_path(path: impl AsRef<std::path::Path>) -> Result<Deck, DeckError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path)
        .map_err(|e| DeckError::Io(path.display().to_string(), e.to_string()))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    read(&bytes, &name)
}

/// Write `cards` as a deck.
pub fn write(c: &Cards, format: DeckFormat) -> String {
    let mut sink: Box<dyn Sink> = match format {
        DeckFormat::Lin => Box::new(LinSink::default()),
        DeckFormat::Ain => Box::new(AinSink::default()),
    };
    cards::a::write(sink.as_mut(), &c.header);
    cards::b::write(sink.as_mut(), c);
    cards::c::write(sink.as_mut(), c);
    cards::d::write(sink.as_mut(), c);
    cards::e::write(sink.as_mut(), c);
    cards::f::write(sink.as_mut(), c);
    cards::g::write(sink.as_mut(), c);
    cards::h::write(sink.as_mut(), c);
    sink.finish()
}
