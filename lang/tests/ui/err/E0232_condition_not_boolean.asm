// A number where a condition is needed, a tolerance on vectors, a missing component.
domain cell {
    type robot, spot;
    pred done(spot);
    action Visit(r: robot, s: spot) {
        pre r.reach - 100, s.at == r.base within 1, s.at.z > 0, s.at[2] > 0;
        eff done(s);
    }
}

problem p: cell {
    objects {
        arm: robot { base: [0, 0], reach: 500 };
        s1: spot { at: [100, 0] };
    }
    goal { done(s1); }
}
