//! What a run found: per-step commands and tube states, events, welds, joints classified from
//! the final poses, goals verified or not, the hold check and the verdict; rendered as a human
//! table, JSON and a per-step pose trace. Deterministic: simulated time only, no wall clock.
//! Plain data and its rendering: it knows no cell.

use crate::cause::Cause;
use crate::config::Fault;
pub use crate::trace::EventKind;
use serde::Serialize;

/// Something that happened during the run (a grasp, a weld, a fault, a failure), on the simulated clock.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Event {
    /// Simulated time, seconds.
    pub time: f64,
    /// The 0-based plan step running (`None`: outside any step).
    pub step: Option<usize>,
    /// The command running when it happened.
    pub command: String,
    /// What kind of event it is, set where it happens.
    pub kind: EventKind,
    /// What happened, in words.
    pub what: String,
}

/// The first thing that went wrong; the run stops there.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Failure {
    /// The 0-based plan step it failed in (`None`: outside any step).
    pub step: Option<usize>,
    /// The command that failed.
    pub command: String,
    /// Simulated time of the failure, seconds.
    pub time: f64,
    /// Why it failed, in words: the cause's, then the failure it was recovering from and the
    /// faults injected, if any (kept equal to `Failure::words`).
    pub reason: String,
    /// Why it failed, as data.
    pub cause: Cause,
    /// The failure whose recovery motion this one is.
    pub recovering_from: Option<Box<Failure>>,
    /// The faults injected in the run (named at the end of `reason`).
    pub injected: Vec<Fault>,
    /// The robot whose track the failing command was in.
    pub robot: Option<String>,
}

/// What an injected fault did, in words.
fn fault_effect(f: &Fault) -> String {
    match f {
        Fault::Slip(t) => format!("the grip on `{t}` was made to give way"),
        Fault::Missing(t) => format!("tube `{t}` was taken out of the cell"),
        Fault::Moved {
            fastener,
            along,
            across,
        } => format!(
            "fastener `{fastener}` was displaced {along} mm along its axis and {across} mm across it"
        ),
    }
}

impl Failure {
    /// A failure of `command` for `cause`.
    pub fn new(
        step: Option<usize>,
        command: impl Into<String>,
        time: f64,
        cause: Cause,
        robot: Option<String>,
    ) -> Failure {
        let mut f = Failure {
            step,
            command: command.into(),
            time,
            reason: String::new(),
            cause,
            recovering_from: None,
            injected: Vec::new(),
            robot,
        };
        f.reason = f.words();
        f
    }

    /// The same failure, met while recovering from `from`.
    pub fn recovering(mut self, from: Failure) -> Failure {
        self.recovering_from = Some(Box::new(from));
        self.reason = self.words();
        self
    }

    /// The same failure in a run with `faults` injected.
    pub fn with_injected(mut self, faults: &[Fault]) -> Failure {
        self.injected = faults.to_vec();
        self.reason = self.words();
        self
    }

    /// Why it failed, in words: the cause, `(recovering from: …)`, `[injected fault: …]`.
    pub fn words(&self) -> String {
        let mut s = self.cause.to_string();
        if let Some(from) = &self.recovering_from {
            s.push_str(&format!(" (recovering from: {from})"));
        }
        if !self.injected.is_empty() {
            let effects: Vec<String> = self.injected.iter().map(fault_effect).collect();
            s.push_str(&format!(" [injected fault: {}]", effects.join("; ")));
        }
        s
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.step {
            Some(s) => write!(
                f,
                "step {} (t = {:.2} s): {}: {}",
                s + 1,
                self.time,
                self.command,
                self.reason
            ),
            None => write!(
                f,
                "{} (t = {:.2} s): {}",
                self.command, self.time, self.reason
            ),
        }
    }
}

