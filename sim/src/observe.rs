//! What the cell shows after a failure, read from the physics alone (body poses, the grasp
//! joints, the clamps' jaws and where each fixture really stands), never from what the program
//! believes: where every tube lies, which fasteners are usable and empty, which welds exist and
//! of what type, which arms are free. Given as facts of the domain (`in`, `empty`, `corner90`,
//! `tee`, `butt`) over the scene's handles, for a replanner. It does not know the planner.

use crate::cell::Cell;
use crate::judge;
use crate::layout::Layout;
use crate::report::JointKind;
use crate::trace::EventKind;
use nalgebra::Vector3;
use serde::Serialize;
use stdlib::{Handle, SceneFact, welding};

/// The predicates an observation decides; every other fact is not observed.
pub const OBSERVED_PREDS: [&str; 5] = [
    welding::IN,
    welding::EMPTY,
    welding::Joint::Corner90.pred(),
    welding::Joint::Tee.pred(),
    welding::Joint::Butt.pred(),
];

/// A fixture farther than this from where the program believes it is displaced, mm.
const DISPLACED_MM: f64 = 0.5;
/// A tube lies in a fastener's seat: within these of the seat as the fixture stands (mm, °).
const SEAT_MM: f64 = 3.0;
const SEAT_DEG: f64 = 2.0;
/// A fastener is empty when no tube comes within this of its seat's axis, mm beyond the radius.
const CLEAR_MM: f64 = 15.0;

/// Where one tube was seen.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", content = "of", rename_all = "snake_case")]
pub enum Seen {
    /// On a slot of a container (pickable from there).
    Container(String),
    /// In the seat of a fastener that stands where the program believes.
    Fastener(String),
    /// In the seat of a displaced fastener: not usable.
    DisplacedFastener(String),
    /// Held by an arm's grasp.
    Gripper(String),
    /// On the table or anywhere else no action picks from.
    Loose,
    /// Not in the cell.
    Missing,
}

/// One tube as observed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TubeSeen {
    /// The tube's name in the scene.
    pub name: String,
    /// Where it was seen.
    pub seen: Seen,
    /// Centre of its axis, mm, world frame (zeros for a missing tube).
    pub centre: [f64; 3],
}

/// One fastener as observed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FastenerSeen {
    /// The fastener's name in the scene.
    pub name: String,
    /// How far it stands from where the program believes, mm.
    pub displaced_mm: f64,
    /// Whether it stands where the program believes (within 0.5 mm), so a plan may use it.
    pub usable: bool,
    /// Whether its jaws are closed.
    pub closed: bool,
    /// The tube in its seat, if any.
    pub holds: Option<String>,
    /// Usable and with no tube in or near its seat (the `empty` fact).
    pub empty: bool,
}

/// One arm as observed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArmSeen {
    /// The robot's name in the scene.
    pub name: String,
    /// The tube it holds; `None`: free.
    pub holding: Option<String>,
}

/// A weld as observed: the two tubes it joins.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WeldSeen {
    /// One welded tube's name.
    pub a: String,
    /// The other welded tube's name.
    pub b: String,
    /// The joint the welded tubes form now (`None`: no joint type).
    pub kind: Option<JointKind>,
}

/// The observed state of the cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Observation {
    /// Simulated time of the observation, s.
    pub time: f64,
    /// Every tube, in layout order.
    pub tubes: Vec<TubeSeen>,
    /// Every fastener, in layout order.
    pub fasteners: Vec<FastenerSeen>,
    /// Every arm, in layout order.
    pub arms: Vec<ArmSeen>,
    /// Every weld that joins two tubes now.
    pub welds: Vec<WeldSeen>,
    /// The domain facts of `OBSERVED_PREDS` that hold, over scene handles.
    #[serde(skip)]
    pub facts: Vec<SceneFact>,
}

impl Observation {
    /// The facts as text, `pred(a, b)`, sorted.
    pub fn fact_texts(&self, scene: &stdlib::SceneSpec) -> Vec<String> {
        let mut v: Vec<String> = self
            .facts
            .iter()
            .map(|f| {
                let args: Vec<&str> = f.args.iter().map(|h| scene.name(*h)).collect();
                format!("{}({})", f.pred, args.join(", "))
            })
            .collect();
        v.sort();
        v
    }
}

