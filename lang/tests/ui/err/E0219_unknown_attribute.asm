use test::cell;

problem p: cell {
    objects {
        r: robot { bsae: [0, 0] };
        x: part { lenght: 10, angle: 5 };
    }
}
