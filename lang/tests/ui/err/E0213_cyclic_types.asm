domain d {
    type a: c, b: a, c: b;
    type self: self;
    pred p(a);
    action A(x: a) { eff p(x); }
}
problem x: d { objects { o: a; } goal { p(o); } }
