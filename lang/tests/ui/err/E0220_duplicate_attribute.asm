use test::cell;

problem p: cell {
    objects { r: robot { reach: 1, reach: 2 }; }
}
