//! The cell's geometry read from a `SceneSpec`: robots, containers, fasteners and tubes with
//! their attributes checked (missing ones are named), where each tube starts, and the fixed
//! dimensions of the fixtures this sandbox builds. Pure data: no rapier here.
//!
//! Trays: a container has only `at`, so its tubes lie side by side in it, parallel to the
//! table's x axis, `pitch` apart along y (the widest tube's diameter plus 22 mm: room for the open
//! fingers), centred on `at`, in the order of their `in(t, c)` facts.
//! (Along y they would cross the fixtures of `two_arms.asm`, whose trays stand 100 mm from them.)
//! Fasteners: a tube clamped in fastener f lies centred at `f.at`, its axis along `f.angle`.

use crate::config::SimConfig;
use crate::error::SetupError;
use stdlib::geometry;
use stdlib::{Handle, Kind, SceneSpec};

/// Height of the tray's bottom plate above the table top, mm.
pub const TRAY_TOP: f64 = 10.0;
/// Height of a clamp's cradle above the table top, mm: the top of its rails.
pub const PAD_TOP: f64 = 40.0;
/// Each cradle pad is two rails; a tube rests on their inner top edges, this far either side of
/// the clamp's axis (a V-like cradle: a straight assembly cannot roll off it), mm.
pub const RAIL_EDGE: f64 = 7.0;
/// Distance of each of a clamp's two pads from its centre along its axis, mm.
pub const PAD_OFFSET: f64 = 70.0;
/// Half length of a pad (and its jaws) along the clamp axis, mm.
pub const PAD_HALF: f64 = 15.0;
/// Jaw thickness across the axis, mm.
pub const JAW_THICK: f64 = 8.0;
/// Extra clearance of each jaw from a tube's side when open, mm.
pub const JAW_OPEN_GAP: f64 = 12.0;
/// The longest tube the cell takes, mm.
pub const MAX_TUBE_LENGTH: f64 = 2000.0;
/// Free space between neighbouring tubes in a tray, mm.
pub const TRAY_GAP: f64 = 22.0;

/// A robot as the scene gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotGeom {
    /// The robot's handle in the scene.
    pub handle: Handle,
    /// The robot's name in the scene.
    pub name: String,
    /// Where its base stands on the table plan, mm.
    pub base: [f64; 2],
    /// How far the arm reaches from its base, mm.
    pub reach: f64,
    /// The heaviest tube it may carry, kg.
    pub payload: f64,
}

/// A container (a tray on the table) and the tubes laid in it.
#[derive(Clone, Debug, PartialEq)]
pub struct ContainerGeom {
    /// The container's handle in the scene.
    pub handle: Handle,
    /// The container's name in the scene.
    pub name: String,
    /// Centre of the tray on the table plan, mm.
    pub at: [f64; 2],
    /// Tubes laid in this container at the start, in slot order.
    pub slots: Vec<Handle>,
    /// Distance between neighbouring slots, mm.
    pub pitch: f64,
    /// Direction of the tubes lying in it (0: along x), radians.
    pub yaw: f64,
    /// How far the row is shifted along the tubes' axis from `at` to clear nearby fixtures, mm.
    pub shift: f64,
}

/// A fastener (a clamp fixture on the table).
#[derive(Clone, Debug, PartialEq)]
pub struct FastenerGeom {
    /// The fastener's handle in the scene.
    pub handle: Handle,
    /// The fastener's name in the scene.
    pub name: String,
    /// Where the program believes the clamp is (the scene's `at`).
    pub at: [f64; 2],
    /// Where the clamp physically stands (differs under a `moved:` fault).
    pub actual_at: [f64; 2],
    /// Direction of the clamp's axis on the table plan, degrees from the x axis.
    pub angle_deg: f64,
}

/// A tube as the scene gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct TubeGeom {
    /// The tube's handle in the scene.
    pub handle: Handle,
    /// The tube's name in the scene.
    pub name: String,
    /// Length, end to end, mm.
    pub length: f64,
    /// Outer radius (half the scene's `diameter`), mm.
    pub radius: f64,
    /// From the geometry (a tube of `wall` thickness) and the material's density, kg.
    pub mass: f64,
    /// False under a `missing:` fault: the tube is not in the cell.
    pub present: bool,
    /// Where it lies before the program runs.
    pub start: Start,
}

