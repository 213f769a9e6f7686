//! Lines, pages and spans: the printed layout every other module reads through.
//!
//! ATB writes a line printer listing. Column 1 of every line is the Fortran
//! carriage-control character (`1` new page, `0` blank line before, blank
//! ordinary line), so a value's *column* is its byte offset plus one. We keep
//! lines as byte slices and never re-encode them: Fortran fixed-width fields
//! are counted in bytes, and a name with a Latin-1 or UTF-8 byte must not shift
//! the numbers printed after it.

pub use atb_model::Span;

/// One printed line, without its line end (`\n` or `\r\n`).
#[derive(Debug, Clone, Copy)]
pub struct Line<'a> {
    pub bytes: &'a [u8],
    /// 1-based line number.
    pub number: u32,
    /// Printed page number (see [`Span`]).
    pub page: u32,
}

impl<'a> Line<'a> {
    pub fn span(&self) -> Span {
        Span {
            line: self.number,
            page: self.page,
            column: None,
            file: None,
        }
    }

    /// True when the line holds nothing but blanks (spaces, tabs, NULs).
    pub fn is_blank(&self) -> bool {
        self.bytes.iter().all(|b| is_space(*b))
    }

    /// True when column 1 holds the new-page carriage control.
    pub fn starts_page(&self) -> bool {
        self.bytes.first() == Some(&b'1')
    }

    /// Bytes of 0-based columns `[start, end)`, clipped to the line.
    pub fn cols(&self, start: usize, end: usize) -> &'a [u8] {
        let end = end.min(self.bytes.len());
        let start = start.min(end);
        self.bytes.get(start..end).unwrap_or(&[])
    }

    /// Text of 0-based columns `[start, end)`, blanks trimmed at both ends.
    pub fn text(&self, start: usize, end: usize) -> String {
        decode(trim(self.cols(start, end)))
    }

    /// Whole line as text (for unparsed blocks and messages).
    pub fn to_text(&self) -> String {
        decode(trim_end(self.bytes))
    }

    pub fn contains(&self, needle: &str) -> bool {
        find(self.bytes, needle).is_some()
    }

    pub fn find(&self, needle: &str) -> Option<usize> {
        find(self.bytes, needle)
    }

    /// The line after its carriage-control column, blanks trimmed.
    pub fn body(&self) -> &'a [u8] {
        trim(self.bytes.get(1..).unwrap_or(&[]))
    }

    /// Does the line's body (after column 1) begin with `prefix`?
    pub fn body_starts_with(&self, prefix: &str) -> bool {
        self.body().starts_with(prefix.as_bytes())
    }
}

pub fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | 0 | b'\r' | 0x0c)
}

pub fn trim(b: &[u8]) -> &[u8] {
    trim_end(trim_start(b))
}

pub fn trim_start(mut b: &[u8]) -> &[u8] {
    while let [first, rest @ ..] = b {
        if is_space(*first) {
            b = rest;
        } else {
            break;
        }
    }
    b
}

pub fn trim_end(mut b: &[u8]) -> &[u8] {
    while let [rest @ .., last] = b {
        if is_space(*last) {
            b = rest;
        } else {
            break;
        }
    }
    b
}

/// First occurrence of `needle` in `hay`. Lines are short (~130 bytes), so
/// a first-byte scan beats building a substring finder for every call.
pub fn find(hay: &[u8], needle: &str) -> Option<usize> {
    let n = needle.as_bytes();
    let Some(&first) = n.first() else {
        return Some(0);
    };
    let mut start = 0;
    while let Some(i) = hay.get(start..).and_then(|h| memchr::memchr(first, h)) {
        let at = start + i;
        if hay.get(at..).is_some_and(|h| h.starts_with(n)) {
            return Some(at);
        }
        start = at + 1;
    }
    None
}

/// Bytes to text: UTF-8 when the bytes are valid UTF-8, otherwise Latin-1 (every
/// byte one character), so a name re-saved by a Windows editor still reads.
/// NUL bytes (an unset Fortran character buffer) become nothing.
pub fn decode(b: &[u8]) -> String {
    let s: String = match std::str::from_utf8(b) {
        Ok(s) => s.to_owned(),
        Err(_) => b.iter().map(|&c| c as char).collect(),
    };
    if s.contains('\0') {
        s.replace('\0', "")
    } else {
        s
    }
}

