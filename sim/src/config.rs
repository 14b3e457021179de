//! Run options: the fixed time step, limits, tolerances and the faults to inject.
//! Parsing of `--fault` strings lives here; checking fault targets against a scene is in `layout`.

use crate::error::SetupError;

/// A deliberate fault, to prove that the checks catch it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "kind", content = "target", rename_all = "lowercase")]
pub enum Fault {
    /// The tube slips out of the gripper while it is carried.
    Slip(String),
    /// The tube is not in its container.
    Missing(String),
    /// The fastener stands shifted across its axis by `SimConfig::moved_offset` mm.
    Moved(String),
}

impl Fault {
    /// Parse `slip:TUBE`, `missing:TUBE` or `moved:FASTENER`.
    pub fn parse(text: &str) -> Result<Fault, SetupError> {
        let (kind, target) = text.split_once(':').ok_or_else(|| {
            SetupError::one(format!(
                "fault `{text}`: expected KIND:NAME (slip:TUBE, missing:TUBE, moved:FASTENER)"
            ))
        })?;
        let target = target.trim().to_string();
        if target.is_empty() {
            return Err(SetupError::one(format!("fault `{text}`: no object named")));
        }
        match kind.trim() {
            "slip" => Ok(Fault::Slip(target)),
            "missing" => Ok(Fault::Missing(target)),
            "moved" => Ok(Fault::Moved(target)),
            other => Err(SetupError::one(format!(
                "fault `{text}`: unknown kind `{other}` (expected slip, missing or moved)"
            ))),
        }
    }

    pub fn target(&self) -> &str {
        match self {
            Fault::Slip(t) | Fault::Missing(t) | Fault::Moved(t) => t,
        }
    }
}

impl std::fmt::Display for Fault {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Fault::Slip(t) => write!(f, "slip:{t}"),
            Fault::Missing(t) => write!(f, "missing:{t}"),
            Fault::Moved(t) => write!(f, "moved:{t}"),
        }
    }
}

/// Simulation settings. `Default` is what `asmplan run` uses.
#[derive(Clone, Debug, PartialEq)]
pub struct SimConfig {
    /// Physics time step, seconds.
    pub dt: f64,
    /// Hard bound on physics steps for the whole run.
    pub max_steps: u64,
    /// Largest allowed interpenetration of two bodies, mm.
    pub max_penetration: f64,
    /// Largest gap between two tube surfaces that a weld may bridge, mm.
    pub weld_gap: f64,
    /// Pose tolerance for "at its fixture target", mm and degrees.
    pub pose_tol_mm: f64,
    pub pose_tol_deg: f64,
    /// How far a `moved:` fault shifts its fastener across its axis, mm.
    pub moved_offset: f64,
    /// Record tube poses every this many physics steps into the trace (0: only at step ends).
    pub trace_every: u64,
    pub faults: Vec<Fault>,
}

impl Default for SimConfig {
    fn default() -> SimConfig {
        SimConfig {
            dt: 1.0 / 240.0,
            max_steps: 200_000,
            max_penetration: 2.0,
            weld_gap: 1.0,
            pose_tol_mm: 1.0,
            pose_tol_deg: 1.0,
            moved_offset: 30.0,
            trace_every: 0,
            faults: Vec::new(),
        }
    }
}

impl SimConfig {
    pub fn with_faults(mut self, faults: Vec<Fault>) -> SimConfig {
        self.faults = faults;
        self
    }

    pub(crate) fn slips(&self, tube: &str) -> bool {
        self.faults
            .iter()
            .any(|f| matches!(f, Fault::Slip(t) if t == tube))
    }

    pub(crate) fn missing(&self, tube: &str) -> bool {
        self.faults
            .iter()
            .any(|f| matches!(f, Fault::Missing(t) if t == tube))
    }

    pub(crate) fn moved(&self, fastener: &str) -> bool {
        self.faults
            .iter()
            .any(|f| matches!(f, Fault::Moved(t) if t == fastener))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faults_parse_and_bad_ones_say_why() {
        assert_eq!(Fault::parse("slip:t1"), Ok(Fault::Slip("t1".into())));
        assert_eq!(Fault::parse("moved:f2"), Ok(Fault::Moved("f2".into())));
        let e = Fault::parse("bend:t1").unwrap_err().to_string();
        assert!(e.contains("unknown kind `bend`"), "{e}");
        assert!(Fault::parse("slip").is_err());
        assert!(Fault::parse("slip:").is_err());
    }
}
