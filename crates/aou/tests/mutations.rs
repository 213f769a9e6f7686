//! Mutation suite (issue 7): damaged copies of every corpus file and fixture
//! must read to `Ok` (with diagnostics) or a typed `Err` — never a panic,
//! never a hang — and a mutation must not change values in sections it did
//! not touch. Deterministic (seeded), bounded per case.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;

use std::sync::mpsc;
use std::time::Duration;

use atb_aou::{AouFile, ReadError};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn inputs() -> Vec<(String, Vec<u8>)> {
    let mut v = Vec::new();
    for f in [
        "minimal.aou",
        "minimal-crlf-nul.aou",
        "rear-impact-demo.aou",
        "three-page-contacts.t31",
    ] {
        v.push((format!("fixtures/{f}"), support::fixture(f)));
    }
    if let Some(dir) = support::corpus() {
        for f in support::aou_files()
            .iter()
            .map(String::as_str)
            .chain(["2657/2657_4.t31"])
        {
            v.push((f.to_string(), std::fs::read(dir.join(f)).unwrap()));
        }
    }
    v
}

/// Read with a hang guard: the parse runs on its own thread and must finish
/// within the bound (a hang detector, not a speed target).
fn read_bounded(bytes: Vec<u8>, what: &str) -> Result<AouFile, ReadError> {
    let (tx, rx) = mpsc::channel();
    let what2 = what.to_string();
    std::thread::spawn(move || {
        let r = std::panic::catch_unwind(|| atb_aou::read(&bytes));
        let _ = tx.send(r.map_err(|_| what2));
    });
    match rx.recv_timeout(Duration::from_secs(20)) {
        Ok(Ok(r)) => r,
        Ok(Err(w)) => panic!("reader panicked on {w}"),
        Err(_) => panic!("reader did not finish within 20 s on {what}"),
    }
}

fn read_th_bounded(bytes: &[u8], what: &str) {
    let r = std::panic::catch_unwind(|| atb_aou::read_time_histories(bytes, "x.t31"));
    assert!(r.is_ok(), "time-history reader panicked on {what}");
}

fn is_aou(name: &str) -> bool {
    name.ends_with(".aou")
}

/// Line number (1-based) holding byte offset `at`.
fn line_of(bytes: &[u8], at: usize) -> u32 {
    1 + bytes[..at.min(bytes.len())]
        .iter()
        .filter(|b| **b == b'\n')
        .count() as u32
}

/// Values of sections that end before line `line` must be unchanged.
fn same_before(orig: &AouFile, got: &AouFile, line: u32, what: &str) {
    let before = |l: u32| l + 1 < line;
    if before(orig.header.nprt_span.line) {
        assert_eq!(orig.header, got.header, "{what}: header changed");
    }
    for s in orig.segments.iter().filter(|s| before(s.span.line)) {
        assert_eq!(
            Some(s),
            got.segment(s.index),
            "{what}: segment {} changed",
            s.index
        );
    }
    for p in orig.planes.iter().filter(|p| before(p.point_spans[2].line)) {
        assert_eq!(
            Some(p),
            got.plane(p.number),
            "{what}: plane {} changed",
            p.number
        );
    }
    for f in &orig.functions {
        let last = match f.parts.last() {
            Some(atb_aou::FunctionPart::Table { spans, .. }) => {
                spans.last().map(|s| s.line).unwrap_or(f.span.line + 10)
            }
            Some(atb_aou::FunctionPart::Polynomial { span, .. })
            | Some(atb_aou::FunctionPart::Constant { span, .. }) => span.line,
            None => f.d_span.line,
        };
        if before(last) {
            assert!(
                got.functions.iter().any(|g| g == f),
                "{what}: function {} changed",
                f.number
            );
        }
    }
    for (k, c) in orig.plane_contacts.iter().enumerate() {
        if before(c.echo.span.line.max(c.span.line)) {
            assert_eq!(
                Some(c),
                got.plane_contacts.get(k),
                "{what}: plane contact {k} changed"
            );
        }
    }
}

fn check(name: &str, orig: &Option<AouFile>, bytes: Vec<u8>, first_changed_line: u32, what: &str) {
    if !is_aou(name) {
        read_th_bounded(&bytes, what);
        return;
    }
    match read_bounded(bytes, what) {
        Ok(got) => {
            if let Some(o) = orig {
                same_before(o, &got, first_changed_line, what);
            }
        }
        Err(e) => {
            // A typed error with a message.
            assert!(!e.to_string().is_empty());
        }
    }
}

fn page_starts(bytes: &[u8]) -> Vec<usize> {
    let mut v = Vec::new();
    let mut at = 0;
    for line in bytes.split(|b| *b == b'\n') {
        if line.first() == Some(&b'1') {
            v.push(at);
        }
        at += line.len() + 1;
    }
    v
}

#[test]
fn truncations() {
    for (name, bytes) in inputs() {
        let orig = is_aou(&name).then(|| atb_aou::read(&bytes).unwrap());
        let n = bytes.len();
        let mut cuts: Vec<usize> = (1..=64).map(|k| n * k / 65).collect();
        cuts.extend(page_starts(&bytes));
        for cut in cuts {
            let what = format!("{name} cut at byte {cut}");
            check(
                &name,
                &orig,
                bytes[..cut].to_vec(),
                line_of(&bytes, cut),
                &what,
            );
        }
    }
}

#[test]
fn random_byte_edits() {
    let mut rng = Rng(0x5DEE_CE66_D1CE_4E5B);
    for (name, bytes) in inputs() {
        let orig = is_aou(&name).then(|| atb_aou::read(&bytes).unwrap());
        for k in 0..200 {
            let mut b = bytes.clone();
            let at = rng.below(b.len());
            match k % 3 {
                0 => b[at] = (rng.next() & 0xFF) as u8,
                1 => b.insert(at, (rng.next() & 0xFF) as u8),
                _ => {
                    b.remove(at);
                }
            }
            let what = format!("{name} edit {k} at byte {at}");
            check(&name, &orig, b, line_of(&bytes, at), &what);
        }
    }
}

