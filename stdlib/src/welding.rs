//! The `std::welding` vocabulary as the code outside the `.asm` text needs it: the predicate
//! names the sandbox, the recording robot and the application read and write, and the three
//! joints with their goal and relation predicates. One copy, so a renamed predicate in
//! `prelude/welding.asm` is changed here once. Knows nothing of what the predicates mean.

/// `in(t, p)`: tube `t` lies in place `p` (a container or a fastener).
pub const IN: &str = "in";
/// `empty(f)`: fastener `f` holds no tube.
pub const EMPTY: &str = "empty";
/// `reach(r, p)`: robot `r` can reach place `p`.
pub const REACH: &str = "reach";

/// The joints two tubes can be welded into (in JSON: `corner90`, `tee`, `butt`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Joint {
    /// Perpendicular, both ends meeting.
    Corner90,
    /// Perpendicular, one tube's end on the other's middle.
    Tee,
    /// Parallel, ends meeting.
    Butt,
}

impl Joint {
    /// Every joint, in the prelude's order.
    pub const ALL: [Joint; 3] = [Joint::Corner90, Joint::Tee, Joint::Butt];

    /// The goal predicate that the weld makes true (`corner90(a, b)`).
    pub const fn pred(self) -> &'static str {
        match self {
            Joint::Corner90 => "corner90",
            Joint::Tee => "tee",
            Joint::Butt => "butt",
        }
    }

    /// The static relation between two fasteners that lets their tubes form it
    /// (`corner90_at(fa, fb)`).
    pub const fn relation(self) -> &'static str {
        match self {
            Joint::Corner90 => "corner90_at",
            Joint::Tee => "tee_at",
            Joint::Butt => "butt_at",
        }
    }

    /// The joint a goal predicate names; `None` for any other predicate.
    pub fn from_pred(pred: &str) -> Option<Joint> {
        Joint::ALL.into_iter().find(|j| j.pred() == pred)
    }
}

/// Whether `pred` is one of the joint goal predicates.
pub fn is_joint(pred: &str) -> bool {
    Joint::from_pred(pred).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The names here are the prelude's: each is declared by `pred` in `welding.asm`.
    #[test]
    fn every_name_is_a_predicate_of_the_prelude() {
        let text = crate::prelude::WELDING;
        let mut names = vec![IN, EMPTY, REACH];
        for j in Joint::ALL {
            names.push(j.pred());
            names.push(j.relation());
            assert_eq!(Joint::from_pred(j.pred()), Some(j));
        }
        for name in names {
            assert!(
                text.contains(&format!("pred {name}(")),
                "`{name}` is not declared in std::welding"
            );
        }
        assert!(!is_joint("in"));
    }
}
