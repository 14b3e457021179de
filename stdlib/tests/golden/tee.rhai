// Robot program for problem `tee` (domain `welding`), lowered by asmplan 0.1.0 from examples/tee.asm.
// Plan: 3 steps, 3 actions, found by the ff planner. Robot: arm.
// Engine: asmplan's sandboxed Rhai (no files, modules or eval); the robot API is docs/robot-api.md.
// Run it with `asmplan exec FILE.rhai --dry-run`. Change the .asm file and lower again rather than edit this.

// ---- scene: the cell this program was lowered for (read by `asmplan exec`) ----
scene_object("arm", "robot", "robot", #{base: [0.0, -450.0], reach: 900.0});
scene_object("tray", "container", "container", #{at: [-400.0, 250.0]});
scene_object("f_stem", "fastener", "fastener", #{angle: 90.0, at: [0.0, 162.5]});
scene_object("f_bar", "fastener", "fastener", #{angle: 0.0, at: [0.0, 0.0]});
scene_object("stem", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("bar", "tube", "tube", #{diameter: 25.0, length: 400.0});
scene_init("in", ["stem", "tray"]);
scene_init("in", ["bar", "tray"]);
scene_init("empty", ["f_stem"]);
scene_init("empty", ["f_bar"]);
scene_init("reach", ["arm", "tray"]);
scene_init("reach", ["arm", "f_stem"]);
scene_init("reach", ["arm", "f_bar"]);
scene_init("tee_at", ["f_stem", "f_bar"]);
scene_goal("tee", ["stem", "bar"]);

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
let f_stem = object("f_stem");
let f_bar = object("f_bar");
let stem = object("stem");
let bar = object("bar");

// ---- plan: 3 steps ----

// step 1 of 3: PickAndPlace(arm, tray, f_stem, stem)
begin_step(1);
PickAndPlace(arm, tray, f_stem, stem);
end_step(1);

// step 2 of 3: PickAndPlace(arm, tray, f_bar, bar)
begin_step(2);
PickAndPlace(arm, tray, f_bar, bar);
end_step(2);

// step 3 of 3: WeldTee(arm, stem, bar, f_stem, f_bar)
begin_step(3);
WeldTee(arm, stem, bar, f_stem, f_bar);
end_step(3);
