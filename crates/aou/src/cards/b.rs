//! Cards B: the articulated bodies. B.1 header, B.2 segments, B.3 joints,
//! B.4 joint spring characteristics, B.5 joint viscous and lock data, B.6
//! integration convergence test inputs.

use crate::cursor::{get, indexed_rows, vec3, Cursor, IndexedRow};
use crate::error::{ReadError, Result};
use crate::text::{find, Line};
pub use atb_model::b::*;
use atb_model::NotPrinted;

#[derive(Debug, Default)]
pub(crate) struct BCards {
    pub subject: Option<SubjectCard>,
    pub segments: Vec<Segment>,
    pub joints: Vec<Joint>,
    pub joint_springs: Vec<JointSpring>,
    pub joint_viscous: Vec<JointViscous>,
    pub convergence_inputs: Vec<ConvergenceInput>,
    pub slip_joints: Vec<SlipJointUnlock>,
}

// Symbols are A4 in 0-based columns [4, 8) of every B table row.
const SYM: (usize, usize) = (4, 8);

pub(crate) fn is_b1(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Test Subject") && l.contains("Segments")
}

/// B.1 page header and the B.2 table that follows it.
pub(crate) fn parse_b1_b2(cur: &mut Cursor<'_>, out: &mut BCards) -> Result<()> {
    let l = cur.expect_line("Card B.1", "the B.1 header")?;
    let segs_at = l.find("Segments").unwrap_or(0);
    let joints_at = l.find("Joints").unwrap_or(0);
    let head = l.cols(0, segs_at);
    let nums = crate::text::trim_end(head);
    let nseg_start = nums
        .iter()
        .rposition(|c| !c.is_ascii_digit())
        .map(|p| p + 1)
        .unwrap_or(0);
    let segment_count = crate::fortran::field_int(l.cols(nseg_start, segs_at)).map_err(|e| {
        ReadError::syntax(
            l.span(),
            format!("segment count before `Segments`: {e}"),
            l.to_text(),
        )
    })?;
    let mid = l.cols(segs_at + 8, joints_at);
    let joint_count = crate::fortran::field_int(mid).map_err(|e| {
        ReadError::syntax(
            l.span(),
            format!("joint count before `Joints`: {e}"),
            l.to_text(),
        )
    })?;
    let title_start = l
        .find("Test Subject")
        .map(|p| p + "Test Subject".len())
        .unwrap_or(0);
    let title = l.text(title_start, nseg_start);
    out.subject = Some(SubjectCard {
        title,
        segment_count,
        joint_count,
        nfbod: 0,
        span: l.span(),
    });
    // Header lines of B.2 down to the first row.
    let start = cur.pos;
    while let Some(l) = cur.peek() {
        if b2_row(&l).is_some() || cur.pos - start > 12 {
            break;
        }
        cur.pos += 1;
    }
    if cur.peek().is_none_or(|l| b2_row(&l).is_none()) {
        cur.pos = start;
        return Ok(());
    }
    loop {
        let save = cur.pos;
        cur.skip_furniture(&["Test Subject"]);
        let Some(l) = cur.peek() else { break };
        let Some(seg) = b2_row(&l) else {
            cur.pos = save;
            break;
        };
        out.segments.push(seg);
        cur.pos += 1;
    }
    Ok(())
}

/// The B.2 echo row (INPUT_BCARDS format 140): `I3, 1X, A4`, weight in
/// columns 9–22, the three principal moments in F9.4 fields (columns 23–51,
/// the first two columns wider), semi-axes, centre (F8.3 each, after two
/// blanks) and principal-axis angles (F9.2). Read by columns, because a heavy
/// segment's moments do not fit F9.4 and print as asterisks that run into
/// each other (`5700.0000******************`): those fields are marked as not
/// printed and the rest of the row is kept.
const B2_FIELDS: [(&str, usize, usize); 13] = [
    ("weight", 8, 22),
    ("moments[0]", 22, 33),
    ("moments[1]", 33, 42),
    ("moments[2]", 42, 51),
    ("semiaxes[0]", 51, 61),
    ("semiaxes[1]", 61, 69),
    ("semiaxes[2]", 69, 77),
    ("center[0]", 77, 87),
    ("center[1]", 87, 95),
    ("center[2]", 95, 103),
    ("principal_axes_deg[0]", 103, 113),
    ("principal_axes_deg[1]", 113, 122),
    ("principal_axes_deg[2]", 122, 131),
];

fn b2_row(l: &Line<'_>) -> Option<Segment> {
    let index = crate::fortran::field_int(l.cols(0, 3)).ok()?;
    let symbol = l.text(SYM.0, SYM.1);
    let mut values = [f64::NAN; 13];
    let mut not_printed = Vec::new();
    let by_columns = l.bytes.len() >= 125
        && crate::text::trim(l.cols(131, l.bytes.len())).is_empty()
        && B2_FIELDS
            .iter()
            .zip(values.iter_mut())
            .all(|((name, a, b), v)| {
                let field = l.cols(*a, *b);
                match crate::fortran::field_real(field) {
                    Ok(x) => {
                        *v = x;
                        true
                    }
                    Err(crate::fortran::NumberError::Overflow(text)) => {
                        let lead = field
                            .iter()
                            .take_while(|c| crate::text::is_space(**c))
                            .count();
                        not_printed.push(NotPrinted {
                            field: (*name).to_string(),
                            printed: text,
                            span: l.span().at_column(a + lead + 1),
                        });
                        true
                    }
                    Err(_) => false,
                }
            });
    if !by_columns {
        // Another layout: blank-separated numbers, all thirteen of them.
        not_printed.clear();
        let v = crate::fortran::numbers(l.cols(SYM.1, l.bytes.len())).ok()?;
        if v.len() != 13 || v.iter().any(|x| x.is_nan()) {
            return None;
        }
        values.copy_from_slice(&v);
    }
    Some(Segment {
        index,
        symbol,
        weight: get(&values, 0),
        moments: vec3(&values, 1),
        semiaxes: vec3(&values, 4),
        center: vec3(&values, 7),
        principal_axes_deg: vec3(&values, 10),
        not_printed,
        lpmi: 0,
        span: l.span(),
    })
}

