domain d {
    type t, u;
    pred p(t, u);
    action A(x: t, y: u) { pre x != y; eff p(x, y); }
    action B(x: t, y: u) { pre x == y; eff p(x, y); }
}
problem x: d { objects { a: t; b: u; } goal { p(a, b); } }
