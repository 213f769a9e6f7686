//! Where a card's values come from: the lines of a deck, read one READ at a
//! time either list-directed (`.LIN`, FORMAT.md §7.2) or by a Fortran
//! format (`.ain`, §1). The card grammar in [`crate::cards`] is written once
//! against [`Source`]; the two implementations differ only in how a READ
//! takes values from lines.

use atb_model::Span;

use crate::error::DeckError;
use crate::format::{Format, Kind, Step};

/// A value as read, with its place.
#[derive(Debug, Clone, PartialEq)]
pub struct Val {
    pub value: Value,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Int(i64),
    Real(f64),
    Text(String),
}

impl Val {
    pub fn f(&self) -> f64 {
        match &self.value {
            Value::Int(i) => *i as f64,
            Value::Real(r) => *r,
            Value::Text(_) => f64::NAN,
        }
    }
    pub fn i(&self) -> i64 {
        match &self.value {
            Value::Int(i) => *i,
            Value::Real(r) => *r as i64,
            Value::Text(_) => 0,
        }
    }
    pub fn s(&self) -> String {
        match &self.value {
            Value::Text(s) => s.clone(),
            Value::Int(i) => i.to_string(),
            Value::Real(r) => r.to_string(),
        }
    }
}

/// One line of the deck: its number (1-based), text, and the label the
/// writer put at its end (`CARD B.2.a`, or columns 73– of a fixed deck).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DeckLine {
    pub number: u32,
    pub text: String,
    pub label: Option<String>,
}

/// Split a deck into lines (CRLF or LF), keeping each line's label.
pub fn lines(bytes: &[u8], fixed: bool) -> Vec<DeckLine> {
    let text: String = match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes.iter().map(|b| *b as char).collect(),
    };
    let text = text
        .strip_prefix('\u{feff}')
        .unwrap_or(&text)
        .replace('\0', " ");
    text.split('\n')
        .enumerate()
        .map(|(k, l)| {
            let l = l.strip_suffix('\r').unwrap_or(l).to_string();
            let label = if fixed {
                fixed_label(&l)
            } else {
                lin_label(&l)
            };
            DeckLine {
                number: u32::try_from(k + 1).unwrap_or(u32::MAX),
                text: l,
                label,
            }
        })
        .collect()
}

/// `... CARD B.2.a` / `... Card H.1.a`: the trailing label of a `.LIN` line.
fn lin_label(l: &str) -> Option<String> {
    let t = l.trim_end();
    let at = t.rfind("CARD ").or_else(|| t.rfind("Card "))?;
    let before = t.get(..at)?;
    // Outside a quoted string: an even number of quotes before it.
    if before.matches('"').count() % 2 == 1 {
        return None;
    }
    Some(t.get(at..)?.split_whitespace().nth(1)?.to_string())
}

/// Columns 73 on of a fixed-format card (the sled deck's `B.2`, `D.2`).
fn fixed_label(l: &str) -> Option<String> {
    let t = l.get(72..).map(str::trim).unwrap_or("");
    (!t.is_empty()).then(|| t.to_string())
}

/// Reading cards.
pub trait Source {
    /// One READ of `n` items under the fixed-format layout `fmt` (in a
    /// list-directed deck the layout only gives each item's kind). Starts a
    /// new line.
    fn read(&mut self, card: &str, fmt: &str, n: usize) -> Result<Vec<Val>, DeckError>;
    /// True for a fixed-format deck.
    fn fixed(&self) -> bool;
    /// The first integer of the next READ (under `fmt`), without consuming
    /// it: a count that sizes the rest of the same READ (H.4's KSG).
    fn peek_count(&self, fmt: &str) -> Option<i64>;
    /// The lines and the position both kinds of deck share.
    fn cursor(&self) -> &DeckCursor;
    fn cursor_mut(&mut self) -> &mut DeckCursor;

