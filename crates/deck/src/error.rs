//! Why a deck could not be read: the file, line and column, and what the
//! card's layout expected there.

/// A deck that does not read as an ATB V.3 input deck.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeckError {
    /// A value of the wrong kind where a card's layout needs one.
    #[error("{file}: line {line}, column {column}: expected {expected}; found {found:?}")]
    Syntax {
        file: String,
        line: u32,
        column: u32,
        expected: String,
        found: String,
    },
    /// The deck ends inside a card.
    #[error("{file}: the deck ends inside card {card}: expected {expected}")]
    Truncated {
        file: String,
        card: String,
        expected: String,
    },
    /// Not a deck at all (an `.aou` listing, binary, empty).
    #[error("{file}: not an ATB input deck: {reason}")]
    NotADeck { file: String, reason: String },
    #[error("{0}: {1}")]
    Io(String, String),
}
