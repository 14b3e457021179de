// A derived predicate must be static: no action may change it.
domain cell {
    type robot, spot;
    pred near(robot, spot);
    pred done(spot);
    derive near(r: robot, s: spot) when distance(r.base, s.at) <= r.reach;
    action Visit(r: robot, s: spot) {
        pre near(r, s);
        eff done(s), !near(r, s);
    }
}

problem p: cell {
    objects {
        arm: robot { base: [0, 0], reach: 500 };
        s1: spot { at: [100, 0] };
    }
    goal { done(s1); }
}
