//! The arm's kinematic model: a six-axis anthropomorphic chain with a spherical wrist
//! (base yaw, shoulder pitch, elbow pitch, forearm roll, wrist pitch, tool roll), its forward
//! kinematics to every link frame and a closed-form inverse kinematics to a tool pose.
//! Pure geometry in millimetres and radians: it knows nothing of rapier or of the scene.

use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use std::f64::consts::{FRAC_PI_2, PI};

/// The arm's dimensions, derived from its `base` and `reach`.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmDims {
    /// Where the base axis stands on the table plan.
    pub base: [f64; 2],
    /// The declared reach: the farthest horizontal distance of the tool point from the base axis.
    pub reach: f64,
    /// Height of the shoulder axis above the table top.
    pub shoulder_height: f64,
    /// Upper arm, shoulder to elbow.
    pub upper: f64,
    /// Forearm, elbow to wrist centre.
    pub fore: f64,
    /// Wrist centre to tool centre point (between the fingertips).
    pub tool: f64,
}

/// Joint angles, radians, in chain order.
pub type Joints = [f64; 6];

/// Tool centre point at the lowest working height the sizing assumes (a tube axis in a tray).
const SIZING_TCP_HEIGHT: f64 = 20.0;

impl ArmDims {
    /// An arm whose tool point reaches exactly `reach` mm horizontally at working height, the
    /// arm stretched out (no farther: the declared reach is the arm's real reach).
    pub fn for_reach(base: [f64; 2], reach: f64) -> ArmDims {
        let shoulder_height = 350.0;
        let tool = 160.0;
        let drop = shoulder_height - (SIZING_TCP_HEIGHT + tool);
        let need = (reach * reach + drop * drop).sqrt();
        ArmDims {
            base,
            reach,
            shoulder_height,
            upper: need * 0.5,
            fore: need * 0.5,
            tool,
        }
    }
}

/// Joint ranges, degrees, in this model's angles. The defaults are a KUKA KR 6 R900 sixx's
/// (KUKA data sheet: A1 ±170°, A2 −190°..+45°, A3 −120°..+156°, A5 ±120°; payload 6 kg,
/// reach 901 mm), mapped to this chain: base yaw ±170° from the direction the arm faces at
/// home; shoulder elevation −45°..190° (A2 negated: 0 is the upper arm level); elbow bend
/// −120°..156° (0 straight); wrist pitch ±120°. The roll axes (A4 ±185°, A6 ±350°) are not
/// limited here: a tube gripper is symmetric and the model picks the nearest roll.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Base yaw limit either side of the home direction, degrees.
    pub yaw_deg: f64,
    /// Shoulder elevation range (min, max), degrees; 0 is the upper arm level.
    pub shoulder_deg: (f64, f64),
    /// Elbow bend range (min, max), degrees; 0 is straight.
    pub elbow_deg: (f64, f64),
    /// Wrist pitch limit either way, degrees.
    pub wrist_deg: f64,
}

impl Default for JointLimits {
    fn default() -> JointLimits {
        JointLimits {
            yaw_deg: 170.0,
            shoulder_deg: (-45.0, 190.0),
            elbow_deg: (-120.0, 156.0),
            wrist_deg: 120.0,
        }
    }
}

/// A joint that would leave its range, how far it would go and the range, degrees.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "joint", rename_all = "snake_case")]
pub enum LimitBreach {
    /// A1: the base yaw from home, beyond ±`limit_deg`.
    Base {
        /// The yaw from home it would need.
        deg: f64,
        /// The limit either side.
        limit_deg: f64,
    },
    /// A2: the shoulder elevation, outside `min_deg..max_deg`.
    Shoulder {
        /// The elevation it would need.
        deg: f64,
        /// The lowest elevation.
        min_deg: f64,
        /// The highest elevation.
        max_deg: f64,
    },
    /// A3: the elbow bend, outside `min_deg..max_deg`.
    Elbow {
        /// The bend it would need.
        deg: f64,
        /// The least bend.
        min_deg: f64,
        /// The most bend.
        max_deg: f64,
    },
    /// A5: the wrist pitch, beyond ±`limit_deg`.
    Wrist {
        /// The pitch it would need.
        deg: f64,
        /// The limit either way.
        limit_deg: f64,
    },
}

impl std::fmt::Display for LimitBreach {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            LimitBreach::Base { deg, limit_deg } => write!(
                f,
                "its base would turn {deg:.0}° from home, beyond ±{limit_deg:.0}° (A1)"
            ),
            LimitBreach::Shoulder {
                deg,
                min_deg,
                max_deg,
            } => write!(
                f,
                "its shoulder would stand at {deg:.0}°, outside {min_deg:.0}°..{max_deg:.0}° (A2)"
            ),
            LimitBreach::Elbow {
                deg,
                min_deg,
                max_deg,
            } => write!(
                f,
                "its elbow would bend {deg:.0}°, outside {min_deg:.0}°..{max_deg:.0}° (A3)"
            ),
            LimitBreach::Wrist { deg, limit_deg } => write!(
                f,
                "its wrist would pitch {deg:.0}°, beyond ±{limit_deg:.0}° (A5)"
            ),
        }
    }
}

