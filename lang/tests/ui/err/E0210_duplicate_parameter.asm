domain d {
    type t;
    pred p(t, t);
    action A(x: t, x: t) { eff p(x, x); }
}
problem x: d { objects { a: t; } goal { p(a, a); } }
