// An attribute that no object of the parameter's type has.
domain cell {
    type robot, spot;
    pred done(spot);
    action Visit(r: robot, s: spot) {
        pre distance(r.base, s.at) <= r.raech;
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
