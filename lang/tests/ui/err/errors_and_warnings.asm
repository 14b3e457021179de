domain d {
    type t;
    pred p(t);
    pred unused(t);
    action A(x: t) { eff p(x); }
}
problem x: d { objects { a: t; } goal { p(b); } }
