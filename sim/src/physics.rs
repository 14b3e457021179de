//! The rapier3d world at millimetre scale: integration parameters, collision groups, what each
//! collider is (a `Part` tag in its user data), glam/nalgebra conversions, and a contact scan.
//! It knows bodies and shapes, not robots' programs or goals.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::*;

/// What a collider is in the cell, by index into the cell's lists.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Part {
    /// The table top.
    Table,
    /// Container `i`'s tray plate.
    Tray(u32),
    /// Fastener `i`'s fixed cradle pads.
    Pad(u32),
    /// One of fastener `i`'s kinematic jaws.
    Jaw(u32),
    /// Tube `i`'s capsule.
    Tube(u32),
    /// Arm `robot`'s link number (0 turret, 1 upper arm, 2 forearm, 3 wrist, 4 tool).
    Link(u32, u32),
    /// Arm `robot`'s finger number (0 or 1).
    Finger(u32, u32),
}

impl Part {
    /// Pack the tag into a collider's `user_data`.
    pub fn encode(self) -> u128 {
        let (k, a, b): (u128, u32, u32) = match self {
            Part::Table => (1, 0, 0),
            Part::Tray(a) => (2, a, 0),
            Part::Pad(a) => (3, a, 0),
            Part::Jaw(a) => (4, a, 0),
            Part::Tube(a) => (5, a, 0),
            Part::Link(a, b) => (6, a, b),
            Part::Finger(a, b) => (7, a, b),
        };
        (k << 64) | (u128::from(a) << 32) | u128::from(b)
    }

    /// Read a tag back from `user_data`; `None` if it is not one.
    pub fn decode(v: u128) -> Option<Part> {
        let a = ((v >> 32) & 0xffff_ffff) as u32;
        let b = (v & 0xffff_ffff) as u32;
        Some(match v >> 64 {
            1 => Part::Table,
            2 => Part::Tray(a),
            3 => Part::Pad(a),
            4 => Part::Jaw(a),
            5 => Part::Tube(a),
            6 => Part::Link(a, b),
            7 => Part::Finger(a, b),
            _ => return None,
        })
    }
}

/// Collision group of static bodies: the table, trays and clamp pads.
pub const G_STATIC: Group = Group::GROUP_1;
/// Collision group of clamp jaws.
pub const G_JAW: Group = Group::GROUP_2;
/// Collision group of tubes.
pub const G_TUBE: Group = Group::GROUP_3;
/// Collision group of arm links.
pub const G_ARM: Group = Group::GROUP_4;
/// Collision group of fingers.
pub const G_FINGER: Group = Group::GROUP_5;

/// The interaction groups for a collider in group `of`: which other groups it meets.
pub fn groups(of: Group) -> InteractionGroups {
    let filter = if of == G_STATIC || of == G_JAW {
        G_TUBE | G_ARM | G_FINGER
    } else if of == G_TUBE {
        G_STATIC | G_JAW | G_TUBE | G_ARM | G_FINGER
    } else {
        // Arm links and fingers meet everything, each other included: arm–arm and self-contact
        // are judged by the watchdog (adjacent links of one arm are let through there).
        G_STATIC | G_JAW | G_TUBE | G_ARM | G_FINGER
    };
    InteractionGroups::new(of, filter, InteractionTestMode::And)
}

/// Convert an f64 nalgebra isometry to rapier's f32 pose.
pub fn to_pose(p: &Isometry3<f64>) -> Pose {
    let t = p.translation.vector;
    let q = p.rotation.quaternion();
    Pose::from_parts(
        Vector::new(t.x as f32, t.y as f32, t.z as f32),
        Rotation::from_xyzw(q.i as f32, q.j as f32, q.k as f32, q.w as f32),
    )
}

/// Convert rapier's f32 pose to an f64 nalgebra isometry.
pub fn from_pose(p: &Pose) -> Isometry3<f64> {
    let t = p.translation;
    let q = p.rotation;
    Isometry3::from_parts(
        Translation3::new(f64::from(t.x), f64::from(t.y), f64::from(t.z)),
        UnitQuaternion::new_normalize(Quaternion::new(
            f64::from(q.w),
            f64::from(q.x),
            f64::from(q.y),
            f64::from(q.z),
        )),
    )
}

/// Convert an f64 nalgebra vector to rapier's f32 vector.
pub fn vec3(v: Vector3<f64>) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}

/// The physics world with millimetre-scale parameters.
pub struct Phys {
    /// Rapier's bodies, colliders, joints and pipeline.
    pub world: PhysicsWorld,
}

