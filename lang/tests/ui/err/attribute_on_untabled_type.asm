use std::welding;

problem p: welding {
    objects {
        spot: place { at: [0, 0] };
        arm: robot { base: [0, 0], reach: 100, colour: 3 };
    }
}
