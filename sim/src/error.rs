//! Why a cell cannot be built or a run cannot start: missing geometry, unknown fault targets,
//! a script that does not compile. Execution failures are not errors: they are in the `Report`.

/// Every problem found before simulation starts, each naming the object or option at fault.
#[derive(Clone, Debug, PartialEq)]
pub struct SetupError {
    /// One line per problem, in the order found.
    pub problems: Vec<String>,
}

impl SetupError {
    /// A setup error with a single problem.
    pub fn one(problem: impl Into<String>) -> SetupError {
        SetupError {
            problems: vec![problem.into()],
        }
    }
}

impl std::fmt::Display for SetupError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.problems.as_slice() {
            [one] => f.write_str(one),
            many => {
                write!(f, "{} problems:", many.len())?;
                for p in many {
                    write!(f, "\n  - {p}")?;
                }
                Ok(())
            }
        }
    }
}

impl std::error::Error for SetupError {}
