use thiserror::Error;

/// Why a counterfactual deck, a run or a grid could not be made.
#[derive(Debug, Error)]
pub enum RerunError {
    #[error("{0}")]
    Deck(#[from] atb_deck::DeckError),
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    #[error("{0}")]
    Case(String),
    #[error("{file}: not a grid manifest: {message}")]
    Manifest { file: String, message: String },
}

impl RerunError {
    pub fn io(path: &std::path::Path, e: impl std::fmt::Display) -> Self {
        RerunError::Io {
            file: path.display().to_string(),
            message: e.to_string(),
        }
    }
}
