// An unknown predicate and an unknown argument in one atom: reported in the order written.
domain d {
    type spot;
    pred done(spot);
    pred seen(spot);
    action Visit(s: spot) {
        pre sen(t);
        eff done(s);
    }
}
problem p: d { objects { a: spot; } goal { done(a); } }
