use test::cell;

domain cell { type t; pred p(t); action A(x: t) { eff p(x); } }
problem x: cell { objects { a: robot; } }
