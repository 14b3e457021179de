//! The physics sandbox: a rapier3d welding cell with an articulated arm that implements
//! `stdlib::Robot`, runs lowered programs and judges the joints physically.
//! It never names `lang` or `planner`: the `stdlib::SceneSpec` is all it sees of a problem.
