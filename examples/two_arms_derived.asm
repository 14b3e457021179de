// Geometry-derived version of two_arms.asm (no reach or joint facts written): two arms, two
// frames, each arm reaching only its own tray and fixture, so a good plan runs both frames in
// parallel (8 steps, not 16). two_arms.asm states that reach by hand; here the geometry must
// say it, so the cell is two_arms.asm's spread 150 mm further apart on each side: at the
// original spacing the west arm's 800 mm reach covers the east fixture (615 mm away), the
// planner may give it east's welds, and the sandbox then finds the two forearms colliding.
// Now the nearest fastener of the other side is 839 mm from each base; the far tray slots
// still lie 763 mm from their own.
use std::welding;

problem two_arms: welding {
    objects {
        west: robot { base: [-450, -450], reach: 800 };
        east: robot { base: [450, -450], reach: 800 };
        tray_w: container { at: [-600, 250] };
        tray_e: container { at: [600, 250] };
        wb: fastener { at: [-412.5, -150], angle: 0 };
        wr: fastener { at: [-250, -12.5], angle: 90 };
        wt: fastener { at: [-387.5, 150], angle: 0 };
        wl: fastener { at: [-550, 12.5], angle: 90 };
        eb: fastener { at: [387.5, -150], angle: 0 };
        er: fastener { at: [550, -12.5], angle: 90 };
        et: fastener { at: [412.5, 150], angle: 0 };
        el: fastener { at: [250, 12.5], angle: 90 };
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
