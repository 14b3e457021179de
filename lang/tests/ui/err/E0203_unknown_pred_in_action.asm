domain d {
    type t;
    pred ready(t);
    pred done(t);
    action A(x: t) { pre raedy(x); eff done(x); }
}
problem x: d { objects { a: t; } init { ready(a); } goal { done(a); } }
