// Geometry-derived version of tee.asm (no reach or joint facts written): A T joint: the end of the stem meets the middle of the bar.
use std::welding;

problem tee: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        f_stem: fastener { at: [0, 162.5], angle: 90 };
        f_bar: fastener { at: [0, 0], angle: 0 };
        stem: tube { length: 300, diameter: 25 };
        bar: tube { length: 400, diameter: 25 };
    }
    init {
        in(stem, tray), in(bar, tray);
        empty(f_stem), empty(f_bar);
    }
    goal {
        tee(stem, bar);
    }
}
