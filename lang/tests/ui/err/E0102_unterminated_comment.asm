use test::cell;

problem p: cell {
    objects { r: robot; }
}
/* this comment never ends