impl JointLimits {
    /// Which joint leaves its range in `q` (base yaw measured from `home_yaw`), if any.
    pub fn check(&self, q: &Joints, home_yaw: f64) -> Result<(), LimitBreach> {
        let deg = |a: f64| a.to_degrees();
        let yaw = deg(wrap(q[0] - home_yaw));
        if yaw.abs() > self.yaw_deg {
            return Err(LimitBreach::Base {
                deg: yaw,
                limit_deg: self.yaw_deg,
            });
        }
        let (s, e, w) = (deg(q[1]), deg(q[2]), deg(q[4]));
        if s < self.shoulder_deg.0 || s > self.shoulder_deg.1 {
            return Err(LimitBreach::Shoulder {
                deg: s,
                min_deg: self.shoulder_deg.0,
                max_deg: self.shoulder_deg.1,
            });
        }
        if e < self.elbow_deg.0 || e > self.elbow_deg.1 {
            return Err(LimitBreach::Elbow {
                deg: e,
                min_deg: self.elbow_deg.0,
                max_deg: self.elbow_deg.1,
            });
        }
        if w.abs() > self.wrist_deg {
            return Err(LimitBreach::Wrist {
                deg: w,
                limit_deg: self.wrist_deg,
            });
        }
        Ok(())
    }
}

/// The default payload, kg (KUKA KR 6 R900 sixx's rated payload).
pub const DEFAULT_PAYLOAD_KG: f64 = 6.0;

/// Every link frame of one arm configuration (world frame, table top at z = 0).
#[derive(Clone, Debug)]
pub struct LinkFrames {
    /// The turret: at the base, turned by joint 1.
    pub turret: Isometry3<f64>,
    /// The upper arm: at the shoulder, its x axis along the link.
    pub upper: Isometry3<f64>,
    /// The forearm: at the elbow, its x axis along the link.
    pub fore: Isometry3<f64>,
    /// The wrist: at the wrist centre, after joints 4 and 5.
    pub wrist: Isometry3<f64>,
    /// The tool: at the tool centre point; z is the approach direction, y the finger travel.
    pub tool: Isometry3<f64>,
}

fn rz(a: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), a)
}
fn ry(a: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::y_axis(), a)
}
fn rx(a: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::x_axis(), a)
}

fn iso(p: Vector3<f64>, r: Rotation3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(p),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

/// The tool orientation pointing straight down with its x axis along `yaw` (the tube's axis).
pub fn tool_down(yaw: f64) -> Rotation3<f64> {
    let x = Vector3::new(yaw.cos(), yaw.sin(), 0.0);
    let z = Vector3::new(0.0, 0.0, -1.0);
    let y = z.cross(&x);
    Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]))
}

/// Forward kinematics.
pub fn forward(d: &ArmDims, q: &Joints) -> LinkFrames {
    let base = Vector3::new(d.base[0], d.base[1], 0.0);
    let r1 = rz(q[0]);
    let shoulder = base + Vector3::new(0.0, 0.0, d.shoulder_height);
    let r_upper = r1 * ry(-q[1]);
    let elbow = shoulder + r_upper * Vector3::new(d.upper, 0.0, 0.0);
    let r_fore = r_upper * ry(q[2]);
    let wrist_c = elbow + r_fore * Vector3::new(d.fore, 0.0, 0.0);
    let r_wrist = r_fore * rx(q[3]) * ry(q[4]);
    let r_tool = r_wrist * rx(q[5]) * ry(FRAC_PI_2);
    let tcp = wrist_c + r_tool * Vector3::new(0.0, 0.0, d.tool);
    LinkFrames {
        turret: iso(base, r1),
        upper: iso(shoulder, r_upper),
        fore: iso(elbow, r_fore),
        wrist: iso(wrist_c, r_wrist),
        tool: iso(tcp, r_tool),
    }
}

/// Why no joint solution exists for a pose.
#[derive(Clone, Debug, PartialEq)]
pub enum IkFailure {
    /// The wrist centre is farther from the shoulder than the stretched arm.
    TooFar {
        /// Distance from the shoulder to the wrist centre, mm.
        needed: f64,
        /// The stretched arm's length, upper arm plus forearm, mm.
        available: f64,
    },
    /// The wrist centre is closer than the folded arm allows.
    TooClose,
}

fn wrap(a: f64) -> f64 {
    let mut a = a % (2.0 * PI);
    if a > PI {
        a -= 2.0 * PI;
    }
    if a < -PI {
        a += 2.0 * PI;
    }
    a
}

/// The same angle moved by whole turns to lie nearest `near`.
fn nearest_turn(a: f64, near: f64) -> f64 {
    near + wrap(a - near)
}