    /// Consume one line without reading it (a dummy record), with its span.
    fn skip_record(&mut self, card: &str) -> Result<Span, DeckError> {
        let c = self.cursor_mut();
        let line = c.lines.get(c.pos).ok_or_else(|| DeckError::Truncated {
            file: c.name.clone(),
            card: card.to_string(),
            expected: "a record".into(),
        })?;
        let number = line.number;
        c.pos += 1;
        c.records.push(Record {
            card: card.to_string(),
            line: number,
            lines: 1,
        });
        Ok(span(number, 0))
    }
    /// The next line's label, if it has one (for sections we read by label).
    fn peek_label(&self) -> Option<String> {
        self.peek_line().and_then(|l| l.label.clone())
    }
    /// The next line, if any.
    fn peek_line(&self) -> Option<&DeckLine> {
        let c = self.cursor();
        c.lines.get(c.pos)
    }
    /// Non-blank lines not consumed yet.
    fn remaining(&self) -> usize {
        let c = self.cursor();
        c.lines
            .iter()
            .skip(c.pos)
            .filter(|l| !l.text.trim().is_empty())
            .count()
    }
    /// Skip comment lines (a first item starting with `#`, CHECK_COMMENT).
    fn skip_comments(&mut self) {
        let c = self.cursor_mut();
        while c
            .lines
            .get(c.pos)
            .is_some_and(|l| l.text.trim_start().starts_with('#'))
        {
            c.pos += 1;
        }
    }
    /// Every card read so far: label, first line, line count.
    fn records(&self) -> &[Record] {
        &self.cursor().records
    }
}

/// A deck's lines, the next one to read, and the cards read so far.
#[derive(Debug, Clone)]
pub struct DeckCursor {
    pub lines: Vec<DeckLine>,
    pub pos: usize,
    pub records: Vec<Record>,
    pub name: String,
}

impl DeckCursor {
    pub fn new(lines: Vec<DeckLine>, name: &str) -> Self {
        DeckCursor {
            lines,
            pos: 0,
            records: Vec::new(),
            name: name.to_string(),
        }
    }

    /// The most values the rest of the deck can hold (every value takes at
    /// least one column): a READ asking for more is cut short, and is
    /// refused before anything is sized by the count.
    pub fn room(&self) -> usize {
        self.lines
            .iter()
            .skip(self.pos)
            .map(|l| l.text.len() + 1)
            .sum()
    }

    /// Refuse a READ of `n` values the deck cannot hold.
    pub fn check_room(&self, card: &str, n: usize) -> Result<(), DeckError> {
        let room = self.room();
        if n > room {
            return Err(DeckError::Truncated {
                file: self.name.clone(),
                card: card.to_string(),
                expected: format!("{n} value(s), more than the {room} columns left in the deck"),
            });
        }
        Ok(())
    }
}

/// A card as it was read: its label, the deck line it started on and how
/// many lines it took.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Record {
    pub card: String,
    pub line: u32,
    pub lines: u32,
}

fn span(line: u32, col: usize) -> Span {
    Span {
        line,
        page: 0,
        column: u32::try_from(col + 1).ok(),
        file: None,
    }
}

/// A list-directed deck (`.LIN`).
pub struct ListSource {
    cur: DeckCursor,
}

/// A token of a list-directed line: its text (quotes removed for strings),
/// whether it was quoted, its 0-based column, and a repeat count (`3*0`).
#[derive(Debug, Clone, PartialEq)]
struct Token {
    text: String,
    quoted: bool,
    col: usize,
    repeat: usize,
    /// A `/` ends the READ.
    slash: bool,
}

