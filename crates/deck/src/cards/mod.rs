//! The card grammar: the order of an ATB V.3 deck's READs, and how many of
//! each, one module per card group as in ATB's input routines. Each module
//! reads its cards from a [`Source`] into the model and writes them from the
//! model to a [`Sink`]; the two halves mirror each other, so a deck read and
//! written again gives the same cards.

pub mod a;
pub mod b;
pub mod c;
pub mod d;
pub mod e;
pub mod f;
pub mod g;
pub mod h;

use atb_model::{Cards, ExtraCard, Span};

use crate::error::DeckError;
use crate::sink::{Out, Sink};
use crate::source::{Source, Val};

pub(crate) type Result<T> = std::result::Result<T, DeckError>;

/// Value `k` of a READ (its last value when out of range: the reads here
/// always ask for exactly the items they index).
pub(crate) fn at(v: &[Val], k: usize) -> Val {
    v.get(k).or(v.last()).cloned().unwrap_or(Val {
        value: crate::source::Value::Int(0),
        span: Span::default(),
    })
}

pub(crate) fn f3(v: &[Val], k: usize) -> [f64; 3] {
    [at(v, k).f(), at(v, k + 1).f(), at(v, k + 2).f()]
}

pub(crate) fn span0(v: &[Val]) -> Span {
    v.first().map(|x| x.span).unwrap_or_default()
}

pub(crate) fn r(x: f64) -> Out {
    Out::R(if x.is_finite() { x } else { 0.0 })
}

pub(crate) fn rs(xs: &[f64]) -> Vec<Out> {
    xs.iter().map(|x| r(*x)).collect()
}

pub(crate) fn i(x: i64) -> Out {
    Out::I(x)
}

pub(crate) fn s(x: &str) -> Out {
    Out::S(x.to_string())
}

/// Cards of a section this reader has no layout for, taken by their labels:
/// the lines labelled `prefix…`, and unlabelled lines right after them, kept
/// verbatim after group `after`.
pub(crate) fn take_by_label(
    src: &mut dyn Source,
    prefix: &str,
    after: &str,
    cards: &mut Cards,
) -> Result<usize> {
    let mut n = 0;
    loop {
        let Some(line) = src.peek_line() else { break };
        let label = line.label.clone();
        let ok = match &label {
            Some(l) => l
                .to_ascii_uppercase()
                .starts_with(&prefix.to_ascii_uppercase()),
            None => n > 0 && !line.text.trim().is_empty(),
        };
        if !ok {
            break;
        }
        let text = line.text.clone();
        let span = src.skip_record(prefix)?;
        cards.extra.push(ExtraCard {
            card: label.unwrap_or_else(|| prefix.to_string()),
            after: after.to_string(),
            lines: vec![text],
            fixed: src.fixed(),
            span,
        });
        n += 1;
    }
    Ok(n)
}

/// Write back the verbatim cards kept after group `after`.
pub(crate) fn write_extra(sink: &mut dyn Sink, cards: &Cards, after: &str) {
    for e in cards.extra.iter().filter(|e| e.after == after) {
        sink.extra(e);
    }
}

/// An array read as 18 values a card (`18I4`: F.1.a, F.3.a, F.4.a, D.7).
pub(crate) fn read_array(src: &mut dyn Source, card: &str, n: usize) -> Result<Vec<Val>> {
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        src.skip_comments();
        let k = (n - out.len()).min(18);
        out.extend(src.read(card, "18I4", k)?);
    }
    Ok(out)
}

pub(crate) fn write_array(sink: &mut dyn Sink, card: &str, values: &[i64]) {
    for chunk in values.chunks(18) {
        sink.write(
            card,
            "18I4",
            &chunk.iter().map(|v| i(*v)).collect::<Vec<_>>(),
        );
    }
}
