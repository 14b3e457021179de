// Division by a constant zero.
domain cell {
    type robot, spot;
    pred done(spot);
    action Visit(r: robot, s: spot) {
        pre norm(s.at) / (2 - 2) < r.reach;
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