fn tokenize(line: &str) -> Vec<Token> {
    let b: Vec<char> = line.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b.get(i).copied().unwrap_or(' ');
        if c == ' ' || c == ',' || c == '\t' {
            i += 1;
            continue;
        }
        if c == '/' {
            out.push(Token {
                text: String::new(),
                quoted: false,
                col: i,
                repeat: 1,
                slash: true,
            });
            break;
        }
        if c == '"' || c == '\'' {
            let q = c;
            let start = i;
            i += 1;
            let mut s = String::new();
            while i < b.len() {
                let d = b.get(i).copied().unwrap_or(q);
                if d == q {
                    if b.get(i + 1) == Some(&q) {
                        s.push(q);
                        i += 2;
                        continue;
                    }
                    i += 1;
                    break;
                }
                s.push(d);
                i += 1;
            }
            out.push(Token {
                text: s,
                quoted: true,
                col: start,
                repeat: 1,
                slash: false,
            });
            continue;
        }
        let start = i;
        while i < b.len() && !matches!(b.get(i), Some(' ' | ',' | '\t' | '/')) {
            i += 1;
        }
        let text: String = b.get(start..i).unwrap_or(&[]).iter().collect();
        // r*c repeats.
        let (repeat, text) = match text.split_once('*') {
            Some((r, v)) if !r.is_empty() && r.chars().all(|c| c.is_ascii_digit()) => {
                (r.parse().unwrap_or(1), v.to_string())
            }
            _ => (1, text),
        };
        out.push(Token {
            text,
            quoted: false,
            col: start,
            repeat,
            slash: false,
        });
    }
    out
}

fn parse_int(t: &str) -> Option<i64> {
    t.trim_start_matches('+').parse().ok()
}

fn parse_real(t: &str) -> Option<f64> {
    let t = t.replace(['D', 'd'], "E");
    let t = t.trim_start_matches('+');
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

impl ListSource {
    pub fn new(lines: Vec<DeckLine>, name: &str) -> Self {
        ListSource {
            cur: DeckCursor::new(lines, name),
        }
    }

    fn err(&self, line: u32, col: usize, expected: String, found: String) -> DeckError {
        DeckError::Syntax {
            file: self.cur.name.clone(),
            line,
            column: u32::try_from(col + 1).unwrap_or(u32::MAX),
            expected,
            found,
        }
    }
}

impl Source for ListSource {
    fn peek_count(&self, _fmt: &str) -> Option<i64> {
        let l = self.cur.lines.get(self.cur.pos)?;
        let t = tokenize(&l.text).into_iter().next()?;
        parse_int(&t.text)
    }

    fn read(&mut self, card: &str, fmt: &str, n: usize) -> Result<Vec<Val>, DeckError> {
        self.cur.check_room(card, n)?;
        let kinds = Format::parse(fmt).kinds(n);
        let first_line = self.cur.pos;
        let mut out: Vec<Val> = Vec::with_capacity(n);
        'lines: while out.len() < n {
            let Some(line) = self.cur.lines.get(self.cur.pos) else {
                return Err(DeckError::Truncated {
                    file: self.cur.name.clone(),
                    card: card.to_string(),
                    expected: format!("{} more value(s)", n - out.len()),
                });
            };
            let number = line.number;
            let text = line.text.clone();
            self.cur.pos += 1;
            for tok in tokenize(&text) {
                if tok.slash {
                    // `/` ends the READ: the items left keep their defaults.
                    while out.len() < n {
                        let kind = kinds.get(out.len()).copied().unwrap_or(Kind::Real);
                        let value = match kind {
                            Kind::Int => Value::Int(0),
                            Kind::Real => Value::Real(0.0),
                            Kind::Text => Value::Text(String::new()),
                        };
                        out.push(Val {
                            value,
                            span: span(number, tok.col),
                        });
                    }
                    break 'lines;
                }
                let kind = kinds.get(out.len()).copied().unwrap_or(Kind::Real);
                let value = match kind {
                    Kind::Text => Some(Value::Text(tok.text.clone())),
                    Kind::Int if !tok.quoted => {
                        parse_int(&tok.text).map(Value::Int).or_else(|| {
                            parse_real(&tok.text)
                                .filter(|v| v.fract() == 0.0)
                                .map(|v| Value::Int(v as i64))
                        })
                    }
                    Kind::Real if !tok.quoted => parse_real(&tok.text).map(Value::Real),
                    _ => None,
                };
                let Some(value) = value else {
                    // A label or stray text where a number belongs: the line
                    // ends here (labels are never read, FORMAT.md §7.2).
                    if out.is_empty() && self.cur.pos == first_line + 1 {
                        return Err(self.err(
                            number,
                            tok.col,
                            format!("{card}: a {kind:?} value"),
                            tok.text,
                        ));
                    }
                    continue 'lines;
                };
                for _ in 0..tok.repeat.max(1) {
                    if out.len() < n {
                        out.push(Val {
                            value: value.clone(),
                            span: span(number, tok.col),
                        });
                    }
                }
                if out.len() >= n {
                    break 'lines;
                }
            }
        }
        let used = u32::try_from(self.cur.pos - first_line).unwrap_or(u32::MAX);
        let line = self
            .cur
            .lines
            .get(first_line)
            .map(|l| l.number)
            .unwrap_or(0);
        self.cur.records.push(Record {
            card: card.to_string(),
            line,
            lines: used,
        });
        Ok(out)
    }

    fn fixed(&self) -> bool {
        false
    }

    fn cursor(&self) -> &DeckCursor {
        &self.cur
    }

    fn cursor_mut(&mut self) -> &mut DeckCursor {
        &mut self.cur
    }
}

