// Five independent mistakes, five diagnostics; checking goes on over the rest.
domain d {
    type t, u;
    pred p(t) ;;
    pred q(t u);
    action A(x: t) {
        pre p(x) q(x);
        eff p(x);
    }
    action B(x t) { eff p(x); }
}
problem x: d {
    objects { a: t; b u; }
    init { p(a) }
    goal { p(a); }
}
