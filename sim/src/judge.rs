//! Joint classification from tube poses: each tube as the segment of its axis, the angle between
//! axes, the closest points and where they fall along each tube. Butt: parallel, ends meeting.
//! Corner 90°: perpendicular, both closest points at ends. T: perpendicular, one end on the
//! other's middle. Pure geometry: no rapier, no scene names.

use crate::report::JointKind;
use nalgebra::Vector3;

/// A tube's axis: from end `p0` to end `p1`, and its radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub p0: Vector3<f64>,
    pub p1: Vector3<f64>,
    pub radius: f64,
}

impl Segment {
    pub fn length(&self) -> f64 {
        (self.p1 - self.p0).norm()
    }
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
    /// Where the closest points fall along each segment, 0..1.
    pub s: f64,
    pub t: f64,
    pub point_a: Vector3<f64>,
    pub point_b: Vector3<f64>,
}

/// Closest points of two segments (Ericson, Real-Time Collision Detection 5.1.9).
pub fn meet(a: &Segment, b: &Segment) -> Meeting {
    let d1 = a.p1 - a.p0;
    let d2 = b.p1 - b.p0;
    let r = a.p0 - b.p0;
    let (aa, ee, f) = (d1.dot(&d1), d2.dot(&d2), d2.dot(&r));
    let c = d1.dot(&r);
    let bb = d1.dot(&d2);
    let denom = aa * ee - bb * bb;
    let mut s = if denom > 1e-9 {
        ((bb * f - c * ee) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = (bb * s + f) / ee;
    if t < 0.0 {
        t = 0.0;
        s = (-c / aa).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((bb - c) / aa).clamp(0.0, 1.0);
    }
    // Parallel segments: take the middle of the overlap as the meeting, not an arbitrary end.
    if denom <= 1e-9 {
        let ends = [
            (0.0, param(b, a.p0)),
            (1.0, param(b, a.p1)),
            (param(a, b.p0), 0.0),
            (param(a, b.p1), 1.0),
        ];
        let dist = |(s, t): (f64, f64)| ((a.p0 + d1 * s) - (b.p0 + d2 * t)).norm();
        let best = ends
            .iter()
            .copied()
            .min_by(|x, y| dist(*x).total_cmp(&dist(*y)))
            .unwrap_or((s, t));
        s = best.0;
        t = best.1;
    }
    let pa = a.p0 + d1 * s;
    let pb = b.p0 + d2 * t;
    let cos = a.dir().dot(&b.dir()).abs().min(1.0);
    Meeting {
        angle_deg: cos.acos().to_degrees(),
        distance: (pa - pb).norm(),
        s,
        t,
        point_a: pa,
        point_b: pb,
    }
}

fn param(seg: &Segment, p: Vector3<f64>) -> f64 {
    let ab = seg.p1 - seg.p0;
    ((p - seg.p0).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
}

/// Angle tolerance, degrees; distance slack beyond touching, mm.
pub const ANGLE_TOL: f64 = 5.0;
pub const DIST_SLACK: f64 = 3.0;

fn at_end(seg: &Segment, u: f64) -> bool {
    let zone = (seg.radius + DIST_SLACK) / seg.length();
    u <= zone || u >= 1.0 - zone
}

/// The joint two tubes form, if any; for a tee, `Some(true)` means `a` is the stem.
pub fn classify(a: &Segment, b: &Segment) -> (Option<JointKind>, Option<bool>, Meeting) {
    let m = meet(a, b);
    let (ea, eb) = (at_end(a, m.s), at_end(b, m.t));
    if m.angle_deg < ANGLE_TOL && m.distance < DIST_SLACK && ea && eb {
        return (Some(JointKind::Butt), None, m);
    }
    let touching = m.distance <= a.radius.max(b.radius) + DIST_SLACK;
    if (m.angle_deg - 90.0).abs() < ANGLE_TOL && touching {
        if ea && eb {
            return (Some(JointKind::Corner90), None, m);
        }
        if ea && !eb {
            return (Some(JointKind::Tee), Some(true), m);
        }
        if eb && !ea {
            return (Some(JointKind::Tee), Some(false), m);
        }
    }
    (None, None, m)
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
