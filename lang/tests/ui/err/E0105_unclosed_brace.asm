use test::cell;

problem p: cell {
    objects { r: robot; }
    goal {
