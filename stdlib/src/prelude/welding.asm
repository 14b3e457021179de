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

    // The static facts, derived from the geometry (millimetres, degrees) when the objects have
    // it; facts written by hand are kept as well (a warning says when one contradicts these).
    // The same formulas as stdlib's geometry module, which the sandbox uses too.
    // A tube clamped in fastener f lies centred on f.at along dir(f.angle).

    // A robot reaches a place whose centre lies within its reach of its base.
    derive reach(r: robot, p: place) when distance(r.base, p.at) <= r.reach;

    // 90° corner: the axes are square; the end of the tube in fa lies against the side of the
    // tube in fb (its end face one radius of b from b's axis), and the outer side of a is flush
    // with the end of b (some tubes of the cell fit so).
    derive corner90_at(fa: fastener, fb: fastener) for a: tube, b: tube when
        angle_diff(fa.angle, fb.angle) == 90 within 5,
        abs(cross(dir(fb.angle), fa.at - fb.at)) - a.length / 2 * abs(cross(dir(fb.angle), dir(fa.angle)))
            == b.diameter / 2 within 3,
        abs(dot(dir(fb.angle), fa.at - fb.at)) + a.diameter / 2 == b.length / 2 within 3;

    // T joint: as a corner, but the end of a meets b clear of b's ends.
    derive tee_at(fa: fastener, fb: fastener) for a: tube, b: tube when
        angle_diff(fa.angle, fb.angle) == 90 within 5,
        abs(cross(dir(fb.angle), fa.at - fb.at)) - a.length / 2 * abs(cross(dir(fb.angle), dir(fa.angle)))
            == b.diameter / 2 within 3,
        abs(dot(dir(fb.angle), fa.at - fb.at)) + a.diameter / 2 < b.length / 2 - 3;

    // Butt joint: the axes are parallel and on one line, and the ends touch.
    derive butt_at(fa: fastener, fb: fastener) for a: tube, b: tube when
        min(angle_diff(fa.angle, fb.angle), 180 - angle_diff(fa.angle, fb.angle)) <= 5,
        abs(cross(dir(fa.angle), fb.at - fa.at)) <= 3,
        abs(dot(dir(fa.angle), fb.at - fa.at)) == (a.length + b.length) / 2 within 3;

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