/// Why the cell cannot go on after a failure (`Cell::recover`). `Display` gives the words the
/// replanning loop prints after `the recovery failed: `.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RecoveryError {
    /// The physics engine panicked earlier in the run: nothing more can be simulated.
    EnginePanicked,
    /// A recovery motion failed; that failure (recovering from the one before) is now the
    /// run's (`Cell::failure`).
    Failed {
        /// The recovery motion's failure.
        failure: Box<Failure>,
    },
}

impl RecoveryError {
    /// The recovery motion's failure (`None`: the engine had panicked).
    pub fn failure(&self) -> Option<&Failure> {
        match self {
            RecoveryError::Failed { failure } => Some(failure),
            RecoveryError::EnginePanicked => None,
        }
    }
}

impl std::fmt::Display for RecoveryError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RecoveryError::EnginePanicked => {
                f.write_str("the physics engine panicked: nothing more can be simulated")
            }
            RecoveryError::Failed { failure } => write!(f, "{failure}"),
        }
    }
}

impl std::error::Error for RecoveryError {}

/// How a command ended, as data. `Display` is the report's `outcome` words: `running`, `ok`,
/// the cause's words, `stopped: another track failed`. Serialised (a command's `result`) with
/// a `kind` tag.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CommandResult {
    /// Started and not finished (the run stopped while it ran).
    Running,
    /// Done.
    Ok,
    /// It failed (or was refused by the command rules: `Cause::Refused`); the run stops here.
    Failed {
        /// Why.
        cause: Cause,
    },
    /// Cut short because a command in another robot's track of the step failed.
    Stopped,
}

impl CommandResult {
    /// Whether the command was done.
    pub fn is_ok(&self) -> bool {
        matches!(self, CommandResult::Ok)
    }

    /// Why the command failed (`None`: it did not fail itself).
    pub fn cause(&self) -> Option<&Cause> {
        match self {
            CommandResult::Failed { cause } => Some(cause),
            CommandResult::Running | CommandResult::Ok | CommandResult::Stopped => None,
        }
    }
}

impl std::fmt::Display for CommandResult {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CommandResult::Running => f.write_str("running"),
            CommandResult::Ok => f.write_str("ok"),
            CommandResult::Failed { cause } => write!(f, "{cause}"),
            CommandResult::Stopped => f.write_str("stopped: another track failed"),
        }
    }
}

/// One command a step made, with its simulated start and end. Serialised with `outcome` (the
/// result's words) beside `result`.
#[derive(Clone, Debug, PartialEq)]
pub struct CommandRecord {
    /// The call as written, e.g. `weld(r, a, b)`.
    pub call: String,
    /// Simulated time the command started, seconds.
    pub start: f64,
    /// Simulated time the command ended, seconds.
    pub end: f64,
    /// How it ended.
    pub result: CommandResult,
}

impl CommandRecord {
    /// `ok`, or why it failed, in words (the JSON's `outcome`).
    pub fn outcome(&self) -> String {
        self.result.to_string()
    }
}

impl Serialize for CommandRecord {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut r = s.serialize_struct("CommandRecord", 5)?;
        r.serialize_field("call", &self.call)?;
        r.serialize_field("start", &self.start)?;
        r.serialize_field("end", &self.end)?;
        r.serialize_field("outcome", &self.outcome())?;
        r.serialize_field("result", &self.result)?;
        r.end()
    }
}

/// What a tube is doing, as data. `Display` is the report's `status` words: `in TRAY`,
/// `clamped in F`, `in F (open)`, `held by ARM`, `loose`, `missing`. Serialised (a tube's
/// `state`) with a `kind` tag, its names beside it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TubeStatus {
    /// On a container (a tray).
    InContainer {
        /// The container's name.
        container: String,
    },
    /// In a fastener whose clamp is closed.
    Clamped {
        /// The fastener's name.
        fastener: String,
    },
    /// In a fastener whose clamp is open.
    InOpen {
        /// The fastener's name.
        fastener: String,
    },
    /// Held by an arm's grasp.
    Held {
        /// The arm's name.
        arm: String,
    },
    /// Anywhere else in the cell.
    Loose,
    /// Not in the cell.
    Missing,
}

