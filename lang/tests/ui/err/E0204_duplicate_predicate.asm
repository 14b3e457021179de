domain d {
    type t;
    pred p(t);
    pred p(t, t);
    action A(x: t) { eff p(x); }
}
problem x: d { objects { a: t; } goal { p(a); } }
