//! Cards H (routines INPUT_HCARDS, INPUT_H1_H3_CARDS): which time histories
//! to write. H.1–H.3 name points (a record per point, at least two records:
//! a dummy follows a single point), H.4–H.9 segments or joints with their
//! reference segments (KSG, then pairs), H.10 groups of segments with a
//! reference card. Later cards (H.11 actuators, H.12 injury criteria) and
//! anything after them are kept by label.

use atb_model::g::TimeHistoryRequest;
use atb_model::{Cards, ExtraCard};

use super::{at, i, rs, span0, Result};
use crate::sink::Sink;
use crate::source::Source;

/// First point record: KSG, KREF, MSG, X, Y, Z, NODPR.
const H1A: &str = "I6, 2I3, 3F12.0, I3";
/// Further point records.
const H1B: &str = "6X, 2I3, 3F12.0, I3";
/// KSG then pairs (FORMAT.md §4.7).
const H4: &str = "I6, 22I3, /, (I9, 21I3)";
const H10B: &str = "2I3, 24I3";

pub fn read(src: &mut dyn Source, cards: &mut Cards) -> Result<()> {
    for card in ["H.1", "H.2", "H.3"] {
        src.skip_comments();
        let first = src.read(&format!("{card}.a"), H1A, 7)?;
        let ksg = at(&first, 0).i().max(0) as usize;
        let mut req = TimeHistoryRequest::new(card, ksg as i64, span0(&first));
        let mut push = |v: &[crate::source::Val], o: usize| {
            req.references.push(at(v, o).i());
            req.items.push(at(v, o + 1).i());
            req.points
                .push([at(v, o + 2).f(), at(v, o + 3).f(), at(v, o + 4).f()]);
            req.flags.push(at(v, o + 5).i());
        };
        if ksg > 0 {
            push(&first, 1);
        }
        for _ in 1..ksg {
            let v = src.read(&format!("{card}.b"), H1B, 6)?;
            push(&v, 0);
        }
        // At least two records: a single (or no) point leaves a dummy.
        for _ in ksg.max(1)..2 {
            src.skip_record(&format!("{card}.b"))?;
        }
        cards.time_history_requests.push(req);
    }
    for card in ["H.4", "H.5", "H.6", "H.7", "H.8", "H.9"] {
        src.skip_comments();
        let ksg = src.peek_count(H4).unwrap_or(0).max(0) as usize;
        let v = src.read(card, H4, ksg.saturating_mul(2).saturating_add(1))?;
        let mut req = TimeHistoryRequest::new(card, ksg as i64, span0(&v));
        for k in 0..ksg {
            req.references.push(at(&v, 1 + 2 * k).i());
            req.items.push(at(&v, 2 + 2 * k).i());
        }
        cards.time_history_requests.push(req);
    }
    src.skip_comments();
    let h10 = src.read("H.10.a", "I6", 1)?;
    let groups = at(&h10, 0).i().max(0) as usize;
    for _ in 0..groups {
        let head = peek_second(src);
        let v = src.read("H.10.b", H10B, 2 + head)?;
        cards.time_history_requests.push(TimeHistoryRequest {
            items: v.iter().skip(2).map(|x| x.i()).collect(),
            references: vec![at(&v, 0).i()],
            ..TimeHistoryRequest::new("H.10", at(&v, 1).i(), span0(&v))
        });
        // The group's reference origin and axes (H.10.c), kept as given.
        let line = src.peek_line().map(|l| l.text.clone()).unwrap_or_default();
        let span = src.skip_record("H.10.c")?;
        cards.extra.push(ExtraCard {
            card: "H.10.c".into(),
            after: "H.10".into(),
            lines: vec![line],
            fixed: src.fixed(),
            span,
        });
    }
    // Whatever follows (H.11, H.12, …) is kept as given, by label.
    while let Some(l) = src.peek_line() {
        if l.text.trim().is_empty() {
            src.skip_record("blank")?;
            continue;
        }
        let card = l.label.clone().unwrap_or_else(|| "H.12".into());
        let text = l.text.clone();
        let span = src.skip_record(&card)?;
        cards.extra.push(ExtraCard {
            card,
            after: "H".into(),
            lines: vec![text],
            fixed: src.fixed(),
            span,
        });
    }
    Ok(())
}

/// The second integer of the next line (an H.10 group's segment count).
fn peek_second(src: &dyn Source) -> usize {
    let Some(l) = src.peek_line() else { return 0 };
    let n = if src.fixed() {
        l.text
            .chars()
            .skip(3)
            .take(3)
            .collect::<String>()
            .trim()
            .parse::<i64>()
            .ok()
    } else {
        l.text
            .split_whitespace()
            .nth(1)
            .and_then(|t| t.parse::<i64>().ok())
    };
    n.unwrap_or(0).clamp(0, 60) as usize
}

pub fn write(sink: &mut dyn Sink, cards: &Cards) {
    let req = |c: &'static str| {
        cards
            .time_history_requests
            .iter()
            .filter(move |r| r.card == c)
    };
    for card in ["H.1", "H.2", "H.3"] {
        let r = req(card).next();
        let n = r.map(|r| r.items.len()).unwrap_or(0);
        let item = |k: usize| {
            let r = r?;
            let p = r.points.get(k).copied().unwrap_or([0.0; 3]);
            let mut v = vec![
                i(r.references.get(k).copied().unwrap_or(0)),
                i(r.items.get(k).copied().unwrap_or(0)),
            ];
            v.extend(rs(&p));
            v.push(i(r.flags.get(k).copied().unwrap_or(0)));
            Some(v)
        };
        let mut first = vec![i(n as i64)];
        first.extend(item(0).unwrap_or_else(|| {
            vec![
                i(0),
                i(0),
                super::r(0.0),
                super::r(0.0),
                super::r(0.0),
                i(0),
            ]
        }));
        sink.write(&format!("{card}.a"), H1A, &first);
        for k in 1..n {
            sink.write(&format!("{card}.b"), H1B, &item(k).unwrap_or_default());
        }
        for _ in n.max(1)..2 {
            sink.dummy(&format!("{card}.b"));
        }
    }
    for card in ["H.4", "H.5", "H.6", "H.7", "H.8", "H.9"] {
        let mut v = Vec::new();
        let mut n = 0;
        for r in req(card) {
            for (k, item) in r.items.iter().enumerate() {
                v.push(i(r.references.get(k).copied().unwrap_or(0)));
                v.push(i(*item));
                n += 1;
            }
        }
        let mut all = vec![i(n)];
        all.extend(v);
        sink.write(card, H4, &all);
    }
    let groups: Vec<&TimeHistoryRequest> = req("H.10").collect();
    sink.write("H.10.a", "I6", &[i(groups.len() as i64)]);
    let refs: Vec<&ExtraCard> = cards.extra.iter().filter(|e| e.card == "H.10.c").collect();
    for (k, g) in groups.iter().enumerate() {
        let mut v = vec![
            i(g.references.first().copied().unwrap_or(0)),
            i(g.items.len() as i64),
        ];
        v.extend(g.items.iter().map(|x| i(*x)));
        sink.write("H.10.b", H10B, &v);
        match refs.get(k) {
            Some(e) => sink.extra(e),
            None => sink.dummy("H.10.c"),
        }
    }
    for e in cards.extra.iter().filter(|e| e.after == "H") {
        sink.extra(e);
    }
}
