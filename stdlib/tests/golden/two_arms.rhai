// Robot program for problem `two_arms` (domain `welding`), lowered by asmplan 0.1.0 from examples/two_arms.asm.
// Plan: 8 steps, 16 actions, found by the ff planner. Robots: west, east (one track each per step).
// Engine: asmplan's sandboxed Rhai (no files, modules or eval); the robot API is docs/robot-api.md.
// Run it with `asmplan exec FILE.rhai --dry-run`. Change the .asm file and lower again rather than edit this.

// ---- scene: the cell this program was lowered for (read by `asmplan exec`) ----
scene_object("west", "robot", "robot", #{base: [-300.0, -450.0], reach: 800.0});
scene_object("east", "robot", "robot", #{base: [300.0, -450.0], reach: 800.0});
scene_object("tray_w", "container", "container", #{at: [-450.0, 250.0]});
scene_object("tray_e", "container", "container", #{at: [450.0, 250.0]});
scene_object("wb", "fastener", "fastener", #{angle: 0.0, at: [-262.5, -150.0]});
scene_object("wr", "fastener", "fastener", #{angle: 90.0, at: [-100.0, -12.5]});
scene_object("wt", "fastener", "fastener", #{angle: 0.0, at: [-237.5, 150.0]});
scene_object("wl", "fastener", "fastener", #{angle: 90.0, at: [-400.0, 12.5]});
scene_object("eb", "fastener", "fastener", #{angle: 0.0, at: [237.5, -150.0]});
scene_object("er", "fastener", "fastener", #{angle: 90.0, at: [400.0, -12.5]});
scene_object("et", "fastener", "fastener", #{angle: 0.0, at: [262.5, 150.0]});
scene_object("el", "fastener", "fastener", #{angle: 90.0, at: [100.0, 12.5]});
scene_object("w1", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("w2", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("w3", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("w4", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("e1", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("e2", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("e3", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_object("e4", "tube", "tube", #{diameter: 25.0, length: 300.0});
scene_init("in", ["w1", "tray_w"]);
scene_init("in", ["w2", "tray_w"]);
scene_init("in", ["w3", "tray_w"]);
scene_init("in", ["w4", "tray_w"]);
scene_init("in", ["e1", "tray_e"]);
scene_init("in", ["e2", "tray_e"]);
scene_init("in", ["e3", "tray_e"]);
scene_init("in", ["e4", "tray_e"]);
scene_init("empty", ["wb"]);
scene_init("empty", ["wr"]);
scene_init("empty", ["wt"]);
scene_init("empty", ["wl"]);
scene_init("empty", ["eb"]);
scene_init("empty", ["er"]);
scene_init("empty", ["et"]);
scene_init("empty", ["el"]);
scene_init("reach", ["west", "tray_w"]);
scene_init("reach", ["west", "wb"]);
scene_init("reach", ["west", "wr"]);
scene_init("reach", ["west", "wt"]);
scene_init("reach", ["west", "wl"]);
scene_init("reach", ["east", "tray_e"]);
scene_init("reach", ["east", "eb"]);
scene_init("reach", ["east", "er"]);
scene_init("reach", ["east", "et"]);
scene_init("reach", ["east", "el"]);
scene_init("corner90_at", ["wb", "wr"]);
scene_init("corner90_at", ["wr", "wt"]);
scene_init("corner90_at", ["wt", "wl"]);
scene_init("corner90_at", ["wl", "wb"]);
scene_init("corner90_at", ["eb", "er"]);
scene_init("corner90_at", ["er", "et"]);
scene_init("corner90_at", ["et", "el"]);
scene_init("corner90_at", ["el", "eb"]);
scene_goal("corner90", ["w1", "w2"]);
scene_goal("corner90", ["w2", "w3"]);
scene_goal("corner90", ["w3", "w4"]);
scene_goal("corner90", ["w4", "w1"]);
scene_goal("corner90", ["e1", "e2"]);
scene_goal("corner90", ["e2", "e3"]);
scene_goal("corner90", ["e3", "e4"]);
scene_goal("corner90", ["e4", "e1"]);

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
let west = object("west");
let east = object("east");
let tray_w = object("tray_w");
let tray_e = object("tray_e");
let wb = object("wb");
let wr = object("wr");
let wt = object("wt");
let wl = object("wl");
let eb = object("eb");
let er = object("er");
let et = object("et");
let el = object("el");
let w1 = object("w1");
let w2 = object("w2");
let w3 = object("w3");
let w4 = object("w4");
let e1 = object("e1");
let e2 = object("e2");
let e3 = object("e3");
let e4 = object("e4");

// ---- plan: 8 steps ----

// step 1 of 8 (2 tracks, may run concurrently): PickAndPlace(west, tray_w, wr, w1), PickAndPlace(east, tray_e, er, e1)
begin_step(1);
track(west);
PickAndPlace(west, tray_w, wr, w1);
track(east);
PickAndPlace(east, tray_e, er, e1);
end_step(1);

// step 2 of 8 (2 tracks, may run concurrently): PickAndPlace(west, tray_w, wt, w2), PickAndPlace(east, tray_e, et, e2)
begin_step(2);
track(west);
PickAndPlace(west, tray_w, wt, w2);
track(east);
PickAndPlace(east, tray_e, et, e2);
end_step(2);

// step 3 of 8 (2 tracks, may run concurrently): PickAndPlace(west, tray_w, wl, w3), PickAndPlace(east, tray_e, el, e3)
begin_step(3);
track(west);
PickAndPlace(west, tray_w, wl, w3);
track(east);
PickAndPlace(east, tray_e, el, e3);
end_step(3);

// step 4 of 8 (2 tracks, may run concurrently): PickAndPlace(west, tray_w, wb, w4), PickAndPlace(east, tray_e, eb, e4)
begin_step(4);
track(west);
PickAndPlace(west, tray_w, wb, w4);
track(east);
PickAndPlace(east, tray_e, eb, e4);
end_step(4);

// step 5 of 8 (2 tracks, may run concurrently): WeldCorner90(west, w1, w2, wr, wt), WeldCorner90(east, e1, e2, er, et)
begin_step(5);
track(west);
WeldCorner90(west, w1, w2, wr, wt);
track(east);
WeldCorner90(east, e1, e2, er, et);
end_step(5);

// step 6 of 8 (2 tracks, may run concurrently): WeldCorner90(west, w2, w3, wt, wl), WeldCorner90(east, e2, e3, et, el)
begin_step(6);
track(west);
WeldCorner90(west, w2, w3, wt, wl);
track(east);
WeldCorner90(east, e2, e3, et, el);
end_step(6);

// step 7 of 8 (2 tracks, may run concurrently): WeldCorner90(west, w3, w4, wl, wb), WeldCorner90(east, e3, e4, el, eb)
begin_step(7);
track(west);
WeldCorner90(west, w3, w4, wl, wb);
track(east);
WeldCorner90(east, e3, e4, el, eb);
end_step(7);

// step 8 of 8 (2 tracks, may run concurrently): WeldCorner90(west, w4, w1, wb, wr), WeldCorner90(east, e4, e1, eb, er)
begin_step(8);
track(west);
WeldCorner90(west, w4, w1, wb, wr);
track(east);
WeldCorner90(east, e4, e1, eb, er);
end_step(8);
