// A syntax error does not stop the checker; names in the skipped statement are not reported.
use test::cell;

problem p: cell {
    objects {
        r robot;
        x: part;
        a: place;
    }
    init { at(x, a); }
    goal { at(x, r); at(y, a); }
}
