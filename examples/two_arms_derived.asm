// Geometry-derived version of two_arms.asm (no reach or joint facts written): Two arms, two frames: each arm reaches only its own tray and fixture,
// so a good plan runs both frames in parallel (8 steps, not 16). Reach 800: the far tray
// slots lie 763 mm from each base (the sandbox checks reach at the real grip points).
use std::welding;

problem two_arms: welding {
    objects {
        west: robot { base: [-300, -450], reach: 800 };
        east: robot { base: [300, -450], reach: 800 };
        tray_w: container { at: [-450, 250] };
        tray_e: container { at: [450, 250] };
        wb: fastener { at: [-262.5, -150], angle: 0 };
        wr: fastener { at: [-100, -12.5], angle: 90 };
        wt: fastener { at: [-237.5, 150], angle: 0 };
        wl: fastener { at: [-400, 12.5], angle: 90 };
        eb: fastener { at: [237.5, -150], angle: 0 };
        er: fastener { at: [400, -12.5], angle: 90 };
        et: fastener { at: [262.5, 150], angle: 0 };
        el: fastener { at: [100, 12.5], angle: 90 };
        w1, w2, w3, w4, e1, e2, e3, e4: tube { length: 300, diameter: 25 };
    }
    init {
        in(w1, tray_w), in(w2, tray_w), in(w3, tray_w), in(w4, tray_w);
        in(e1, tray_e), in(e2, tray_e), in(e3, tray_e), in(e4, tray_e);
        empty(wb), empty(wr), empty(wt), empty(wl), empty(eb), empty(er), empty(et), empty(el);
    }
    goal {
        corner90(w1, w2), corner90(w2, w3), corner90(w3, w4), corner90(w4, w1);
        corner90(e1, e2), corner90(e2, e3), corner90(e3, e4), corner90(e4, e1);
    }
}
