// Warnings do not stop the program: unused predicate and parameter, an object no action can
// take, a fact and a goal listed twice, a `use` given twice.
use test::cell;
use test::cell;

domain d {
    type t, lonely;
    pred p(t);
    pred never(t);
    action A(x: t, y: t, _z: t) {
        eff p(x);
    }
}

problem q: d {
    objects { a: t; alone: lonely; }
    init { p(a); p(a); }
    goal { p(a); p(a); }
}
