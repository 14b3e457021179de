// The real std::welding prelude, with its geometry table.
use std::welding;

problem one: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        fa: fastener { at: [0, 0], angle: 0 };
        fb: fastener { at: [150, 0], angle: 90 };
        a, b: tube { length: 300, diameter: 25 };
    }
    init {
        in(a, tray), in(b, tray);
        empty(fa), empty(fb);
        reach(arm, tray), reach(arm, fa), reach(arm, fb);
        corner90_at(fa, fb);
    }
    goal { corner90(a, b); }
}
