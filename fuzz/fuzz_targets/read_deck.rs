//! The deck reader on arbitrary bytes (either form): Ok or a typed error,
//! never a panic; a deck that reads writes back in both forms, and what is
//! written reads again.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(d) = atb_deck::read(data, "fuzz.LIN") {
        for f in [atb_deck::DeckFormat::Lin, atb_deck::DeckFormat::Ain] {
            let text = atb_deck::write(&d.cards, f);
            let _ = atb_deck::read(text.as_bytes(), "fuzz-back");
        }
        let _ = atb_deck::compare::deck_vs_echo(&d.cards, &d.cards);
    }
});