/// One touching or interpenetrating pair seen by the narrow phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touch {
    /// One part of the pair.
    pub a: Part,
    /// The other part of the pair.
    pub b: Part,
    /// Smallest signed distance between the shapes, mm (negative: penetration).
    pub dist: f64,
}

impl Phys {
    /// A world with gravity −9810 mm/s² along z and time step `dt`, seconds.
    pub fn new(dt: f64) -> Phys {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -9810.0);
        let p = &mut world.integration_parameters;
        p.dt = dt as f32;
        // Measured (see DEPENDENCIES.md and the test below): at millimetre scale a capsule lying
        // on a plane rolls tens of mm unless contacts are recycled; recycling at 1 mm keeps it
        // within 0.001 mm, and the contact distances the watchdog reads stale by at most 1 mm.
        p.length_unit = 100.0;
        p.num_solver_iterations = 8;
        p.contact_recycling = true;
        p.normalized_contact_recycle_distance = 0.01;
        Phys { world }
    }

    /// Advance the world by one time step.
    pub fn step(&mut self) {
        self.world.step();
    }

    /// What a collider is, from its user data.
    pub fn part(&self, c: ColliderHandle) -> Option<Part> {
        self.world
            .colliders
            .get(c)
            .and_then(|c| Part::decode(c.user_data))
    }

    /// Every collider pair in contact (within `within` mm), sorted for determinism. The narrow
    /// phase nominates the pairs (its cached distances may be stale by the recycle distance);
    /// the distance reported is measured exactly on the current poses.
    /// Pairs of passive parts (no arm link or finger) are only measured when the cache says
    /// they may interpenetrate by more than `deep` mm (less the recycle slack).
    pub fn touches(&self, within: f64, deep: f64) -> Vec<Touch> {
        let cols = &self.world.colliders;
        let mut out = Vec::new();
        for pair in self.world.narrow_phase.contact_pairs() {
            let mut min = f64::INFINITY;
            for m in pair.manifolds() {
                for pt in &m.points {
                    min = min.min(f64::from(pt.dist));
                }
            }
            if min > within + 1.5 {
                continue;
            }
            let (Some(c1), Some(c2)) = (cols.get(pair.collider1), cols.get(pair.collider2)) else {
                continue;
            };
            let active = |c: &Collider| {
                matches!(
                    Part::decode(c.user_data),
                    Some(Part::Link(..) | Part::Finger(..))
                )
            };
            if !active(c1) && !active(c2) && min > -deep + 1.5 {
                continue;
            }
            let exact = rapier3d::parry::query::contact(
                c1.position(),
                c1.shape(),
                c2.position(),
                c2.shape(),
                within as f32,
            );
            let Ok(Some(contact)) = exact else {
                continue;
            };
            let dist = f64::from(contact.dist);
            if let (Some(a), Some(b)) = (Part::decode(c1.user_data), Part::decode(c2.user_data)) {
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                out.push(Touch { a, b, dist });
            }
        }
        out.sort_by(|x, y| (x.a, x.b).cmp(&(y.a, y.b)).then(x.dist.total_cmp(&y.dist)));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_round_trip() {
        for p in [
            Part::Table,
            Part::Jaw(3),
            Part::Link(1, 4),
            Part::Finger(0, 1),
            Part::Tube(7),
        ] {
            assert_eq!(Part::decode(p.encode()), Some(p));
        }
        assert_eq!(Part::decode(0), None);
    }

    #[test]
    fn a_capsule_tube_settles_on_the_table_without_rolling() {
        let mut ph = Phys::new(1.0 / 240.0);
        let w = &mut ph.world;
        let table =
            w.insert_body(RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -10.0)));
        w.insert_collider(
            ColliderBuilder::cuboid(500.0, 500.0, 10.0).build(),
            Some(table),
        );
        let tube =
            w.insert_body(RigidBodyBuilder::dynamic().translation(Vector::new(0.0, 0.0, 12.6)));
        w.insert_collider(
            ColliderBuilder::capsule_x(137.5, 12.5)
                .density(2.5e-6)
                .friction(0.7)
                .build(),
            Some(tube),
        );
        for _ in 0..480 {
            ph.step();
        }
        let p = ph.world.bodies[tube].translation();
        assert!((p.x.abs() + p.y.abs()) < 0.05, "tube moved to {p:?}");
        assert!((f64::from(p.z) - 12.5).abs() < 0.3, "tube height {}", p.z);
    }
}
