domain d {
    type t;
    pred p(t];
    pred q(t);
}
problem x: d { objects { a: t; } goal { q(a); } }