/// A fixed-format deck (`.ain`).
pub struct FixedSource {
    cur: DeckCursor,
}

impl FixedSource {
    pub fn new(lines: Vec<DeckLine>, name: &str) -> Self {
        FixedSource {
            cur: DeckCursor::new(lines, name),
        }
    }
}

/// A numeric field read as Fortran does on input: blank is 0, a decimal
/// point in the field overrides the format's decimals, `D` exponents, and
/// an exponent without its letter (`1.5-3`).
fn fixed_number(field: &str, kind: Kind, decimals: usize) -> Option<Value> {
    let t = field.trim();
    if t.is_empty() {
        return Some(match kind {
            Kind::Int => Value::Int(0),
            _ => Value::Real(0.0),
        });
    }
    // Embedded blanks in numeric fields are ignored (BN).
    let t: String = t.chars().filter(|c| *c != ' ').collect();
    match kind {
        Kind::Int => parse_int(&t).map(Value::Int),
        _ => {
            if let Some(v) = parse_real(&t) {
                let v = if !t.contains('.') && !t.contains(['E', 'e', 'D', 'd']) && decimals > 0 {
                    v / 10f64.powi(i32::try_from(decimals).unwrap_or(0))
                } else {
                    v
                };
                return Some(Value::Real(v));
            }
            // `1.5-3` → 1.5E-3
            let k = t
                .char_indices()
                .skip(1)
                .find(|(_, c)| *c == '-' || *c == '+')?
                .0;
            let (m, e) = t.split_at(k);
            parse_real(&format!("{m}E{e}")).map(Value::Real)
        }
    }
}

impl Source for FixedSource {
    fn peek_count(&self, fmt: &str) -> Option<i64> {
        let l = self.cur.lines.get(self.cur.pos)?;
        let first = Format::parse(fmt)
            .steps(1)
            .into_iter()
            .find_map(|s| match s {
                Step::Field { col, width, .. } => Some((col, width)),
                Step::Record => None,
            })?;
        let field: String = l.text.chars().skip(first.0).take(first.1).collect();
        match fixed_number(&field, Kind::Int, 0)? {
            Value::Int(i) => Some(i),
            _ => None,
        }
    }

