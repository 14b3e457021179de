use test::cell;

problem p: cell {
    objects { r: robot; x: part; a: place; s: slot; }
    init { at(x); free(s, s); }
    goal { at(x, s, a); }
}