/// Where a tube lies before the program runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// In a container's tray.
    Container {
        /// The container.
        container: Handle,
        /// The slot it lies in, counted from 0 in `ContainerGeom::slots`.
        slot: usize,
    },
    /// Already clamped in this fastener.
    Fastener(Handle),
}

/// A planned tube pose: the centre of its axis and the axis direction on the table plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanPose {
    /// Centre of the tube's axis, mm, world frame.
    pub centre: [f64; 3],
    /// Direction of the axis on the table plan, radians from the x axis.
    pub yaw: f64,
}

/// The whole cell's geometry, read from a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Every robot object of the scene, in scene order.
    pub robots: Vec<RobotGeom>,
    /// Every container object of the scene, in scene order.
    pub containers: Vec<ContainerGeom>,
    /// Every fastener object of the scene, in scene order.
    pub fasteners: Vec<FastenerGeom>,
    /// Every tube object of the scene, in scene order.
    pub tubes: Vec<TubeGeom>,
}

/// An optional attribute: its single number in range, or `default`.
fn optional(
    spec: &SceneSpec,
    i: usize,
    attr: &str,
    default: f64,
    what: &str,
    problems: &mut Vec<String>,
) -> f64 {
    if spec.objects[i].attr(attr).is_none() {
        return default;
    }
    need(spec, i, attr, 1, what, problems).map_or(default, |v| v[0])
}

/// Steel, kg/m³.
pub const STEEL_DENSITY: f64 = 7850.0;
/// A tube's wall thickness when none is given, mm.
pub const DEFAULT_WALL: f64 = 2.0;

/// The mass of a tube, kg: its wall's cross-section times its length times the density.
pub fn tube_mass(length: f64, radius: f64, wall: f64, density: f64) -> f64 {
    let inner = (radius - wall).max(0.0);
    let area = std::f64::consts::PI * (radius * radius - inner * inner);
    area * length * density * 1e-9
}

fn need<'a>(
    spec: &'a SceneSpec,
    i: usize,
    attr: &str,
    len: usize,
    what: &str,
    problems: &mut Vec<String>,
) -> Option<&'a [f64]> {
    let o = &spec.objects[i];
    let range = stdlib::prelude::attr_range(o.kind, attr);
    match o.attr(attr) {
        Some(v)
            if v.len() == len
                && v.iter().all(|x| x.is_finite())
                && range.is_none_or(|(lo, hi, _)| v.iter().all(|x| (lo..=hi).contains(x))) =>
        {
            Some(v)
        }
        Some(v) if v.len() == len => {
            let (lo, hi, unit) = range.unwrap_or((f64::MIN, f64::MAX, ""));
            problems.push(format!(
                "{} `{}`: attribute `{attr}` is {v:?}, outside {lo}..{hi} {unit}",
                o.type_name, o.name
            ));
            None
        }
        Some(v) => {
            problems.push(format!(
                "{} `{}`: attribute `{attr}` must be {what}, found {} number(s)",
                o.type_name,
                o.name,
                v.len()
            ));
            None
        }
        None => {
            problems.push(format!(
                "{} `{}` needs `{attr}: {what}` to be simulated",
                o.type_name, o.name
            ));
            None
        }
    }
}

