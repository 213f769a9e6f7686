//! Where everything is at t = 0: the frame of every segment, vehicle and the
//! ground, and the contact planes and ellipsoids placed in them.
//!
//! ATB gives a plane's points in the frame of the segment the F.1 card
//! attaches it to (a vehicle, the ground, or a body segment), and a segment's
//! ellipsoid in the segment's own axes. Whether a plane faces the segment that
//! touches it, and how deep a foot starts in a floor, can only be said after
//! both are placed in the inertial frame:
//!
//! - the ground is the inertial frame;
//! - a vehicle starts at its initial position and yaw–pitch–roll (C.2 X0 and
//!   angles, or the spline-fit initial conditions), rotation order 3, 2, 1;
//! - a body's reference segment starts at its G.2 position, given in the axes
//!   of segment IREF4 (0: the ground); the echo prints the other segments'
//!   inertial positions, computed by ATB through the joints;
//! - a segment's orientation is its G.3 yaw, pitch, roll applied in the axis
//!   order IYPR(1:3) (blank: 1, 2, 3), relative to segment IYPR(4) (the ground
//!   when it names the ground segment or 0).
//!
//! Rotations are local → inertial: a vector v given in a segment's axes is
//! R·v in the inertial frame. ATB's direction-cosine matrix D is Rᵀ (FORMAT.md
//! §1.2 addition: P(J+1) = P(JNT) + Dᵀ(JNT)·r − Dᵀ(J+1)·r′).

use std::collections::BTreeMap;

use nalgebra::{
    Isometry3, Matrix2, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector2, Vector3,
};
use serde::{Deserialize, Serialize};

use crate::c::VehicleSegments;
use crate::g::InitialConditions;
use crate::{Joint, Plane, Segment, Span, Vehicle};

/// Rotation (local → inertial) of the angles yaw (about z), pitch (y) and
/// roll (x), applied in the axis order `order` (1 = x, 2 = y, 3 = z; the
/// first listed is applied first, about the unrotated axis).
pub fn rotation(angles_deg: [f64; 3], order: [i64; 3]) -> Rotation3<f64> {
    let [yaw, pitch, roll] = angles_deg.map(f64::to_radians);
    order.iter().fold(Rotation3::identity(), |r, axis| {
        let step = match axis.abs() {
            1 => Rotation3::from_axis_angle(&Vector3::x_axis(), roll),
            2 => Rotation3::from_axis_angle(&Vector3::y_axis(), pitch),
            3 => Rotation3::from_axis_angle(&Vector3::z_axis(), yaw),
            _ => Rotation3::identity(),
        };
        r * step
    })
}

/// Rotation of a vehicle's yaw, pitch, roll (order 3, 2, 1).
pub fn vehicle_rotation(angles_deg: [f64; 3]) -> Rotation3<f64> {
    rotation(angles_deg, [3, 2, 1])
}

fn iso(origin: Vector3<f64>, r: Rotation3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(origin),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

/// One segment's frame at t = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegmentFrame {
    pub segment: i64,
    /// Local → inertial.
    pub pose: Isometry3<f64>,
    /// Where the position and the orientation were read.
    pub position_span: Span,
    pub rotation_span: Span,
}

impl SegmentFrame {
    pub fn origin(&self) -> Point3<f64> {
        Point3::from(self.pose.translation.vector)
    }
    pub fn rotation(&self) -> Rotation3<f64> {
        self.pose.rotation.to_rotation_matrix()
    }
    /// A point given in the segment's axes, in the inertial frame.
    pub fn to_inertial(&self, p: [f64; 3]) -> Point3<f64> {
        self.pose.transform_point(&Point3::from(p))
    }
}

/// Every frame that could be placed, and why the others could not.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct InitialFrames {
    pub frames: BTreeMap<i64, SegmentFrame>,
    /// Segments without a frame, with the reason.
    pub missing: BTreeMap<i64, String>,
    /// For segments the echo prints an inertial position for, the distance
    /// between that position and the one the joints give from the parent's
    /// frame (a check of our reading of the angles; 0 to print precision).
    pub chain_residual: BTreeMap<i64, f64>,
}

impl InitialFrames {
    pub fn get(&self, segment: i64) -> Option<&SegmentFrame> {
        self.frames.get(&segment)
    }
}

