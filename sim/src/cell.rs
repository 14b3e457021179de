//! The welding cell as rapier bodies: table, trays, clamp fixtures (fixed cradle pads and
//! kinematic jaws), dynamic capsule tubes, and each arm's kinematic links and fingers.
//! Building and posing bodies lives here; it does not move anything over time (`motion`,
//! `tracks`) nor know robot commands (`commands`, `ops`).

use crate::config::SimConfig;
use crate::error::SetupError;
use crate::kinematics::{self, ArmDims, Joints, LinkFrames};
use crate::layout::{
    FastenerGeom, JAW_OPEN_GAP, JAW_THICK, Layout, PAD_HALF, PAD_OFFSET, PAD_TOP, PlanPose,
    RAIL_EDGE, RobotGeom, Start, TRAY_TOP, TubeGeom,
};
use crate::moves::Track;
use crate::physics::{
    G_ARM, G_FINGER, G_JAW, G_STATIC, G_TUBE, Part, Phys, from_pose, groups, to_pose,
};
use crate::report::{Event, Failure, StepRecord, WeldRecord};
use crate::trace::{ArmOut, Trace};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::*;
use stdlib::SceneSpec;

/// Finger tips reach this far below the tool centre point (the tube's axis when grasping), mm.
pub const FINGER_TIP: f64 = 7.0;
/// Finger length, mm.
pub const FINGER_LEN: f64 = 70.0;
/// Finger thickness (across the grip), mm.
pub const FINGER_THICK: f64 = 8.0;
/// Finger width, mm.
pub const FINGER_WIDTH: f64 = 20.0;
/// How much wider than the tube each finger stands when open, mm.
pub const FINGER_OPEN_GAP: f64 = 9.0;
/// Bases closer than this stand on each other, mm (twice the turret's radius).
pub const BASE_CLEARANCE: f64 = 120.0;

/// A held tube: the fixed joint formed on a closed, contacting grasp.
#[derive(Clone, Debug)]
pub struct Grasp {
    /// The held tube's index in `Cell::tubes`.
    pub tube: usize,
    /// The fixed joint holding the tube to the tool; `None` once the grip has given way.
    pub joint: Option<ImpulseJointHandle>,
    /// The held body's pose in the tool frame when the grasp formed.
    pub rel: Isometry3<f64>,
}

/// One arm's rapier bodies and its current joint state.
pub struct ArmRig {
    /// The arm as laid out from the scene.
    pub geom: RobotGeom,
    /// The arm's dimensions, derived from its base and reach.
    pub dims: ArmDims,
    /// Current joint angles, radians.
    pub joints: Joints,
    /// Tool yaw being held (the tool's x axis on the table plan), radians.
    pub yaw: f64,
    /// Kinematic bodies of the turret, upper arm, forearm, wrist and tool.
    pub links: [RigidBodyHandle; 5],
    /// The two fingers' kinematic bodies.
    pub fingers: [RigidBodyHandle; 2],
    /// Inner face of each finger from the tool's centre plane, mm.
    pub finger_gap: f64,
    /// The tube held now, if any.
    pub grasp: Option<Grasp>,
    /// The tube the fingers may touch in the current command.
    pub target_tube: Option<usize>,
    /// Joint ranges the arm must stay within.
    pub limits: kinematics::JointLimits,
    /// The base yaw at home, from which the base's range is measured.
    pub home_yaw: f64,
}

/// A clamp fixture: fixed cradle pads and four kinematic jaws at a fastener.
pub struct Clamp {
    /// The fastener as laid out from the scene.
    pub geom: FastenerGeom,
    /// The jaws' kinematic bodies.
    pub jaws: [RigidBodyHandle; 4],
    /// Inner face of each jaw from the clamp's axis, mm.
    pub gap: f64,
    /// Whether the clamp is closed.
    pub closed: bool,
    /// Largest tube radius in the cell: the pads and open jaws are sized for it.
    pub size: f64,
}

/// A tube and its collider in the world.
pub struct TubeBody {
    /// The tube as laid out from the scene.
    pub geom: TubeGeom,
    /// Its capsule collider; `None` for a tube missing by fault.
    pub collider: Option<ColliderHandle>,
}

