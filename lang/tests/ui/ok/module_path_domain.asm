// The domain can be named by its module path instead of a `use`.
problem p: test::cell {
    objects { r: robot; x: part; a: place; s: slot; }
    init { at(x, a); free(s); }
    goal { at(x, s); }
}
