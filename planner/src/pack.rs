//! Packing a sequential plan into parallel steps: each operator goes to the earliest step
//! after every earlier operator it conflicts with or takes a precondition from. The result is
//! checked by `validate`; if it ever failed, the plan stays one operator per step.

use crate::task::{OpId, Plan, Task};
use crate::validate::validate;

/// Parallel steps for a valid sequential plan. Linear in the plan's length: per fact, the
/// latest step that needs, adds or deletes it; per resource and operator, the latest step
/// that uses it (the same earliest steps as comparing every pair of operators).
pub fn pack(task: &Task, seq: &[OpId]) -> Plan {
    // Latest step + 1 (0: none yet).
    let n = task.facts.len();
    let mut last_pre = vec![0usize; n];
    let mut last_add = vec![0usize; n];
    let mut last_del = vec![0usize; n];
    let mut last_op: crate::fxhash::FxHashMap<OpId, usize> = Default::default();
    let mut last_res: crate::fxhash::FxHashMap<lang::model::ObjectId, usize> = Default::default();
    let mut steps: Vec<Vec<OpId>> = Vec::new();
    let at = |v: &[usize], f: crate::task::FactId| v.get(f.idx()).copied().unwrap_or(0);
    for &o in seq {
        let op = task.op(o);
        // Conflicts (`Task::conflicts`), support (an earlier add of a precondition), repeats.
        let mut earliest = last_op.get(&o).copied().unwrap_or(0);
        for &f in &op.pre {
            earliest = earliest.max(at(&last_add, f)).max(at(&last_del, f));
        }
        for &f in &op.add {
            earliest = earliest.max(at(&last_del, f));
        }
        for &f in &op.del {
            earliest = earliest.max(at(&last_pre, f)).max(at(&last_add, f));
        }
        for r in &op.resources {
            earliest = earliest.max(last_res.get(r).copied().unwrap_or(0));
        }
        if steps.len() <= earliest {
            steps.resize_with(earliest + 1, Vec::new);
        }
        steps[earliest].push(o);
        let mark = earliest + 1;
        let raise = |v: &mut [usize], f: crate::task::FactId| {
            if let Some(x) = v.get_mut(f.idx()) {
                *x = (*x).max(mark);
            }
        };
        for &f in &op.pre {
            raise(&mut last_pre, f);
        }
        for &f in &op.add {
            raise(&mut last_add, f);
        }
        for &f in &op.del {
            raise(&mut last_del, f);
        }
        for &r in &op.resources {
            let e = last_res.entry(r).or_insert(0);
            *e = (*e).max(mark);
        }
        let e = last_op.entry(o).or_insert(0);
        *e = (*e).max(mark);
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
