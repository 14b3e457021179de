// Geometry-derived version of frame.asm (no reach or joint facts written): A square frame of four tubes, 325 mm outside, welded at four 90° corners (pinwheel layout).
use std::welding;

problem frame: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        f_bottom: fastener { at: [-12.5, -150], angle: 0 };
        f_right:  fastener { at: [150, -12.5], angle: 90 };
        f_top:    fastener { at: [12.5, 150], angle: 0 };
        f_left:   fastener { at: [-150, 12.5], angle: 90 };
        bottom, right, top, left: tube { length: 300, diameter: 25 };
    }
    init {
        in(bottom, tray), in(right, tray), in(top, tray), in(left, tray);
        empty(f_bottom), empty(f_right), empty(f_top), empty(f_left);
    }
    goal {
        corner90(bottom, right), corner90(right, top);
        corner90(top, left), corner90(left, bottom);
    }
}
