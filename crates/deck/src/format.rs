//! Fortran edit descriptors: the fixed-format card layouts of FORMAT.md §1
//! (`A4, 2X, 10F6.0, I4`), read and written as Fortran does.
//!
//! A format is a list of descriptors; a READ of n items walks it, each data
//! descriptor (`Iw`, `Fw.d`, `Ew.d`, `Aw`) taking one item, `nX` skipping
//! columns, `/` ending the record. When the list is exhausted with items
//! left, the format *reverts*: a new record starts at the last top-level
//! parenthesised group, or at the beginning when there is none (`12F6.0`
//! reads 15 values as a record of 12 and one of 3).

/// What kind of value a data descriptor carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Int,
    Real,
    Text,
}

#[derive(Debug, Clone, PartialEq)]
enum Item {
    /// A data field of `width` columns (`decimals` for F/E).
    Data {
        kind: Kind,
        width: usize,
        decimals: usize,
    },
    Skip(usize),
    NewRecord,
    Group(Vec<Item>, usize),
}

/// A parsed format.
#[derive(Debug, Clone, PartialEq)]
pub struct Format {
    items: Vec<Item>,
    /// Index of the top-level group reversion returns to.
    revert: usize,
}

/// One step of walking a format for a READ or WRITE.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Step {
    /// A field: 0-based start column in the current record, width, kind, decimals.
    Field {
        col: usize,
        width: usize,
        kind: Kind,
        decimals: usize,
    },
    /// Start a new record (line).
    Record,
}

