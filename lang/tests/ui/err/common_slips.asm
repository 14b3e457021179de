// Slips a newcomer makes: `=` for `:`, a missing `;` before `}`, a missing comma between
// arguments and between atoms.
use test::cell;

problem p: cell {
    objects {
        r: robot { reach = 5 };
        x: part
    }
    init { at(x r); }
    goal { at(x, r) at(x, r); }
}
