// Größe, Schweißnaht, 焊接 — non-ASCII text before the mistake.
use test::cell;

problem p: cell {
    objects { rôbot_ü: robot; teil_ß: part; ablage: place; s: slot; }
    init { at(teil_ß, ablage); free(s); }
    goal { at(teil_ß, schlitz); }
}
