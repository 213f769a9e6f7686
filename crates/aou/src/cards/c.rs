//! Cards C: vehicle motion. Title, C.2 parameters, and the motion the run
//! uses: a unidirectional deceleration table (with ATB's integrated velocity
//! and position), a spline fit (with the printed linear and angular time
//! histories), or a half-sine. Also the "Vehicle Paths to Ground" page.

use crate::cursor::{get, key_values, lookup, vec3, Cursor};
use crate::error::{ReadError, Result};
use crate::fortran::{field_real, fixed_fields, numbers};
use crate::text::{Line, Span};
pub use atb_model::c::*;

const SECTION: &str = "Cards C";

pub(crate) fn is_c(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Vehicle Deceleration Inputs")
}

pub(crate) fn is_paths(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Vehicle Paths to Ground")
}

/// From the `Vehicle Deceleration Inputs` page header through the vehicle's
/// motion pages.
pub(crate) fn parse(cur: &mut Cursor<'_>) -> Result<Vehicle> {
    let head = cur.expect_line(SECTION, "the vehicle page")?;
    cur.skip_furniture(&[]);
    let tl = cur.expect_line(SECTION, "the vehicle title (card C.1)")?;
    let title = tl.text(1, tl.bytes.len());
    cur.skip_blank();
    let hl = cur.expect_line(SECTION, "the C.2 header")?;
    if !hl.contains("NATAB") {
        return Err(ReadError::syntax(
            hl.span(),
            "the C.2 header (`Yaw Pitch Roll VIPS ... NATAB`)",
            hl.to_text(),
        ));
    }
    let vl = cur.expect_line(SECTION, "the C.2 values")?;
    let v = numbers(vl.bytes).map_err(|(c, t)| {
        ReadError::syntax(vl.span().at_column(c + 1), "14 numbers of card C.2", t)
    })?;
    if v.len() != 14 {
        return Err(ReadError::syntax(
            vl.span(),
            format!("14 numbers of card C.2, found {}", v.len()),
            vl.to_text(),
        ));
    }
    let params = VehicleParams {
        yaw: get(&v, 0),
        pitch: get(&v, 1),
        roll: get(&v, 2),
        vips: get(&v, 3),
        vtime: get(&v, 4),
        x0: vec3(&v, 5),
        natab: get(&v, 8) as i64,
        at0: get(&v, 9),
        adt: get(&v, 10),
        i1: get(&v, 11) as i64,
        i3: get(&v, 12) as i64,
        mseg: get(&v, 13) as i64,
        span: vl.span(),
    };
    let mut vehicle = Vehicle::new(title, params, head.span());
    // VINTST messages about ignored C.2 fields come before the motion block.
    loop {
        cur.skip_blank();
        let Some(l) = cur.peek() else { break };
        let block = l.contains("Unidirectional Vehicle Position Tables")
            || l.contains("Spline-Fit Tabular Input")
            || l.contains("Vehicle Linear Time History");
        if block || l.starts_page() || vehicle.notes.len() >= 20 {
            break;
        }
        vehicle
            .notes
            .push((l.span(), l.to_text().trim().to_string()));
        cur.advance();
    }
    match cur.peek() {
        Some(l) if l.contains("Unidirectional Vehicle Position Tables") => {
            cur.advance();
            vehicle.pulse = parse_table(cur);
            let expected = vehicle.params.natab + (vehicle.params.natab + 1) % 2;
            if vehicle.pulse.len() as i64 != expected
                && vehicle.pulse.len() as i64 != vehicle.params.natab
            {
                cur.warn(
                    l.span(),
                    format!(
                        "vehicle table has {} rows, NATAB = {} (expected {} after ATB makes it odd)",
                        vehicle.pulse.len(),
                        vehicle.params.natab,
                        expected
                    ),
                );
            }
        }
        Some(l) if l.contains("Spline-Fit Tabular Input") => {
            cur.advance();
            let spline = parse_spline(cur, l.span())?;
            if spline.ltype == 0 {
                vehicle.kind = VehicleKind::SixDof;
            }
            vehicle.spline = Some(spline);
            parse_histories(cur, &mut vehicle);
        }
        Some(l) if l.contains("Vehicle Linear Time History") => {
            // Option 3: the six-degree-of-freedom table goes straight to the
            // histories (no spline block, FORMAT.md §1.3.4).
            if vehicle.params.natab < 0 {
                vehicle.kind = VehicleKind::SixDof;
            }
            parse_histories(cur, &mut vehicle);
        }
        _ => {}
    }
    Ok(vehicle)
}

