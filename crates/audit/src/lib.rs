//! # atb-checks: the audit of an ATB run
//!
//! [`audit`] takes a file read by `atb-aou` and returns a [`Checklist`]:
//! ordered [`Item`]s with a stable `id`, a [`Status`], a summary, the
//! [`Evidence`] they rest on (values with units and the page/line they came
//! from) and a rationale. One module per check under [`checks`]; every
//! threshold is in [`Thresholds`] (defaults, or a TOML file).
//!
//! ```
//! let bytes = include_bytes!("../../../fixtures/minimal.aou");
//! let file = atb_aou::read(bytes)?;
//! let list = atb_checks::audit(&file, &atb_checks::Options::default());
//! let dv = list.item("pulse.delta_v").expect("pulse check");
//! assert_eq!(dv.status, atb_checks::Status::Pass);
//! assert!(dv.evidence.iter().all(|e| e.span.line > 0));
//! # Ok::<(), atb_aou::ReadError>(())
//! ```

pub mod case_kind;
pub mod case_model;
pub mod checklist;
pub mod checks;
pub mod fingerprint;
pub mod surface;
pub mod thresholds;
pub mod units;

pub use checklist::{Checklist, Evidence, Finding, Item, Status, Value};
pub use thresholds::{ConfigError, Thresholds};

use atb_aou::AouFile;

/// What the user tells the audit beyond the file.
#[derive(Debug, Clone, Default)]
pub struct Options {
    pub thresholds: Thresholds,
    /// The Δv the case claims, in m/s (parse with [`units::parse_speed_m_s`]).
    pub claimed_dv_m_s: Option<f64>,
    /// File name for the checklist.
    pub file_name: String,
    /// The input deck to compare the echo with (`deck.echo_matches`), made
    /// with [`attach_deck`] so that its spans cite the deck's lines.
    pub deck: Option<AttachedDeck>,
    /// A deck found beside the file that could not be read, and why.
    pub deck_unreadable: Option<String>,
}

/// An input deck whose lines the file holds as a companion, so that a deck
/// span cites `2657_4.LIN, line 8`.
#[derive(Debug, Clone)]
pub struct AttachedDeck {
    pub deck: atb_deck::Deck,
    /// Index of the deck among `file.companions` (`span.in_file(companion)`).
    pub companion: u16,
}

/// Hand the deck's lines to `file` (for citations) and keep the deck for
/// the audit.
pub fn attach_deck(file: &mut AouFile, deck: atb_deck::Deck) -> AttachedDeck {
    let lines = deck.lines.iter().map(|l| l.text.clone()).collect();
    let companion = file.attach_deck(&deck.name, lines);
    AttachedDeck { deck, companion }
}

/// Everything a check may look at.
pub struct Ctx<'a> {
    pub file: &'a AouFile,
    pub t: &'a Thresholds,
    pub conv: units::Conv,
    pub claimed_dv_m_s: Option<f64>,
    pub deck: Option<&'a AttachedDeck>,
    pub deck_unreadable: Option<&'a str>,
}

/// Run every check, in checklist order.
pub fn audit(file: &AouFile, opts: &Options) -> Checklist {
    let ctx = Ctx {
        file,
        t: &opts.thresholds,
        conv: units::Conv::new(&file.header.units),
        claimed_dv_m_s: opts.claimed_dv_m_s,
        deck: opts.deck.as_ref(),
        deck_unreadable: opts.deck_unreadable.as_deref(),
    };
    let items = checks::ALL
        .iter()
        .map(|check| {
            let mut item = check(&ctx);
            item.shorten(checklist::SUMMARY_MAX);
            item
        })
        .collect();
    Checklist {
        file: opts.file_name.clone(),
        companion_files: file.companions.iter().map(|c| c.file.clone()).collect(),
        items,
        thresholds: opts.thresholds.clone(),
    }
}
