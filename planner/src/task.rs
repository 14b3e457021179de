//! The grounded STRIPS task: interned facts and operators, the initial state and the goal.
//! Built by `ground` from a `lang::model::Program`; the search code sees only this.

use crate::bits::BitSet;
use lang::model::{ActionId, ObjectId, PredId};

/// Index into `Task::facts`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FactId(pub u32);

/// Index into `Task::ops`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct OpId(pub u32);

impl FactId {
    /// The index, for slicing `Task::facts` and per-fact tables.
    pub fn idx(self) -> usize {
        self.0 as usize
    }
}

impl OpId {
    /// The index, for slicing `Task::ops` and per-operator tables.
    pub fn idx(self) -> usize {
        self.0 as usize
    }
}

/// A ground atom. `negated` marks the complement fact introduced to compile a negative
/// precondition or goal `!pred(args)` into positive STRIPS.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Fact {
    /// The predicate, in the program's domain.
    pub pred: PredId,
    /// One object per predicate parameter.
    pub args: Vec<ObjectId>,
    /// This is the complement fact `!pred(args)`, true exactly when `pred(args)` is false.
    pub negated: bool,
}

/// A ground action instance.
#[derive(Clone, Debug)]
pub struct Operator {
    /// The action schema this instance came from.
    pub action: ActionId,
    /// One object per schema parameter, in parameter order.
    pub args: Vec<ObjectId>,
    /// Facts that must hold before it (complement facts for negative preconditions), in the
    /// schema's order.
    pub pre: Vec<FactId>,
    /// Facts it makes true.
    pub add: Vec<FactId>,
    /// Facts it makes false; none of them is also in `add`.
    pub del: Vec<FactId>,
    /// Objects bound to `uses` parameters: two operators sharing one are mutex.
    pub resources: Vec<ObjectId>,
}

/// A grounded STRIPS task: what every engine searches, `validate` checks and `explain` names.
#[derive(Clone, Debug)]
pub struct Task {
    /// The interned facts; a `FactId` indexes here.
    pub facts: Vec<Fact>,
    /// The operators; an `OpId` indexes here.
    pub ops: Vec<Operator>,
    /// The facts true in the initial state (every other fact is false there).
    pub init: Vec<FactId>,
    /// The facts that must all hold at the end of a plan.
    pub goal: Vec<FactId>,
    /// For each `goal` entry, the index of the goal literal in `Program::problem.goal` it came
    /// from (so explanations can point at its span). Empty for hand-built tasks.
    pub goal_src: Vec<usize>,
    /// Grounded goal group by goal group over a chosen subset of the objects (`partial.rs`):
    /// its plans are plans of the problem, but no lower bound or proof from it holds for the
    /// problem, which may have more operators.
    pub partial: bool,
}

impl Task {
    /// The fact `id` names (panics on an id not of this task).
    pub fn fact(&self, id: FactId) -> &Fact {
        &self.facts[id.idx()]
    }

    /// The operator `id` names (panics on an id not of this task).
    pub fn op(&self, id: OpId) -> &Operator {
        &self.ops[id.idx()]
    }

    /// `a` and `b` may not share a step: one deletes what the other needs or adds, or they
    /// share a `uses` resource. The one interference rule of the graph, packing and `validate`.
    pub fn conflicts(&self, a: OpId, b: OpId) -> bool {
        match (self.ops.get(a.idx()), self.ops.get(b.idx())) {
            (Some(x), Some(y)) => x.conflicts_with(y),
            _ => true,
        }
    }

    /// Where goal number `i` came from in the program's goal list.
    pub fn goal_source(&self, i: usize) -> Option<usize> {
        self.goal_src.get(i).copied()
    }
}

impl Operator {
    /// See [`Task::conflicts`].
    pub fn conflicts_with(&self, other: &Operator) -> bool {
        let hits = |del: &[FactId], o: &Operator| {
            del.iter().any(|d| o.pre.contains(d) || o.add.contains(d))
        };
        hits(&self.del, other)
            || hits(&other.del, self)
            || self.resources.iter().any(|r| other.resources.contains(r))
    }
}

/// A parallel plan: each step is a set of pairwise non-mutex operators, in a fixed order.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Plan {
    /// The parallel steps, first to last.
    pub steps: Vec<Vec<OpId>>,
}

impl Plan {
    /// The steps' operators one after another: a valid sequential plan.
    pub fn linearize(&self) -> Vec<OpId> {
        self.steps.iter().flatten().copied().collect()
    }

    /// The number of operators over all steps.
    pub fn n_actions(&self) -> usize {
        self.steps.iter().map(Vec::len).sum()
    }
}

/// Applies a set of operators at once: all deletes, then all adds.
pub(crate) fn apply(task: &Task, s: &BitSet, ops: &[OpId]) -> BitSet {
    let mut n = s.clone();
    for &o in ops {
        for d in &task.op(o).del {
            n.remove(d.idx());
        }
    }
    for &o in ops {
        for a in &task.op(o).add {
            n.insert(a.idx());
        }
    }
    n
}

impl Task {
    /// Estimated heap and inline bytes of the task, for the memory budget.
    pub fn bytes(&self) -> usize {
        // A vector's allocation: its elements and the allocator's header.
        let v = |n: usize, elem: usize| if n == 0 { 0 } else { n * elem + 16 };
        let ops: usize = self
            .ops
            .iter()
            .map(|o| {
                std::mem::size_of::<Operator>()
                    + v(o.args.len(), 4)
                    + v(o.pre.len(), 4)
                    + v(o.add.len(), 4)
                    + v(o.del.len(), 4)
                    + v(o.resources.len(), 4)
            })
            .sum();
        let facts: usize = self
            .facts
            .iter()
            .map(|f| std::mem::size_of::<Fact>() + v(f.args.len(), 4))
            .sum();
        ops + facts + (self.init.len() + self.goal.len()) * 4
    }
}
