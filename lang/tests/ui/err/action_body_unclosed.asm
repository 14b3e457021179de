domain d {
    type t;
    pred p(t);
    action A(x: t) {
        eff p(x);

    action B(y: t) { eff !p(y); }
}
problem x: d { objects { a: t; } goal { p(a); } }