impl std::fmt::Display for TubeStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TubeStatus::InContainer { container } => write!(f, "in {container}"),
            TubeStatus::Clamped { fastener } => write!(f, "clamped in {fastener}"),
            TubeStatus::InOpen { fastener } => write!(f, "in {fastener} (open)"),
            TubeStatus::Held { arm } => write!(f, "held by {arm}"),
            TubeStatus::Loose => f.write_str("loose"),
            TubeStatus::Missing => f.write_str("missing"),
        }
    }
}

/// A tube's state at the end of a step. Serialised with `status` (the state's words) beside
/// `state`.
#[derive(Clone, Debug, PartialEq)]
pub struct TubeState {
    /// The tube's name in the scene.
    pub name: String,
    /// What it is doing.
    pub state: TubeStatus,
    /// Centre of its axis, mm, world frame.
    pub centre: [f64; 3],
    /// Direction of its axis on the table plan, degrees from the x axis.
    pub yaw_deg: f64,
    /// Angle of the axis out of the table plane.
    pub tilt_deg: f64,
}

impl TubeState {
    /// `in TRAY`, `clamped in F`, `in F (open)`, `held by ARM`, `loose`, `missing` (the JSON's
    /// `status`).
    pub fn status(&self) -> String {
        self.state.to_string()
    }
}

impl Serialize for TubeState {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut r = s.serialize_struct("TubeState", 6)?;
        r.serialize_field("name", &self.name)?;
        r.serialize_field("status", &self.status())?;
        r.serialize_field("state", &self.state)?;
        r.serialize_field("centre", &self.centre)?;
        r.serialize_field("yaw_deg", &self.yaw_deg)?;
        r.serialize_field("tilt_deg", &self.tilt_deg)?;
        r.end()
    }
}

/// What one plan step did: its commands and the tubes' states after it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepRecord {
    /// 0-based plan step (`None`: commands outside any step).
    pub step: Option<usize>,
    /// The step's commands in the order they ran.
    pub commands: Vec<CommandRecord>,
    /// Tube states when the step ended (or failed).
    pub tubes: Vec<TubeState>,
}

/// A weld made during the run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WeldRecord {
    /// One welded tube's name.
    pub a: String,
    /// The other welded tube's name.
    pub b: String,
    /// Where the weld was made: midway between the axes' closest points, mm, world frame.
    pub point: [f64; 3],
    /// Gap between the tube surfaces when welded, mm.
    pub gap: f64,
    /// The 0-based plan step that made it.
    pub step: Option<usize>,
}

/// The type of joint two tubes form: the welding vocabulary's (`stdlib::welding::Joint`),
/// written `corner90`, `tee`, `butt` in JSON.
pub type JointKind = stdlib::welding::Joint;

/// Two tubes that touch at the end, classified from their poses.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointFound {
    /// One tube's name.
    pub a: String,
    /// The other tube's name.
    pub b: String,
    /// The joint type they form (`None`: touching, but no joint type).
    pub kind: Option<JointKind>,
    /// For a tee: the tube whose end meets the other's side.
    pub stem: Option<String>,
    /// Angle between the axes, 0..90°.
    pub angle_deg: f64,
    /// Distance between the two axes' closest points, mm.
    pub distance_mm: f64,
    /// Whether the two tubes were welded together.
    pub welded: bool,
    /// Midpoint of the axes' closest points, mm, world frame.
    pub point: [f64; 3],
}

/// A joint goal (`corner90`, `tee`, `butt`) judged on the final cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GoalCheck {
    /// The goal as text, e.g. `corner90(a, b)`.
    pub goal: String,
    /// The joint type the goal asks for.
    pub expected: JointKind,
    /// The joint type the tubes form at the end (`None`: none).
    pub found: Option<JointKind>,
    /// Whether the two tubes were welded together.
    pub welded: bool,
    /// Welded, of the expected type (for a tee, with the goal's stem).
    pub verified: bool,
    /// Why it is not verified (empty when it is): `why`'s words.
    pub note: String,
    /// Why it is not verified, as data (`None` when it is).
    pub why: Option<GoalMiss>,
}

