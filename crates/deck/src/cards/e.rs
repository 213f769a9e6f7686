//! Cards E (routine INPUT_FUNCTIONS): one function each — number and title
//! (E.1), D0…D4 (E.2), then part 1 and part 2 by the signs of D1 and D2: a
//! polynomial (E.3) or a table (E.4.a, the point count, and E.4.b, the
//! points, over as many lines as they take). A function number above
//! MAX_FUNC = 98 ends the cards (the decks use 999).

use atb_model::{Cards, ForceFunction, FunctionPart};

use super::{at, i, r, rs, s, span0, Result};
use crate::sink::Sink;
use crate::source::Source;

const MAX_FUNC: i64 = 98;

pub fn read(src: &mut dyn Source, cards: &mut Cards) -> Result<()> {
    loop {
        src.skip_comments();
        let e1 = src.read("E.1", "I4, 4X, A20", 2)?;
        let number = at(&e1, 0).i();
        if number > MAX_FUNC || number <= 0 {
            cards.functions_end = Some(number);
            return Ok(());
        }
        let d = src.read("E.2", "6F12.0", 5)?;
        let dv = [
            at(&d, 0).f(),
            at(&d, 1).f(),
            at(&d, 2).f(),
            at(&d, 3).f(),
            at(&d, 4).f(),
        ];
        let mut parts = Vec::new();
        if dv[1] == 0.0 {
            parts.push(FunctionPart::Constant {
                value: dv[2],
                span: span0(&d),
            });
        } else {
            for sel in [dv[1], dv[2]] {
                if sel > 0.0 {
                    let c = src.read("E.3", "6F12.0", 6)?;
                    let mut a = [0.0; 6];
                    for (k, x) in a.iter_mut().enumerate() {
                        *x = at(&c, k).f();
                    }
                    parts.push(FunctionPart::Polynomial {
                        coefficients: a,
                        span: span0(&c),
                    });
                } else if sel < 0.0 {
                    let n = src.read("E.4.a", "12I6", 1)?;
                    let npi = at(&n, 0).i().max(0) as usize;
                    let t = src.read("E.4.b", "6F12.0", npi.saturating_mul(2))?;
                    let points = t.chunks(2).map(|p| [at(p, 0).f(), at(p, 1).f()]).collect();
                    let spans = t.chunks(2).map(span0).collect();
                    parts.push(FunctionPart::Table {
                        points,
                        spans,
                        span: span0(&n),
                    });
                }
            }
        }
        cards.functions.push(ForceFunction {
            number,
            title: at(&e1, 1).s().trim_end().to_string(),
            nti: 0,
            d: dv,
            parts,
            span: span0(&e1),
            d_span: span0(&d),
        });
    }
}

pub fn write(sink: &mut dyn Sink, cards: &Cards) {
    for f in &cards.functions {
        sink.write("E.1", "I4, 4X, A20", &[i(f.number), s(&f.title)]);
        sink.write("E.2", "6F12.0", &rs(&f.d));
        if f.d[1] == 0.0 {
            continue;
        }
        for p in &f.parts {
            match p {
                FunctionPart::Polynomial { coefficients, .. } => {
                    sink.write("E.3", "6F12.0", &rs(coefficients))
                }
                FunctionPart::Table { points, .. } => {
                    sink.write("E.4.a", "12I6", &[i(points.len() as i64)]);
                    let v: Vec<_> = points.iter().flat_map(|p| [r(p[0]), r(p[1])]).collect();
                    sink.write("E.4.b", "6F12.0", &v);
                }
                FunctionPart::Constant { .. } => {}
            }
        }
    }
    let end = cards.functions_end.unwrap_or(999);
    sink.write("E.1", "I4, 4X, A20", &[i(end), s("")]);
}
