use test::cell;

problem p: cell {
    objects {
        r: robot { base: 5, reach: [1, 2] };
        s: slot { at: [1, 2, 3] };
        x: part { length: [3] };
    }
}
