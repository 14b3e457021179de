//! The setup check before any motion, on exact shapes with zero tolerance (only the f32 numeric
//! floor): no two fixtures overlap (cradles and jaws, the jaws open), no tray overlaps a
//! fixture, and no tube where it starts overlaps anything but the place it lies in.
//! Tubes at their fixture targets are checked when each is placed (`commands`); nothing moves
//! here.

use crate::cell::Cell;
use crate::commands::INTERFERENCE_FLOOR;
use crate::error::SetupError;
use crate::physics::Part;

/// Which fixture or object a part belongs to, for "does not meet itself".
fn owner(p: Part) -> (u8, u32) {
    match p {
        Part::Table => (0, 0),
        Part::Tray(i) => (1, i),
        Part::Pad(i) | Part::Jaw(i) => (2, i),
        Part::Tube(i) => (3, i),
        Part::Link(r, _) | Part::Finger(r, _) => (4, r),
    }
}

impl Cell {
    pub(crate) fn check_setup(&self) -> Result<(), SetupError> {
        let cols: Vec<_> = self
            .phys
            .world
            .colliders
            .iter()
            .filter_map(|(h, c)| {
                let p = Part::decode(c.user_data)?;
                // Arms are checked in motion; the table is under everything.
                if matches!(p, Part::Link(..) | Part::Finger(..) | Part::Table) {
                    return None;
                }
                Some((p, self.collider_pose(h)?, c))
            })
            .collect();
        let mut problems = Vec::new();
        let mut seen = std::collections::BTreeSet::new();
        for (i, (pa, posa, ca)) in cols.iter().enumerate() {
            for (pb, posb, cb) in &cols[i + 1..] {
                if owner(*pa) == owner(*pb) {
                    continue;
                }
                // A tube lying in a tray or a cradle rests on it (touching, not overlapping).
                let rests = |t: Part, on: Part| {
                    match (t, on) {
                    (Part::Tube(k), Part::Tray(c)) => self.tubes.get(k as usize).is_some_and(|t| {
                        matches!(t.geom.start, crate::layout::Start::Container { container, .. }
                            if self.layout.containers.get(c as usize).is_some_and(|c| c.handle == container))
                    }),
                    (Part::Tube(k), Part::Pad(f) | Part::Jaw(f)) => {
                        self.tubes.get(k as usize).is_some_and(|t| {
                            matches!(t.geom.start, crate::layout::Start::Fastener(h)
                                if self.clamps.get(f as usize).is_some_and(|c| c.geom.handle == h))
                        })
                    }
                    _ => false,
                }
                };
                if rests(*pa, *pb) || rests(*pb, *pa) {
                    continue;
                }
                let Ok(Some(k)) =
                    rapier3d::parry::query::contact(posa, ca.shape(), posb, cb.shape(), 0.0)
                else {
                    continue;
                };
                let d = f64::from(k.dist);
                if d < -INTERFERENCE_FLOOR {
                    let (a, b) = (self.name_of_part(*pa), self.name_of_part(*pb));
                    if seen.insert((owner(*pa), owner(*pb))) {
                        problems.push(format!(
                            "setup: {a} and {b} overlap by {:.2} mm before anything moves",
                            -d
                        ));
                    }
                }
            }
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(SetupError { problems })
        }
    }
}
