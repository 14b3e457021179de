// Numeric conditions and derived facts in a domain of one's own: every operator and function.
domain cell {
    type robot, spot;
    pred near(robot, spot);
    pred square(spot, spot);
    pred done(spot);
    derive near(r: robot, s: spot) when distance(r.base, s.at) <= r.reach;
    derive square(a: spot, b: spot) when angle_diff(a.angle, b.angle) == 90 within 0.5, a != b;
    action Visit(r: robot, s: spot, t: spot) {
        uses r;
        pre near(r, s), square(s, t), s.at.x >= 0 and s.at[1] > -1e3 or not (r.reach < 0),
            abs(cross(dir(s.angle), t.at - s.at)) + min(1, 2, 3) * max(0, -1) <= sqrt(4e6),
            dot(dir(t.angle), [1, 0]) < 1 + cos(0) - sin(90) + norm(r.base) / 2;
        eff done(s);
    }
}

problem p: cell {
    objects {
        arm: robot { base: [0, 0], reach: 500 };
        s1: spot { at: [100, 0], angle: 0 };
        s2: spot { at: [0, 100], angle: 450 };
    }
    goal { done(s1); }
}
