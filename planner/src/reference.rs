//! The reference answers the property tests compare the engines with: breadth-first search
//! over explicit states, sequential (fewest actions) and parallel (fewest steps). Every plan
//! they hand out has passed `validate` (a plan that did not is reported as a fault, not
//! returned). Knows no engine.

use crate::task::Task;
use crate::validate::validate;

pub use crate::bfs::Reference;

/// A plan with the fewest actions, `NoPlan`, or `TooBig` past `max_states` states.
pub fn sequential(task: &Task, max_states: usize) -> Reference {
    checked(task, crate::bfs::sequential(task, max_states))
}

/// A plan with the fewest parallel steps under `validate`'s rule. Exponential; tiny tasks.
pub fn parallel(task: &Task, max_states: usize) -> Reference {
    checked(task, crate::bfs::parallel(task, max_states))
}

fn checked(task: &Task, r: Reference) -> Reference {
    match r {
        Reference::Plan(p) => match validate(task, &p) {
            Ok(()) => Reference::Plan(p),
            Err(f) => Reference::Fault(f.to_string()),
        },
        other @ (Reference::NoPlan { .. } | Reference::TooBig | Reference::Fault(_)) => other,
    }
}
