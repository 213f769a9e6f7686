//! Time-history pages: the tables ATB prints into the `.aou` (units 21…,
//! headed `Page: NN.pp`) and into companion `.tNN` files.
//!
//! This module recognises the pages and keeps their lines with the page
//! header decoded; the typed series reader builds on it.

use serde::{Deserialize, Serialize};

use crate::cursor::Cursor;
use crate::error::Result;
use crate::text::{Line, Span};

/// One time-history page: its unit (`NN` of `Page: NN.pp`), its page within
/// the unit (`pp`), the header fields and the lines below the header.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TablePage {
    pub unit: u32,
    pub part: u32,
    pub date: String,
    pub description: [String; 2],
    pub vehicle: String,
    pub subject: String,
    /// Lines after the header, verbatim with their spans.
    pub lines: Vec<(Span, String)>,
    pub span: Span,
}

pub(crate) fn is_table_page(l: &Line<'_>) -> bool {
    l.starts_page() && l.contains("Date:")
}

/// `Page: 21.01` / `PAGE: 31.00` on the second header line.
pub(crate) fn unit_and_part(l: &Line<'_>) -> Option<(u32, u32)> {
    let p = l.find("Page:").or_else(|| l.find("PAGE:"))? + 5;
    let t = l.text(p, l.bytes.len());
    let (u, part) = t.split_once('.')?;
    Some((u.trim().parse().ok()?, part.trim().parse().ok()?))
}

fn after_label(l: &Line<'_>, label: &str) -> String {
    match l.find(label) {
        Some(p) => {
            let start = p + label.len();
            // Stop before a `Page:` label on the same line.
            let end = l
                .find("Page:")
                .or_else(|| l.find("PAGE:"))
                .filter(|e| *e > start)
                .unwrap_or(l.bytes.len());
            l.text(start, end)
        }
        None => String::new(),
    }
}

/// Read one page: the five header lines, then every line up to the next page.
pub(crate) fn parse_page(cur: &mut Cursor<'_>) -> Result<TablePage> {
    let head = cur.expect_line("time-history page", "the `Date:` line")?;
    let mut page = TablePage {
        unit: 0,
        part: 0,
        date: after_label(&head, "Date:"),
        description: [String::new(), String::new()],
        vehicle: String::new(),
        subject: String::new(),
        lines: Vec::new(),
        span: head.span(),
    };
    // Run Description (two lines, the second carrying Page: NN.pp),
    // Vehicle Deceleration, Test Subject.
    for k in 0..4 {
        let Some(l) = cur.peek() else { break };
        if l.starts_page() {
            break;
        }
        if let Some((u, p)) = unit_and_part(&l) {
            page.unit = u;
            page.part = p;
        }
        match k {
            0 => page.description[0] = after_label(&l, "Run Description:"),
            1 => page.description[1] = after_label(&l, "").trim().to_string(),
            2 => page.vehicle = after_label(&l, "Vehicle Deceleration:"),
            _ => page.subject = after_label(&l, "Test Subject:"),
        }
        cur.advance();
    }
    while let Some(l) = cur.peek() {
        if l.starts_page() {
            break;
        }
        page.lines.push((l.span(), l.to_text()));
        cur.advance();
    }
    if page.unit == 0 {
        cur.warn(
            page.span,
            "time-history page without a `Page: NN.pp` unit label",
        );
    }
    Ok(page)
}
