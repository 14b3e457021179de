//! The welding cell's geometry, the one source of truth for the planner's derived facts and the
//! sandbox: where a tube clamped in a fastener lies, whether a robot reaches a place, which
//! joint two clamped tubes form on the plan (the formulas of `std::welding`'s `derive` rules,
//! written again here so each checks the other), and how two tube axes meet in space (closest
//! points, angle) and what joint that is. Millimetres and degrees. Pure arithmetic: no rapier,
//! no scene, no names.

/// Angle tolerance of a joint, degrees.
pub const ANGLE_TOL: f64 = 5.0;
/// Distance slack beyond touching, mm.
pub const DIST_SLACK: f64 = 3.0;

/// A fastener on the table plan: the centre of its clamp and the direction of the tube it holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clamp {
    /// The clamp's centre on the table plan, mm.
    pub at: [f64; 2],
    /// The direction of the clamped tube's axis, degrees counterclockwise from +x.
    pub angle_deg: f64,
}

/// A tube's size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TubeSize {
    /// Length along the axis, mm.
    pub length: f64,
    /// Outer diameter, mm.
    pub diameter: f64,
}

/// The unit vector of a direction in degrees.
pub fn dir(deg: f64) -> [f64; 2] {
    let r = deg.to_radians();
    [r.cos(), r.sin()]
}

/// The difference of two directions, modulo 360, in 0..=180 degrees.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    if d > 180.0 { 360.0 - d } else { d }
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}
fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// The distance from a robot's base to a place, and whether it is within reach.
pub fn reaches(base: [f64; 2], reach: f64, at: [f64; 2]) -> (f64, bool) {
    let d = sub(at, base);
    let distance = dot(d, d).sqrt();
    (distance, distance <= reach)
}

/// Where a tube clamped in `clamp` lies on the plan: its centre (the clamp's) and the yaw of its
/// axis, radians (the clamp's direction).
pub fn clamped_pose(clamp: Clamp) -> ([f64; 2], f64) {
    (clamp.at, clamp.angle_deg.to_radians())
}

/// Where a clamp stands when displaced `along` its axis and `across` it (mm, across to the
/// left of its direction).
pub fn displaced(clamp: Clamp, along: f64, across: f64) -> [f64; 2] {
    let a = clamp.angle_deg.to_radians();
    [
        clamp.at[0] + along * a.cos() - across * a.sin(),
        clamp.at[1] + along * a.sin() + across * a.cos(),
    ]
}

/// Where a tube clamped in `clamp` lies on the plan: centred on the clamp along its direction.
/// Returns the two ends of its axis.
pub fn clamped_axis(clamp: Clamp, tube: TubeSize) -> ([f64; 2], [f64; 2]) {
    let (c, yaw) = clamped_pose(clamp);
    let u = [yaw.cos(), yaw.sin()];
    let h = tube.length / 2.0;
    (
        [c[0] - u[0] * h, c[1] - u[1] * h],
        [c[0] + u[0] * h, c[1] + u[1] * h],
    )
}

/// For square axes: the end of tube `a` (in `fa`) lies against the side of tube `b` (in `fb`),
/// and where along `b`: the distance from b's centre to where a's axis crosses it, plus a's
/// radius (`b.length / 2` at b's end).
fn end_on_side(fa: Clamp, a: TubeSize, fb: Clamp, b: TubeSize) -> Option<f64> {
    if (angle_diff(fa.angle_deg, fb.angle_deg) - 90.0).abs() > ANGLE_TOL {
        return None;
    }
    let (ua, ub) = (dir(fa.angle_deg), dir(fb.angle_deg));
    let d = sub(fa.at, fb.at);
    let gap = cross(ub, d).abs() - a.length / 2.0 * cross(ub, ua).abs();
    if (gap - b.diameter / 2.0).abs() > DIST_SLACK {
        return None;
    }
    Some(dot(ub, d).abs() + a.diameter / 2.0)
}

