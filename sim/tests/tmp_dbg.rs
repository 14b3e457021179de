use sim::{SimConfig, demo, run_calls_in};
#[test]
fn dbg() {
    let ex = demo::frame();
    let r = run_calls_in(&ex.spec, &ex.calls, SimConfig::default()).unwrap();
    for s in &r.steps {
        println!("step {:?}", s.step);
        for t in &s.tubes { println!("   {} {} {:?} {:.2}", t.name, t.status, t.centre.map(|v| (v*100.0).round()/100.0), t.yaw_deg); }
    }
    for e in &r.events { println!("{:.2} {}", e.time, e.what); }
}
