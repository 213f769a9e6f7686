//! The reader's error type: what was expected, and where.

use crate::text::Span;

/// Why a file could not be read as an ATB `.aou`.
///
/// Every variant names the place (line, page, column) so the message can be
/// checked against the printout; the CLI prefixes the file name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReadError {
    /// The bytes are not an ATB listing at all (empty, binary, an input deck).
    #[error("not an ATB output file: {reason}")]
    NotAtbOutput { reason: String },
    /// A section every run prints is missing (e.g. "Cards A not found").
    #[error("{what} not found{}", after.map(|s| format!(" (searched to {s})")).unwrap_or_default())]
    Missing { what: String, after: Option<Span> },
    /// A line of a known layout did not hold what its layout requires.
    #[error("{span}: {expected}; found {found:?}")]
    Syntax {
        span: Span,
        expected: String,
        found: String,
    },
    /// The file ends inside the input echo, so the model would be incomplete.
    #[error("file ends at line {last_line} inside {section}: {expected}")]
    Truncated {
        last_line: u32,
        section: String,
        expected: String,
    },
    /// The input is larger than the configured limit.
    #[error("input is {size} bytes, more than the limit of {limit} bytes")]
    TooLarge { size: u64, limit: u64 },
}

impl ReadError {
    pub(crate) fn syntax(
        span: Span,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Self {
        ReadError::Syntax {
            span,
            expected: expected.into(),
            found: found.into(),
        }
    }
}

pub type Result<T, E = ReadError> = std::result::Result<T, E>;
