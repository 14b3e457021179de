domain d {
    type t;
    pred p(t);
    action A(x: t) {
        eff p(x);
        do call(x);
    }
}
problem x: d { objects { a: t; } goal { p(a); } }