    fn read(&mut self, card: &str, fmt: &str, n: usize) -> Result<Vec<Val>, DeckError> {
        self.cur.check_room(card, n)?;
        let steps = Format::parse(fmt).steps(n);
        let first = self.cur.pos;
        let mut line =
            self.cur
                .lines
                .get(self.cur.pos)
                .cloned()
                .ok_or_else(|| DeckError::Truncated {
                    file: self.cur.name.clone(),
                    card: card.to_string(),
                    expected: format!("{n} value(s)"),
                })?;
        self.cur.pos += 1;
        let mut out = Vec::with_capacity(n);
        for st in steps {
            match st {
                Step::Record => {
                    line = self.cur.lines.get(self.cur.pos).cloned().ok_or_else(|| {
                        DeckError::Truncated {
                            file: self.cur.name.clone(),
                            card: card.to_string(),
                            expected: format!("{} more value(s)", n - out.len()),
                        }
                    })?;
                    self.cur.pos += 1;
                }
                Step::Field {
                    col,
                    width,
                    kind,
                    decimals,
                } => {
                    let field: String = line.text.chars().skip(col).take(width).collect();
                    let value = match kind {
                        Kind::Text => Some(Value::Text(field.trim_end().to_string())),
                        _ => fixed_number(&field, kind, decimals),
                    };
                    let Some(value) = value else {
                        return Err(DeckError::Syntax {
                            file: self.cur.name.clone(),
                            line: line.number,
                            column: u32::try_from(col + 1).unwrap_or(u32::MAX),
                            expected: format!("{card}: a {kind:?} field of {width} columns"),
                            found: field,
                        });
                    };
                    out.push(Val {
                        value,
                        span: span(line.number, col),
                    });
                }
            }
        }
        let start = self.cur.lines.get(first).map(|l| l.number).unwrap_or(0);
        let used = u32::try_from(self.cur.pos - first).unwrap_or(u32::MAX);
        self.cur.records.push(Record {
            card: card.to_string(),
            line: start,
            lines: used,
        });
        Ok(out)
    }

    fn fixed(&self) -> bool {
        true
    }

    fn cursor(&self) -> &DeckCursor {
        &self.cur
    }

    fn cursor_mut(&mut self) -> &mut DeckCursor {
        &mut self.cur
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn list_directed_lines_labels_and_continuation() {
        let text = "\"LT \"    29.92467    1.352168    CARD B.2.a\n0    0    0.25    25    0.5    100    \n2    1000    3    1000    \n3*0 /\n";
        let mut s = ListSource::new(lines(text.as_bytes(), false), "t.LIN");
        assert_eq!(s.cursor().lines[0].label.as_deref(), Some("B.2.a"));
        let v = s.read("B.2.a", "A4, 2F6.0", 3).unwrap();
        assert_eq!(v[0].value, Value::Text("LT ".into()));
        assert_eq!(v[2].f(), 1.352168);
        assert_eq!(v[2].span.line, 1);
        // One READ over two unlabelled lines (an E.4.b table).
        let t = s.read("E.4.b", "6F12.0", 10).unwrap();
        assert_eq!(t[9].f(), 1000.0);
        assert_eq!(t[6].span.line, 3);
        let r = s.read("X", "5I4", 5).unwrap();
        assert_eq!(
            r.iter().map(|v| v.i()).collect::<Vec<_>>(),
            vec![0, 0, 0, 0, 0]
        );
    }

    #[test]
    fn fixed_fields() {
        let text = " LT  134.7721.62801.01011.79545.16807.43603.7780.00000.00000-.0720   0  B.2 \n";
        let mut s = FixedSource::new(lines(text.as_bytes(), true), "t.ain");
        assert_eq!(s.cursor().lines[0].label.as_deref(), Some("B.2"));
        let v = s.read("B.2", "A4, 2X, 10F6.0, I4", 12).unwrap();
        assert_eq!(v[0].s(), " LT");
        assert_eq!(v[1].f(), 34.772);
        assert_eq!(v[10].f(), -0.072);
        assert_eq!(v[11].i(), 0);
        assert_eq!(v[1].span.column, Some(7));
        assert_eq!(fixed_number("   0", Kind::Real, 0), Some(Value::Real(0.0)));
        assert_eq!(fixed_number(" 123", Kind::Real, 2), Some(Value::Real(1.23)));
    }
}
