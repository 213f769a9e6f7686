//! Sections the reader keeps as rows: known by their title but without a
//! field-by-field layout in FORMAT.md (slip-joint unlock conditions, applied
//! force functions, constraints, belts, air bags, wind, water), or not known
//! at all.
//!
//! Such a section is a [`NamedBlock`]: its kind, title, card tag and every
//! row with its numbers and span. The main loop hands a section to a known
//! parser the moment one claims its first line, so an unfamiliar section never
//! hides the sections after it, and nothing in it is dropped: a reviewer sees
//! it listed, and the checks can say which part of the run was not read.

use serde::{Deserialize, Serialize};

use crate::text::{card_tag, Line, Span};

/// What an uninterpreted section is, from its title or card tag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BlockKind {
    /// `Unlock Conditions for Slip Joints` (joints with |JTYPE| ≥ 5).
    SlipJointUnlock,
    /// Applied force or torque functions (D.1 NFORCE, cards D.9).
    AppliedForces,
    /// Rolling/sliding constraints (D.1 NQ).
    Constraints,
    /// Belts (D.1 NBLT).
    Belts,
    /// Air bags (D.1 NBAG).
    Airbags,
    /// Wind forces (D.1 NWINDF).
    Wind,
    /// Water forces (D.1 NWATER).
    Water,
    /// Euler-joint or flexible-element inputs (B.4.b, B.5.b/c).
    JointExtras,
    /// A message printed by a routine during the run (routine name first).
    RunMessage,
    /// A section this reader does not know.
    Unfamiliar,
}

impl BlockKind {
    pub fn as_str(self) -> &'static str {
        match self {
            BlockKind::SlipJointUnlock => "slip-joint unlock conditions",
            BlockKind::AppliedForces => "applied force/torque functions",
            BlockKind::Constraints => "constraints",
            BlockKind::Belts => "belts",
            BlockKind::Airbags => "air bags",
            BlockKind::Wind => "wind forces",
            BlockKind::Water => "water forces",
            BlockKind::JointExtras => "Euler/flexible joint inputs",
            BlockKind::RunMessage => "run message",
            BlockKind::Unfamiliar => "unfamiliar section",
        }
    }
}

/// One row of a block: the line as printed and the numbers it holds (empty
/// for prose).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BlockRow {
    pub text: String,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub numbers: Vec<f64>,
    pub span: Span,
}

/// A titled section kept as rows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedBlock {
    pub kind: BlockKind,
    pub title: String,
    /// The right-margin card tag, when the page prints one (`D.9`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub card: Option<String>,
    /// `input echo` or `run output`.
    pub region: String,
    pub rows: Vec<BlockRow>,
    pub span: Span,
}

/// The title of a line that can start a section: a page title, or prose
/// beginning with a letter (`0 Unlock Conditions for Slip Joints`).
pub(crate) fn title_of(l: &Line<'_>) -> Option<String> {
    if l.starts_page() {
        let t = crate::cursor::page_title(l);
        return (!t.is_empty()).then_some(t);
    }
    let body = l.body();
    let first = body.first()?;
    if !first.is_ascii_alphabetic() {
        return None;
    }
    let text = crate::text::decode(body);
    // A title is words, not a row of numbers behind a name.
    let numeric = text
        .split_whitespace()
        .filter(|w| crate::fortran::numbers(w.as_bytes()).is_ok_and(|v| !v.is_empty()))
        .count();
    let words = text.split_whitespace().count();
    (numeric * 2 < words.max(1)).then(|| match card_tag(l) {
        Some(tag) => {
            text.get(..text.rfind("Card").unwrap_or(text.len()))
                .unwrap_or(&text)
                .trim()
                .to_string()
                + &format!(" (Card {tag})")
        }
        None => text.trim().to_string(),
    })
}

