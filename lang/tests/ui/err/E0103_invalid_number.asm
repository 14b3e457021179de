use test::cell;

problem p: cell {
    objects { r: robot { reach: 12mm, base: [1.2.3, 0] }; }
}