impl Cell {
    /// Is fastener `ci` standing away from where the program believes?
    fn displacement(&self, ci: usize) -> f64 {
        let g = &self.clamps[ci].geom;
        (g.actual_at[0] - g.at[0]).hypot(g.actual_at[1] - g.at[1])
    }

    /// The clamp whose seat (as it physically stands) tube `ti` lies in.
    fn seat_of(&self, ti: usize) -> Option<usize> {
        let p = self.tube_pose(ti)?;
        let r = self.tubes[ti].geom.radius;
        let axis = p.rotation * Vector3::x();
        self.clamps.iter().position(|cl| {
            let mut g = cl.geom.clone();
            g.at = g.actual_at;
            let seat = crate::cell::plan_iso(&Layout::seat_pose(&g, r));
            let d = p.translation.vector - seat.translation.vector;
            let seat_axis = seat.rotation * Vector3::x();
            let across = (d - seat_axis * d.dot(&seat_axis)).norm();
            let along = d.dot(&seat_axis).abs();
            let angle = axis.dot(&seat_axis).abs().min(1.0).acos().to_degrees();
            across <= SEAT_MM && along <= 40.0 && angle <= SEAT_DEG
        })
    }

    /// The container whose slot tube `ti` lies on.
    pub(crate) fn tray_of(&self, ti: usize) -> Option<usize> {
        let q = self.tube_pose(ti)?.translation.vector;
        let r = self.tubes[ti].geom.radius;
        self.layout.containers.iter().position(|c| {
            (0..=c.slots.len()).any(|k| {
                let s = self.layout.slot_pose(c, k, r);
                (q.x - s.centre[0]).hypot(q.y - s.centre[1]) < c.pitch / 2.0
                    && (q.z - s.centre[2]).abs() < 2.0
            })
        })
    }

    fn holder_arm(&self, ti: usize) -> Option<usize> {
        self.arms.iter().position(|a| {
            a.grasp
                .as_ref()
                .is_some_and(|g| g.tube == ti && g.joint.is_some())
        })
    }

    /// Does any tube come near fastener `ci`'s seat axis (so nothing can be placed there)?
    fn occupied(&self, ci: usize) -> bool {
        let mut g = self.clamps[ci].geom.clone();
        g.at = g.actual_at;
        let radius = self.clamps[ci].size;
        let seat = crate::cell::plan_iso(&Layout::seat_pose(&g, radius));
        let half = seat.rotation * Vector3::new(crate::layout::PAD_OFFSET + 20.0, 0.0, 0.0);
        let axis = judge::Segment {
            p0: seat.translation.vector - half,
            p1: seat.translation.vector + half,
            radius,
        };
        (0..self.tubes.len()).any(|i| {
            self.segment(i).is_some_and(|s| {
                judge::meet(&axis, &s).distance < s.radius + radius.min(s.radius) + CLEAR_MM
            })
        })
    }