impl Layout {
    /// Read and check every attribute the cell needs; all problems are reported at once.
    pub fn from_scene(spec: &SceneSpec, config: &SimConfig) -> Result<Layout, SetupError> {
        let mut problems = Vec::new();
        let mut layout = Layout {
            robots: Vec::new(),
            containers: Vec::new(),
            fasteners: Vec::new(),
            tubes: Vec::new(),
        };
        for (i, o) in spec.objects.iter().enumerate() {
            let handle = Handle(i as u32);
            match o.kind {
                Kind::Robot => {
                    let base = need(spec, i, "base", 2, "[x, y]", &mut problems);
                    let reach = need(spec, i, "reach", 1, "mm", &mut problems);
                    let payload = optional(
                        spec,
                        i,
                        "payload",
                        crate::kinematics::DEFAULT_PAYLOAD_KG,
                        "kg",
                        &mut problems,
                    );
                    if let (Some(b), Some(r)) = (base, reach) {
                        layout.robots.push(RobotGeom {
                            handle,
                            name: o.name.clone(),
                            base: [b[0], b[1]],
                            reach: r[0],
                            payload,
                        });
                    }
                }
                Kind::Container => {
                    if let Some(at) = need(spec, i, "at", 2, "[x, y]", &mut problems) {
                        layout.containers.push(ContainerGeom {
                            handle,
                            name: o.name.clone(),
                            at: [at[0], at[1]],
                            slots: Vec::new(),
                            pitch: 0.0,
                            yaw: 0.0,
                            shift: 0.0,
                        });
                    }
                }
                Kind::Fastener => {
                    let at = need(spec, i, "at", 2, "[x, y]", &mut problems);
                    let angle = need(spec, i, "angle", 1, "degrees", &mut problems);
                    if let (Some(at), Some(angle)) = (at, angle) {
                        let (along, across) = config.moved(&o.name).unwrap_or((0.0, 0.0));
                        let clamp = geometry::Clamp {
                            at: [at[0], at[1]],
                            angle_deg: angle[0],
                        };
                        layout.fasteners.push(FastenerGeom {
                            handle,
                            name: o.name.clone(),
                            at: clamp.at,
                            actual_at: geometry::displaced(clamp, along, across),
                            angle_deg: angle[0],
                        });
                    }
                }
                Kind::Tube => {
                    let length = need(spec, i, "length", 1, "mm", &mut problems);
                    let diameter = need(spec, i, "diameter", 1, "mm", &mut problems);
                    let wall = optional(spec, i, "wall", DEFAULT_WALL, "mm", &mut problems);
                    let density =
                        optional(spec, i, "density", STEEL_DENSITY, "kg/m³", &mut problems);
                    if let (Some(l), Some(d)) = (length, diameter) {
                        let min = 2.0 * (PAD_OFFSET + PAD_HALF) + 10.0;
                        if d[0] < 16.0 || d[0] > 80.0 {
                            problems.push(format!(
                                "tube `{}`: diameter {} mm is outside 16..80 mm, what the gripper and clamps take",
                                o.name, d[0]
                            ));
                        }
                        if l[0] > MAX_TUBE_LENGTH {
                            problems.push(format!(
                                "tube `{}`: length {} mm is longer than {MAX_TUBE_LENGTH} mm, the longest tube this cell's clamps and table take",
                                o.name, l[0]
                            ));
                        }
                        if wall > d[0] / 2.0 {
                            problems.push(format!(
                                "tube `{}`: wall {wall} mm is thicker than its radius {} mm",
                                o.name,
                                d[0] / 2.0
                            ));
                        }
                        if l[0] < min {
                            problems.push(format!(
                                "tube `{}`: length {} mm is shorter than {min} mm, the span of a clamp's pads",
                                o.name, l[0]
                            ));
                        }
                        layout.tubes.push(TubeGeom {
                            handle,
                            name: o.name.clone(),
                            length: l[0],
                            radius: d[0] / 2.0,
                            mass: tube_mass(l[0], d[0] / 2.0, wall, density),
                            present: !config.missing(&o.name),
                            start: Start::Fastener(handle),
                        });
                    }
                }
                Kind::Other => {}
            }
        }
        layout.place_tubes(spec, &mut problems);
        layout.arrange_trays(&mut problems);
        layout.check_faults(spec, config, &mut problems);
        if problems.is_empty() {
            Ok(layout)
        } else {
            Err(SetupError { problems })
        }
    }

