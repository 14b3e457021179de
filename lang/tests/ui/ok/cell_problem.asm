// A problem over the tiny test prelude, with attributes.
use test::cell;

problem p: cell {
    objects {
        arm: robot { base: [0, 0], reach: 500 };
        bin: place { at: [10, 10] };
        s1, s2: slot { at: [1, 2], angle: 90 };
        bolt: part { length: 12.5 };
    }
    init {
        at(bolt, bin);
        free(s1), free(s2);
    }
    goal {
        at(bolt, s1);
        !at(bolt, bin);
    }
}