/// `corner90_at(fa, fb)` for these tubes: square, a's end against b's side, a flush with b's end.
pub fn corner90(fa: Clamp, a: TubeSize, fb: Clamp, b: TubeSize) -> bool {
    end_on_side(fa, a, fb, b).is_some_and(|along| (along - b.length / 2.0).abs() <= DIST_SLACK)
}

/// `tee_at(fa, fb)` for these tubes: square, a's end against b's side clear of b's ends.
pub fn tee(fa: Clamp, a: TubeSize, fb: Clamp, b: TubeSize) -> bool {
    end_on_side(fa, a, fb, b).is_some_and(|along| along < b.length / 2.0 - DIST_SLACK)
}

/// `butt_at(fa, fb)` for these tubes: parallel, on one line, ends touching.
pub fn butt(fa: Clamp, a: TubeSize, fb: Clamp, b: TubeSize) -> bool {
    let diff = angle_diff(fa.angle_deg, fb.angle_deg);
    let ua = dir(fa.angle_deg);
    let d = sub(fb.at, fa.at);
    diff.min(180.0 - diff) <= ANGLE_TOL
        && cross(ua, d).abs() <= DIST_SLACK
        && (dot(ua, d).abs() - (a.length + b.length) / 2.0).abs() <= DIST_SLACK
}

/// A joint two tubes form: the welding vocabulary's.
pub use crate::welding::Joint;

/// A tube's axis in space: from end `p0` to end `p1`, and its radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// One end of the axis, mm.
    pub p0: [f64; 3],
    /// The other end of the axis, mm.
    pub p1: [f64; 3],
    /// The tube's radius, mm.
    pub radius: f64,
}

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn along(p: [f64; 3], d: [f64; 3], s: f64) -> [f64; 3] {
    [p[0] + d[0] * s, p[1] + d[1] * s, p[2] + d[2] * s]
}
fn norm3(a: [f64; 3]) -> f64 {
    dot3(a, a).sqrt()
}
fn unit3(a: [f64; 3]) -> [f64; 3] {
    let n = norm3(a);
    [a[0] / n, a[1] / n, a[2] / n]
}

impl Segment {
    /// The axis's length, mm.
    pub fn length(&self) -> f64 {
        norm3(sub3(self.p1, self.p0))
    }
}

/// How two segments meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Meeting {
    /// Angle between the axes, 0..90°.
    pub angle_deg: f64,
    /// Distance between the closest points of the axes, mm.
    pub distance: f64,
    /// Where the closest point on the first segment falls along it, 0..1 (0 at `p0`).
    pub s: f64,
    /// Where the closest point on the second segment falls along it, 0..1 (0 at `p0`).
    pub t: f64,
    /// The closest point on the first segment's axis.
    pub point_a: [f64; 3],
    /// The closest point on the second segment's axis.
    pub point_b: [f64; 3],
}

fn param(seg: &Segment, p: [f64; 3]) -> f64 {
    let ab = sub3(seg.p1, seg.p0);
    (dot3(sub3(p, seg.p0), ab) / dot3(ab, ab)).clamp(0.0, 1.0)
}

/// Closest points of two segments (Ericson, Real-Time Collision Detection 5.1.9).
pub fn meet(a: &Segment, b: &Segment) -> Meeting {
    let d1 = sub3(a.p1, a.p0);
    let d2 = sub3(b.p1, b.p0);
    let r = sub3(a.p0, b.p0);
    let (aa, ee, f) = (dot3(d1, d1), dot3(d2, d2), dot3(d2, r));
    let c = dot3(d1, r);
    let bb = dot3(d1, d2);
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
        let dist = |(s, t): (f64, f64)| norm3(sub3(along(a.p0, d1, s), along(b.p0, d2, t)));
        let best = ends
            .iter()
            .copied()
            .min_by(|x, y| dist(*x).total_cmp(&dist(*y)))
            .unwrap_or((s, t));
        s = best.0;
        t = best.1;
    }
    let pa = along(a.p0, d1, s);
    let pb = along(b.p0, d2, t);
    // Unit directions first, then their dot product (the order of operations the sandbox had).
    let cos = dot3(unit3(d1), unit3(d2)).abs().min(1.0);
    Meeting {
        angle_deg: cos.acos().to_degrees(),
        distance: norm3(sub3(pa, pb)),
        s,
        t,
        point_a: pa,
        point_b: pb,
    }
}

