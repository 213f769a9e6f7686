//! [`Span`]: where a value stood in the file it was read from.

use serde::{Deserialize, Serialize};

/// Where something stood in the file: 1-based line number and the printed page
/// number of the page that holds it (`Page N` at the right of the page's first
/// line; `0` before the first page header). `column` is 1-based when given.
/// `file` is absent for the `.aou` itself and names a companion file (index
/// into `AouFile::companions`) for values read from a `.tNN` file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct Span {
    pub line: u32,
    pub page: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<u16>,
}

impl Span {
    /// The same span, in companion file `k`.
    pub fn in_file(self, k: u16) -> Span {
        Span {
            file: Some(k),
            ..self
        }
    }

    /// The same span pointing at a 1-based column.
    pub fn at_column(self, column: usize) -> Span {
        Span {
            column: Some(u32::try_from(column).unwrap_or(u32::MAX)),
            ..self
        }
    }
}

impl std::fmt::Display for Span {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "page {}, line {}", self.page, self.line)?;
        if let Some(c) = self.column {
            write!(f, ", column {c}")?;
        }
        Ok(())
    }
}

/// A field the file did not print a value for: ATB printed asterisks because
/// the value did not fit its Fortran field (e.g. a moment of inertia of
/// 28 000 lb·s²·in in an F9.4 field). The model keeps the field's place and
/// marks its value as unknown instead of dropping the row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NotPrinted {
    /// Field name as the model calls it (`moments[1]`, `weight`).
    pub field: String,
    /// What stood in the field (`*********`).
    pub printed: String,
    /// Line and column of the field.
    pub span: Span,
}

/// Something a reader or a cross-check noticed that the user should know,
/// with its place.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Warning {
    pub message: String,
    pub span: Span,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.span, self.message)
    }
}