/// The whole cell and the run's record so far.
pub struct Cell {
    /// The scene the cell was built from.
    pub spec: SceneSpec,
    /// Positions and sizes derived from the scene.
    pub layout: Layout,
    /// The run's settings.
    pub config: SimConfig,
    /// The rapier world.
    pub phys: Phys,
    /// The arms, in layout order.
    pub arms: Vec<ArmRig>,
    /// The clamps, one per fastener in layout order.
    pub clamps: Vec<Clamp>,
    /// The tubes, in layout order.
    pub tubes: Vec<TubeBody>,
    /// Simulated time so far, seconds.
    pub time: f64,
    /// Physics steps taken so far.
    pub steps: u64,
    /// The plan step running now (counted from 0, `step_base` added); `None` outside steps.
    pub step: Option<usize>,
    /// The command running now, for events and failures.
    pub command: String,
    /// Events so far, in time order.
    pub events: Vec<Event>,
    /// What each plan step did so far (commands outside steps get records of their own).
    pub records: Vec<StepRecord>,
    /// The trace frames and events recorded for replay.
    pub trace: Trace,
    /// The welds made so far.
    pub welds: Vec<WeldRecord>,
    /// The failure that stopped the run, if any.
    pub failure: Option<Failure>,
    /// The arm a watchdog failure is blamed on (for naming the track at fault).
    pub(crate) blame: Option<usize>,
    /// The command rules, checked on every call before anything moves: the recording
    /// robot's symbolic cell, the same rules `exec --dry-run` applies.
    pub(crate) rules: stdlib::RecordingRobot,
    /// The tracks of the open plan step, queued until `end_step` runs them together.
    pub(crate) pending: Vec<Track>,
    /// The robot whose track the next commands belong to.
    pub(crate) track: Option<stdlib::Handle>,
    /// The physics engine panicked: nothing more may be simulated.
    pub(crate) poisoned: bool,
    pub(crate) slip_armed: Vec<usize>,
    /// Welds that are multibody joints (tube indices).
    pub(crate) joined: Vec<(usize, usize)>,
    /// Added to a program's 0-based step numbers: a repaired plan's steps follow the steps
    /// already run on this cell (`asmplan run --replan`).
    pub step_base: usize,
    /// Per arm: the place and grip pose of its last pick (where a recovery puts a tube back).
    pub(crate) origins: std::collections::BTreeMap<usize, (stdlib::Handle, PlanPose)>,
    /// Per tube: where an observation saw it lying in a container (a repaired plan picks it
    /// there, not at its slot as first laid out).
    pub(crate) seen: std::collections::BTreeMap<usize, (stdlib::Handle, PlanPose)>,
}

fn iso_xy(x: f64, y: f64, z: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
    )
}

/// The world isometry of a table-plan pose (centre and yaw about z).
pub fn plan_iso(p: &PlanPose) -> Isometry3<f64> {
    iso_xy(p.centre[0], p.centre[1], p.centre[2], p.yaw)
}

fn cuboid(hx: f64, hy: f64, hz: f64) -> ColliderBuilder {
    ColliderBuilder::cuboid(hx as f32, hy as f32, hz as f32)
}

