use test::cell;

problem p: cell {
    objects { arm: robot; bolt: part; bin: place; s1: slot; }
    init { at(blot, bin); free(s1); }
    goal { at(bolt, s2); }
}
