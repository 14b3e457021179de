use test::cell;

problem p: cell {
    objects { r: robot; x: part; a: place; s: slot; }
    init { at(x, a), !free(s); }
    goal { at(x, s); }
}
