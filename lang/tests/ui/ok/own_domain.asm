// A domain of the file's own, with subtypes, `!=`, `==` and a `do` block with braces and strings.
domain shop {
    type agent, spot;
    type shelf: spot, bench: shelf;
    type item;

    pred on(item, spot);
    pred holding(agent, item);
    pred handfree(agent);

    action Take(a: agent, i: item, s: spot) {
        uses a;
        pre on(i, s), handfree(a);
        eff !on(i, s), holding(a, i), !handfree(a);
        do {
            if true { log("take {"); }
            /* } in a comment */
            pick(a, i);
        }
    }

    action Put(a: agent, i: item, s: spot, t: spot) {
        uses a;
        pre holding(a, i), s != t, t == t;
        eff !holding(a, i), on(i, t), handfree(a);
        do { place(a, i, s, t); }
    }
}

problem tidy: shop {
    objects {
        me: agent;
        b1: bench;
        top: shelf;
        cup: item;
    }
    init { on(cup, b1); handfree(me); }
    goal { on(cup, top); }
}