/// Lines of a table header: consumed when they are the known header words.
fn skip_header(cur: &mut Cursor<'_>, words: &[&str]) {
    while let Some(l) = cur.peek() {
        if l.is_blank()
            || words.iter().any(|w| find(l.bytes, w).is_some())
            || crate::cursor::is_bare_tag(&l)
        {
            cur.pos += 1;
        } else {
            break;
        }
    }
}

pub(crate) fn is_b3(l: &Line<'_>) -> bool {
    l.contains("Seg(JNT)")
}

/// B.3 joints (from the `Joint  Location(...) - Seg(JNT)` header).
pub(crate) fn parse_b3(cur: &mut Cursor<'_>, out: &mut BCards) -> Result<()> {
    skip_header(cur, &["Joint ", "J SYM"]);
    let rows: Vec<IndexedRow> = {
        let mut rows = Vec::new();
        loop {
            let save = cur.pos;
            cur.skip_furniture(&["Test Subject"]);
            let Some(l) = cur.peek() else { break };
            match crate::cursor::indexed_row(&l, SYM.0, SYM.1) {
                Some(r) if r.values.len() == 20 || r.values.len() == 14 => {
                    rows.push(r);
                    cur.pos += 1;
                }
                _ => {
                    cur.pos = save;
                    break;
                }
            }
        }
        rows
    };
    for r in rows {
        let v = &r.values;
        let (axes_parent, axes_child) = if v.len() == 20 {
            // ID1 Yaw ID2 Pitch ID3 Roll, twice.
            let axes = |s: usize| JointAxes {
                ids: Some([get(v, s) as i64, get(v, s + 2) as i64, get(v, s + 4) as i64]),
                angles_deg: [get(v, s + 1), get(v, s + 3), get(v, s + 5)],
            };
            (axes(8), axes(14))
        } else {
            (
                JointAxes {
                    ids: None,
                    angles_deg: vec3(v, 8),
                },
                JointAxes {
                    ids: None,
                    angles_deg: vec3(v, 11),
                },
            )
        };
        out.joints.push(Joint {
            index: r.index,
            symbol: r.symbol,
            parent: get(v, 0) as i64,
            child: r.index + 1,
            pin: get(v, 1) as i64,
            location_parent: vec3(v, 2),
            location_child: vec3(v, 5),
            axes_parent,
            axes_child,
            ieuler: 0,
            unlock: [0.0; 2],
            euler_axes_deg: [0.0; 3],
            span: r.span,
        });
    }
    Ok(())
}

pub(crate) fn is_b4(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Joint Torque Characteristics")
}

/// B.4 page (from its `Joint Torque Characteristics` header).
pub(crate) fn parse_b4(cur: &mut Cursor<'_>, out: &mut BCards) -> Result<()> {
    cur.advance();
    skip_header(cur, &["Spring", "Joint", "(J=1)"]);
    for r in indexed_rows(
        cur,
        SYM.0,
        SYM.1,
        Some(10),
        &["Joint Torque Characteristics"],
    ) {
        let v = &r.values;
        let coeff = |s: usize| SpringCoefficients {
            coefficients: vec3(v, s),
            energy_dissipation: get(v, s + 3),
            stop_deg: get(v, s + 4),
        };
        out.joint_springs.push(JointSpring {
            joint: r.index,
            symbol: r.symbol.clone(),
            flexural: coeff(0),
            torsional: coeff(5),
            span: r.span,
        });
    }
    Ok(())
}

pub(crate) fn is_b5(l: &Line<'_>) -> bool {
    l.contains("Joint Viscous Characteristics")
}

/// B.5 table (from its title line).
pub(crate) fn parse_b5(cur: &mut Cursor<'_>, out: &mut BCards) -> Result<()> {
    skip_header(cur, &["Joint Viscous", "Viscous", "Joint ", "SEC./DEG"]);
    for r in indexed_rows(
        cur,
        SYM.0,
        SYM.1,
        Some(7),
        &["Joint Torque Characteristics"],
    ) {
        let v = &r.values;
        out.joint_viscous.push(JointViscous {
            joint: r.index,
            symbol: r.symbol.clone(),
            viscous: get(v, 0),
            coulomb_friction: get(v, 1),
            full_friction_velocity: get(v, 2),
            max_locked_torque: get(v, 3),
            min_unlocked_torque: get(v, 4),
            min_unlocked_velocity: get(v, 5),
            impulse_restitution: get(v, 6),
            span: r.span,
        });
    }
    Ok(())
}

pub(crate) fn is_b6(l: &Line<'_>) -> bool {
    l.contains("Segment Integration Convergence Test Input")
}

/// B.6 table (from its title line).
pub(crate) fn parse_b6(cur: &mut Cursor<'_>, out: &mut BCards) -> Result<()> {
    cur.advance();
    skip_header(
        cur,
        &["Velocities", "Accelerations", "SEC.", "Segment", "No. Sym"],
    );
    for r in indexed_rows(cur, SYM.0, SYM.1, Some(12), &[]) {
        let v = &r.values;
        out.convergence_inputs.push(ConvergenceInput {
            segment: r.index,
            symbol: r.symbol.clone(),
            values: [vec3(v, 0), vec3(v, 3), vec3(v, 6), vec3(v, 9)],
            span: r.span,
        });
    }
    Ok(())
}