fn parse_table(cur: &mut Cursor<'_>) -> Vec<PulseRow> {
    let mut rows = Vec::new();
    // Header: Time/Acc/Velocity/Position, units, blank.
    while let Some(l) = cur.peek() {
        if l.is_blank() || l.contains("(msec)") || l.contains("Velocity") {
            cur.advance();
        } else {
            break;
        }
    }
    loop {
        let save = cur.pos;
        cur.skip_furniture(&["Vehicle Deceleration Inputs"]);
        let Some(l) = cur.peek() else { break };
        // 2(F11.5, F10.2, F13.4, F13.5, 3X)
        let f = fixed_fields(l.bytes, 0, &[11, 10, 13, 13, 3, 11, 10, 13, 13]);
        let group = |k: usize| -> Option<PulseRow> {
            let g = f.get(k..k + 4)?;
            Some(PulseRow {
                time_ms: field_real(g.first()?).ok()?,
                acc_g: field_real(g.get(1)?).ok()?,
                velocity: field_real(g.get(2)?).ok()?,
                position: field_real(g.get(3)?).ok()?,
                span: l.span(),
            })
        };
        let tail_blank = f.get(4).is_none_or(|t| crate::text::trim(t).is_empty());
        match group(0) {
            Some(a) if tail_blank => {
                rows.push(a);
                if let Some(b) = group(5) {
                    rows.push(b.clone());
                    let last = rows.len() - 1;
                    if let Some(r) = rows.get_mut(last) {
                        r.span = r.span.at_column(51);
                    }
                }
                cur.advance();
            }
            _ => {
                cur.pos = save;
                break;
            }
        }
    }
    rows.sort_by(|a, b| a.time_ms.total_cmp(&b.time_ms));
    rows
}

fn parse_spline(cur: &mut Cursor<'_>, span: Span) -> Result<SplineInput> {
    cur.skip_blank();
    let ll = cur.expect_line(SECTION, "LTYPE/LFIT/NPTS of the spline-fit input")?;
    let kv = key_values(ll.bytes);
    let need = |k: &str| {
        lookup(&kv, k)
            .ok_or_else(|| ReadError::syntax(ll.span(), format!("`{k} = value`"), ll.to_text()))
    };
    let (ltype, lfit, npts) = (
        need("LTYPE")? as i64,
        need("LFIT")? as i64,
        need("NPTS")? as i64,
    );
    let mut pos = vec![f64::NAN; 6];
    let mut vel = vec![f64::NAN; 6];
    // Initial conditions: position for LTYPE 2, position and velocity for
    // LTYPE 3, none for LTYPE 1 (VSPLIN formats 130/135): a label line, then a
    // `X= .. Y= .. Z= ..` line.
    let groups = match ltype {
        2 => 1,
        3 => 2,
        _ => 0,
    };
    for target in [&mut pos, &mut vel].into_iter().take(groups) {
        cur.skip_blank();
        let label = cur.expect_line(SECTION, "the spline initial-condition label")?;
        if !label.contains("Initial") {
            return Err(ReadError::syntax(
                label.span(),
                "an `Initial Linear Position` / `Initial Linear Velocity` label",
                label.to_text(),
            ));
        }
        let kl = cur.expect_line(SECTION, "the spline initial conditions")?;
        *target = key_values(kl.bytes).into_iter().map(|(_, v)| v).collect();
    }
    let mut spline = SplineInput {
        ltype,
        lfit,
        npts,
        vmeg: [0.0; 3],
        initial_position: vec3(&pos, 0),
        initial_angles_deg: vec3(&pos, 3),
        initial_velocity: vec3(&vel, 0),
        initial_angular_velocity_deg: vec3(&vel, 3),
        points: Vec::new(),
        span,
    };
    // Input data pages.
    loop {
        cur.skip_furniture(&[]);
        let Some(l) = cur.peek() else { break };
        if l.contains("Spline-Fit Input Data for")
            || l.contains("Linear Deceleration")
            || l.contains("Time(")
        {
            cur.advance();
            continue;
        }
        match numbers(l.bytes) {
            Ok(v) if v.len() == 7 => {
                spline.points.push(SplinePoint {
                    time: get(&v, 0),
                    linear_decel_g: vec3(&v, 1),
                    angular_acc_deg: vec3(&v, 4),
                    span: l.span(),
                });
                cur.advance();
            }
            _ => break,
        }
    }
    if spline.points.len() as i64 != npts {
        cur.warn(
            span,
            format!(
                "spline input lists {} points, NPTS = {npts}",
                spline.points.len()
            ),
        );
    }
    Ok(spline)
}

