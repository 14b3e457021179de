domain d {
    type t;
    pred goal(t);
    pred p(t);
    action A(x: t) { eff p(x); }
}
problem x: d { objects { a: t; } goal { p(a); } }
