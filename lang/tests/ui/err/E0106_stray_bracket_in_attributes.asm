use std::welding;

problem corner: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] ] };
        f1: fastener { at: [0, 0], angle: 0 };
        tube1: tube { length: 300, diameter: 25 };
    }
    init {
        in(tube1, tray);
        empty(f1);
        reach(arm, tray), reach(arm, f1);
    }
    goal {
        in(tube1, f1);
    }
}
