//! The checklist: items with status, summary, evidence and rationale.

use atb_aou::Span;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    NotApplicable,
    Info,
    Pass,
    Warn,
    Fail,
}

impl Status {
    pub fn as_str(self) -> &'static str {
        match self {
            Status::NotApplicable => "not_applicable",
            Status::Info => "info",
            Status::Pass => "pass",
            Status::Warn => "warn",
            Status::Fail => "fail",
        }
    }
}

/// A value of a piece of evidence: a number in `unit`, or text.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Value {
    Number(f64),
    Text(String),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Number(x) => write!(f, "{}", fmt_num(*x)),
            Value::Text(s) => f.write_str(s),
        }
    }
}

/// A number as a reader expects it: up to 4 significant decimals, no
/// trailing zeros.
pub fn fmt_num(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    // No negative zero: a value that prints as 0 is 0.
    let x = x + 0.0;
    let a = x.abs();
    let s = if a >= 1000.0 {
        format!("{x:.1}")
    } else if a >= 10.0 {
        format!("{x:.2}")
    } else if a >= 0.01 || a == 0.0 {
        format!("{x:.4}")
    } else {
        format!("{x:.3e}")
    };
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A speed or Δv converted at the edge (mph, km/h, ft/s): two decimals.
pub fn fmt_2(x: f64) -> String {
    format!("{x:.2}")
}

/// A signed percentage to one decimal, without a negative zero: `+1.3 %`,
/// `0.0 %`.
pub fn fmt_pct(x: f64) -> String {
    let r = (x * 10.0).round() / 10.0;
    if r == 0.0 {
        "0.0 %".into()
    } else {
        format!("{r:+.1} %")
    }
}

/// One value a finding rests on, with its unit and the place it came from.
/// Computed values carry the span of the first input they were computed from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evidence {
    pub label: String,
    pub value: Value,
    pub unit: String,
    pub span: Span,
}

impl Evidence {
    pub fn num(label: impl Into<String>, value: f64, unit: impl Into<String>, span: Span) -> Self {
        Evidence {
            label: label.into(),
            value: Value::Number(value),
            unit: unit.into(),
            span,
        }
    }
    pub fn text(label: impl Into<String>, value: impl Into<String>, span: Span) -> Self {
        Evidence {
            label: label.into(),
            value: Value::Text(value.into()),
            unit: String::new(),
            span,
        }
    }
}

/// The result of a check for one subject (a contact, a function, a plane).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Finding {
    pub subject: String,
    pub status: Status,
    pub summary: String,
    pub evidence: Vec<Evidence>,
}

/// One checklist item. `evidence` holds every value the item used (the
/// findings' evidence included); `findings` groups it by subject.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Item {
    pub id: String,
    pub title: String,
    pub status: Status,
    pub summary: String,
    pub evidence: Vec<Evidence>,
    pub rationale: String,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub findings: Vec<Finding>,
}

impl Item {
    pub fn new(id: &str, title: &str, rationale: &str) -> Self {
        Item {
            id: id.into(),
            title: title.into(),
            status: Status::NotApplicable,
            summary: String::new(),
            evidence: Vec::new(),
            rationale: rationale.into(),
            findings: Vec::new(),
        }
    }

    /// The item's summary from its findings' summaries (`; `-joined), or
    /// `none` when it has no finding.
    pub fn summarise(&mut self, none: &str) {
        self.summary = if self.findings.is_empty() {
            none.to_string()
        } else {
            self.findings
                .iter()
                .map(|f| f.summary.clone())
                .collect::<Vec<_>>()
                .join("; ")
        };
    }