    fn place_tubes(&mut self, spec: &SceneSpec, problems: &mut Vec<String>) {
        for ti in 0..self.tubes.len() {
            let t = self.tubes[ti].handle;
            let place = spec
                .init
                .iter()
                .find(|f| f.pred == stdlib::welding::IN && f.args.len() == 2 && f.args[0] == t)
                .map(|f| f.args[1]);
            let Some(place) = place else {
                problems.push(format!(
                    "tube `{}` is in no place: add `in({}, CONTAINER)` to init",
                    spec.name(t),
                    spec.name(t)
                ));
                continue;
            };
            if let Some(c) = self.containers.iter_mut().find(|c| c.handle == place) {
                c.slots.push(t);
                self.tubes[ti].start = Start::Container {
                    container: place,
                    slot: c.slots.len() - 1,
                };
            } else if self.fasteners.iter().any(|f| f.handle == place) {
                self.tubes[ti].start = Start::Fastener(place);
            } else {
                problems.push(format!(
                    "tube `{}` starts in `{}`, which is neither a container nor a fastener with geometry",
                    spec.name(t),
                    spec.name(place)
                ));
            }
        }
        for c in &mut self.containers {
            let widest = c
                .slots
                .iter()
                .filter_map(|h| self.tubes.iter().find(|t| t.handle == *h))
                .map(|t| 2.0 * t.radius)
                .fold(0.0, f64::max);
            c.pitch = widest + TRAY_GAP;
        }
    }

    /// Lay each tray's row along x, centred on `at`, unless a tube (with 3 mm to spare) or the
    /// fingers around its middle would cross a fixture (its seated tube, cradle or open jaws);
    /// then try the row shifted along its axis by 25, 50 or 75 mm, then along y the same way.
    /// No room at all is a setup error.
    fn arrange_trays(&mut self, problems: &mut Vec<String>) {
        let longest = self.tubes.iter().map(|t| t.length).fold(0.0, f64::max);
        let size = self.tubes.iter().map(|t| t.radius).fold(0.0, f64::max);
        let mut keep_out = Vec::new();
        for f in &self.fasteners {
            let a = f.angle_deg.to_radians();
            keep_out.push(Rect::new(f.actual_at, a, longest / 2.0, size));
            for s in [-1.0, 1.0] {
                let c = [
                    f.actual_at[0] + s * PAD_OFFSET * a.cos(),
                    f.actual_at[1] + s * PAD_OFFSET * a.sin(),
                ];
                keep_out.push(Rect::new(c, a, PAD_HALF, size + JAW_OPEN_GAP + JAW_THICK));
            }
        }
        for ci in 0..self.containers.len() {
            let mut chosen = None;
            'search: for yaw in [0.0, std::f64::consts::FRAC_PI_2] {
                for shift in [0.0, -25.0, 25.0, -50.0, 50.0, -75.0, 75.0] {
                    let mut c = self.containers[ci].clone();
                    c.yaw = yaw;
                    c.shift = shift;
                    let clear = (0..c.slots.len()).all(|k| {
                        let t = self.tube(c.slots[k]);
                        let (len, r) = t.map_or((longest, size), |t| (t.length, t.radius));
                        let p = self.slot_pose(&c, k, r);
                        let tube =
                            Rect::new([p.centre[0], p.centre[1]], yaw, len / 2.0 + 5.0, r + 3.0);
                        let fingers = Rect::new([p.centre[0], p.centre[1]], yaw, 45.0, r + 20.0);
                        keep_out
                            .iter()
                            .all(|k| !tube.overlaps(k) && !fingers.overlaps(k))
                    });
                    if clear {
                        chosen = Some((yaw, shift));
                        break 'search;
                    }
                }
            }
            match chosen {
                Some((yaw, shift)) => {
                    self.containers[ci].yaw = yaw;
                    self.containers[ci].shift = shift;
                }
                None => problems.push(format!(
                    "container `{}`: no room to lay its {} tube(s) side by side clear of the fasteners near it",
                    self.containers[ci].name,
                    self.containers[ci].slots.len()
                )),
            }
        }
    }

    fn check_faults(&self, spec: &SceneSpec, config: &SimConfig, problems: &mut Vec<String>) {
        use crate::config::Fault;
        for fault in &config.faults {
            let name = fault.target();
            let kind = spec
                .handle(name)
                .and_then(|h| spec.object(h))
                .map(|o| o.kind);
            let ok = match fault {
                Fault::Slip(_) | Fault::Missing(_) => kind == Some(Kind::Tube),
                Fault::Moved { .. } => kind == Some(Kind::Fastener),
            };
            if !ok {
                let want = match fault {
                    Fault::Slip(_) | Fault::Missing(_) => "tube",
                    Fault::Moved { .. } => "fastener",
                };
                problems.push(format!(
                    "fault `{fault}`: there is no {want} named `{name}`"
                ));
            }
        }
    }

    /// The robot with handle `h`.
    pub fn robot(&self, h: Handle) -> Option<&RobotGeom> {
        self.robots.iter().find(|r| r.handle == h)
    }
    /// The container with handle `h`.
    pub fn container(&self, h: Handle) -> Option<&ContainerGeom> {
        self.containers.iter().find(|c| c.handle == h)
    }
    /// The fastener with handle `h`.
    pub fn fastener(&self, h: Handle) -> Option<&FastenerGeom> {
        self.fasteners.iter().find(|f| f.handle == h)
    }
    /// The tube with handle `h`.
    pub fn tube(&self, h: Handle) -> Option<&TubeGeom> {
        self.tubes.iter().find(|t| t.handle == h)
    }

    /// Where a tube lies in slot `slot` of container `c`.
    pub fn slot_pose(&self, c: &ContainerGeom, slot: usize, radius: f64) -> PlanPose {
        let n = c.slots.len().max(1) as f64;
        let across = (slot as f64 - (n - 1.0) / 2.0) * c.pitch;
        let (dx, dy) = (c.yaw.cos(), c.yaw.sin());
        PlanPose {
            centre: [
                c.at[0] + dx * c.shift - dy * across,
                c.at[1] + dy * c.shift + dx * across,
                TRAY_TOP + radius,
            ],
            yaw: c.yaw,
        }
    }
}

