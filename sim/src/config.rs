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
    /// The fastener stands displaced from where the program believes it: `along` its axis and
    /// `across` it (to its left), mm. `moved:F` alone is 30 mm across.
    Moved {
        /// The fastener displaced.
        fastener: String,
        /// Displacement along the fastener's axis, mm.
        along: f64,
        /// Displacement across the fastener's axis (to its left), mm.
        across: f64,
    },
}

/// Every fault kind, for `--help` and for error messages.
pub const FAULT_HELP: &str = "slip:TUBE (the grip on TUBE gives way while it is carried), missing:TUBE (TUBE is not in its container), moved:FASTENER[:DX,DY] (the fastener stands displaced DX mm along its axis and DY mm across it; default 0,30)";

impl Fault {
    /// Parse `slip:TUBE`, `missing:TUBE`, `moved:FASTENER` or `moved:FASTENER:DX,DY`.
    pub fn parse(text: &str) -> Result<Fault, SetupError> {
        let (kind, target) = text.split_once(':').ok_or_else(|| {
            SetupError::one(format!("fault `{text}`: expected one of {FAULT_HELP}"))
        })?;
        let target = target.trim().to_string();
        if target.is_empty() {
            return Err(SetupError::one(format!("fault `{text}`: no object named")));
        }
        match kind.trim() {
            "slip" => Ok(Fault::Slip(target)),
            "missing" => Ok(Fault::Missing(target)),
            "moved" => {
                let (name, offset) = match target.split_once(':') {
                    Some((n, o)) => (n.trim().to_string(), Some(o)),
                    None => (target.clone(), None),
                };
                let (along, across) = match offset {
                    None => (0.0, 30.0),
                    Some(o) => {
                        let nums: Vec<Option<f64>> = o
                            .split(',')
                            .map(|x| {
                                x.trim()
                                    .parse::<f64>()
                                    .ok()
                                    .filter(|v| v.is_finite() && v.abs() <= 1000.0)
                            })
                            .collect();
                        match nums.as_slice() {
                            [Some(a), Some(b)] => (*a, *b),
                            _ => {
                                return Err(SetupError::one(format!(
                                    "fault `{text}`: the offset must be DX,DY in mm (each within ±1000), e.g. moved:{name}:0.8,0"
                                )));
                            }
                        }
                    }
                };
                Ok(Fault::Moved {
                    fastener: name,
                    along,
                    across,
                })
            }
            other => Err(SetupError::one(format!(
                "fault `{text}`: unknown kind `{other}`; the kinds are {FAULT_HELP}"
            ))),
        }
    }

    /// The object the fault acts on: the tube or the fastener.
    pub fn target(&self) -> &str {
        match self {
            Fault::Slip(t) | Fault::Missing(t) => t,
            Fault::Moved { fastener, .. } => fastener,
        }
    }
}

impl std::fmt::Display for Fault {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Fault::Slip(t) => write!(f, "slip:{t}"),
            Fault::Missing(t) => write!(f, "missing:{t}"),
            Fault::Moved {
                fastener,
                along,
                across,
            } => write!(f, "moved:{fastener}:{along},{across}"),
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
    /// Position tolerance for "at its fixture target", mm.
    pub pose_tol_mm: f64,
    /// Angle tolerance for "at its fixture target", degrees.
    pub pose_tol_deg: f64,
    /// Record a trace frame every this many physics steps (8: 30 Hz at 240 Hz; 0: only at step ends).
    pub trace_every: u64,
    /// Faults to inject during the run.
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
            trace_every: 8,
            faults: Vec::new(),
        }
    }
}

impl SimConfig {
    /// The same settings with `faults` to inject.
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

    /// How far a `moved:` fault displaces `fastener`: along its axis and across it, mm.
    pub(crate) fn moved(&self, fastener: &str) -> Option<(f64, f64)> {
        self.faults.iter().find_map(|f| match f {
            Fault::Moved {
                fastener: n,
                along,
                across,
            } if n == fastener => Some((*along, *across)),
            Fault::Slip(_) | Fault::Missing(_) | Fault::Moved { .. } => None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faults_parse_and_bad_ones_say_why() {
        assert_eq!(Fault::parse("slip:t1"), Ok(Fault::Slip("t1".into())));
        let moved = |along, across| Fault::Moved {
            fastener: "f2".into(),
            along,
            across,
        };
        assert_eq!(Fault::parse("moved:f2"), Ok(moved(0.0, 30.0)));
        assert_eq!(Fault::parse("moved:f2:0.8,-2"), Ok(moved(0.8, -2.0)));
        assert!(Fault::parse("moved:f2:1").is_err());
        assert!(Fault::parse("moved:f2:x,1").is_err());
        let e = Fault::parse("bend:t1").unwrap_err().to_string();
        assert!(e.contains("unknown kind `bend`"), "{e}");
        assert!(Fault::parse("slip").is_err());
        assert!(Fault::parse("slip:").is_err());
    }
}
