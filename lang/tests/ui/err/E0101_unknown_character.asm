use test::cell;

problem p: cell {
    objects { r: robot; x: part$; }
    goal { }
}
