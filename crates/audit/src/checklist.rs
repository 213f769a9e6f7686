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
