#!/usr/bin/env python3
"""Step-optimal planning beside its peers, and plan lengths after post-processing
(docs/benchmarks.md, "SAT engine").

  python3 planner/benches/sat_compare.py optimal [--timeout S] [--only SUBSTR]
  python3 planner/benches/sat_compare.py lengths [--timeout S]

`optimal`: asmplan --optimal with --engine sat and --engine graphplan, and Fast Downward's
astar(lmcut()) (which minimises actions, not steps: on one-arm cells the two coincide), on the
welding series (genframes K, with one and two robots; the 30-goal tee/butt cell written below)
and on the IPC corpus in tests/pddl. `lengths`: asmplan's default plan (FF + post-processing)
beside lama-first, problem by problem, in actions.
Needs target/release/asmplan and the venv of planner/benches/compare.py (ASMPLAN_VENV)."""
import argparse, glob, os, re, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED = os.environ.get("ASMPLAN_SHARED", os.path.join(os.path.dirname(ROOT), "shared"))
VENV = os.environ.get("ASMPLAN_VENV", "/work/venv")
ASMPLAN = os.path.join(ROOT, "target", "release", "asmplan")


def fd_driver():
    hits = glob.glob(os.path.join(VENV, "lib", "python3*", "site-packages", "up_fast_downward",
                                  "downward", "fast-downward.py"))
    return hits[0] if hits else None


def run(cmd, timeout, cwd):
    """(exit status or 'timeout', wall seconds, stdout); the whole process tree dies on timeout."""
    t0 = time.time()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, 9)
        p.communicate()
        return "timeout", timeout, ""
    return p.returncode, time.time() - t0, out


def teebutt(n_tubes, n_goals, out):
    """One arm, a row of n_tubes fasteners: butt joints along the row, tee joints across it
    (fastener i to i + 2), the first n_goals joints as goals. Writes .asm, returns its path."""
    objs = ["arm: robot { base: [0, -450], reach: 100000 };", "tray: container { at: [-400, 250] };"]
    init = ["reach(arm, tray)"]
    for i in range(n_tubes):
        objs.append("f%d: fastener { at: [%d, 0], angle: 0 }; t%d: tube { length: 300, diameter: 25 };"
                    % (i, 310 * i, i))
        init.append("in(t%d, tray), empty(f%d), reach(arm, f%d)" % (i, i, i))
    joints = []
    for i in range(n_tubes - 1):
        joints.append(("butt", i, i + 1))
    for i in range(0, n_tubes - 2, 3):
        joints.append(("tee", i, i + 2))
    joints = joints[:n_goals]
    for kind, a, b in joints:
        init.append("%s_at(f%d, f%d)" % (kind, a, b))
    goal = ["%s(t%d, t%d)" % (kind, a, b) for kind, a, b in joints]
    path = os.path.join(out, "teebutt-%d-g%d.asm" % (n_tubes, n_goals))
    with open(path, "w") as f:
        f.write("use std::welding;\nproblem teebutt: welding {\n objects { %s }\n init { %s; }\n goal { %s; }\n}\n"
                % (" ".join(objs), ", ".join(init), ", ".join(goal)))
    return path


def welding_cases(out):
    gen = os.path.join(SHARED, "bench", "genframes.py")
    cases = []
    for k, r in [(1, 1), (3, 1), (10, 1), (25, 1), (2, 2), (4, 2), (6, 2), (10, 2)]:
        args = [sys.executable, gen, str(k)] + (["--robots", str(r)] if r > 1 else []) + [out]
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
        stem = "frames-%d" % k + ("-r%d" % r if r > 1 else "")
        cases.append((stem, [os.path.join(out, stem + ".asm")]))
    asm = teebutt(24, 30, out)
    pddl_dir = os.path.join(out, "teebutt")
    subprocess.run([ASMPLAN, "export", asm, "--pddl", pddl_dir, "--force"], check=True,
                   stdout=subprocess.DEVNULL)
    cases.append(("teebutt-30", [asm]))
    return cases


def ipc_cases():
    cases = []
    for d in sorted(glob.glob(os.path.join(ROOT, "tests", "pddl", "*", "domain.pddl"))):
        for p in sorted(glob.glob(os.path.join(os.path.dirname(d), "*.pddl"))):
            if p != d:
                name = os.path.basename(os.path.dirname(d)) + "/" + os.path.basename(p)[:-5]
                cases.append((name, [d, p]))
    return cases


def pddl_of(files, out):
    """The PDDL pair for a case: given, or written by genframes / export beside the .asm."""
    if len(files) == 2:
        return files
    asm = files[0]
    pddl = asm[:-4] + ".pddl"
    if os.path.exists(pddl):
        return [os.path.join(SHARED, "bench", "welding-domain.pddl"), pddl]
    d = os.path.join(out, "teebutt")
    return [os.path.join(d, "domain.pddl"), glob.glob(os.path.join(d, "*.pddl"))[-1]] \
        if os.path.isdir(d) else None


def asmplan(files, extra, timeout, out):
    status, wall, text = run([ASMPLAN, "plan"] + extra + files, timeout, out)
    m = re.search(r"plan: (\d+) steps, (\d+) actions", text)
    opt = "optimal" in text.split("\n", 3)[0] if m else False
    if m:
        return "%.2f s, %s steps%s" % (wall, m.group(1), " (proven)" if opt else ""), int(m.group(2))
    return ("timeout" if status == "timeout" else "exit %s" % status), None


def fd(files, search, timeout, out):
    driver = fd_driver()
    if driver is None:
        return "no FD", None
    cmd = [sys.executable, driver, "--plan-file", os.path.join(out, "fd.plan")] + files + \
        (["--alias", "lama-first"] if search == "lama-first" else ["--search", search])
    status, wall, text = run(cmd, timeout, out)
    m = re.search(r"Plan length: (\d+) step", text)
    if m:
        return "%.2f s, %s actions" % (wall, m.group(1)), int(m.group(1))
    return ("timeout" if status == "timeout" else "exit %s" % status), None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["optimal", "lengths"])
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--only", default="")
    ap.add_argument("--out", default=os.path.join(ROOT, "target", "bench-sat"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.what == "optimal":
        cases = welding_cases(args.out) + ipc_cases()
        print("| problem | asmplan --optimal (sat) | asmplan --optimal --engine graphplan | FD astar(lmcut()) |")
        print("|---|---|---|---|")
        for name, files in cases:
            if args.only not in name:
                continue
            sat = asmplan(files, ["--optimal", "--engine", "sat"], args.timeout, args.out)[0]
            gp = asmplan(files, ["--optimal", "--engine", "graphplan"], args.timeout, args.out)[0]
            pddl = pddl_of(files, args.out)
            lm = fd(pddl, "astar(lmcut())", args.timeout, args.out)[0] if pddl else "-"
            print("| %s | %s | %s | %s |" % (name, sat, gp, lm), flush=True)
    else:
        print("| problem | asmplan (FF + post-processing) | lama-first | ratio |")
        print("|---|---|---|---|")
        total = [0, 0]
        for name, files in ipc_cases():
            if args.only not in name:
                continue
            a, an = asmplan(files, ["--engine", "ff"], args.timeout, args.out)
            l, ln = fd(files, "lama-first", args.timeout, args.out)
            ratio = "%.2f" % (an / ln) if an and ln else "-"
            if an and ln:
                total[0] += an
                total[1] += ln
            print("| %s | %s | %s | %s |" % (name, a, l, ratio), flush=True)
        if total[1]:
            print("| all solved by both | %d actions | %d actions | %.3f |" % (total[0], total[1], total[0] / total[1]))


if __name__ == "__main__":
    main()
