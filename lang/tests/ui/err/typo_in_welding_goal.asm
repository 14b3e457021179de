// A new user's typo: the output names the line, the column, the name and the likely one.
use std::welding;

problem corner: welding {
    objects {
        arm: robot;
        tray: container;
        fa, fb: fastener;
        a, b: tube;
    }
    init {
        in(a, tray), in(b, tray);
        empty(fa), empty(fb);
        reach(arm, tray), reach(arm, fa), reach(arm, fb);
        corner90_at(fa, fb);
    }
    goal { coner90(a, b); }
}
