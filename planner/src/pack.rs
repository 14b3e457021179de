//! Packing a sequential plan into parallel steps: each operator goes to the earliest step
//! after every earlier operator it conflicts with or takes a precondition from. The result is
//! checked by `validate`; if it ever failed, the plan stays one operator per step.

use crate::task::{OpId, Plan, Task};
use crate::validate::validate;

/// Parallel steps for a valid sequential plan.
pub fn pack(task: &Task, seq: &[OpId]) -> Plan {
    let mut step_of: Vec<usize> = Vec::with_capacity(seq.len());
    let mut steps: Vec<Vec<OpId>> = Vec::new();
    for (i, &o) in seq.iter().enumerate() {
        let op = task.op(o);
        let mut earliest = 0usize;
        for (j, &prev) in seq[..i].iter().enumerate() {
            if step_of[j] < earliest {
                continue;
            }
            let p = task.op(prev);
            let depends =
                task.conflicts(prev, o) || p.add.iter().any(|a| op.pre.contains(a)) || prev == o;
            if depends {
                earliest = step_of[j] + 1;
            }
        }
        if steps.len() <= earliest {
            steps.resize_with(earliest + 1, Vec::new);
        }
        steps[earliest].push(o);
        step_of.push(earliest);
    }
    for s in &mut steps {
        s.sort_unstable();
    }
    let plan = Plan { steps };
    if validate(task, &plan).is_ok() {
        plan
    } else {
        Plan {
            steps: seq.iter().map(|&o| vec![o]).collect(),
        }
    }
}