    /// Make the summary one line of at most `max` characters for the
    /// checklist table: kept when it fits; otherwise the worst findings
    /// first (their subjects, or the one flagged finding's own summary cut at
    /// a word), then `and N more`. The findings keep every detail.
    pub fn shorten(&mut self, max: usize) {
        self.summary = self.summary.replace('\n', " ");
        if self.summary.chars().count() <= max {
            return;
        }
        let mut fs: Vec<&Finding> = self.findings.iter().collect();
        fs.sort_by(|a, b| b.status.cmp(&a.status));
        let flagged: Vec<&Finding> = fs
            .iter()
            .copied()
            .filter(|f| f.status >= Status::Warn)
            .collect();
        let (head, pool) = match flagged.as_slice() {
            [] => {
                // Nothing flagged: the summary's own first clauses.
                self.summary = cut_clauses(&self.summary, max);
                return;
            }
            [one] => {
                let text = if self.summary.contains(&one.summary) {
                    self.summary.clone()
                } else {
                    format!("{}: {}", one.subject, one.summary)
                };
                self.summary = cut_clauses(&text, max);
                return;
            }
            many => (
                format!(
                    "{} of {} findings {}: ",
                    many.len(),
                    fs.len(),
                    if many.iter().any(|f| f.status == Status::Fail) {
                        "fail or warn"
                    } else {
                        "warn"
                    }
                ),
                flagged,
            ),
        };
        if pool.is_empty() {
            self.summary = cut_words(&self.summary, max);
            return;
        }
        let mut out = head;
        let mut used = 0;
        for (k, f) in pool.iter().enumerate() {
            let rest = pool.len() - k - 1;
            let tail = if rest > 0 {
                format!("; and {rest} more")
            } else {
                String::new()
            };
            let piece = if used == 0 {
                f.subject.clone()
            } else {
                format!("; {}", f.subject)
            };
            if out.chars().count() + piece.chars().count() + tail.chars().count() > max {
                break;
            }
            out.push_str(&piece);
            used += 1;
        }
        let left = pool.len() - used;
        if left > 0 {
            out.push_str(&format!(
                "{}and {left} more",
                if used > 0 { "; " } else { "" }
            ));
        }
        self.summary = cut_words(&out, max);
    }

    /// Add a finding; the item's status becomes the worst of its findings.
    pub fn add(&mut self, f: Finding) {
        self.status = if self.findings.is_empty() {
            f.status
        } else {
            self.status.max(f.status)
        };
        for e in &f.evidence {
            let mut e = e.clone();
            e.label = format!("{}: {}", f.subject, e.label);
            self.evidence.push(e);
        }
        self.findings.push(f);
    }
}

/// `text` cut after its last `; ` clause that fits in `max` characters
/// (with `…`), or at a word when even the first clause is too long.
fn cut_clauses(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        return text.to_string();
    }
    let mut out = String::new();
    for clause in text.split("; ") {
        let extra = if out.is_empty() { 0 } else { 2 };
        if out.chars().count() + extra + clause.chars().count() + 2 > max {
            break;
        }
        if !out.is_empty() {
            out.push_str("; ");
        }
        out.push_str(clause);
    }
    if out.is_empty() {
        return cut_words(text, max);
    }
    out.push_str("; …");
    out
}

/// `text` cut at a word boundary to at most `max` characters, with `…`.
fn cut_words(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        return text.to_string();
    }
    let mut out = String::new();
    for w in text.split(' ') {
        if out.chars().count() + w.chars().count() + 2 > max {
            break;
        }
        if !out.is_empty() {
            out.push(' ');
        }
        out.push_str(w);
    }
    if out.is_empty() {
        out = text.chars().take(max.saturating_sub(1)).collect();
    }
    out.push('…');
    out
}

/// The checklist of one file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Checklist {
    pub file: String,
    /// Companion files by the index a span's `file` gives (values read
    /// from a `.tNN` file cite that file's line).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub companion_files: Vec<String>,
    pub items: Vec<Item>,
    /// The thresholds used, as a table (the report prints them).
    pub thresholds: crate::Thresholds,
}

/// The longest one-line summary an item carries in the checklist table.
pub const SUMMARY_MAX: usize = 200;

impl Checklist {
    pub fn item(&self, id: &str) -> Option<&Item> {
        self.items.iter().find(|i| i.id == id)
    }
    pub fn worst(&self) -> Status {
        self.items
            .iter()
            .map(|i| i.status)
            .max()
            .unwrap_or(Status::NotApplicable)
    }
    pub fn count(&self, s: Status) -> usize {
        self.items.iter().filter(|i| i.status == s).count()
    }
}
