// Robot program for problem `frame` (domain `welding`), lowered by asmplan 0.1.0 from examples/frame.asm.
// Plan: 8 steps, 8 actions, found by the ff planner. Robot: arm.
// Engine: asmplan's sandboxed Rhai (no files, modules or eval); the robot API is docs/robot-api.md.
// Run it with `asmplan exec FILE.rhai --dry-run`. Change the .asm file and lower again rather than edit this.

// ---- scene: the cell this program was lowered for (read by `asmplan exec`) ----
scene_object("arm", "robot", "robot", #{base: [0.0, -450.0], reach: 900.0});
scene_object("tray", "container", "container", #{at: [-400.0, 250.0]});
scene_object("f_bottom", "fastener", "fastener", #{angle: 0.0, at: [-12.5, -150.0]});
scene_object("f_right", "fastener", "fastener", #{angle: 90.0, at: [150.0, -12.5]});
scene_object("f_top", "fastener", "fastener", #{angle: 0.0, at: [12.5, 150.0]});
scene_object("f_left", "fastener", "fastener", #{angle: 90.0, at: [-150.0, 12.5]});
scene_object("bottom", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("right", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("top", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("left", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_init("in", ["bottom", "tray"]);
scene_init("in", ["right", "tray"]);
scene_init("in", ["top", "tray"]);
scene_init("in", ["left", "tray"]);
scene_init("empty", ["f_bottom"]);
scene_init("empty", ["f_right"]);
scene_init("empty", ["f_top"]);
scene_init("empty", ["f_left"]);
scene_init("reach", ["arm", "tray"]);
scene_init("reach", ["arm", "f_bottom"]);
scene_init("reach", ["arm", "f_right"]);
scene_init("reach", ["arm", "f_top"]);
scene_init("reach", ["arm", "f_left"]);
scene_init("corner90_at", ["f_bottom", "f_right"]);
scene_init("corner90_at", ["f_right", "f_top"]);
scene_init("corner90_at", ["f_top", "f_left"]);
scene_init("corner90_at", ["f_left", "f_bottom"]);
scene_goal("corner90", ["bottom", "right"]);
scene_goal("corner90", ["right", "top"]);
scene_goal("corner90", ["top", "left"]);
scene_goal("corner90", ["left", "bottom"]);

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
let f_bottom = object("f_bottom");
let f_right = object("f_right");
let f_top = object("f_top");
let f_left = object("f_left");
let bottom = object("bottom");
let right = object("right");
let top = object("top");
let left = object("left");

// ---- plan: 8 steps ----

// step 1 of 8: PickAndPlace(arm, tray, f_bottom, bottom)
begin_step(1);
PickAndPlace(arm, tray, f_bottom, bottom);
end_step(1);

// step 2 of 8: PickAndPlace(arm, tray, f_right, right)
begin_step(2);
PickAndPlace(arm, tray, f_right, right);
end_step(2);

// step 3 of 8: PickAndPlace(arm, tray, f_top, top)
begin_step(3);
PickAndPlace(arm, tray, f_top, top);
end_step(3);

// step 4 of 8: PickAndPlace(arm, tray, f_left, left)
begin_step(4);
PickAndPlace(arm, tray, f_left, left);
end_step(4);

// step 5 of 8: WeldCorner90(arm, bottom, right, f_bottom, f_right)
begin_step(5);
WeldCorner90(arm, bottom, right, f_bottom, f_right);
end_step(5);

// step 6 of 8: WeldCorner90(arm, right, top, f_right, f_top)
begin_step(6);
WeldCorner90(arm, right, top, f_right, f_top);
end_step(6);

// step 7 of 8: WeldCorner90(arm, top, left, f_top, f_left)
begin_step(7);
WeldCorner90(arm, top, left, f_top, f_left);
end_step(7);

// step 8 of 8: WeldCorner90(arm, left, bottom, f_left, f_bottom)
begin_step(8);
WeldCorner90(arm, left, bottom, f_left, f_bottom);
end_step(8);
