// Robot program for problem `corner` (domain `welding`), lowered by asmplan 0.1.0 from examples/corner_derived.asm.
// Plan: 3 steps, 3 actions, found by the ff planner. Robot: arm.
// Engine: asmplan's sandboxed Rhai (no files, modules or eval); the robot API is docs/robot-api.md.
// Run it with `asmplan exec FILE.rhai --dry-run`. Change the .asm file and lower again rather than edit this.

// ---- scene: the cell this program was lowered for (read by `asmplan exec`) ----
scene_object("arm", "robot", "robot", #{base: [0.0, -450.0], reach: 900.0});
scene_object("tray", "container", "container", #{at: [-400.0, 250.0]});
scene_object("f1", "fastener", "fastener", #{angle: 0.0, at: [0.0, 0.0]});
scene_object("f2", "fastener", "fastener", #{angle: 90.0, at: [162.5, 137.5]});
scene_object("tube1", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("tube2", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_init("in", ["tube1", "tray"]);
scene_init("in", ["tube2", "tray"]);
scene_init("empty", ["f1"]);
scene_init("empty", ["f2"]);
scene_goal("corner90", ["tube1", "tube2"]);

// ---- actions: one function per action schema, from its `do` block ----

// PickAndPlace(r: robot, c: container, f: fastener, t: tube) — its do block at <std::welding>:55
fn PickAndPlace(r, c, f, t) {
    open(r, f);
    pick_and_place(r, c, f, t);
    close(r, f);
}

// WeldCorner90(r: robot, a: tube, b: tube, fa: fastener, fb: fastener) — its do block at <std::welding>:67
fn WeldCorner90(r, a, b, fa, fb) {
    weld(r, a, b);
}

// WeldTee(r: robot, a: tube, b: tube, fa: fastener, fb: fastener) — its do block at <std::welding>:77
fn WeldTee(r, a, b, fa, fb) {
    weld(r, a, b);
}

// WeldButt(r: robot, a: tube, b: tube, fa: fastener, fb: fastener) — its do block at <std::welding>:87
fn WeldButt(r, a, b, fa, fb) {
    weld(r, a, b);
}

// ---- objects ----
let arm = object("arm");
let tray = object("tray");
let f1 = object("f1");
let f2 = object("f2");
let tube1 = object("tube1");
let tube2 = object("tube2");

// ---- plan: 3 steps ----

// step 1 of 3: PickAndPlace(arm, tray, f1, tube1)
begin_step(1);
PickAndPlace(arm, tray, f1, tube1);
end_step(1);

// step 2 of 3: PickAndPlace(arm, tray, f2, tube2)
begin_step(2);
PickAndPlace(arm, tray, f2, tube2);
end_step(2);

// step 3 of 3: WeldCorner90(arm, tube1, tube2, f1, f2)
begin_step(3);
WeldCorner90(arm, tube1, tube2, f1, f2);
end_step(3);
