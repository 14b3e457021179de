domain d {
    type t: thingy;
    pred p(t);
    action A(x: t) { eff p(x); }
}
problem x: d { objects { a: t; } goal { p(a); } }
