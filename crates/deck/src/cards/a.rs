//! Cards A (routine INPUT_ACARDS): the date and two description lines
//! (A.1), units and gravity (A.3), integration control (A.4), the NPRT
//! print-control array (A.5) and, when NPRT(34) > 0, its time windows (A.6).

use atb_model::{ExtraCard, Header, Units};

use super::{at, i, r, s, span0, Result};
use crate::sink::Sink;
use crate::source::Source;

pub fn read(src: &mut dyn Source) -> Result<(Header, Vec<ExtraCard>)> {
    src.skip_comments();
    // Fixed layout `A12, /, A80, /, A80`: one READ a line in a .LIN deck.
    let date = src.read("A.1.a", "A12", 1)?;
    let d1 = src.read("A.1.b", "A80", 1)?;
    let d2 = src.read("A.1.c", "A80", 1)?;
    src.skip_comments();
    let u = src.read("A.3", "3A4, 4F12.0", 7)?;
    let a4 = src.read("A.4", "2I4, 4F8.0", 6)?;
    let a5 = src.read("A.5", "36I2", 36)?;
    let mut nprt: Vec<i64> = a5.iter().map(|v| v.i()).collect();
    let mut extra = Vec::new();
    let windows = nprt.get(33).copied().unwrap_or(0);
    for _ in 0..windows.max(0) {
        let v = src.read("A.6", "A1, 1X, A1, 1X, A1, 1X, F10.3, 1X, F10.3", 5)?;
        extra.push(ExtraCard {
            card: "A.6".into(),
            after: "A".into(),
            lines: vec![v.iter().map(|x| x.s()).collect::<Vec<_>>().join(" ")],
            fixed: false,
            span: span0(&v),
        });
    }
    // The deck's raw NPRT(36); ATB forces it to 1 (the echo prints 1).
    if let Some(last) = nprt.get_mut(35) {
        *last = (*last).max(0);
    }
    let gravity = [at(&u, 3).f(), at(&u, 4).f(), at(&u, 5).f()];
    let header = Header {
        program_version: String::new(),
        program_line: String::new(),
        program_span: Default::default(),
        date: at(&date, 0).s().trim().to_string(),
        description: [
            at(&d1, 0).s().trim_end().to_string(),
            at(&d2, 0).s().trim_end().to_string(),
        ],
        description_spans: [span0(&d1), span0(&d2)],
        units: Units {
            length: at(&u, 0).s().trim().to_string(),
            mass: at(&u, 1).s().trim().to_string(),
            time: at(&u, 2).s().trim().to_string(),
        },
        gravity,
        // As given: G = 0 means |gravity| to ATB (the echo prints that).
        g: at(&u, 6).f(),
        ndint: at(&a4, 0).i(),
        nsteps: at(&a4, 1).i(),
        dt: at(&a4, 2).f(),
        h0: at(&a4, 3).f(),
        hmax: at(&a4, 4).f(),
        hmin: at(&a4, 5).f(),
        nprt,
        span: span0(&date),
        units_span: span0(&u),
        integration_span: span0(&a4),
        nprt_span: span0(&a5),
    };
    Ok((header, extra))
}

pub fn write(sink: &mut dyn Sink, h: &Header) {
    sink.write("A.1.a", "A12", &[s(&h.date)]);
    sink.write("A.1.b", "A80", &[s(&h.description[0])]);
    sink.write("A.1.c", "A80", &[s(&h.description[1])]);
    let u = &h.units;
    // The unit names are A4 fields.
    let unit = |x: &str| format!("{x:<4}");
    sink.write(
        "A.3",
        "3A4, 4F12.0",
        &[
            s(&unit(&u.length)),
            s(&unit(&u.mass)),
            s(&unit(&u.time)),
            r(h.gravity[0]),
            r(h.gravity[1]),
            r(h.gravity[2]),
            r(h.g),
        ],
    );
    sink.write(
        "A.4",
        "2I4, 4F8.0",
        &[
            i(h.ndint),
            i(h.nsteps),
            r(h.dt),
            r(h.h0),
            r(h.hmax),
            r(h.hmin),
        ],
    );
    let mut nprt = h.nprt.clone();
    nprt.resize(36, 0);
    sink.write(
        "A.5",
        "36I2",
        &nprt.iter().map(|v| i(*v)).collect::<Vec<_>>(),
    );
}
