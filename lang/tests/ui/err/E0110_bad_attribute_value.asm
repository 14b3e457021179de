use test::cell;

problem p: cell {
    objects {
        r: robot { base: [0, zero], reach: 5 };
        x: part { length: 3 };
    }
    goal { }
}