/// Why a joint goal is not verified. `Display` is the goal's `note`. Serialised with a `kind`
/// tag.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum GoalMiss {
    /// The two tubes were not welded together.
    NotWelded,
    /// Welded, but they do not form the goal's joint type.
    WrongType {
        /// The joint type they form (`None`: none).
        found: Option<JointKind>,
    },
    /// A tee, but the other tube is its stem.
    WrongStem {
        /// The tube whose end meets the other's side.
        stem: String,
        /// The stem the goal names.
        expected: String,
    },
}

impl std::fmt::Display for GoalMiss {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GoalMiss::NotWelded => f.write_str("not welded"),
            GoalMiss::WrongType { found } => write!(
                f,
                "the tubes meet as {}",
                found.map_or("no joint type", JointKind::pred)
            ),
            GoalMiss::WrongStem { stem, expected } => {
                write!(f, "the stem is `{stem}`, not `{expected}`")
            }
        }
    }
}

/// A tube's pose at the end of the run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FinalPose {
    /// The tube's name in the scene.
    pub name: String,
    /// Centre of its axis, mm, world frame.
    pub centre: [f64; 3],
    /// Direction of its axis on the table plan, degrees from the x axis.
    pub yaw_deg: f64,
    /// Angle of the axis out of the table plane, degrees.
    pub tilt_deg: f64,
    /// The fastener whose seat this tube was placed in, and the pose error from it.
    pub fixture: Option<String>,
    /// Distance of the tube's centre from the fixture's target, mm.
    pub error_mm: Option<f64>,
    /// Angle between the tube's axis and the fixture target's, degrees.
    pub error_deg: Option<f64>,
    /// Whether the error is within the pose tolerance (`None`: not in a fastener).
    pub within_tolerance: Option<bool>,
}

/// An `in(tube, place)` goal judged on the final cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlaceCheck {
    /// The goal as text, e.g. `in(t, f)`.
    pub goal: String,
    /// Whether the tube physically lies where the program put it.
    pub verified: bool,
    /// Why it is not verified (empty when it is): `why`'s words.
    pub note: String,
    /// Why it is not verified, as data (`None` when it is).
    pub why: Option<PlaceMiss>,
}

/// Why an `in(tube, place)` goal is not verified. `Display` is the goal's `note`. Serialised
/// with a `kind` tag.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PlaceMiss {
    /// The program leaves the tube in another place.
    Elsewhere {
        /// The tube.
        tube: String,
    },
    /// In the fastener, by the program, but not at its target within the pose tolerance.
    OffTarget {
        /// The tube.
        tube: String,
        /// The fastener.
        fastener: String,
    },
    /// On the container, by the program, but not physically on its plate.
    NotIn {
        /// The tube.
        tube: String,
        /// The container.
        container: String,
    },
}

impl std::fmt::Display for PlaceMiss {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlaceMiss::Elsewhere { tube } => write!(f, "the program leaves `{tube}` elsewhere"),
            PlaceMiss::OffTarget { tube, fastener } => write!(
                f,
                "`{tube}` is not at `{fastener}`'s target within tolerance"
            ),
            PlaceMiss::NotIn { tube, container } => {
                write!(f, "`{tube}` does not lie in `{container}`")
            }
        }
    }
}

