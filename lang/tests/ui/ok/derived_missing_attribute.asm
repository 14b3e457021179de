// A fastener with geometry but no `angle`: nothing is derived about it (a warning says so).
use std::welding;

problem partial: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        f1: fastener { at: [0, 0] };
        t1: tube { length: 300, diameter: 25 };
    }
    init {
        in(t1, tray);
        empty(f1);
    }
    goal { in(t1, f1); }
}
