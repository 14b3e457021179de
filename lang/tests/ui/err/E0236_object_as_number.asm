// An object where a number is needed, and a predicate inside an expression.
domain cell {
    type robot, spot;
    pred done(spot);
    pred near(robot, spot);
    action Visit(r: robot, s: spot) {
        pre r < 500, near(r, s) or s.at.x > 0;
        eff done(s);
    }
}

problem p: cell {
    objects {
        arm: robot { base: [0, 0], reach: 500 };
        s1: spot { at: [100, 0] };
    }
    init { near(arm, s1); }
    goal { done(s1); }
}