    /// The cell as it physically is now.
    pub fn observe(&self) -> Observation {
        let spec = &self.spec;
        let mut facts = Vec::new();
        let mut tubes = Vec::new();
        for (i, t) in self.tubes.iter().enumerate() {
            let h = t.geom.handle;
            let centre = self
                .tube_pose(i)
                .map_or([0.0; 3], |p| p.translation.vector.into());
            let seen = if self.tube_pose(i).is_none() {
                Seen::Missing
            } else if let Some(a) = self.holder_arm(i) {
                Seen::Gripper(self.arms[a].geom.name.clone())
            } else if let Some(ci) = self.seat_of(i) {
                let cl = &self.clamps[ci].geom;
                if self.displacement(ci) > DISPLACED_MM {
                    Seen::DisplacedFastener(cl.name.clone())
                } else {
                    facts.push(SceneFact {
                        pred: welding::IN.into(),
                        args: vec![h, cl.handle],
                    });
                    Seen::Fastener(cl.name.clone())
                }
            } else if let Some(k) = self.tray_of(i) {
                let c = &self.layout.containers[k];
                facts.push(SceneFact {
                    pred: welding::IN.into(),
                    args: vec![h, c.handle],
                });
                Seen::Container(c.name.clone())
            } else {
                Seen::Loose
            };
            tubes.push(TubeSeen {
                name: t.geom.name.clone(),
                seen,
                centre,
            });
        }
        let mut fasteners = Vec::new();
        for (ci, cl) in self.clamps.iter().enumerate() {
            let displaced_mm = self.displacement(ci);
            let usable = displaced_mm <= DISPLACED_MM;
            let holds = (0..self.tubes.len())
                .find(|&i| self.holder_arm(i).is_none() && self.seat_of(i) == Some(ci))
                .map(|i| self.tubes[i].geom.name.clone());
            let empty = usable && holds.is_none() && !self.occupied(ci);
            if empty {
                facts.push(SceneFact {
                    pred: welding::EMPTY.into(),
                    args: vec![cl.geom.handle],
                });
            }
            fasteners.push(FastenerSeen {
                name: cl.geom.name.clone(),
                displaced_mm: (displaced_mm * 100.0).round() / 100.0,
                usable,
                closed: cl.closed,
                holds,
                empty,
            });
        }
        let arms = self
            .arms
            .iter()
            .map(|a| ArmSeen {
                name: a.geom.name.clone(),
                holding: a
                    .grasp
                    .as_ref()
                    .filter(|g| g.joint.is_some())
                    .map(|g| self.tubes[g.tube].geom.name.clone()),
            })
            .collect();
        let mut welds = Vec::new();
        for &(ia, ib) in &self.welded_pairs() {
            let (Some(sa), Some(sb)) = (self.segment(ia), self.segment(ib)) else {
                continue;
            };
            let (kind, stem, _) = judge::classify(&sa, &sb);
            let (ha, hb) = (self.tubes[ia].geom.handle, self.tubes[ib].geom.handle);
            // Facts in the order the goals name them; a tee's stem first.
            let (x, y) = match (kind, stem) {
                (Some(JointKind::Tee), Some(false)) => (hb, ha),
                (Some(JointKind::Tee), _) => (ha, hb),
                _ if spec.goals.iter().any(|g| {
                    g.args.as_slice() == [hb, ha] && JointKind::from_pred(&g.pred) == kind
                }) =>
                {
                    (hb, ha)
                }
                _ => (ha, hb),
            };
            if let Some(k) = kind {
                facts.push(SceneFact {
                    pred: k.pred().into(),
                    args: vec![x, y],
                });
            }
            welds.push(WeldSeen {
                a: spec.name(x).to_string(),
                b: spec.name(y).to_string(),
                kind,
            });
        }
        Observation {
            time: self.time,
            tubes,
            fasteners,
            arms,
            welds,
            facts,
        }
    }

    /// The welded pairs (tube indices), each once, in the order they were made.
    fn welded_pairs(&self) -> Vec<(usize, usize)> {
        let mut out: Vec<(usize, usize)> = Vec::new();
        for w in &self.welds {
            let (Some(a), Some(b)) = (
                self.tubes.iter().position(|t| t.geom.name == w.a),
                self.tubes.iter().position(|t| t.geom.name == w.b),
            ) else {
                continue;
            };
            if !out
                .iter()
                .any(|&(x, y)| (x, y) == (a, b) || (x, y) == (b, a))
            {
                out.push((a, b));
            }
        }
        out
    }

    /// Did a one-shot fault (a grip made to give way) act in plan step `step` (0-based, as the
    /// cell numbers steps)? Its failure need not recur when the same action is tried again.
    /// Every fault event is one: the other faults (`missing:`, `moved:`) act when the cell is
    /// built, not in a step.
    pub fn transient_fault_in(&self, step: usize) -> bool {
        self.events
            .iter()
            .any(|e| e.step == Some(step) && e.kind == EventKind::Fault)
    }

    /// The handle of a scene object by name (for callers holding names).
    pub fn handle_of(&self, name: &str) -> Option<Handle> {
        self.spec.handle(name)
    }
}
