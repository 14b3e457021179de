import sys
# The hostile inputs of docs/benchmarks.md ("Front end under hostile input"): run in an empty directory,
# then copy tests/pddl/gripper/domain.pddl there and run run.sh BINARY.
for scale in (10, 100, 1000):
    open(f"errors-{scale}.asm","w").write("domain d { type t; " + "pred 1; "*(20*scale) + "}")
    s = "domain d { type t; "; pad = "x"*90
    parts=[s]; n=len(s)
    while n < 10000*scale:
        p=f"pred p{n}(u); /*{pad}*/ "; parts.append(p); n+=len(p)
    parts.append("}"); open(f"longline-{scale}.asm","w").write("".join(parts))
    n=40*scale
    c=["domain d {\n    type t0;\n"]+[f"    type t{i}: t{i-1};\n" for i in range(1,n)]
    c.append(f"    pred p(t0);\n    action A(x: t{n-1}) {{ pre p(x); eff !p(x); }}\n}}\nproblem q: d {{ objects {{ a: t{n-1}; }} init {{ p(a); }} goal {{ !p(a); }} }}\n")
    open(f"chain-{scale}.asm","w").write("".join(c))
    n=4*scale
    open(f"cycle-{scale}.asm","w").write("domain d {\n"+"".join(f"    type c{i}: c{(i+1)%n};\n" for i in range(n))+"}\nproblem q: d { }\n")
    open(f"closers-{scale}.pddl","w").write(")"*(100*scale))
