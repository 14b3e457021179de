//! Joint classification from tube poses: each tube as the segment of its axis, the angle between
//! axes, the closest points and where they fall along each tube. Butt: parallel, ends meeting.
//! Corner 90°: perpendicular, both closest points at ends. T: perpendicular, one end on the
//! other's middle. The arithmetic is `stdlib::geometry`'s (one source of truth with the
//! planner's derived facts); this file adapts it to nalgebra vectors. No rapier, no scene names.

use crate::report::JointKind;
use nalgebra::Vector3;
use stdlib::geometry;

/// A tube's axis: from end `p0` to end `p1`, and its radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// One end of the axis, mm.
    pub p0: Vector3<f64>,
    /// The other end of the axis, mm.
    pub p1: Vector3<f64>,
    /// Tube radius, mm.
    pub radius: f64,
}

impl Segment {
    /// Axis length, end to end, mm.
    pub fn length(&self) -> f64 {
        (self.p1 - self.p0).norm()
    }
    /// Unit vector from `p0` to `p1`.
    pub fn dir(&self) -> Vector3<f64> {
        (self.p1 - self.p0).normalize()
    }
}

/// How two segments meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Meeting {
    /// Angle between the axes, 0..90°.
    pub angle_deg: f64,
    /// Distance between the closest points of the axes, mm.
    pub distance: f64,
    /// Where the closest point falls along the first segment, 0..1.
    pub s: f64,
    /// Where the closest point falls along the second segment, 0..1.
    pub t: f64,
    /// The closest point on the first segment's axis, mm.
    pub point_a: Vector3<f64>,
    /// The closest point on the second segment's axis, mm.
    pub point_b: Vector3<f64>,
}

fn to_plain(s: &Segment) -> geometry::Segment {
    geometry::Segment {
        p0: s.p0.into(),
        p1: s.p1.into(),
        radius: s.radius,
    }
}

fn from_plain(m: geometry::Meeting) -> Meeting {
    Meeting {
        angle_deg: m.angle_deg,
        distance: m.distance,
        s: m.s,
        t: m.t,
        point_a: m.point_a.into(),
        point_b: m.point_b.into(),
    }
}

/// Closest points of two segments: `stdlib::geometry::meet`, the computation the planner's
/// geometry cross-checks use too.
pub fn meet(a: &Segment, b: &Segment) -> Meeting {
    from_plain(geometry::meet(&to_plain(a), &to_plain(b)))
}

/// Angle tolerance, degrees; distance slack beyond touching, mm (`stdlib::geometry`'s).
pub use geometry::{ANGLE_TOL, DIST_SLACK};

/// The joint two tubes form, if any (`stdlib::geometry::classify`); for a tee, `Some(true)`
/// means `a` is the stem.
pub fn classify(a: &Segment, b: &Segment) -> (Option<JointKind>, Option<bool>, Meeting) {
    let (kind, stem, m) = geometry::classify(&to_plain(a), &to_plain(b));
    (kind, stem, from_plain(m))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(cx: f64, cy: f64, deg: f64, len: f64) -> Segment {
        let d = Vector3::new(deg.to_radians().cos(), deg.to_radians().sin(), 0.0) * len / 2.0;
        let c = Vector3::new(cx, cy, 42.5);
        Segment {
            p0: c - d,
            p1: c + d,
            radius: 12.5,
        }
    }

    #[test]
    fn the_examples_fixtures_give_their_joint_types() {
        // corner.asm
        let (k, _, m) = classify(&seg(0.0, 0.0, 0.0, 300.0), &seg(162.5, 137.5, 90.0, 300.0));
        assert_eq!(k, Some(JointKind::Corner90), "{m:?}");
        // tee.asm: the stem's end on the bar's middle
        let (k, stem, _) = classify(&seg(0.0, 162.5, 90.0, 300.0), &seg(0.0, 0.0, 0.0, 400.0));
        assert_eq!((k, stem), (Some(JointKind::Tee), Some(true)));
        // butt.asm
        let (k, _, m) = classify(&seg(-150.0, 0.0, 0.0, 300.0), &seg(150.0, 0.0, 0.0, 300.0));
        assert_eq!(k, Some(JointKind::Butt), "{m:?}");
        // frame.asm: every corner of the pinwheel
        let f = [
            seg(-12.5, -150.0, 0.0, 300.0),
            seg(150.0, -12.5, 90.0, 300.0),
            seg(12.5, 150.0, 0.0, 300.0),
            seg(-150.0, 12.5, 90.0, 300.0),
        ];
        for i in 0..4 {
            let (k, _, m) = classify(&f[i], &f[(i + 1) % 4]);
            assert_eq!(k, Some(JointKind::Corner90), "corner {i}: {m:?}");
            assert!(
                (m.distance - 12.5).abs() < 1e-9,
                "ends meet sides at the radius"
            );
        }
        // Opposite sides of the frame do not touch.
        assert_eq!(classify(&f[0], &f[2]).0, None);
    }

    #[test]
    fn apart_or_skewed_tubes_form_no_joint() {
        let (k, _, _) = classify(&seg(0.0, 0.0, 0.0, 300.0), &seg(180.0, 140.0, 90.0, 300.0));
        assert_eq!(k, None);
        let (k, _, _) = classify(&seg(0.0, 0.0, 0.0, 300.0), &seg(155.0, 100.0, 60.0, 300.0));
        assert_eq!(k, None);
    }
}