/// After the program: clamps opened and the assembly left to settle.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HoldCheck {
    /// How long the assembly was left to settle with the clamps open, seconds.
    pub settle_s: f64,
    /// Largest move of a tube's centre while settling, mm.
    pub max_drift_mm: f64,
    /// Largest turn of a tube's axis while settling, degrees.
    pub max_drift_deg: f64,
    /// Whether the assembly stayed within the pose tolerance and passed the lift test.
    pub held: bool,
    /// Tubes lifted with their assembly in the lift test, and how far each rose, mm.
    pub lifted: Vec<(String, f64)>,
    /// Welded assemblies (their tubes' names) with no free grasp to lift them: their welds
    /// were not load-tested.
    pub not_lifted: Vec<Vec<String>>,
    /// The lift test's notes (`; `-separated, one per `not_lifted` assembly), or why the check
    /// failed (the words of the `hold check` failure's cause).
    pub note: String,
}

/// The run's overall outcome.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Every goal joint exists physically, welded, of the goal's type, and the welds held.
    AllVerified,
    /// A command failed (or the hold check failed): see `failure`.
    ExecutionFailed,
    /// The program ran, but some goal joint is not there.
    GoalsUnmet,
}

/// What the sandbox draws: the geometry of the cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sketch {
    /// The table's extent on the plan: lowest and highest (x, y) corners, mm.
    pub table: ([f64; 2], [f64; 2]),
    /// name, base, reach.
    pub robots: Vec<(String, [f64; 2], f64)>,
    /// name, centre.
    pub containers: Vec<(String, [f64; 2])>,
    /// name, believed centre, actual centre, angle in degrees.
    pub fasteners: Vec<(String, [f64; 2], [f64; 2], f64)>,
    /// name, length, radius.
    pub tubes: Vec<(String, f64, f64)>,
}

/// Everything a run found, for the human table and `--json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
    /// The overall outcome.
    pub verdict: Verdict,
    /// What stopped the run, if anything did.
    pub failure: Option<Failure>,
    /// Every joint goal, judged.
    pub goals: Vec<GoalCheck>,
    /// `in` goals.
    pub places: Vec<PlaceCheck>,
    /// Every pair of tubes meeting at an end, classified from the final poses.
    pub joints: Vec<JointFound>,
    /// Every weld made.
    pub welds: Vec<WeldRecord>,
    /// The hold check (`None`: not run, because the run failed or made no weld).
    pub hold: Option<HoldCheck>,
    /// Every tube's final pose.
    pub final_poses: Vec<FinalPose>,
    /// What each plan step did (commands outside steps get records of their own).
    pub steps: Vec<StepRecord>,
    /// Every event, in time order.
    pub events: Vec<Event>,
    /// The faults injected.
    pub faults: Vec<Fault>,
    /// Simulated time of the whole run, seconds.
    pub sim_time_s: f64,
    /// Physics steps taken.
    pub physics_steps: u64,
    /// Physics time step, seconds.
    pub dt: f64,
    /// The cell's geometry, for drawing.
    pub sketch: Sketch,
    /// The script's error when the program stopped (as the runtime words it).
    pub script_error: Option<String>,
    /// The script line of the failing plan action's call (map it with the source map).
    pub script_line: Option<usize>,
    /// The motion trace recorded during the run.
    #[serde(skip)]
    pub trace: crate::trace::Trace,
}

fn r1(x: f64) -> f64 {
    (x * 10.0).round() / 10.0
}

impl Report {
    /// Whether the verdict is `AllVerified`.
    pub fn all_verified(&self) -> bool {
        self.verdict == Verdict::AllVerified
    }

    /// The report as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// The motion trace (docs/sim.md, "The motion trace") as JSON.
    pub fn trace_json(&self) -> String {
        self.trace.to_json()
    }

