domain d { type t; pred p(t); }
}
problem x: d { objects { a: t; } goal { p(a); } }
