// Geometry-derived version of corner.asm (no reach or joint facts written): One 90° corner: two tubes from a tray, clamped and welded end to end.
use std::welding;

problem corner: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        f1: fastener { at: [0, 0], angle: 0 };
        f2: fastener { at: [162.5, 137.5], angle: 90 };
        tube1, tube2: tube { length: 300, diameter: 25 };
    }
    init {
        in(tube1, tray), in(tube2, tray);
        empty(f1), empty(f2);
    }
    goal {
        corner90(tube1, tube2);
    }
}
