domain d {
    type t;
    pred p(t;
    pred q(t);
    action A(x: t) { eff q(x); }
}
problem x: d { objects { a: t; } goal { q(a); } }
