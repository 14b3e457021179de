domain d {
    type t;
    pred p(t);
    pred q(t, t);
    action A(x: t, y: t) { pre p(z), x != w; eff q(x, yy); }
}
problem x: d { objects { a: t; } goal { p(a); } }