/// Closed-form inverse kinematics (elbow up), the wrist branch nearest `near`.
pub fn inverse(
    d: &ArmDims,
    tcp: Point3<f64>,
    r_tool: &Rotation3<f64>,
    near: &Joints,
) -> Result<Joints, IkFailure> {
    let approach = r_tool * Vector3::z();
    let w = tcp.coords - approach * d.tool;
    let dx = w.x - d.base[0];
    let dy = w.y - d.base[1];
    let radial = (dx * dx + dy * dy).sqrt();
    let q1 = if radial < 1e-9 { near[0] } else { dy.atan2(dx) };
    let s = w.z - d.shoulder_height;
    let dist2 = radial * radial + s * s;
    let (l1, l2) = (d.upper, d.fore);
    let cos_phi = (dist2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    // At exactly the declared reach the arm is stretched: allow rounding, not more.
    if cos_phi > 1.0 + 1e-9 {
        return Err(IkFailure::TooFar {
            needed: dist2.sqrt(),
            available: l1 + l2,
        });
    }
    if cos_phi < -0.95 {
        return Err(IkFailure::TooClose);
    }
    let phi = cos_phi.min(1.0).acos();
    let alpha = s.atan2(radial) + (l2 * phi.sin()).atan2(l1 + l2 * phi.cos());
    let q2 = alpha;
    let q3 = phi;
    let beta = alpha - phi;
    let r_fore = rz(q1) * ry(-beta);
    let m = r_fore.transpose() * r_tool * ry(FRAC_PI_2).transpose();
    let m = m.matrix();
    let b = m[(0, 0)].clamp(-1.0, 1.0).acos();
    let (a, c) = if b.sin().abs() < 1e-6 {
        let sum = m[(2, 1)].atan2(m[(1, 1)]);
        (near[3], sum - near[3])
    } else {
        (m[(1, 0)].atan2(-m[(2, 0)]), m[(0, 1)].atan2(m[(0, 2)]))
    };
    let first = [
        q1,
        q2,
        q3,
        nearest_turn(a, near[3]),
        b,
        nearest_turn(c, near[5]),
    ];
    let second = [
        q1,
        q2,
        q3,
        nearest_turn(a + PI, near[3]),
        -b,
        nearest_turn(c + PI, near[5]),
    ];
    let cost = |q: &Joints| -> f64 { (0..6).map(|i| (q[i] - near[i]).abs()).sum() };
    Ok(if cost(&first) <= cost(&second) {
        first
    } else {
        second
    })
}

/// A resting configuration: arm folded up, tool down, facing `toward` (a point on the table).
pub fn home(d: &ArmDims, toward: [f64; 2]) -> Joints {
    let q1 = (toward[1] - d.base[1]).atan2(toward[0] - d.base[0]);
    let guess = [q1, 1.0, 1.6, 0.0, 1.0, 0.0];
    let radial = 0.45 * (d.upper + d.fore);
    let tcp = Point3::new(
        d.base[0] + radial * q1.cos(),
        d.base[1] + radial * q1.sin(),
        250.0,
    );
    inverse(d, tcp, &tool_down(q1 + FRAC_PI_2), &guess).unwrap_or(guess)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dims() -> ArmDims {
        ArmDims::for_reach([0.0, -450.0], 900.0)
    }

    #[test]
    fn inverse_then_forward_returns_the_pose() {
        let d = dims();
        let mut near = home(&d, [0.0, 0.0]);
        for (x, y, z, yaw) in [
            (0.0, 0.0, 42.5, 0.0),
            (162.5, 137.5, 60.0, FRAC_PI_2),
            (-400.0, 250.0, 22.5, FRAC_PI_2),
            (-460.0, 310.0, 22.5, 1.0),
            (300.0, -200.0, 150.0, -2.0),
        ] {
            let r = tool_down(yaw);
            let q = inverse(&d, Point3::new(x, y, z), &r, &near).expect("reachable");
            let f = forward(&d, &q);
            let p = f.tool.translation.vector;
            assert!(
                (p - Vector3::new(x, y, z)).norm() < 1e-6,
                "position {p:?} for {x},{y},{z}"
            );
            let got = f.tool.rotation.to_rotation_matrix();
            let err = (got.matrix() - r.matrix()).norm();
            assert!(err < 1e-6, "orientation error {err} at yaw {yaw}");
            near = q;
        }
    }

    #[test]
    fn reach_is_the_horizontal_limit_at_working_height() {
        let d = dims();
        let near = home(&d, [0.0, 0.0]);
        let at = |r: f64| {
            inverse(
                &d,
                Point3::new(0.0, -450.0 + r, 20.0),
                &tool_down(0.0),
                &near,
            )
        };
        assert!(at(900.0).is_ok());
        assert!(matches!(at(1100.0), Err(IkFailure::TooFar { .. })));
    }
}
