// Geometry-derived version of butt.asm (no reach or joint facts written): A butt joint: two tubes end to end on one axis.
use std::welding;

problem butt: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        f1: fastener { at: [-150, 0], angle: 0 };
        f2: fastener { at: [150, 0], angle: 0 };
        left, right: tube { length: 300, diameter: 25 };
    }
    init {
        in(left, tray), in(right, tray);
        empty(f1), empty(f2);
    }
    goal {
        butt(left, right);
    }
}
