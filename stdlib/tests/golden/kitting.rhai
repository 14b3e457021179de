// Robot program for problem `kit` (domain `kitting`), lowered by asmplan 0.1.0 from examples/kitting.asm.
// Plan: 6 steps, 6 actions, found by the ff planner. Robot: arm.
// Engine: asmplan's sandboxed Rhai (no files, modules or eval); the robot API is docs/robot-api.md.
// Run it with `asmplan exec FILE.rhai --dry-run`. Change the .asm file and lower again rather than edit this.

// ---- scene: the cell this program was lowered for (read by `asmplan exec`) ----
scene_object("arm", "robot", "robot", #{});
scene_object("rack1", "rack", "other", #{});
scene_object("s1", "slot", "other", #{});
scene_object("s2", "slot", "other", #{});
scene_object("s3", "slot", "other", #{});
scene_object("c1", "clamp", "other", #{});
scene_object("c2", "clamp", "other", #{});
scene_object("c3", "clamp", "other", #{});
scene_init("on", ["c1", "rack1"]);
scene_init("on", ["c2", "rack1"]);
scene_init("on", ["c3", "rack1"]);
scene_init("vacant", ["s1"]);
scene_init("vacant", ["s2"]);
scene_init("vacant", ["s3"]);
scene_goal("on", ["c1", "s1"]);
scene_goal("on", ["c2", "s2"]);
scene_goal("on", ["c3", "s3"]);
scene_goal("closed", ["c1"]);
scene_goal("closed", ["c2"]);
scene_goal("closed", ["c3"]);

// ---- actions: one function per action schema, from its `do` block ----

// Mount(r: robot, from: rack, to: slot, c: clamp) — its do block at examples/kitting.asm:17
fn Mount(r, from, to, c) {
    pick_and_place(r, from, to, c);
    offset_x(c, 2.5);
}

// Lock(r: robot, s: slot, c: clamp) — its do block at examples/kitting.asm:27
fn Lock(r, s, c) {
    close(r, c);
}

// ---- objects ----
let arm = object("arm");
let rack1 = object("rack1");
let s1 = object("s1");
let s2 = object("s2");
let s3 = object("s3");
let c1 = object("c1");
let c2 = object("c2");
let c3 = object("c3");

// ---- plan: 6 steps ----

// step 1 of 6: Mount(arm, rack1, s1, c1)
begin_step(1);
Mount(arm, rack1, s1, c1);
end_step(1);

// step 2 of 6: Lock(arm, s1, c1)
begin_step(2);
Lock(arm, s1, c1);
end_step(2);

// step 3 of 6: Mount(arm, rack1, s2, c2)
begin_step(3);
Mount(arm, rack1, s2, c2);
end_step(3);

// step 4 of 6: Lock(arm, s2, c2)
begin_step(4);
Lock(arm, s2, c2);
end_step(4);

// step 5 of 6: Mount(arm, rack1, s3, c3)
begin_step(5);
Mount(arm, rack1, s3, c3);
end_step(5);

// step 6 of 6: Lock(arm, s3, c3)
begin_step(6);
Lock(arm, s3, c3);
end_step(6);