    /// The table a person reads.
    pub fn human(&self) -> String {
        let mut s = String::new();
        s.push_str("step  command                                    sim t (s)  outcome\n");
        for rec in &self.steps {
            let label = rec.step.map_or("-".to_string(), |n| (n + 1).to_string());
            for c in &rec.commands {
                s.push_str(&format!(
                    "{label:<5} {:<42} {:>9.2}  {}\n",
                    c.call, c.end, c.result
                ));
            }
        }
        if !self.welds.is_empty() || !self.goals.is_empty() {
            s.push_str("\ngoal                     found      welded  verified\n");
            for g in &self.goals {
                s.push_str(&format!(
                    "{:<24} {:<10} {:<7} {}{}\n",
                    g.goal,
                    g.found.map_or("none", JointKind::pred),
                    if g.welded { "yes" } else { "no" },
                    if g.verified { "yes" } else { "NO" },
                    if g.note.is_empty() {
                        String::new()
                    } else {
                        format!("  ({})", g.note)
                    }
                ));
            }
        }
        for p in &self.places {
            s.push_str(&format!(
                "{:<24} {:<10} {:<7} {}{}\n",
                p.goal,
                "place",
                "-",
                if p.verified { "yes" } else { "NO" },
                if p.note.is_empty() {
                    String::new()
                } else {
                    format!("  ({})", p.note)
                }
            ));
        }
        if !self.final_poses.is_empty() {
            s.push_str("\ntube       x (mm)   y (mm)   z (mm)   yaw (°)  fixture     error\n");
            for p in &self.final_poses {
                let err = match (p.error_mm, p.error_deg) {
                    (Some(m), Some(d)) => format!(
                        "{m:.2} mm / {d:.2}°{}",
                        if p.within_tolerance == Some(false) {
                            "  OUT OF TOLERANCE"
                        } else {
                            ""
                        }
                    ),
                    _ => String::new(),
                };
                s.push_str(&format!(
                    "{:<10} {:>8.1} {:>8.1} {:>8.1} {:>8.1}  {:<11} {}\n",
                    p.name,
                    p.centre[0],
                    p.centre[1],
                    p.centre[2],
                    p.yaw_deg,
                    p.fixture.as_deref().unwrap_or("-"),
                    err
                ));
            }
        }
        if let Some(h) = &self.hold {
            s.push_str(&format!(
                "\nhold check: clamps opened, {:.1} s settle: drift {:.2} mm / {:.2}°{}{}\n",
                h.settle_s,
                h.max_drift_mm,
                h.max_drift_deg,
                if h.lifted.is_empty() {
                    String::new()
                } else {
                    format!(", lift raised {} tube(s) together", h.lifted.len())
                },
                if h.held { "" } else { " — FAILED" }
            ));
            if !h.note.is_empty() {
                s.push_str(&format!("  {}\n", h.note));
            }
        }
        s.push_str(&format!(
            "\nsimulated {:.2} s in {} physics steps of {:.2} ms\n",
            self.sim_time_s,
            self.physics_steps,
            self.dt * 1000.0
        ));
        match (&self.verdict, &self.failure) {
            (Verdict::AllVerified, _) => s.push_str(&format!(
                "all joints verified ({} of {}){}\n",
                self.goals.len(),
                self.goals.len(),
                if self.places.is_empty() {
                    String::new()
                } else {
                    format!(", {} place goal(s) verified", self.places.len())
                }
            )),
            (_, Some(f)) => s.push_str(&format!("execution failed at {f}\n")),
            (_, None) => {
                let missing = self.goals.iter().filter(|g| !g.verified).count()
                    + self.places.iter().filter(|g| !g.verified).count();
                let off = self
                    .final_poses
                    .iter()
                    .filter(|p| p.within_tolerance == Some(false))
                    .count();
                if missing > 0 {
                    s.push_str(&format!("{missing} goal(s) not verified\n"));
                }
                if off > 0 {
                    s.push_str(&format!(
                        "{off} tube(s) outside the pose tolerance of their fixture\n"
                    ));
                }
            }
        }
        s
    }