/// Classify by title words and card tag.
pub(crate) fn kind_of(title: &str, card: Option<&str>) -> BlockKind {
    let t = title.to_ascii_lowercase();
    let card = card.unwrap_or("");
    if t.contains("unlock") || t.contains("slip joint") {
        BlockKind::SlipJointUnlock
    } else if t.contains("applied force")
        || t.contains("applied torque")
        || t.contains("force function")
        || t.contains("torque function")
        || card.starts_with("D.9")
    {
        BlockKind::AppliedForces
    } else if t.contains("constraint") || card.starts_with("D.6") {
        BlockKind::Constraints
    } else if t.contains("air bag") || t.contains("airbag") || card.starts_with("D.4") {
        BlockKind::Airbags
    } else if (t.contains("belt") && !t.contains("harness")) || card.starts_with("D.3") {
        BlockKind::Belts
    } else if t.contains("wind") {
        BlockKind::Wind
    } else if t.contains("water") {
        BlockKind::Water
    } else if t.contains("euler") || t.contains("flexible") {
        BlockKind::JointExtras
    } else {
        BlockKind::Unfamiliar
    }
}

/// A routine's message in the run output: the line begins with an upper-case
/// routine name followed by text (`HBPLAY Time = …`, `EQUILB …`).
pub(crate) fn is_run_message(l: &Line<'_>) -> bool {
    let body = l.body();
    let word: Vec<u8> = body
        .iter()
        .take_while(|c| c.is_ascii_alphanumeric() || **c == b'_')
        .copied()
        .collect();
    word.len() >= 4
        && word
            .iter()
            .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || *c == b'_')
        && word.first().is_some_and(|c| c.is_ascii_uppercase())
        && body
            .get(word.len())
            .is_some_and(|c| *c == b' ' || *c == b':' || *c == b'-')
}

/// Build a block from a run of lines no parser claimed. `None` when the run
/// does not start with a title (it stays an unparsed block).
pub(crate) fn block_of(lines: &[Line<'_>], region: &str) -> Option<NamedBlock> {
    let first = lines.iter().find(|l| !l.is_blank())?;
    let title = title_of(first)?;
    let card = lines.iter().take(3).find_map(card_tag);
    let kind = if region == "run output" && is_run_message(first) {
        BlockKind::RunMessage
    } else {
        kind_of(&title, card.as_deref())
    };
    let rows = lines
        .iter()
        .filter(|l| !l.is_blank())
        .map(|l| BlockRow {
            text: l.to_text(),
            numbers: crate::fortran::numbers(l.bytes).unwrap_or_default(),
            span: l.span(),
        })
        .collect();
    Some(NamedBlock {
        kind,
        title,
        card,
        region: region.to_string(),
        rows,
        span: first.span(),
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn line(s: &'static str) -> Line<'static> {
        Line {
            bytes: s.as_bytes(),
            number: 7,
            page: 3,
        }
    }

    #[test]
    fn titles_and_kinds() {
        let l = line("0 Unlock Conditions for Slip Joints");
        assert_eq!(
            title_of(&l).as_deref(),
            Some("Unlock Conditions for Slip Joints")
        );
        assert_eq!(
            kind_of("Unlock Conditions for Slip Joints", None),
            BlockKind::SlipJointUnlock
        );
        assert_eq!(
            kind_of("Applied Force Functions", None),
            BlockKind::AppliedForces
        );
        assert_eq!(title_of(&line("  1 FRP    0.000    0.000")), None);
        assert!(is_run_message(&line("0 HBPLAY Time =     2.000 msec.")));
        assert!(!is_run_message(&line("0 Test failed at time")));
    }

    #[test]
    fn block_keeps_every_row() {
        let ls = [
            line("0 Applied Force Functions"),
            line(""),
            line("    1   20   -28.900   36.000    2.800"),
        ];
        let b = block_of(&ls, "input echo").unwrap();
        assert_eq!(b.kind, BlockKind::AppliedForces);
        assert_eq!(b.rows.len(), 2);
        assert_eq!(b.rows[1].numbers, vec![1.0, 20.0, -28.9, 36.0, 2.8]);
        assert_eq!(b.span.line, 7);
    }
}
