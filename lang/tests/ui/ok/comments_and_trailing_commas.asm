/* A block comment /* nested */ before everything. */
use test::cell; // a line comment

problem p: cell {
    objects {
        r: robot { base: [0, 0,], reach: 1e3, };
        a: place;
        s: slot;
        x: part;
    }
    init { at(x, a,), free(s),; }
    goal { at(x, s); }
}