impl Cell {
    /// Build the cell of a scene; every missing attribute is named in the error.
    pub fn new(spec: &SceneSpec, config: SimConfig) -> Result<Cell, SetupError> {
        let layout = Layout::from_scene(spec, &config)?;
        if layout.robots.is_empty() {
            return Err(SetupError::one("the scene has no robot to run the program"));
        }
        for (i, a) in layout.robots.iter().enumerate() {
            for b in &layout.robots[i + 1..] {
                let d = (a.base[0] - b.base[0]).hypot(a.base[1] - b.base[1]);
                if d < BASE_CLEARANCE {
                    return Err(SetupError::one(format!(
                        "robots `{}` and `{}` stand on overlapping bases: {d:.0} mm apart, less than {BASE_CLEARANCE:.0} mm",
                        a.name, b.name
                    )));
                }
            }
        }
        let trace = Trace::new(&Phys::new(config.dt), config.dt, Vec::new(), |_| {
            String::new()
        });
        let mut cell = Cell {
            spec: spec.clone(),
            phys: Phys::new(config.dt),
            layout,
            config,
            arms: Vec::new(),
            clamps: Vec::new(),
            tubes: Vec::new(),
            time: 0.0,
            steps: 0,
            step: None,
            command: String::new(),
            events: Vec::new(),
            records: Vec::new(),
            trace,
            welds: Vec::new(),
            failure: None,
            blame: None,
            rules: stdlib::RecordingRobot::new(spec),
            pending: Vec::new(),
            track: None,
            poisoned: false,
            slip_armed: Vec::new(),
            joined: Vec::new(),
            step_base: 0,
            origins: std::collections::BTreeMap::new(),
            seen: std::collections::BTreeMap::new(),
        };
        cell.build_static();
        cell.build_clamps();
        cell.build_tubes();
        cell.build_arms();
        cell.slip_armed = (0..cell.tubes.len())
            .filter(|&i| cell.config.slips(&cell.tubes[i].geom.name))
            .collect();
        cell.pose_kinematics(true);
        let arms = cell
            .arms
            .iter()
            .map(|a| ArmOut {
                name: a.geom.name.clone(),
                base: a.geom.base,
                reach: a.geom.reach,
                shoulder_height: a.dims.shoulder_height,
                upper: a.dims.upper,
                fore: a.dims.fore,
                tool: a.dims.tool,
            })
            .collect();
        cell.trace = Trace::new(&cell.phys, cell.config.dt, arms, |p| cell.object_of_part(p));
        cell.check_setup()?;
        cell.record_trace();
        Ok(cell)
    }

    fn build_static(&mut self) {
        let (lo, hi) = self.layout.table_extent();
        let w = &mut self.phys.world;
        let table = w.insert_body(RigidBodyBuilder::fixed());
        let (cx, cy) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
        let (hx, hy) = ((hi[0] - lo[0]) / 2.0, (hi[1] - lo[1]) / 2.0);
        let top = cuboid(hx, hy, 20.0)
            .translation(Vector::new(cx as f32, cy as f32, -20.0))
            .friction(0.6)
            .collision_groups(groups(G_STATIC))
            .user_data(Part::Table.encode())
            .build();
        w.insert_collider(top, Some(table));
        for (i, c) in self.layout.containers.iter().enumerate() {
            let n = c.slots.len().max(1) as f64;
            let longest = c
                .slots
                .iter()
                .filter_map(|h| self.layout.tube(*h))
                .map(|t| t.length)
                .fold(200.0, f64::max);
            let plate = cuboid(
                longest / 2.0 + 20.0,
                n * c.pitch / 2.0 + 10.0,
                TRAY_TOP / 2.0,
            )
            .position(to_pose(&iso_xy(
                c.at[0] + c.shift * c.yaw.cos(),
                c.at[1] + c.shift * c.yaw.sin(),
                TRAY_TOP / 2.0,
                c.yaw,
            )))
            .friction(0.7)
            .collision_groups(groups(G_STATIC))
            .user_data(Part::Tray(i as u32).encode())
            .build();
            w.insert_collider(plate, Some(table));
        }
    }

