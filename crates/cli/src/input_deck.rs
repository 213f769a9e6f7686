//! The input deck that goes with an `.aou`: the one named with `--deck`, or
//! the one beside it with the same stem ([`atb_deck::beside`]).

use std::path::Path;

use atb_aou::AouFile;
use atb_checks::Options;

use crate::Fatal;

/// Attach the deck for `aou` to `file` and `opts`: the one given (an error
/// if it cannot be read), else the one beside the file (one that cannot be
/// read is reported by `deck.echo_matches`, not fatal).
pub fn attach(
    file: &mut AouFile,
    opts: &mut Options,
    aou: &Path,
    given: Option<&Path>,
) -> Result<(), Fatal> {
    let (path, explicit) = match given {
        Some(p) => (p.to_path_buf(), true),
        None => match atb_deck::beside(aou) {
            Some(p) => (p, false),
            None => return Ok(()),
        },
    };
    match atb_deck::read_path(&path) {
        Ok(deck) => opts.deck = Some(atb_checks::attach_deck(file, deck)),
        Err(e) if explicit => return Err(Fatal(format!("--deck {e}"))),
        Err(e) => opts.deck_unreadable = Some(format!("{}: {e}", path.display())),
    }
    Ok(())
}
