// std::welding — the standard welding-cell domain (shipped inside asmplan).
// Its interface (names, parameter order, meaning) is fixed by the language contract;
// the `do` blocks are the generic-level robot program of each action.

domain welding {
    type robot, place, tube;
    type container: place, fastener: place;

    pred in(tube, place);
    pred empty(fastener);
    pred reach(robot, place);
    pred corner90_at(fastener, fastener);
    pred tee_at(fastener, fastener);
    pred butt_at(fastener, fastener);
    pred corner90(tube, tube);
    pred tee(tube, tube);
    pred butt(tube, tube);

    // Take tube t from container c and clamp it in the empty fastener f.
    action PickAndPlace(r: robot, c: container, f: fastener, t: tube) {
        uses r;
        pre reach(r, c), reach(r, f), in(t, c), empty(f);
        eff !in(t, c), in(t, f), !empty(f);
        do {
            open(r, f);
            pick_and_place(r, c, f, t);
            close(r, f);
        }
    }

    // Weld the tubes clamped in fa and fb into a 90° corner.
    action WeldCorner90(r: robot, a: tube, b: tube, fa: fastener, fb: fastener) {
        uses r;
        pre corner90_at(fa, fb), in(a, fa), in(b, fb), reach(r, fa), reach(r, fb);
        eff corner90(a, b);
        do {
            weld(r, a, b);
        }
    }

    // Weld the end of the tube in fa to the side of the tube in fb.
    action WeldTee(r: robot, a: tube, b: tube, fa: fastener, fb: fastener) {
        uses r;
        pre tee_at(fa, fb), in(a, fa), in(b, fb), reach(r, fa), reach(r, fb);
        eff tee(a, b);
        do {
            weld(r, a, b);
        }
    }

    // Weld the tubes in fa and fb end to end on one axis.
    action WeldButt(r: robot, a: tube, b: tube, fa: fastener, fb: fastener) {
        uses r;
        pre butt_at(fa, fb), in(a, fa), in(b, fb), reach(r, fa), reach(r, fb);
        eff butt(a, b);
        do {
            weld(r, a, b);
        }
    }
}