/// Place every segment, vehicle and the ground at t = 0.
pub fn initial_frames(
    segments: &[Segment],
    joints: &[Joint],
    vehicles: &[Vehicle],
    vsegs: &VehicleSegments,
    ic: &InitialConditions,
) -> InitialFrames {
    let mut out = InitialFrames::default();
    let ground = vsegs.ground;
    out.frames.insert(
        ground,
        SegmentFrame {
            segment: ground,
            pose: Isometry3::identity(),
            position_span: Span::default(),
            rotation_span: Span::default(),
        },
    );
    for vs in vsegs.vehicles.iter().filter(|v| !v.body_segment) {
        let Some(v) = vehicles.get(vs.vehicle) else {
            continue;
        };
        if v.params.i1 != 0 {
            out.missing.insert(
                vs.segment,
                format!(
                    "vehicle {} moves relative to segment {} (C.2 I1 = {}): its frame is not modelled",
                    vs.name, v.params.i3, v.params.i1
                ),
            );
            continue;
        }
        let s = v.initial_state();
        out.frames.insert(
            vs.segment,
            SegmentFrame {
                segment: vs.segment,
                pose: iso(Vector3::from(s.position), vehicle_rotation(s.angles_deg)),
                position_span: s.position_span,
                rotation_span: s.position_span,
            },
        );
    }
    // Body segments in index order: references (lower-numbered segments or
    // vehicles) are placed before the segments that refer to them.
    let mut order: Vec<&Segment> = segments.iter().collect();
    order.sort_by_key(|s| s.index);
    let is_reference = |k: i64| k == 1 || joints.iter().any(|j| j.child == k && j.parent == 0);
    for s in order {
        let k = s.index;
        let (Some(p), Some(r)) = (
            ic.positions.iter().find(|p| p.segment == k),
            ic.rotations.iter().find(|r| r.segment == k),
        ) else {
            out.missing
                .insert(k, "no G.2/G.3 row for this segment in the echo".into());
            continue;
        };
        let order3 = match r.iypr.as_slice() {
            [a, b, c, ..] if *a != 0 => [*a, *b, *c],
            _ => [1, 2, 3],
        };
        let reference = r.iypr.get(3).copied().unwrap_or(0);
        let local = rotation(r.angles_deg, order3);
        let rot = if reference == 0 || reference == ground {
            Some(local)
        } else if reference > 0 {
            out.frames.get(&reference).map(|f| f.rotation() * local)
        } else {
            None
        };
        let Some(rot) = rot else {
            out.missing.insert(
                k,
                format!(
                    "orientation relative to {} (IYPR(4) = {reference}) is not modelled",
                    if reference < 0 {
                        "the proximal joint's axes"
                    } else {
                        "a segment placed after it"
                    }
                ),
            );
            continue;
        };
        let position = if is_reference(k) && p.iref4 != 0 && p.iref4 != ground {
            match out.frames.get(&p.iref4) {
                Some(f) => f.to_inertial(p.position).coords,
                None => {
                    out.missing.insert(
                        k,
                        format!(
                            "position relative to segment {} (IREF4), which has no frame",
                            p.iref4
                        ),
                    );
                    continue;
                }
            }
        } else {
            Vector3::from(p.position)
        };
        let frame = SegmentFrame {
            segment: k,
            pose: iso(position, rot),
            position_span: p.span,
            rotation_span: r.span,
        };
        if !is_reference(k) {
            if let Some(j) = joints.iter().find(|j| j.child == k && j.parent > 0) {
                if let Some(parent) = out.frames.get(&j.parent) {
                    let through = parent.to_inertial(j.location_parent).coords
                        - rot * Vector3::from(j.location_child);
                    out.chain_residual.insert(k, (through - position).norm());
                }
            }
        }
        out.frames.insert(k, frame);
    }
    out
}

/// A contact plane placed in the inertial frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlacedPlane {
    pub number: i64,
    /// The segment whose frame the points are given in.
    pub frame_segment: i64,
    /// P1, P2, P3 and the fourth corner P2 + P3 − P1, inertial.
    pub corners: [Point3<f64>; 4],
    /// Unit normal (P2−P1)×(P3−P1), inertial; zero for collinear points.
    pub normal: Vector3<f64>,
}

/// Unit normal and parallelogram area of three points.
pub fn normal_area(p: &[[f64; 3]; 3]) -> (Vector3<f64>, f64) {
    let [a, b, c] = p.map(Vector3::from);
    let n = (b - a).cross(&(c - a));
    let area = n.norm();
    if area > 0.0 {
        (n / area, area)
    } else {
        (Vector3::zeros(), 0.0)
    }
}

/// Place `plane` in the frame of segment `frame_segment`.
pub fn place_plane(
    plane: &Plane,
    frame_segment: i64,
    frames: &InitialFrames,
) -> Option<PlacedPlane> {
    let f = frames.get(frame_segment)?;
    let [p1, p2, p3] = plane.points.map(|p| f.to_inertial(p));
    let p4 = p2 + (p3 - p1);
    let (n_local, _) = normal_area(&plane.points);
    Some(PlacedPlane {
        number: plane.number,
        frame_segment,
        corners: [p1, p2, p3, p4],
        normal: f.rotation() * n_local,
    })
}

