// A hand-written fact that the geometry contradicts is kept, with a warning giving the numbers.
use std::welding;

problem far: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        f1: fastener { at: [1500, 0], angle: 0 };
        f2: fastener { at: [0, 0], angle: 0 };
        t1, t2: tube { length: 300, diameter: 25 };
    }
    init {
        in(t1, tray), in(t2, tray);
        empty(f1), empty(f2);
        reach(arm, f1);
        corner90_at(f1, f2);
    }
    goal { in(t1, f1); }
}
