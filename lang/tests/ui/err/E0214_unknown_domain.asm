domain kitchen { type t; pred p(t); action A(x: t) { eff p(x); } }
problem x: kichen { objects { a: t; } goal { p(a); } }
