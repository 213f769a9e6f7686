//! Cards C (routines INPUT_VEHICLE, VINO34, VSPLIN): per vehicle group the
//! title (C.1) and motion parameters (C.2), then by NATAB the deceleration
//! table (C.3, NATAB > 0), or the C.2.b card and the six-degree-of-freedom
//! table (C.4, LTYPE 0) or the spline-fit data (C.5, LTYPE 1–3: the initial
//! conditions first). The group with MSEG = 0, the primary vehicle, ends
//! the C cards (FORMAT.md §1.3 and its additions).

use atb_model::c::{SplineInput, SplinePoint, VehicleParams};
use atb_model::{Cards, PulseRow, Vehicle, VehicleKind};

use super::{at, f3, i, r, rs, s, span0, Result};
use crate::sink::Sink;
use crate::source::Source;

const C2: &str = "8F6.0, I6, 2F6.0, 3I2";
const C2B: &str = "3I6, 22X, 3F10.0";
const C3: &str = "12F6.0";
const C4: &str = "10X, 6F10.0";
const C5: &str = "7F10.0";

/// At most MAXVEH = 6 groups.
const MAX_GROUPS: usize = 6;

pub fn read(src: &mut dyn Source, cards: &mut Cards) -> Result<()> {
    for _ in 0..MAX_GROUPS {
        src.skip_comments();
        let title = src.read("C.1", "A80", 1)?;
        let v = src.read("C.2.a", C2, 14)?;
        let params = VehicleParams {
            yaw: at(&v, 0).f(),
            pitch: at(&v, 1).f(),
            roll: at(&v, 2).f(),
            vips: at(&v, 3).f(),
            vtime: at(&v, 4).f(),
            x0: f3(&v, 5),
            natab: at(&v, 8).i(),
            at0: at(&v, 9).f(),
            adt: at(&v, 10).f(),
            i1: at(&v, 11).i(),
            i3: at(&v, 12).i(),
            mseg: at(&v, 13).i(),
            span: span0(&v),
        };
        let mut vehicle = Vehicle::new(
            at(&title, 0).s().trim_end().to_string(),
            params,
            span0(&title),
        );
        let natab = vehicle.params.natab;
        let (at0, adt) = (vehicle.params.at0, vehicle.params.adt);
        if natab > 0 {
            vehicle.kind = VehicleKind::Table;
            let a = src.read("C.3", C3, natab as usize)?;
            vehicle.pulse = a
                .iter()
                .enumerate()
                .map(|(k, x)| PulseRow {
                    // Times in ms as the echo prints them; ATB integrates
                    // velocity and position, which a deck does not hold.
                    time_ms: (at0 + adt * k as f64) * 1000.0,
                    acc_g: x.f(),
                    velocity: f64::NAN,
                    position: f64::NAN,
                    span: x.span,
                })
                .collect();
        } else if natab < 0 {
            let b = src.read("C.2.b", C2B, 6)?;
            let ltype = at(&b, 0).i();
            let mut sp = SplineInput {
                ltype,
                lfit: at(&b, 1).i(),
                npts: at(&b, 2).i(),
                vmeg: f3(&b, 3),
                initial_position: [0.0; 3],
                initial_angles_deg: [0.0; 3],
                initial_velocity: [0.0; 3],
                initial_angular_velocity_deg: [0.0; 3],
                points: Vec::new(),
                span: span0(&b),
            };
            if ltype == 0 {
                vehicle.kind = VehicleKind::SixDof;
                for k in 0..natab.unsigned_abs() {
                    let p = src.read("C.4", C4, 6)?;
                    sp.points.push(SplinePoint {
                        time: at0 + adt * k as f64,
                        linear_decel_g: f3(&p, 0),
                        angular_acc_deg: f3(&p, 3),
                        span: span0(&p),
                    });
                }
            } else {
                vehicle.kind = VehicleKind::Spline;
                let initial = (ltype - 1).clamp(0, 2) as usize;
                for k in 0..initial.saturating_add(sp.npts.max(0) as usize) {
                    let p = src.read("C.5", C5, 7)?;
                    match (k, initial) {
                        (0, 1..) => {
                            sp.initial_position = f3(&p, 1);
                            sp.initial_angles_deg = f3(&p, 4);
                        }
                        (1, 2) => {
                            sp.initial_velocity = f3(&p, 1);
                            sp.initial_angular_velocity_deg = f3(&p, 4);
                        }
                        _ => sp.points.push(SplinePoint {
                            time: at(&p, 0).f(),
                            linear_decel_g: f3(&p, 1),
                            angular_acc_deg: f3(&p, 4),
                            span: span0(&p),
                        }),
                    }
                }
            }
            vehicle.spline = Some(sp);
        }
        let last = vehicle.params.mseg == 0;
        cards.vehicles.push(vehicle);
        if last {
            break;
        }
    }
    Ok(())
}

/// The C.3 values of a table: NATAB of them (the echo prints one more row
/// when NATAB is even, the last value repeated).
pub fn table_values(v: &Vehicle) -> Vec<f64> {
    let n = v.params.natab.max(0) as usize;
    v.pulse.iter().take(n).map(|p| p.acc_g).collect()
}

pub fn write(sink: &mut dyn Sink, cards: &Cards) {
    for v in &cards.vehicles {
        let p = &v.params;
        sink.write("C.1", "A80", &[s(&v.title)]);
        let mut c2 = rs(&[p.yaw, p.pitch, p.roll, p.vips, p.vtime]);
        c2.extend(rs(&p.x0));
        c2.push(i(p.natab));
        c2.extend(rs(&[p.at0, p.adt]));
        c2.extend([i(p.i1), i(p.i3), i(p.mseg)]);
        sink.write("C.2.a", C2, &c2);
        if p.natab > 0 {
            sink.write("C.3", C3, &rs(&table_values(v)));
        } else if p.natab < 0 {
            let Some(sp) = &v.spline else { continue };
            let mut b = vec![i(sp.ltype), i(sp.lfit), i(sp.npts)];
            b.extend(rs(&sp.vmeg));
            sink.write("C.2.b", C2B, &b);
            if sp.ltype == 0 {
                for q in &sp.points {
                    let mut row = rs(&q.linear_decel_g);
                    row.extend(rs(&q.angular_acc_deg));
                    sink.write("C.4", C4, &row);
                }
            } else {
                if sp.ltype >= 2 {
                    let mut row = vec![r(0.0)];
                    row.extend(rs(&sp.initial_position));
                    row.extend(rs(&sp.initial_angles_deg));
                    sink.write("C.5", C5, &row);
                }
                if sp.ltype >= 3 {
                    let mut row = vec![r(0.0)];
                    row.extend(rs(&sp.initial_velocity));
                    row.extend(rs(&sp.initial_angular_velocity_deg));
                    sink.write("C.5", C5, &row);
                }
                for q in &sp.points {
                    let mut row = vec![r(q.time)];
                    row.extend(rs(&q.linear_decel_g));
                    row.extend(rs(&q.angular_acc_deg));
                    sink.write("C.5", C5, &row);
                }
            }
        }
    }
}
