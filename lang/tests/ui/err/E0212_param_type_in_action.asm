domain d {
    type robot, place;
    type slot: place;
    pred free(slot);
    pred near(robot, place);
    action A(r: robot, p: place, s: slot) { pre free(p), near(r, s); eff !free(s); }
}
problem x: d { objects { a: robot; s: slot; } init { free(s); } goal { !free(s); } }
