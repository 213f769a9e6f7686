//! Writing cards: the mirror of [`crate::source`]. The card grammar writes
//! each READ's values through a [`Sink`]; [`LinSink`] writes one list-directed
//! line per READ (values four blanks apart, strings quoted, the trailing
//! `CARD X.Y` label the archive's decks use), [`AinSink`] writes the
//! fixed-format records of the card's Fortran layout (label in columns 73–,
//! where the layout leaves them free).

use atb_model::ExtraCard;

use crate::format::{fit_int, fit_real, Format, Kind, Step};

/// A value to write.
#[derive(Debug, Clone, PartialEq)]
pub enum Out {
    I(i64),
    R(f64),
    S(String),
}

pub trait Sink {
    fn fixed(&self) -> bool;
    /// One READ's values under the fixed layout `fmt`.
    fn write(&mut self, card: &str, fmt: &str, values: &[Out]);
    /// A dummy record (a blank card in a fixed deck, `0` in a list-directed one).
    fn dummy(&mut self, card: &str);
    /// A card kept verbatim.
    fn extra(&mut self, e: &ExtraCard);
    fn finish(self: Box<Self>) -> String;
}

/// A real as the archive's decks write it: the shortest text that reads
/// back to the same value (`0.002`, `6.25E-05`, `386.088`).
pub fn shortest(v: f64) -> String {
    if !v.is_finite() {
        return "0".into();
    }
    if v == v.trunc() && v.abs() < 1e15 {
        return format!("{}", v as i64);
    }
    let plain = format!("{v}");
    if v.abs() >= 1e-4 && v.abs() < 1e7 {
        plain
    } else {
        let e = format!("{v:E}");
        match e.split_once('E') {
            Some((m, x)) => {
                let x: i32 = x.parse().unwrap_or(0);
                format!("{m}E{}{:02}", if x < 0 { '-' } else { '+' }, x.abs())
            }
            None => plain,
        }
    }
}

/// Cards whose continuation records are separate READs, labelled each
/// (`F.1.a`, `F.3.a`, `F.4.a`, `D.7`: 18 values a card); other READs that
/// run over several records continue on unlabelled lines (`E.4.b`, `C.3`).
fn labels_each_record(card: &str) -> bool {
    matches!(
        card,
        "F.1.a" | "F.3.a" | "F.4.a" | "D.7" | "F.8.a" | "F.8.b"
    )
}

/// A list-directed deck.
#[derive(Default)]
pub struct LinSink {
    out: Vec<String>,
}

impl Sink for LinSink {
    fn fixed(&self) -> bool {
        false
    }

    fn write(&mut self, card: &str, fmt: &str, values: &[Out]) {
        // Split where the fixed layout starts a new record (reversion).
        let steps = Format::parse(fmt).steps(values.len());
        let mut records: Vec<Vec<&Out>> = vec![Vec::new()];
        let mut k = 0;
        for s in steps {
            match s {
                Step::Record => records.push(Vec::new()),
                Step::Field { .. } => {
                    if let (Some(v), Some(r)) = (values.get(k), records.last_mut()) {
                        r.push(v);
                    }
                    k += 1;
                }
            }
        }
        for (i, r) in records.iter().enumerate() {
            let mut line = r
                .iter()
                .map(|v| match v {
                    Out::I(i) => i.to_string(),
                    Out::R(x) => shortest(*x),
                    Out::S(s) => format!("\"{}\"", s.replace('"', "\"\"")),
                })
                .collect::<Vec<_>>()
                .join("    ");
            if i == 0 || labels_each_record(card) {
                line.push_str(&format!("    CARD {card}"));
            } else {
                line.push_str("    ");
            }
            self.out.push(line);
        }
    }

    fn dummy(&mut self, card: &str) {
        self.out.push(format!("    0    CARD {card}"));
    }

    fn extra(&mut self, e: &ExtraCard) {
        if e.fixed {
            // Values of a fixed card, blank-separated.
            for l in &e.lines {
                let mut l = l.get(..72.min(l.len())).unwrap_or(l).trim_end().to_string();
                l.push_str(&format!("    CARD {}", e.card));
                self.out.push(l);
            }
        } else {
            self.out.extend(e.lines.iter().cloned());
        }
    }