    fn build_clamps(&mut self) {
        let size = self
            .layout
            .tubes
            .iter()
            .map(|t| t.radius)
            .fold(0.0, f64::max);
        for (i, f) in self.layout.fasteners.clone().into_iter().enumerate() {
            let w = &mut self.phys.world;
            let frame = iso_xy(
                f.actual_at[0],
                f.actual_at[1],
                0.0,
                f.angle_deg.to_radians(),
            );
            let pads = w.insert_body(RigidBodyBuilder::fixed().pose(to_pose(&frame)));
            for s in [-1.0, 1.0] {
                for side in [-1.0, 1.0] {
                    let rail = cuboid(PAD_HALF, 2.0, PAD_TOP / 2.0)
                        .translation(Vector::new(
                            (s * PAD_OFFSET) as f32,
                            (side * (RAIL_EDGE + 2.0)) as f32,
                            (PAD_TOP / 2.0) as f32,
                        ))
                        .friction(0.7)
                        .collision_groups(groups(G_STATIC))
                        .user_data(Part::Pad(i as u32).encode())
                        .build();
                    w.insert_collider(rail, Some(pads));
                }
            }
            let jaw_h = 1.3 * size;
            let mut jaws = Vec::new();
            for _ in 0..4 {
                let body = w.insert_body(RigidBodyBuilder::kinematic_position_based());
                let c = cuboid(PAD_HALF, JAW_THICK / 2.0, jaw_h / 2.0)
                    .friction(0.7)
                    .collision_groups(groups(G_JAW))
                    .active_collision_types(ActiveCollisionTypes::all())
                    .user_data(Part::Jaw(i as u32).encode())
                    .build();
                w.insert_collider(c, Some(body));
                jaws.push(body);
            }
            self.clamps.push(Clamp {
                geom: f,
                jaws: [jaws[0], jaws[1], jaws[2], jaws[3]],
                gap: size + JAW_OPEN_GAP,
                closed: false,
                size,
            });
        }
    }

    /// Where jaw `k` (0..4) of a clamp stands for the clamp's current gap.
    pub fn jaw_pose(clamp: &Clamp, k: usize) -> Isometry3<f64> {
        let f = &clamp.geom;
        let frame = iso_xy(
            f.actual_at[0],
            f.actual_at[1],
            0.0,
            f.angle_deg.to_radians(),
        );
        let axial = if k < 2 { -PAD_OFFSET } else { PAD_OFFSET };
        let side = if k.is_multiple_of(2) { -1.0 } else { 1.0 };
        let jaw_h = 1.3 * clamp.size;
        frame
            * Translation3::new(
                axial,
                side * (clamp.gap + JAW_THICK / 2.0),
                PAD_TOP + 0.5 + jaw_h / 2.0,
            )
    }

    /// The pose a tube would have lying in its start place (as built, not as believed).
    fn start_pose(&self, t: &TubeGeom) -> Isometry3<f64> {
        match t.start {
            Start::Container { container, slot } => {
                let pose = self
                    .layout
                    .container(container)
                    .map(|c| self.layout.slot_pose(c, slot, t.radius));
                plan_iso(&pose.unwrap_or(PlanPose {
                    centre: [0.0, 0.0, t.radius],
                    yaw: 0.0,
                }))
            }
            Start::Fastener(f) => {
                let seat = self.layout.fastener(f).map(|f| {
                    let mut g = f.clone();
                    g.at = g.actual_at;
                    Layout::seat_pose(&g, t.radius)
                });
                plan_iso(&seat.unwrap_or(PlanPose {
                    centre: [0.0, 0.0, t.radius],
                    yaw: 0.0,
                }))
            }
        }
    }

    fn build_tubes(&mut self) {
        for (i, t) in self.layout.tubes.clone().into_iter().enumerate() {
            let mut collider = None;
            if t.present {
                let pose = self.start_pose(&t);
                let w = &mut self.phys.world;
                let body = w.insert_body(
                    RigidBodyBuilder::dynamic()
                        .pose(to_pose(&pose))
                        .linear_damping(0.2)
                        .angular_damping(1.0),
                );
                let c =
                    ColliderBuilder::capsule_x((t.length / 2.0 - t.radius) as f32, t.radius as f32)
                        .mass(t.mass.max(0.01) as f32)
                        .friction(0.7)
                        .collision_groups(groups(G_TUBE))
                        .user_data(Part::Tube(i as u32).encode())
                        .build();
                collider = Some(w.insert_collider(c, Some(body)));
            }
            self.tubes.push(TubeBody { geom: t, collider });
        }
    }

