use test::cell;

problem p: cell {
    objects { r: robot; x: part; a: place; s: slot; }
    init { at(r, a); free(a); }
    goal { at(x, s); }
}