fn parse_list(s: &[u8], i: &mut usize) -> Vec<Item> {
    let mut out = Vec::new();
    while *i < s.len() {
        let c = s.get(*i).copied().unwrap_or(b' ');
        match c {
            b' ' | b',' => *i += 1,
            b')' => {
                *i += 1;
                return out;
            }
            b'/' => {
                out.push(Item::NewRecord);
                *i += 1;
            }
            _ => {
                // [repeat] (group | descriptor)
                let mut rep = 0usize;
                let mut has_rep = false;
                while let Some(d) = s.get(*i).filter(|d| d.is_ascii_digit()) {
                    rep = rep * 10 + usize::from(d - b'0');
                    has_rep = true;
                    *i += 1;
                }
                let rep = if has_rep { rep.max(1) } else { 1 };
                let Some(&d) = s.get(*i) else { break };
                *i += 1;
                match d.to_ascii_uppercase() {
                    b'(' => out.push(Item::Group(parse_list(s, i), rep)),
                    b'X' => out.push(Item::Skip(rep)),
                    b'I' | b'F' | b'E' | b'D' | b'A' => {
                        let mut w = 0usize;
                        while let Some(x) = s.get(*i).filter(|x| x.is_ascii_digit()) {
                            w = w * 10 + usize::from(x - b'0');
                            *i += 1;
                        }
                        let mut dec = 0usize;
                        if s.get(*i) == Some(&b'.') {
                            *i += 1;
                            while let Some(x) = s.get(*i).filter(|x| x.is_ascii_digit()) {
                                dec = dec * 10 + usize::from(x - b'0');
                                *i += 1;
                            }
                        }
                        let kind = match d.to_ascii_uppercase() {
                            b'I' => Kind::Int,
                            b'A' => Kind::Text,
                            _ => Kind::Real,
                        };
                        for _ in 0..rep {
                            out.push(Item::Data {
                                kind,
                                width: w,
                                decimals: dec,
                            });
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    out
}

impl Format {
    /// Parse a format such as `A4, 2X, 10F6.0, I4` or `I4, 4X, A20, /, (3F12.0)`.
    pub fn parse(text: &str) -> Format {
        let mut i = 0;
        let items = parse_list(text.as_bytes(), &mut i);
        let revert = items
            .iter()
            .rposition(|x| matches!(x, Item::Group(..)))
            .unwrap_or(0);
        Format { items, revert }
    }

    /// The steps of a READ (or WRITE) of `n` items: fields with their
    /// columns, and record breaks (the first record is implied).
    pub fn steps(&self, n: usize) -> Vec<Step> {
        let mut out = Vec::new();
        let mut col = 0usize;
        let mut taken = 0usize;
        let mut first = true;
        // Guard against formats without data descriptors.
        if !has_data(&self.items) {
            return out;
        }
        while taken < n {
            let from = if first { 0 } else { self.revert };
            if !first {
                out.push(Step::Record);
                col = 0;
            }
            first = false;
            for item in self.items.iter().skip(from) {
                walk(item, &mut out, &mut col, &mut taken, n);
                if taken >= n {
                    break;
                }
            }
        }
        out
    }

    /// The kinds of the first `n` items.
    pub fn kinds(&self, n: usize) -> Vec<Kind> {
        self.steps(n)
            .into_iter()
            .filter_map(|s| match s {
                Step::Field { kind, .. } => Some(kind),
                Step::Record => None,
            })
            .collect()
    }
}

fn has_data(items: &[Item]) -> bool {
    items.iter().any(|x| match x {
        Item::Data { .. } => true,
        Item::Group(g, _) => has_data(g),
        _ => false,
    })
}

fn walk(item: &Item, out: &mut Vec<Step>, col: &mut usize, taken: &mut usize, n: usize) {
    if *taken >= n {
        return;
    }
    match item {
        Item::Data {
            kind,
            width,
            decimals,
        } => {
            out.push(Step::Field {
                col: *col,
                width: *width,
                kind: *kind,
                decimals: *decimals,
            });
            *col += width;
            *taken += 1;
        }
        Item::Skip(w) => *col += w,
        Item::NewRecord => {
            out.push(Step::Record);
            *col = 0;
        }
        Item::Group(g, rep) => {
            for _ in 0..*rep {
                for x in g {
                    walk(x, out, col, taken, n);
                    if *taken >= n {
                        return;
                    }
                }
            }
        }
    }
}

/// A real written into `width` columns as precisely as it fits, in Fortran
/// style: no leading zero (`.00000`, `-.0720`), a point always, an exponent
/// only when nothing else fits.
pub fn fit_real(v: f64, width: usize) -> String {
    if !v.is_finite() {
        return "*".repeat(width);
    }
    // The fixed form with the most decimals that fits, and the exponent
    // form (`1.23E8`, `6.2E-5`: Fortran reads both) with the most mantissa
    // digits that fits; whichever is nearer the value.
    let fixed = (0..=width.saturating_sub(1)).rev().find_map(|dec| {
        let s = format!("{v:.dec$}");
        let s = if dec == 0 { format!("{s}.") } else { s };
        let s = s
            .strip_prefix("0.")
            .map(|r| format!(".{r}"))
            .or_else(|| s.strip_prefix("-0.").map(|r| format!("-.{r}")))
            .unwrap_or(s);
        (s.len() <= width).then_some(s)
    });
    let exponent = (0..=width.saturating_sub(3)).rev().find_map(|dec| {
        let s = format!("{v:.dec$E}");
        (s.len() <= width).then_some(s)
    });
    let err = |s: &Option<String>| {
        s.as_ref()
            .and_then(|s| s.parse::<f64>().ok())
            .map(|x| (x - v).abs())
            .unwrap_or(f64::INFINITY)
    };
    let best = if err(&exponent) < err(&fixed) {
        exponent
    } else {
        fixed.or(exponent)
    };
    match best {
        Some(s) => format!("{s:>width$}"),
        None => "*".repeat(width),
    }
}

/// An integer right-justified in `width` columns (asterisks when too wide).
pub fn fit_int(v: i64, width: usize) -> String {
    let s = v.to_string();
    if s.len() <= width {
        format!("{s:>width$}")
    } else {
        "*".repeat(width)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn columns_and_reversion() {
        let f = Format::parse("A4, 2X, 10F6.0, I4");
        let s = f.steps(12);
        assert_eq!(
            s[0],
            Step::Field {
                col: 0,
                width: 4,
                kind: Kind::Text,
                decimals: 0
            }
        );
        assert_eq!(
            s[1],
            Step::Field {
                col: 6,
                width: 6,
                kind: Kind::Real,
                decimals: 0
            }
        );
        assert_eq!(
            s[11],
            Step::Field {
                col: 66,
                width: 4,
                kind: Kind::Int,
                decimals: 0
            }
        );
        let c3 = Format::parse("12F6.0").steps(15);
        assert_eq!(c3.iter().filter(|x| **x == Step::Record).count(), 1);
        let d2 = Format::parse("I4, 4X, A20, /, (3F12.0)").steps(11);
        assert_eq!(d2.iter().filter(|x| **x == Step::Record).count(), 3);
        assert_eq!(d2[2], Step::Record);
        assert_eq!(
            Format::parse("2(F11.5, F10.2)").kinds(3),
            vec![Kind::Real; 3]
        );
    }

    #[test]
    fn fitting() {
        assert_eq!(fit_real(0.0, 6), ".00000");
        assert_eq!(fit_real(-0.072, 6), "-.0720");
        assert_eq!(fit_real(34.772, 6), "34.772");
        assert_eq!(fit_real(10.0, 6), "10.000");
        assert_eq!(fit_real(386.088, 12), "386.08800000");
        assert_eq!(fit_real(6.25e-5, 8), ".0000625");
        assert_eq!(fit_real(28000.0, 6), "28000.");
        assert_eq!(fit_real(123456789.0, 6), "1.23E8");
        // More digits in the exponent form than in `.00006`.
        assert_eq!(fit_real(6.25e-5, 6), "6.3E-5");
        assert_eq!(fit_real(-1.5e-9, 8), "-1.50E-9");
        assert_eq!(fit_int(-501, 5), " -501");
    }
}