    pub(crate) fn round_for_output(&mut self) {
        for p in &mut self.final_poses {
            for v in &mut p.centre {
                *v = (*v * 1000.0).round() / 1000.0;
            }
        }
        self.sim_time_s = (self.sim_time_s * 1e6).round() / 1e6;
        for j in &mut self.joints {
            j.angle_deg = r1(j.angle_deg * 10.0) / 10.0;
            j.distance_mm = r1(j.distance_mm * 100.0) / 100.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failures_words_are_its_cause_then_what_it_recovered_from_then_the_faults() {
        let first = Failure::new(
            Some(1),
            "pick_and_place(arm, tray, f1, t1)",
            2.5,
            Cause::NotClamped { tube: "t1".into() },
            Some("arm".into()),
        );
        assert_eq!(
            first.reason,
            "cannot weld: tube `t1` is not held by a closed clamp"
        );
        let then = Failure::new(
            None,
            "recovery(arm): opens its fingers and lifts clear",
            3.0,
            Cause::StepBound { max_steps: 10 },
            Some("arm".into()),
        )
        .recovering(first)
        .with_injected(&[Fault::Slip("t1".into())]);
        assert_eq!(
            then.reason,
            "the run exceeded its bound of 10 physics steps (recovering from: step 2 (t = 2.50 s): \
             pick_and_place(arm, tray, f1, t1): cannot weld: tube `t1` is not held by a closed clamp) \
             [injected fault: the grip on `t1` was made to give way]"
        );
        assert_eq!(then.reason, then.words());
    }

    #[test]
    fn the_typed_states_read_as_the_words_before() {
        let n = |s: &str| s.to_string();
        let words = [
            (
                TubeStatus::InContainer {
                    container: n("tray"),
                },
                "in tray",
            ),
            (TubeStatus::Clamped { fastener: n("f1") }, "clamped in f1"),
            (TubeStatus::InOpen { fastener: n("f1") }, "in f1 (open)"),
            (TubeStatus::Held { arm: n("arm") }, "held by arm"),
            (TubeStatus::Loose, "loose"),
            (TubeStatus::Missing, "missing"),
        ];
        for (state, w) in words {
            assert_eq!(state.to_string(), w);
            let t = TubeState {
                name: n("t"),
                state,
                centre: [0.0; 3],
                yaw_deg: 0.0,
                tilt_deg: 0.0,
            };
            let v = serde_json::to_value(&t).expect("serialises");
            assert_eq!(v["status"], w, "{v}");
            assert!(v["state"]["kind"].is_string(), "{v}");
        }
        let refused = Cause::Refused {
            rule: n("`f1` is not open"),
        };
        let results = [
            (CommandResult::Running, "running"),
            (CommandResult::Ok, "ok"),
            (CommandResult::Failed { cause: refused }, "`f1` is not open"),
            (CommandResult::Stopped, "stopped: another track failed"),
        ];
        for (r, w) in results {
            assert_eq!(r.to_string(), w);
        }
        assert_eq!(GoalMiss::NotWelded.to_string(), "not welded");
        assert_eq!(
            GoalMiss::WrongType { found: None }.to_string(),
            "the tubes meet as no joint type"
        );
        assert_eq!(
            GoalMiss::WrongType {
                found: Some(JointKind::Butt)
            }
            .to_string(),
            "the tubes meet as butt"
        );
        assert_eq!(
            GoalMiss::WrongStem {
                stem: n("bar"),
                expected: n("stem")
            }
            .to_string(),
            "the stem is `bar`, not `stem`"
        );
        assert_eq!(
            PlaceMiss::Elsewhere { tube: n("t") }.to_string(),
            "the program leaves `t` elsewhere"
        );
        assert_eq!(
            PlaceMiss::OffTarget {
                tube: n("t"),
                fastener: n("f")
            }
            .to_string(),
            "`t` is not at `f`'s target within tolerance"
        );
        assert_eq!(
            PlaceMiss::NotIn {
                tube: n("t"),
                container: n("tray")
            }
            .to_string(),
            "`t` does not lie in `tray`"
        );
        assert_eq!(
            RecoveryError::EnginePanicked.to_string(),
            "the physics engine panicked: nothing more can be simulated"
        );
    }
}