/// "Vehicle Linear Time History" and "Vehicle Angular Time History" pages.
fn parse_histories(cur: &mut Cursor<'_>, vehicle: &mut Vehicle) {
    let mut which: Option<bool> = None; // Some(true) linear, Some(false) angular
    loop {
        let Some(l) = cur.peek() else { break };
        if l.is_blank()
            || crate::cursor::is_bare_page_header(&l, &[])
            || crate::cursor::is_bare_tag(&l)
        {
            cur.advance();
            continue;
        }
        if l.contains("Vehicle Linear Time History") {
            which = Some(true);
            cur.advance();
            continue;
        }
        if l.contains("Vehicle Angular Time History") {
            which = Some(false);
            cur.advance();
            continue;
        }
        let is_header = l.contains("(msec)")
            || l.contains("Time ") && l.contains("Accel")
            || l.body_starts_with("MSEG");
        if which.is_some() && (is_header || l.contains("Decelerations") || l.contains("MSEG =")) {
            cur.advance();
            continue;
        }
        let Some(linear) = which else { break };
        match numbers(l.bytes) {
            Ok(v) if v.len() == 10 => {
                let row = VehicleHistoryRow {
                    time_ms: get(&v, 0),
                    acceleration: vec3(&v, 1),
                    velocity: vec3(&v, 4),
                    displacement: vec3(&v, 7),
                    span: l.span(),
                };
                if linear {
                    vehicle.linear_history.push(row);
                } else {
                    vehicle.angular_history.push(row);
                }
                cur.advance();
            }
            _ => break,
        }
    }
}

/// "Vehicle Paths to Ground" page (VPATH formats 115–135): prose, the
/// column header, then per vehicle a name line (vehicle, coordinate system,
/// path of reference segments) and a number line (the ground printed as 0).
pub(crate) fn parse_paths(cur: &mut Cursor<'_>) -> Vec<VehiclePath> {
    cur.advance();
    let mut out = Vec::new();
    let mut names: Vec<String> = Vec::new();
    while let Some(l) = cur.peek() {
        if l.starts_page() {
            break;
        }
        let is_prose = l.contains("ground (inertial)")
            || l.contains("coord category")
            || l.contains("accelerometer data")
            || l.contains("Vehicle Path to Ground");
        if l.is_blank() || is_prose {
            cur.advance();
            continue;
        }
        match numbers(l.bytes) {
            Ok(v) if v.len() >= 2 => {
                out.push(VehiclePath {
                    names: std::mem::take(&mut names),
                    vehicle_segment: get(&v, 0) as i64,
                    coord: get(&v, 1) as i64,
                    path: v.iter().skip(2).map(|x| *x as i64).collect(),
                    span: l.span(),
                });
                cur.advance();
            }
            _ => {
                // A name line: A4 names only (`VEH1  GRND    GRND`).
                let text = l.to_text();
                let words: Vec<String> = text.split_whitespace().map(str::to_string).collect();
                let all_names = !words.is_empty()
                    && words.len() <= 21
                    && words
                        .iter()
                        .all(|w| w.len() <= 4 && w.chars().any(|c| c.is_ascii_alphabetic()));
                if !all_names || !names.is_empty() {
                    break;
                }
                names = words;
                cur.advance();
            }
        }
    }
    out
}