    fn build_arms(&mut self) {
        let size = self
            .layout
            .tubes
            .iter()
            .map(|t| t.radius)
            .fold(12.5, f64::max);
        let centre = {
            let (lo, hi) = self.layout.table_extent();
            [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0]
        };
        for (ri, r) in self.layout.robots.clone().into_iter().enumerate() {
            let dims = ArmDims::for_reach(r.base, r.reach);
            let joints = kinematics::home(&dims, centre);
            let w = &mut self.phys.world;
            let ri32 = ri as u32;
            let arm_collider = |b: ColliderBuilder, link: u32| {
                b.collision_groups(groups(G_ARM))
                    .active_collision_types(ActiveCollisionTypes::all())
                    .user_data(Part::Link(ri32, link).encode())
                    .build()
            };
            let mut links = Vec::new();
            for link in 0..5u32 {
                let body = w.insert_body(RigidBodyBuilder::kinematic_position_based());
                let shape = match link {
                    0 => ColliderBuilder::ball(60.0).translation(Vector::new(
                        0.0,
                        0.0,
                        dims.shoulder_height as f32,
                    )),
                    1 => ColliderBuilder::capsule_x((dims.upper / 2.0 - 40.0) as f32, 35.0)
                        .translation(Vector::new((dims.upper / 2.0) as f32, 0.0, 0.0)),
                    2 => ColliderBuilder::capsule_x((dims.fore / 2.0 - 40.0) as f32, 28.0)
                        .translation(Vector::new((dims.fore / 2.0) as f32, 0.0, 0.0)),
                    3 => ColliderBuilder::ball(32.0),
                    _ => {
                        // The tool: a stem from the wrist down to a palm above the fingers.
                        let palm_z = FINGER_TIP - FINGER_LEN - 10.0;
                        let stem_top = -dims.tool + 40.0;
                        let stem_bottom = palm_z - 10.0;
                        let half = ((stem_bottom - stem_top) / 2.0).max(1.0);
                        w.insert_collider(
                            arm_collider(
                                cuboid(
                                    FINGER_WIDTH,
                                    size + FINGER_OPEN_GAP + FINGER_THICK + 2.0,
                                    10.0,
                                )
                                .translation(Vector::new(
                                    0.0,
                                    0.0,
                                    palm_z as f32,
                                )),
                                link,
                            ),
                            Some(body),
                        );
                        ColliderBuilder::capsule_z(half as f32, 20.0).translation(Vector::new(
                            0.0,
                            0.0,
                            ((stem_top + stem_bottom) / 2.0) as f32,
                        ))
                    }
                };
                w.insert_collider(arm_collider(shape, link), Some(body));
                links.push(body);
            }
            let mut fingers = Vec::new();
            for k in 0..2u32 {
                let body = w.insert_body(RigidBodyBuilder::kinematic_position_based());
                let c = cuboid(FINGER_WIDTH / 2.0, FINGER_THICK / 2.0, FINGER_LEN / 2.0)
                    .translation(Vector::new(
                        0.0,
                        0.0,
                        (FINGER_TIP - FINGER_LEN / 2.0) as f32,
                    ))
                    .friction(1.0)
                    .collision_groups(groups(G_FINGER))
                    .active_collision_types(ActiveCollisionTypes::all())
                    .user_data(Part::Finger(ri32, k).encode())
                    .build();
                w.insert_collider(c, Some(body));
                fingers.push(body);
            }
            let yaw = {
                let f = kinematics::forward(&dims, &joints);
                let x = f.tool.rotation * Vector3::x();
                x.y.atan2(x.x)
            };
            let home_yaw = joints[0];
            self.arms.push(ArmRig {
                geom: r,
                dims,
                joints,
                yaw,
                limits: kinematics::JointLimits::default(),
                home_yaw,
                links: [links[0], links[1], links[2], links[3], links[4]],
                fingers: [fingers[0], fingers[1]],
                finger_gap: size + FINGER_OPEN_GAP,
                grasp: None,
                target_tube: None,
            });
        }
    }

