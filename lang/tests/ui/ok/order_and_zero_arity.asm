// The problem may come before its domain, names may be used before they are declared,
// predicates may take no arguments, and `object` accepts every object.
problem p: d {
    objects { a: thing; b: other; }
    init { ready(); tagged(b); }
    goal { !ready(); seen(a); }
}

domain d {
    action Look(x: object) {
        pre ready();
        eff seen(x), !ready();
    }
    action Tag(y: other) {
        pre tagged(y);
        eff tagged(y);
    }
    pred seen(object);
    pred tagged(other);
    pred ready();
    type thing, other: thing;
}
