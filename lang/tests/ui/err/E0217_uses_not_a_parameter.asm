domain d {
    type robot;
    pred busy(robot);
    action A(r: robot) { uses rr, arm; eff busy(r); }
}
problem x: d { objects { a: robot; } goal { busy(a); } }