/// A segment's contact ellipsoid placed in the inertial frame: centre and
/// the matrix M = R·diag(a², b², c²)·Rᵀ (x on the surface: (x−c)ᵀM⁻¹(x−c) = 1).
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedEllipsoid {
    pub segment: i64,
    pub center: Point3<f64>,
    pub matrix: Matrix3<f64>,
}

pub fn place_ellipsoid(segment: &Segment, frames: &InitialFrames) -> Option<PlacedEllipsoid> {
    let f = frames.get(segment.index)?;
    let r = f.rotation();
    let e = Matrix3::from_diagonal(&Vector3::from(segment.semiaxes.map(|a| a * a)));
    Some(PlacedEllipsoid {
        segment: segment.index,
        center: f.to_inertial(segment.center),
        matrix: r.matrix() * e * r.matrix().transpose(),
    })
}

/// The deflection ATB would compute for an ellipsoid against a plane
/// (routine PLELP, FORMAT.md §3.4): C = √(nᵀMn) − n·(c − P1). Positive:
/// penetration; negative: the clearance. Also the deepest point of the
/// ellipsoid along −n and whether it lies over the parallelogram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneGap {
    pub deflection: f64,
    pub deepest: Point3<f64>,
    pub over_plane: bool,
}

pub fn plane_gap(e: &PlacedEllipsoid, p: &PlacedPlane) -> Option<PlaneGap> {
    let n = p.normal;
    if n.norm() == 0.0 {
        return None;
    }
    let mn = e.matrix * n;
    let support = n.dot(&mn).sqrt();
    let [p1, p2, p3, _] = p.corners;
    let deflection = support - n.dot(&(e.center - p1));
    let deepest = e.center - mn / support;
    // Parallelogram coordinates of the deepest point's foot on the plane.
    let (u, v) = (p2 - p1, p3 - p1);
    let d = deepest - p1;
    let g = Matrix2::new(u.dot(&u), u.dot(&v), u.dot(&v), v.dot(&v));
    let rhs = Vector2::new(d.dot(&u), d.dot(&v));
    let over_plane = g
        .try_inverse()
        .map(|gi| gi * rhs)
        .is_some_and(|st| (0.0..=1.0).contains(&st.x) && (0.0..=1.0).contains(&st.y));
    Some(PlaneGap {
        deflection,
        deepest,
        over_plane,
    })
}

/// The exact outline of an ellipsoid projected orthographically onto the
/// plane spanned by unit vectors `u` and `v`: centre and the two semi-axes of
/// the projected ellipse (in (u, v) coordinates).
pub fn projected_ellipse(
    e: &PlacedEllipsoid,
    u: Vector3<f64>,
    v: Vector3<f64>,
) -> ((f64, f64), [Vector2<f64>; 2]) {
    let m = e.matrix;
    let p = Matrix2::new(
        u.dot(&(m * u)),
        u.dot(&(m * v)),
        v.dot(&(m * u)),
        v.dot(&(m * v)),
    );
    let eig = p.symmetric_eigen();
    let axes = [0, 1].map(|k| {
        let len = eig
            .eigenvalues
            .get(k)
            .copied()
            .unwrap_or(0.0)
            .max(0.0)
            .sqrt();
        let dir = eig.eigenvectors.column(k).into_owned();
        dir * len
    });
    ((e.center.coords.dot(&u), e.center.coords.dot(&v)), axes)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn pitch_rotates_local_z_toward_inertial_x() {
        // Sled: the HP joint force (−2.98, 0, −12.2) lb inertial, resolved
        // into the head's axes (pitch 13.46°), is (−0.06, 0, −12.56) lb.
        let r = rotation([0.0, 13.46, 0.0], [3, 2, 1]);
        let local = r.inverse() * Vector3::new(-2.98, 0.0, -12.2);
        assert!((local.x - -0.058).abs() < 2e-3, "{local}");
        assert!((local.z - -12.56).abs() < 1e-2, "{local}");
    }

    #[test]
    fn default_order_is_x_then_y_then_z() {
        let r = rotation([90.0, 0.0, 90.0], [1, 2, 3]);
        // Rx(90)·Rz(90): x → Rx(y) = z.
        let x = r * Vector3::x();
        assert!((x - Vector3::z()).norm() < 1e-12, "{x}");
    }

    #[test]
    fn projected_sphere_is_a_circle() {
        let e = PlacedEllipsoid {
            segment: 1,
            center: Point3::new(1.0, 2.0, 3.0),
            matrix: Matrix3::identity() * 4.0,
        };
        let (c, axes) = projected_ellipse(&e, Vector3::x(), Vector3::z());
        assert_eq!(c, (1.0, 3.0));
        assert!((axes[0].norm() - 2.0).abs() < 1e-12);
        assert!((axes[1].norm() - 2.0).abs() < 1e-12);
    }
}