/// Height of the axis of a tube of `radius` resting on a cradle's rails.
pub fn seat_height(radius: f64) -> f64 {
    PAD_TOP + (radius * radius - RAIL_EDGE * RAIL_EDGE).max(0.0).sqrt()
}

impl Layout {
    /// Where a tube of `radius` lies when clamped in fastener `f` as the program believes it.
    /// The plan position is `stdlib::geometry::clamped_pose`, the one the derived facts use.
    pub fn seat_pose(f: &FastenerGeom, radius: f64) -> PlanPose {
        let (centre, yaw) = geometry::clamped_pose(geometry::Clamp {
            at: f.at,
            angle_deg: f.angle_deg,
        });
        PlanPose {
            centre: [centre[0], centre[1], seat_height(radius)],
            yaw,
        }
    }

    /// Corners of the table plan that holds every place, with a margin, mm.
    pub fn table_extent(&self) -> ([f64; 2], [f64; 2]) {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        let mut add = |p: [f64; 2], r: f64| {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k] - r);
                hi[k] = hi[k].max(p[k] + r);
            }
        };
        let longest = self.tubes.iter().map(|t| t.length).fold(0.0, f64::max);
        for c in &self.containers {
            add(c.at, longest / 2.0 + c.pitch * c.slots.len() as f64 / 2.0);
        }
        for f in &self.fasteners {
            add(f.actual_at, longest / 2.0 + 60.0);
        }
        if !lo[0].is_finite() {
            return ([-500.0, -500.0], [500.0, 500.0]);
        }
        (lo, hi)
    }
}

/// A rectangle on the table plan: centre, direction of its length, half length, half width.
#[derive(Clone, Copy, Debug)]
struct Rect {
    c: [f64; 2],
    u: [f64; 2],
    hl: f64,
    hw: f64,
}

impl Rect {
    fn new(c: [f64; 2], yaw: f64, hl: f64, hw: f64) -> Rect {
        Rect {
            c,
            u: [yaw.cos(), yaw.sin()],
            hl,
            hw,
        }
    }

    /// Half extent of the rectangle projected on unit axis `n`.
    fn radius_on(&self, n: [f64; 2]) -> f64 {
        let v = [-self.u[1], self.u[0]];
        self.hl * (self.u[0] * n[0] + self.u[1] * n[1]).abs()
            + self.hw * (v[0] * n[0] + v[1] * n[1]).abs()
    }

    /// Separating-axis test.
    fn overlaps(&self, o: &Rect) -> bool {
        let d = [o.c[0] - self.c[0], o.c[1] - self.c[1]];
        [self.u, [-self.u[1], self.u[0]], o.u, [-o.u[1], o.u[0]]]
            .iter()
            .all(|n| (d[0] * n[0] + d[1] * n[1]).abs() < self.radius_on(*n) + o.radius_on(*n))
    }
}
