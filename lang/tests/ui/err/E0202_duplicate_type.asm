domain d {
    type t, u;
    type t;
    type object;
    pred p(t, u);
    action A(x: t, y: u) { eff p(x, y); }
}
problem x: d { objects { a: t; b: u; } goal { p(a, b); } }
