//! The line cursor every section parser reads through, and the helpers they
//! share: skipping page furniture, reading `index symbol numbers...` rows,
//! recording warnings with their spans.

use crate::error::{ReadError, Result};
use crate::fortran::{field_int, numbers};
use crate::text::{card_tag, decode, trim, Line, Span};

pub use atb_model::Warning;

pub(crate) struct Cursor<'a> {
    pub lines: &'a [Line<'a>],
    pub pos: usize,
    pub warnings: Vec<Warning>,
}

impl<'a> Cursor<'a> {
    pub fn new(lines: &'a [Line<'a>]) -> Self {
        Cursor {
            lines,
            pos: 0,
            warnings: Vec::new(),
        }
    }

    pub fn peek(&self) -> Option<Line<'a>> {
        self.lines.get(self.pos).copied()
    }

    /// The line `k` lines ahead of the next one (`peek_at(0) == peek()`).
    pub fn peek_at(&self, k: usize) -> Option<Line<'a>> {
        self.lines.get(self.pos + k).copied()
    }

    pub fn advance(&mut self) -> Option<Line<'a>> {
        let l = self.peek();
        if l.is_some() {
            self.pos += 1;
        }
        l
    }

    pub fn last_line_number(&self) -> u32 {
        self.lines.last().map(|l| l.number).unwrap_or(0)
    }

    pub fn warn(&mut self, span: Span, message: impl Into<String>) {
        self.warnings.push(Warning {
            message: message.into(),
            span,
        });
    }

    pub fn skip_blank(&mut self) {
        while let Some(l) = self.peek() {
            if l.is_blank() {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    /// Skip blank lines, bare page headers (`1 ... Page N` with no title, or
    /// with one of `titles` repeated) and bare card-tag lines: the furniture
    /// between the rows of a section that runs over a page break.
    pub fn skip_furniture(&mut self, titles: &[&str]) {
        while let Some(l) = self.peek() {
            if l.is_blank() || is_bare_page_header(&l, titles) || is_bare_tag(&l) {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    /// Error for a file that ends inside a section of the input echo.
    pub fn truncated(&self, section: &str, expected: impl Into<String>) -> ReadError {
        ReadError::Truncated {
            last_line: self.last_line_number(),
            section: section.into(),
            expected: expected.into(),
        }
    }

    /// Next line, or the truncation error for `section`.
    pub fn expect_line(&mut self, section: &str, expected: &str) -> Result<Line<'a>> {
        match self.advance() {
            Some(l) => Ok(l),
            None => Err(self.truncated(section, expected)),
        }
    }
}

/// A page-start line whose title is empty or one of `titles`.
pub(crate) fn is_bare_page_header(l: &Line<'_>, titles: &[&str]) -> bool {
    if !l.starts_page() || crate::text::printed_page_number(l.bytes).is_none() {
        return false;
    }
    let title = page_title(l);
    title.is_empty() || titles.iter().any(|t| title.starts_with(t))
}

/// The title of a page-start line: text between column 2 and the `Page N`.
pub(crate) fn page_title(l: &Line<'_>) -> String {
    let b = l.bytes;
    let end = crate::text::find(b, "Page")
        .into_iter()
        .chain(crate::text::find(b, "PAGE"))
        .filter(|i| *i > 80)
        .min()
        .unwrap_or(b.len());
    decode(trim(b.get(1..end).unwrap_or(&[])))
}

/// A line holding only a card tag at the right margin (and maybe `0`).
pub(crate) fn is_bare_tag(l: &Line<'_>) -> bool {
    if card_tag(l).is_none() {
        return false;
    }
    let b = l.bytes;
    let tag_start = crate::text::find(b, "Card").unwrap_or(b.len());
    trim(b.get(1..tag_start).unwrap_or(&[])).is_empty()
}

/// A table row `index symbol v1 v2 ...`: the index in 0-based columns
/// `[0, sym_start)`, the symbol in `[sym_start, sym_end)`, numbers after.
#[derive(Debug, Clone)]
pub(crate) struct IndexedRow {
    pub index: i64,
    pub symbol: String,
    pub values: Vec<f64>,
    pub span: Span,
}

pub(crate) fn indexed_row(l: &Line<'_>, sym_start: usize, sym_end: usize) -> Option<IndexedRow> {
    let index = field_int(l.cols(0, sym_start)).ok()?;
    let symbol = l.text(sym_start, sym_end);
    let values = numbers(l.cols(sym_end, l.bytes.len())).ok()?;
    Some(IndexedRow {
        index,
        symbol,
        values,
        span: l.span(),
    })
}

/// Read consecutive indexed rows with exactly `n` values (or any count when
/// `n` is `None`), skipping page furniture between them. Stops at the first
/// line that is not such a row.
pub(crate) fn indexed_rows(
    cur: &mut Cursor<'_>,
    sym_start: usize,
    sym_end: usize,
    n: Option<usize>,
    titles: &[&str],
) -> Vec<IndexedRow> {
    let mut rows = Vec::new();
    loop {
        let save = cur.pos;
        cur.skip_furniture(titles);
        let Some(l) = cur.peek() else { break };
        match indexed_row(&l, sym_start, sym_end) {
            Some(r) if n.is_none_or(|n| r.values.len() == n) => {
                rows.push(r);
                cur.pos += 1;
            }
            _ => {
                cur.pos = save;
                break;
            }
        }
    }
    rows
}

/// `[a, b, c]` from a slice known to hold at least `start + 3` values.
pub(crate) fn vec3(v: &[f64], start: usize) -> [f64; 3] {
    [
        v.get(start).copied().unwrap_or(f64::NAN),
        v.get(start + 1).copied().unwrap_or(f64::NAN),
        v.get(start + 2).copied().unwrap_or(f64::NAN),
    ]
}

pub(crate) fn get(v: &[f64], i: usize) -> f64 {
    v.get(i).copied().unwrap_or(f64::NAN)
}

/// Values `key = number` found anywhere on a line (`NDINT =   4  DT =0.002`).
pub(crate) fn key_values(b: &[u8]) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(rel) = b.get(i..).and_then(|r| memchr::memchr(b'=', r)) {
        let eq = i + rel;
        let before = trim(b.get(..eq).unwrap_or(&[]));
        let key_start = before
            .iter()
            .rposition(|c| crate::text::is_space(*c) || *c == b',')
            .map(|p| p + 1)
            .unwrap_or(0);
        let key = decode(before.get(key_start..).unwrap_or(&[]));
        let after = b.get(eq + 1..).unwrap_or(&[]);
        let after_trim = crate::text::trim_start(after);
        let skipped = after.len() - after_trim.len();
        if let Ok((rest, v)) = crate::fortran::real(after_trim) {
            out.push((key, v));
            i = eq + 1 + skipped + (after_trim.len() - rest.len());
        } else {
            i = eq + 1;
        }
    }
    out
}

pub(crate) fn lookup(kv: &[(String, f64)], key: &str) -> Option<f64> {
    kv.iter().find(|(k, _)| k == key).map(|(_, v)| *v)
}