/// Split a file into lines and give each its printed page.
///
/// A page starts at a line with `1` in column 1 whose right end reads
/// `Page N` or `PAGE N` (the echo, the run output and time-history pages in the
/// `.aou`), or that holds `Date:` (the first line of a companion `.tNN` file,
/// which prints no page number; such pages keep the previous page number).
pub fn split_lines(input: &[u8]) -> Vec<Line<'_>> {
    let input = input.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(input);
    let mut lines = Vec::with_capacity(input.len() / 80 + 1);
    let mut page = 0u32;
    let mut number = 0u32;
    let mut rest = input;
    while !rest.is_empty() {
        let (line, next) = match memchr::memchr(b'\n', rest) {
            Some(i) => (
                rest.get(..i).unwrap_or(&[]),
                rest.get(i + 1..).unwrap_or(&[]),
            ),
            None => (rest, &[][..]),
        };
        let line = line.strip_suffix(b"\r").unwrap_or(line);
        number = number.saturating_add(1);
        if line.first() == Some(&b'1') {
            if let Some(p) = printed_page_number(line) {
                page = p;
            }
        }
        lines.push(Line {
            bytes: line,
            number,
            page,
        });
        rest = next;
    }
    lines
}

/// `Page N` / `PAGE N` at the right end of a page-start line.
pub fn printed_page_number(line: &[u8]) -> Option<u32> {
    let t = trim_end(line);
    let digits_start = t
        .iter()
        .rposition(|b| !b.is_ascii_digit())
        .map(|i| i + 1)
        .unwrap_or(0);
    let digits = t.get(digits_start..)?;
    if digits.is_empty() || digits.len() > 9 {
        return None;
    }
    let before = trim_end(t.get(..digits_start)?);
    if before.ends_with(b"Page") || before.ends_with(b"PAGE") {
        std::str::from_utf8(digits).ok()?.parse().ok()
    } else {
        None
    }
}

/// The card tag printed at the right margin (`Cards D.2`, `Card  B.1`,
/// `Card D.1a`, `Cards F.8.D`): returns the tag after the word, e.g. `D.2`.
pub fn card_tag(line: &Line<'_>) -> Option<String> {
    let t = trim_end(line.bytes);
    // The tag is the last word; the word before it is `Card` or `Cards`.
    let last_space = t.iter().rposition(|b| is_space(*b))?;
    let tag = t.get(last_space + 1..)?;
    let before = trim_end(t.get(..last_space)?);
    let word_ok = before.ends_with(b"Cards") || before.ends_with(b"Card");
    let tag_ok = tag.first().is_some_and(|c| c.is_ascii_uppercase())
        && tag.iter().all(|c| c.is_ascii_alphanumeric() || *c == b'.')
        && tag.len() <= 8;
    // Tags sit far right (column > 60); "Card" words inside prose do not count.
    if word_ok && tag_ok && last_space > 60 {
        Some(decode(tag))
    } else {
        None
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn crlf_lf_and_pages() {
        let text = b"1 Title          Page    7\r\n  a\r\n\n1                Page   8\n  b";
        let lines = split_lines(text);
        assert_eq!(lines.len(), 5);
        assert_eq!(lines[0].page, 7);
        assert_eq!(lines[1].bytes, b"  a");
        assert_eq!(lines[2].page, 7);
        assert_eq!(lines[3].page, 8);
        assert_eq!(lines[4].number, 5);
        assert_eq!(lines[4].page, 8);
    }

    #[test]
    fn bom_is_skipped() {
        let lines = split_lines(b"\xEF\xBB\xBF1   x   PAGE    1\n");
        assert_eq!(lines[0].page, 1);
        assert!(lines[0].starts_page());
    }

    #[test]
    fn card_tags() {
        let l = |s: &'static str| Line {
            bytes: s.as_bytes(),
            number: 1,
            page: 1,
        };
        let pad = " ".repeat(100);
        let a = format!("{pad}Card  B.1");
        let b = format!("0 Plane Inputs{pad}Cards D.2");
        let c = format!("{pad}Card D.1a");
        assert_eq!(
            card_tag(&l(Box::leak(a.into_boxed_str()))).as_deref(),
            Some("B.1")
        );
        assert_eq!(
            card_tag(&l(Box::leak(b.into_boxed_str()))).as_deref(),
            Some("D.2")
        );
        assert_eq!(
            card_tag(&l(Box::leak(c.into_boxed_str()))).as_deref(),
            Some("D.1a")
        );
        assert_eq!(card_tag(&l("Cards A")), None);
    }

    #[test]
    fn decode_nul_and_latin1() {
        assert_eq!(decode(b"ab\0\0"), "ab");
        assert_eq!(decode(b"caf\xe9"), "caf\u{e9}");
        assert_eq!(decode("café".as_bytes()), "café");
    }
}