    /// Put every kinematic body where the arms' joints and the clamps' gaps say; `teleport`
    /// only at build time, afterwards as next kinematic positions (so contacts see the motion).
    pub fn pose_kinematics(&mut self, teleport: bool) {
        let mut targets: Vec<(RigidBodyHandle, Isometry3<f64>)> = Vec::new();
        for arm in &self.arms {
            let f: LinkFrames = kinematics::forward(&arm.dims, &arm.joints);
            let frames = [f.turret, f.upper, f.fore, f.wrist, f.tool];
            for (b, p) in arm.links.iter().zip(frames) {
                targets.push((*b, p));
            }
            for (k, b) in arm.fingers.iter().enumerate() {
                let side = if k == 0 { -1.0 } else { 1.0 };
                let off = Translation3::new(0.0, side * (arm.finger_gap + FINGER_THICK / 2.0), 0.0);
                targets.push((*b, f.tool * off));
            }
        }
        for c in &self.clamps {
            for (k, b) in c.jaws.iter().enumerate() {
                targets.push((*b, Cell::jaw_pose(c, k)));
            }
        }
        for (b, p) in targets {
            if let Some(body) = self.phys.world.bodies.get_mut(b) {
                let mut pose = to_pose(&p);
                // Same rotation, same hemisphere: a sign flip of the quaternion would read as a
                // full turn in one step and fling whatever the body holds.
                if pose.rotation.dot(body.position().rotation) < 0.0 {
                    pose.rotation = -pose.rotation;
                }
                if teleport {
                    body.set_position(pose, true);
                } else {
                    body.set_next_kinematic_position(pose);
                }
            }
        }
    }

    /// A tube's collider pose in the world (its axis is the local x).
    pub fn tube_pose(&self, i: usize) -> Option<Isometry3<f64>> {
        let c = self.tubes.get(i)?.collider?;
        self.phys
            .world
            .colliders
            .get(c)
            .map(|c| from_pose(c.position()))
    }

    /// The rigid body a tube's collider belongs to now (welded tubes share one).
    pub fn tube_body(&self, i: usize) -> Option<RigidBodyHandle> {
        let c = self.tubes.get(i)?.collider?;
        self.phys.world.colliders.get(c).and_then(|c| c.parent())
    }

    /// The tool centre point's pose in the world from the arm's current joints.
    pub fn tool_pose(&self, arm: usize) -> Isometry3<f64> {
        let a = &self.arms[arm];
        kinematics::forward(&a.dims, &a.joints).tool
    }

    /// The name of the object a part belongs to (the table is `table`).
    pub fn object_of_part(&self, p: Part) -> String {
        match p {
            Part::Table => "table".into(),
            Part::Tray(i) => self
                .layout
                .containers
                .get(i as usize)
                .map_or_else(String::new, |c| c.name.clone()),
            Part::Pad(i) | Part::Jaw(i) => self
                .layout
                .fasteners
                .get(i as usize)
                .map_or_else(String::new, |f| f.name.clone()),
            Part::Tube(i) => self
                .layout
                .tubes
                .get(i as usize)
                .map_or_else(String::new, |t| t.name.clone()),
            Part::Link(r, _) | Part::Finger(r, _) => self
                .layout
                .robots
                .get(r as usize)
                .map_or_else(String::new, |a| a.name.clone()),
        }
    }

    /// A collider's pose in the world from its body's pose (valid before the first step).
    pub fn collider_pose(&self, c: ColliderHandle) -> Option<Pose> {
        let col = self.phys.world.colliders.get(c)?;
        let body = self.phys.world.bodies.get(col.parent()?)?;
        Some(match col.position_wrt_parent() {
            Some(rel) => *body.position() * *rel,
            None => *body.position(),
        })
    }

    /// The index in `tubes` of the tube with handle `h`.
    pub fn tube_index(&self, h: stdlib::Handle) -> Option<usize> {
        self.tubes.iter().position(|t| t.geom.handle == h)
    }
    /// The index in `arms` of the robot with handle `h`.
    pub fn arm_index(&self, h: stdlib::Handle) -> Option<usize> {
        self.arms.iter().position(|a| a.geom.handle == h)
    }
    /// The index in `clamps` of the fastener with handle `h`.
    pub fn clamp_index(&self, h: stdlib::Handle) -> Option<usize> {
        self.clamps.iter().position(|c| c.geom.handle == h)
    }
}