    fn finish(self: Box<Self>) -> String {
        let mut s = self.out.join("\r\n");
        s.push_str("\r\n");
        s
    }
}

/// A fixed-format deck.
#[derive(Default)]
pub struct AinSink {
    out: Vec<String>,
}

impl Sink for AinSink {
    fn fixed(&self) -> bool {
        true
    }

    fn write(&mut self, card: &str, fmt: &str, values: &[Out]) {
        let steps = Format::parse(fmt).steps(values.len());
        let mut records: Vec<String> = vec![String::new()];
        let mut k = 0;
        for s in steps {
            match s {
                Step::Record => records.push(String::new()),
                Step::Field {
                    col, width, kind, ..
                } => {
                    let text = match (values.get(k), kind) {
                        (Some(Out::I(i)), _) => fit_int(*i, width),
                        (Some(Out::R(x)), Kind::Int) => fit_int(*x as i64, width),
                        (Some(Out::R(x)), _) => fit_real(*x, width),
                        (Some(Out::S(s)), _) => {
                            let s: String = s.chars().take(width).collect();
                            format!("{s:<width$}")
                        }
                        (None, _) => " ".repeat(width),
                    };
                    if let Some(r) = records.last_mut() {
                        while r.chars().count() < col {
                            r.push(' ');
                        }
                        r.push_str(&text);
                    }
                    k += 1;
                }
            }
        }
        for (i, mut r) in records.into_iter().enumerate() {
            // The label goes in columns 73– where the layout leaves them free.
            if i == 0 && r.chars().count() <= 72 {
                while r.chars().count() < 72 {
                    r.push(' ');
                }
                r.push_str(card);
            }
            self.out.push(r.trim_end().to_string());
        }
    }

    fn dummy(&mut self, _card: &str) {
        self.out.push(String::new());
    }

    fn extra(&mut self, e: &ExtraCard) {
        if e.fixed {
            self.out.extend(e.lines.iter().cloned());
        } else {
            // A list-directed card has no columns: its tokens, 12 columns each.
            for l in &e.lines {
                let body = match l.rfind("CARD ").or_else(|| l.rfind("Card ")) {
                    Some(i) => l.get(..i).unwrap_or(l),
                    None => l,
                };
                let line: String = body
                    .split_whitespace()
                    .map(|t| format!("{t:>12}"))
                    .collect();
                self.out.push(line);
            }
        }
    }

    fn finish(self: Box<Self>) -> String {
        let mut s = self.out.join("\r\n");
        s.push_str("\r\n");
        s
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn shortest_forms() {
        assert_eq!(shortest(0.002), "0.002");
        assert_eq!(shortest(6.25e-5), "6.25E-05");
        assert_eq!(shortest(386.088), "386.088");
        assert_eq!(shortest(-501.0), "-501");
        assert_eq!(shortest(29.92467), "29.92467");
    }

    #[test]
    fn lines_as_the_archive_writes_them() {
        let mut s = LinSink::default();
        s.write(
            "A.4",
            "2I4, 4F8.0",
            &[
                Out::I(4),
                Out::I(500),
                Out::R(0.002),
                Out::R(0.0005),
                Out::R(0.001),
                Out::R(6.25e-5),
            ],
        );
        s.write(
            "E.4.b",
            "6F12.0",
            &(0..8).map(|k| Out::R(k as f64)).collect::<Vec<_>>(),
        );
        let text = Box::new(s).finish();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "4    500    0.002    0.0005    0.001    6.25E-05    CARD A.4"
        );
        assert_eq!(lines[1], "0    1    2    3    4    5    CARD E.4.b");
        assert_eq!(lines[2], "6    7    ");
        let mut a = AinSink::default();
        a.write(
            "B.2",
            "A4, 2X, 10F6.0, I4",
            &[
                Out::S(" LT".into()),
                Out::R(34.772),
                Out::R(1.628),
                Out::R(1.0101),
                Out::R(1.7954),
                Out::R(5.168),
                Out::R(7.436),
                Out::R(3.778),
                Out::R(0.0),
                Out::R(0.0),
                Out::R(-0.072),
                Out::I(0),
            ],
        );
        let t = Box::new(a).finish();
        assert!(
            t.starts_with(
                " LT   34.7721.62801.01011.79545.16807.43603.7780.00000.00000-.0720   0  B.2"
            ),
            "{t}"
        );
    }
}
