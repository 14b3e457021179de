// Two parts, one robot: move both parts into slots.
domain cell {
    type robot, place, part;
    type slot: place;              // a slot is a place

    pred at(part, place);
    pred free(slot);

    action Move(r: robot, p: part, from: place, to: slot) {
        uses r;                                  // one robot does one thing per step
        pre at(p, from), free(to), from != to;
        eff !at(p, from), at(p, to), !free(to);
        do { pick_and_place(r, from, to, p); }   // Rhai, run when the plan is executed
    }
}

problem tidy: cell {
    objects {
        arm: robot;
        bin: place;
        s1, s2: slot;
        a, b: part;
    }
    init {
        at(a, bin), at(b, bin);
        free(s1), free(s2);
    }
    goal {
        at(a, s1), at(b, s2);
    }
}
