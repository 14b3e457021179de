use test::cell;

problem p: cell {
    objects {
        r: robot;
        a, b, a: place;
        r: part;
    }
}
