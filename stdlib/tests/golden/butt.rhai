// Robot program for problem `butt` (domain `welding`), lowered by asmplan 0.1.0 from examples/butt.asm.
// Plan: 3 steps, 3 actions, found by the ff planner. Robot: arm.
// Engine: asmplan's sandboxed Rhai (no files, modules or eval); the robot API is docs/robot-api.md.
// Run it with `asmplan exec FILE.rhai --dry-run`. Change the .asm file and lower again rather than edit this.

// ---- scene: the cell this program was lowered for (read by `asmplan exec`) ----
scene_object("arm", "robot", "robot", #{base: [0.0, -450.0], reach: 900.0});
scene_object("tray", "container", "container", #{at: [-400.0, 250.0]});
scene_object("f1", "fastener", "fastener", #{angle: 0.0, at: [-150.0, 0.0]});
scene_object("f2", "fastener", "fastener", #{angle: 0.0, at: [150.0, 0.0]});
scene_object("left", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("right", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_init("in", ["left", "tray"]);
scene_init("in", ["right", "tray"]);
scene_init("empty", ["f1"]);
scene_init("empty", ["f2"]);
scene_init("reach", ["arm", "tray"]);
scene_init("reach", ["arm", "f1"]);
scene_init("reach", ["arm", "f2"]);
scene_init("butt_at", ["f1", "f2"]);
scene_goal("butt", ["left", "right"]);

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
let left = object("left");
let right = object("right");

// ---- plan: 3 steps ----

// step 1 of 3: PickAndPlace(arm, tray, f1, left)
begin_step(1);
PickAndPlace(arm, tray, f1, left);
end_step(1);

// step 2 of 3: PickAndPlace(arm, tray, f2, right)
begin_step(2);
PickAndPlace(arm, tray, f2, right);
end_step(2);

// step 3 of 3: WeldButt(arm, left, right, f1, f2)
begin_step(3);
WeldButt(arm, left, right, f1, f2);
end_step(3);
