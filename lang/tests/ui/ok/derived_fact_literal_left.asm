// W0230 against a literal names the requirement, also when the literal is written first.
domain cell {
    type spot;
    pred high(spot);
    pred done(spot);
    derive high(s: spot) when 50 <= s.at.y;
    action Visit(s: spot) {
        pre high(s);
        eff done(s);
    }
}

problem p: cell {
    objects {
        s1: spot { at: [0, 20] };
    }
    init { high(s1); }
    goal { done(s1); }
}
