//! Bad input never panics: every corpus deck, and our written decks, cut
//! and mutated in a few hundred deterministic ways, reads to Ok or a typed
//! error naming the file; what reads writes back in both forms and reads
//! again. (The cargo-fuzz target `read_deck` does the same at random.)
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn mutate(bytes: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut b = bytes.to_vec();
    match rng.below(6) {
        // Cut anywhere.
        0 => b.truncate(rng.below(b.len())),
        // Flip bytes.
        1 => {
            for _ in 0..1 + rng.below(8) {
                let i = rng.below(b.len());
                if let Some(x) = b.get_mut(i) {
                    *x = (rng.next() & 0xff) as u8;
                }
            }
        }
        // Drop a line.
        2 => {
            let lines: Vec<&[u8]> = bytes.split(|c| *c == b'\n').collect();
            let k = rng.below(lines.len());
            b = lines
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != k)
                .flat_map(|(_, l)| l.iter().copied().chain([b'\n']))
                .collect();
        }
        // Duplicate a line.
        3 => {
            let lines: Vec<&[u8]> = bytes.split(|c| *c == b'\n').collect();
            let k = rng.below(lines.len());
            b = lines
                .iter()
                .enumerate()
                .flat_map(|(i, l)| {
                    let n = if i == k { 2 } else { 1 };
                    std::iter::repeat_n(l.iter().copied().chain([b'\n']).collect::<Vec<u8>>(), n)
                        .flatten()
                })
                .collect();
        }
        // A digit made huge or negative.
        4 => {
            if let Some(i) = (0..b.len())
                .map(|_| rng.below(b.len()))
                .find(|i| b[*i].is_ascii_digit())
            {
                let s: &[u8] = if rng.below(2) == 0 {
                    b"99999999"
                } else {
                    b"-7"
                };
                b.splice(i..=i, s.iter().copied());
            }
        }
        // Blanks where values were.
        _ => {
            let i = rng.below(b.len());
            let n = rng.below(40).min(b.len() - i);
            for x in b.iter_mut().skip(i).take(n) {
                if *x != b'\n' {
                    *x = b' ';
                }
            }
        }
    }
    b
}

#[test]
fn mutated_decks_never_panic() {
    let decks = atb_testkit::corpus_files(&["lin", "ain"]);
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut ok, mut err) = (0, 0);
    for p in &decks {
        let bytes = std::fs::read(p).unwrap();
        for _ in 0..60 {
            let m = mutate(&bytes, &mut rng);
            match atb_deck::read(&m, "mutated.LIN") {
                Ok(d) => {
                    ok += 1;
                    for f in [atb_deck::DeckFormat::Lin, atb_deck::DeckFormat::Ain] {
                        let text = atb_deck::write(&d.cards, f);
                        let _ = atb_deck::read(text.as_bytes(), "again");
                    }
                }
                Err(e) => {
                    err += 1;
                    assert!(e.to_string().contains("mutated.LIN"), "{e}");
                }
            }
        }
    }
    if !decks.is_empty() {
        // Both outcomes occur, so the test exercises both paths.
        assert!(ok > 50 && err > 50, "ok {ok}, err {err}");
    }
}

/// Found by the fuzz target: counts whose sum overflows, and counts far
/// beyond what the deck holds, are errors, not panics or huge allocations.
#[test]
fn huge_counts_are_errors() {
    let Some(c) = atb_testkit::corpus() else {
        return;
    };
    let text = std::fs::read_to_string(c.join("2657/2657_4.LIN")).unwrap();
    let f3a = text.lines().find(|l| l.contains("CARD F.3.a")).unwrap();
    let big = "9223372036854775807";
    let huge = text.replacen(f3a, &format!("{big}    {big}    2    2    2    3    1    2    2    0    1    2    3    0    0    CARD F.3.a"), 1);
    let e = atb_deck::read(huge.as_bytes(), "huge.LIN")
        .unwrap_err()
        .to_string();
    assert!(e.contains("huge.LIN"), "{e}");
    // A table of 10^15 points (E.4.a of function 4).
    let npi = text.replacen("5    CARD E.4.a", "1000000000000000    CARD E.4.a", 1);
    let e = atb_deck::read(npi.as_bytes(), "npi.LIN")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("card E.4.b") && e.contains("more than the"),
        "{e}"
    );
}
