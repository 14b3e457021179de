// A function that is not built in.
domain cell {
    type robot, spot;
    pred done(spot);
    action Visit(r: robot, s: spot) {
        pre distanse(r.base, s.at) <= r.reach;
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
