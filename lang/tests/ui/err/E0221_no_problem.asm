// Only a domain: nothing to plan.
domain d { type t; pred p(t); action A(x: t) { eff p(x); } }