fn at_end(seg: &Segment, u: f64) -> bool {
    let zone = (seg.radius + DIST_SLACK) / seg.length();
    u <= zone || u >= 1.0 - zone
}

/// The joint two tubes form, if any; for a tee, `Some(true)` means `a` is the stem.
pub fn classify(a: &Segment, b: &Segment) -> (Option<Joint>, Option<bool>, Meeting) {
    let m = meet(a, b);
    let (ea, eb) = (at_end(a, m.s), at_end(b, m.t));
    if m.angle_deg < ANGLE_TOL && m.distance < DIST_SLACK && ea && eb {
        return (Some(Joint::Butt), None, m);
    }
    let touching = m.distance <= a.radius.max(b.radius) + DIST_SLACK;
    if (m.angle_deg - 90.0).abs() < ANGLE_TOL && touching {
        if ea && eb {
            return (Some(Joint::Corner90), None, m);
        }
        if ea && !eb {
            return (Some(Joint::Tee), Some(true), m);
        }
        if eb && !ea {
            return (Some(Joint::Tee), Some(false), m);
        }
    }
    (None, None, m)
}

/// The segment of a tube clamped in `clamp`, its axis at height `z`.
pub fn clamped_segment(clamp: Clamp, tube: TubeSize, z: f64) -> Segment {
    let (p0, p1) = clamped_axis(clamp, tube);
    Segment {
        p0: [p0[0], p0[1], z],
        p1: [p1[0], p1[1], z],
        radius: tube.diameter / 2.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T300: TubeSize = TubeSize {
        length: 300.0,
        diameter: 25.0,
    };

    fn clamp(x: f64, y: f64, angle_deg: f64) -> Clamp {
        Clamp {
            at: [x, y],
            angle_deg,
        }
    }

    #[test]
    fn the_frame_pinwheel_has_its_four_corners_in_one_direction() {
        let f = [
            clamp(-12.5, -150.0, 0.0),
            clamp(150.0, -12.5, 90.0),
            clamp(12.5, 150.0, 0.0),
            clamp(-150.0, 12.5, 90.0),
        ];
        for i in 0..4 {
            let (a, b) = (f[i], f[(i + 1) % 4]);
            assert!(corner90(a, T300, b, T300), "corner {i}");
            assert!(!corner90(b, T300, a, T300), "reverse {i}");
            assert!(!tee(a, T300, b, T300));
            let (k, _, _) = classify(
                &clamped_segment(a, T300, 42.5),
                &clamped_segment(b, T300, 42.5),
            );
            assert_eq!(k, Some(Joint::Corner90), "the sandbox's judge agrees");
        }
        assert!(!corner90(f[0], T300, f[2], T300));
    }

    #[test]
    fn tee_and_butt_of_the_examples() {
        let bar = TubeSize {
            length: 400.0,
            diameter: 25.0,
        };
        assert!(tee(
            clamp(0.0, 162.5, 90.0),
            T300,
            clamp(0.0, 0.0, 0.0),
            bar
        ));
        assert!(!tee(
            clamp(0.0, 162.5, 90.0),
            bar,
            clamp(0.0, 0.0, 0.0),
            T300
        ));
        assert!(butt(
            clamp(-150.0, 0.0, 0.0),
            T300,
            clamp(150.0, 0.0, 0.0),
            T300
        ));
        assert!(!butt(
            clamp(-150.0, 0.0, 0.0),
            T300,
            clamp(160.0, 0.0, 0.0),
            T300
        ));
        assert_eq!(reaches([0.0, -450.0], 900.0, [0.0, 0.0]), (450.0, true));
    }
}
