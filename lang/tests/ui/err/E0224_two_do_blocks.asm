domain d {
    type t;
    pred p(t);
    action A(x: t) {
        eff p(x);
        do { one(x); }
        do { two(x); }
    }
}
problem x: d { objects { a: t; } goal { p(a); } }
