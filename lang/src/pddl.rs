//! PDDL in and out: read a STRIPS domain and problem into the checked `model`, and write a
//! model back as PDDL. Shares `Diagnostic` and `Span` with the `.asm` front end.
