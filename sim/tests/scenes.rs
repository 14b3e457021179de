//! The example cells run physically to "all joints verified", and faults are caught at their step.

use sim::{SimConfig, demo, run_calls_in};

#[test]
fn corner_is_verified() {
    let ex = demo::corner();
    let r = run_calls_in(&ex.spec, &ex.calls, SimConfig::default()).expect("cell builds");
    println!("{}", r.human());
    assert!(r.all_verified(), "{}", r.human());
}
