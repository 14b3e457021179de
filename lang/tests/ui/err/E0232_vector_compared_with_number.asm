// A vector compared with a number: a point is not a distance.
domain cell {
    type robot, spot;
    pred done(spot);
    action Visit(r: robot, s: spot) {
        pre s.at - r.base <= r.reach;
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