#[test]
fn whole_file_transformations() {
    for (name, bytes) in inputs() {
        let orig = is_aou(&name).then(|| atb_aou::read(&bytes).unwrap());
        let text_crlf: Vec<u8> = {
            let lf: Vec<u8> = bytes.iter().copied().filter(|b| *b != b'\r').collect();
            let mut out = Vec::with_capacity(lf.len() * 2);
            for b in &lf {
                if *b == b'\n' {
                    out.push(b'\r');
                }
                out.push(*b);
            }
            out
        };
        let lf: Vec<u8> = bytes.iter().copied().filter(|b| *b != b'\r').collect();
        let mut bom = b"\xEF\xBB\xBF".to_vec();
        bom.extend_from_slice(&bytes);
        for (what, b) in [("CRLF", text_crlf), ("LF", lf), ("BOM", bom)] {
            if !is_aou(&name) {
                read_th_bounded(&b, what);
                continue;
            }
            let got = read_bounded(b, &format!("{name} {what}"))
                .unwrap_or_else(|e| panic!("{name} {what}: {e}"));
            let o = orig.as_ref().unwrap();
            // Line ends and a BOM change no value.
            assert_eq!(o.segments, got.segments, "{name} {what}");
            assert_eq!(o.functions, got.functions, "{name} {what}");
            assert_eq!(o.plane_contacts, got.plane_contacts, "{name} {what}");
            assert_eq!(o.header, got.header, "{name} {what}");
        }
    }
}

#[test]
fn targeted_damage() {
    for (name, bytes) in inputs().into_iter().filter(|(n, _)| is_aou(n)) {
        let orig = atb_aou::read(&bytes).unwrap();
        let text = String::from_utf8_lossy(&bytes).into_owned();
        // Latin-1 bytes in a plane name.
        if let Some(p) = orig.planes.first() {
            let mut b = bytes.clone();
            let line_start: usize = bytes
                .split(|c| *c == b'\n')
                .take(p.span.line as usize - 1)
                .map(|l| l.len() + 1)
                .sum();
            let pos = line_start + 19;
            if pos + 2 < b.len() {
                b[pos] = 0xE9;
                b[pos + 1] = 0xFC;
                let got = read_bounded(b, &format!("{name} latin-1 name")).unwrap();
                assert_eq!(got.planes.len(), orig.planes.len());
                assert!(
                    got.planes[0].name.contains('\u{e9}'),
                    "{name}: Latin-1 decoded: {:?}",
                    got.planes[0].name
                );
                assert_eq!(
                    got.planes[0].points, orig.planes[0].points,
                    "{name}: numbers after a Latin-1 name unchanged"
                );
            }
        }
        // `****` overflow in a numeric column (a segment weight).
        if let Some(s) = orig.segments.first() {
            let line = text.lines().nth(s.span.line as usize - 1).unwrap();
            let w = format!("{:.3}", s.weight);
            if let Some(i) = line.find(&w) {
                let stars = "*".repeat(w.len());
                let bad = text.replacen(
                    line,
                    &format!("{}{}{}", &line[..i], stars, &line[i + w.len()..]),
                    1,
                );
                match read_bounded(bad.into_bytes(), &format!("{name} overflow")) {
                    Ok(got) => {
                        let g = got.segment(s.index);
                        assert!(
                            g.is_none_or(|g| g.weight.is_nan()),
                            "{name}: an overflowed weight must not read as a number"
                        );
                        assert_eq!(
                            got.functions, orig.functions,
                            "{name}: later sections unchanged"
                        );
                    }
                    Err(e) => assert!(e.to_string().contains("line"), "{e}"),
                }
            }
        }
        // A doubled page.
        let starts = page_starts(&bytes);
        if starts.len() > 3 {
            let (a, b) = (starts[2], starts[3]);
            let mut d = bytes[..b].to_vec();
            d.extend_from_slice(&bytes[a..b]);
            d.extend_from_slice(&bytes[b..]);
            match read_bounded(d, &format!("{name} doubled page")) {
                Ok(got) => same_before(
                    &orig,
                    &got,
                    line_of(&bytes, b),
                    &format!("{name} doubled page"),
                ),
                Err(e) => assert!(!e.to_string().is_empty()),
            }
        }
        // Cards E removed.
        let lines: Vec<&str> = text.split('\n').collect();
        let first_e = orig.functions.first().map(|f| f.span.line as usize - 1);
        let after_e = orig
            .plane_contacts
            .first()
            .map(|c| c.span.line as usize - 4);
        if let (Some(a), Some(b)) = (first_e, after_e) {
            if a < b && b < lines.len() {
                let cut: String = lines[..a]
                    .iter()
                    .chain(lines[b..].iter())
                    .copied()
                    .collect::<Vec<_>>()
                    .join("\n");
                let got = read_bounded(cut.into_bytes(), &format!("{name} no Cards E")).unwrap();
                assert!(got.functions.is_empty(), "{name}");
                assert_eq!(
                    got.planes, orig.planes,
                    "{name}: sections before Cards E unchanged"
                );
                assert_eq!(
                    got.plane_contacts.len(),
                    orig.plane_contacts.len(),
                    "{name}: contacts still read"
                );
                assert!(
                    got.diagnostics
                        .warnings
                        .iter()
                        .any(|w| w.contains("not defined")),
                    "{name}: missing functions reported"
                );
            }
        }
    }
}
