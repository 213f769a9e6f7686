//! Cards B: the articulated bodies. B.1 header, B.2 segments, B.3 joints,
//! B.4 joint spring characteristics, B.5 joint viscous and lock data, B.6
//! integration convergence test inputs.

use serde::{Deserialize, Serialize};

use crate::cursor::{get, indexed_rows, vec3, Cursor, IndexedRow};
use crate::error::{ReadError, Result};
use crate::text::{find, Line, Span};

/// Card B.1: the subject and its counts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Subject title as printed (`95TH PERCENTILE MALE`; may be blank).
    pub title: String,
    pub segment_count: i64,
    pub joint_count: i64,
    pub span: Span,
}

/// Card B.2: one segment. Symbols repeat when a model holds several
/// occupants; identify segments by `index`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub index: i64,
    pub symbol: String,
    /// Weight, in force units (UNITM as printed, e.g. lb).
    pub weight: f64,
    /// Principal moments of inertia, in UNITM·UNITT²·UNITL.
    pub moments: [f64; 3],
    /// Contact-ellipsoid semi-axes a, b, c, in UNITL.
    pub semiaxes: [f64; 3],
    /// Ellipsoid centre in the segment frame, in UNITL.
    pub center: [f64; 3],
    /// Principal axes yaw, pitch, roll, in degrees.
    pub principal_axes_deg: [f64; 3],
    pub span: Span,
}

/// One end of a joint's axis definition: rotation-axis ids (when printed) and
/// angles in degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointAxes {
    /// Axis numbers ID1..ID3 (printed by the sled layout only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ids: Option<[i64; 3]>,
    pub angles_deg: [f64; 3],
}

/// Card B.3: joint `index` joins segment `parent` (the JNT column) to segment
/// `child` = index + 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    pub index: i64,
    pub symbol: String,
    pub parent: i64,
    pub child: i64,
    /// Joint type (PIN column).
    pub pin: i64,
    /// Joint location in the parent's frame and in the child's, UNITL.
    pub location_parent: [f64; 3],
    pub location_child: [f64; 3],
    pub axes_parent: JointAxes,
    pub axes_child: JointAxes,
    pub span: Span,
}

/// Spring characteristics of one joint (B.4), flexural then torsional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointSpring {
    pub joint: i64,
    pub symbol: String,
    pub flexural: SpringCoefficients,
    pub torsional: SpringCoefficients,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpringCoefficients {
    /// Linear, quadratic, cubic coefficient, in UNITL·UNITM/deg^J.
    pub coefficients: [f64; 3],
    pub energy_dissipation: f64,
    /// Joint stop, in degrees.
    pub stop_deg: f64,
}

/// Viscous and lock/unlock characteristics of one joint (B.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointViscous {
    pub joint: i64,
    pub symbol: String,
    /// In UNITL·UNITM·UNITT/deg.
    pub viscous: f64,
    /// In UNITL·UNITM.
    pub coulomb_friction: f64,
    /// In deg/UNITT.
    pub full_friction_velocity: f64,
    pub max_locked_torque: f64,
    pub min_unlocked_torque: f64,
    /// In rad/UNITT.
    pub min_unlocked_velocity: f64,
    pub impulse_restitution: f64,
    pub span: Span,
}

/// Integration convergence test inputs of one segment (B.6): magnitude test,
/// absolute and relative error for angular velocity, linear velocity, angular
/// acceleration and linear acceleration, in that order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConvergenceInput {
    pub segment: i64,
    pub symbol: String,
    pub values: [[f64; 3]; 4],
    pub span: Span,
}

#[derive(Debug, Default)]
pub(crate) struct BCards {
    pub bodies: Vec<Body>,
    pub segments: Vec<Segment>,
    pub joints: Vec<Joint>,
    pub joint_springs: Vec<JointSpring>,
    pub joint_viscous: Vec<JointViscous>,
    pub convergence_inputs: Vec<ConvergenceInput>,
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
    out.bodies.push(Body {
        title,
        segment_count,
        joint_count,
        span: l.span(),
    });
    // Header lines of B.2 down to the first row.
    skip_until_row(cur, 13);
    let rows = indexed_rows(cur, SYM.0, SYM.1, Some(13), &["Test Subject"]);
    for r in rows {
        out.segments.push(Segment {
            index: r.index,
            symbol: r.symbol,
            weight: get(&r.values, 0),
            moments: vec3(&r.values, 1),
            semiaxes: vec3(&r.values, 4),
            center: vec3(&r.values, 7),
            principal_axes_deg: vec3(&r.values, 10),
            span: r.span,
        });
    }
    Ok(())
}

/// Skip header lines until a line that reads as an indexed row with `n` values.
fn skip_until_row(cur: &mut Cursor<'_>, n: usize) {
    let start = cur.pos;
    while let Some(l) = cur.peek() {
        if crate::cursor::indexed_row(&l, SYM.0, SYM.1).is_some_and(|r| r.values.len() == n) {
            return;
        }
        if cur.pos - start > 12 {
            cur.pos = start;
            return;
        }
        cur.pos += 1;
    }
    cur.pos = start;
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
