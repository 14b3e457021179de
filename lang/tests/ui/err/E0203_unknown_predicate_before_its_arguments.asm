// An unknown predicate and an unknown argument in one atom: reported in the order written; the
// predicate suggested for the typo gets no "never used" warning on top.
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
