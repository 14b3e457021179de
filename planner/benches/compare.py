#!/usr/bin/env python3
"""asmplan beside Fast Downward (lama-first) and pyperplan (GBFS + hFF) on the same welding
PDDL: genframes K = 1, 3, 10, 25, 100, 250 and the paper's series (one initial state, --goals N).
Measures wall time and peak memory with /usr/bin/time -v, writes a markdown table and an SVG plot.

  python3 planner/benches/compare.py [--out DIR] [--timeout S] [--quick] [--planners asmplan,fd,pyperplan]

Needs: target/release/asmplan (cargo build --release), ../shared/bench/{genframes.py,welding-domain.pddl},
and for the peers a venv: python3 -m venv /work/venv && /work/venv/bin/pip install up-fast-downward pyperplan
(override with ASMPLAN_VENV). Planners that are missing are reported as such, not skipped silently."""
import argparse, glob, os, re, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED = os.environ.get("ASMPLAN_SHARED", os.path.join(os.path.dirname(ROOT), "shared"))
VENV = os.environ.get("ASMPLAN_VENV", "/work/venv")


def fd_driver():
    hits = glob.glob(os.path.join(VENV, "lib", "python3*", "site-packages", "up_fast_downward", "downward", "fast-downward.py"))
    return hits[0] if hits else None


def run(cmd, timeout, cwd):
    """Runs cmd under /usr/bin/time -v; returns (status, seconds, peak MiB, stdout)."""
    t0 = time.time()
    # A session of its own, so that a timeout kills the planner's whole process tree (FD's
    # driver and pyperplan would otherwise go on running and skew every later figure).
    p = subprocess.Popen(["/usr/bin/time", "-v"] + cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, 9)
        p.communicate()
        return ("timeout", timeout, None, "")
    p.stdout, p.stderr = out, err
    wall = time.time() - t0
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr)
    mem = int(m.group(1)) / 1024 if m else None
    return (p.returncode, wall, mem, p.stdout)


def plan_length(planner, out, workdir):
    if planner == "asmplan":
        m = re.search(r"plan: (\d+) steps, (\d+) actions", out)
        return "%s steps / %s actions" % (m.group(1), m.group(2)) if m else ""
    if planner == "fd":
        m = re.search(r"Plan length: (\d+) step", out)
        return "%s actions" % m.group(1) if m else ""
    m = re.search(r"Plan length: (\d+)", out)
    return "%s actions" % m.group(1) if m else ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(ROOT, "target", "bench"))
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--quick", action="store_true", help="K = 1, 3, 10 only")
    ap.add_argument("--planners", default="asmplan,fd,pyperplan")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    gen = os.path.join(SHARED, "bench", "genframes.py")
    domain = os.path.join(SHARED, "bench", "welding-domain.pddl")
    asmplan = os.path.join(ROOT, "target", "release", "asmplan")
    ks = [1, 3, 10] if args.quick else [1, 3, 10, 25, 100, 250]
    goal_series = [] if args.quick else [4, 10, 20, 40, 100]
    cases = []
    for k in ks:
        subprocess.run([sys.executable, gen, str(k), args.out], check=True)
        cases.append(("frames-%d" % k, "frames-%d" % k, k * 4))
    for n in goal_series:
        subprocess.run([sys.executable, gen, "25", "--goals", str(n), args.out], check=True)
        cases.append(("goals-%d" % n, "frames-25-g%d" % n, n))
    planners = args.planners.split(",")
    driver = fd_driver()
    pyperplan = os.path.join(VENV, "bin", "pyperplan")
    rows = []
    for label, stem, goals in cases:
        pddl = os.path.join(args.out, stem + ".pddl")
        asm = os.path.join(args.out, stem + ".asm")
        row = {"case": label, "goals": goals}
        for pl in planners:
            if pl == "asmplan":
                if not os.path.exists(asmplan):
                    row[pl] = ("missing", None, None, "")
                    continue
                # The .asm (with `uses r`: one robot, serial steps) and the PDDL (no resources).
                r = run([asmplan, "plan", asm, "--color", "never"], args.timeout, args.out)
                row["asmplan"] = r + (plan_length("asmplan", r[3], args.out),)
                r = run([asmplan, "plan", domain, pddl, "--color", "never"], args.timeout, args.out)
                row["asmplan-pddl"] = r + (plan_length("asmplan", r[3], args.out),)
            elif pl == "fd":
                if not driver:
                    row[pl] = ("missing", None, None, "")
                    continue
                wd = os.path.join(args.out, "fd-" + label)
                os.makedirs(wd, exist_ok=True)
                r = run([sys.executable if not os.path.exists(os.path.join(VENV, "bin", "python")) else os.path.join(VENV, "bin", "python"),
                         driver, "--alias", "lama-first", domain, pddl], args.timeout, wd)
                row["fd"] = r + (plan_length("fd", r[3], wd),)
            elif pl == "pyperplan":
                if not os.path.exists(pyperplan):
                    row[pl] = ("missing", None, None, "")
                    continue
                wd = os.path.join(args.out, "pp-" + label)
                os.makedirs(wd, exist_ok=True)
                r = run([pyperplan, "-s", "gbf", "-H", "hff", domain, pddl], min(args.timeout, 60), wd)
                row["pyperplan"] = r + (plan_length("pyperplan", r[3], wd),)
        rows.append(row)
        print(label, {k: (v[0], round(v[1], 2) if v[1] else None, round(v[2]) if v[2] else None, v[4] if len(v) > 4 else "")
                      for k, v in row.items() if isinstance(v, tuple)}, flush=True)
    cols = [c for c in ["asmplan", "asmplan-pddl", "fd", "pyperplan"] if any(c in r for r in rows)]
    names = {"asmplan": "asmplan (.asm, uses r)", "asmplan-pddl": "asmplan (PDDL)", "fd": "FD lama-first", "pyperplan": "pyperplan gbf hFF"}

    def cell(v):
        if v is None:
            return "—"
        st, t, mem, _, length = v if len(v) == 5 else v + ("",)
        if st == "timeout":
            return "timeout (%ds)" % t
        if st == "missing":
            return "not installed"
        s = "%.2f s, %s MiB" % (t, "%.0f" % mem if mem else "?")
        if st != 0:
            s += " (exit %s)" % st
        return s + ("<br>" + length if length else "")

    md = ["| case | goals | " + " | ".join(names[c] for c in cols) + " | FD ÷ asmplan |",
          "|---|---:|" + "---|" * len(cols) + "---:|"]
    for r in rows:
        ratio = ""
        a, f = r.get("asmplan"), r.get("fd")
        if a and f and a[0] == 0 and a[1]:
            ratio = ("≥ %.0f×" % (f[1] / a[1])) if f[0] == "timeout" else ("%.0f×" % (f[1] / a[1]) if f[0] == 0 else "")
        md.append("| %s | %d | %s | %s |" % (r["case"], r["goals"], " | ".join(cell(r.get(c)) for c in cols), ratio))
    table = "\n".join(md) + "\n"
    with open(os.path.join(args.out, "compare.md"), "w") as fh:
        fh.write(table)
    write_svg(rows, cols, names, os.path.join(args.out, "compare.svg"), args.timeout)
    print(table)
    print("wrote", os.path.join(args.out, "compare.md"), "and compare.svg")


def write_svg(rows, cols, names, path, timeout):
    """Time per case (log scale), one polyline per planner; timeouts drawn at the timeout line."""
    import math
    frames = [r for r in rows if r["case"].startswith("frames-")]
    if not frames:
        return
    w, h, ml, mb, mt = 640, 360, 60, 50, 20
    lo, hi = math.log10(0.001), math.log10(max(timeout, 1))
    colors = {"asmplan": "#1b7f3b", "asmplan-pddl": "#7fbf3f", "fd": "#c0392b", "pyperplan": "#2c6fbb"}
    x = lambda i: ml + i * (w - ml - 20) / max(1, len(frames) - 1)
    y = lambda t: mt + (hi - math.log10(max(t, 0.001))) / (hi - lo) * (h - mt - mb)
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (w, h),
           '<rect width="100%" height="100%" fill="white"/>']
    for e in range(-3, int(hi) + 1):
        yy = y(10 ** e)
        out.append('<line x1="%d" x2="%d" y1="%.1f" y2="%.1f" stroke="#ddd"/>' % (ml, w - 20, yy, yy))
        out.append('<text x="%d" y="%.1f" text-anchor="end">%gs</text>' % (ml - 4, yy + 4, 10 ** e))
    for i, r in enumerate(frames):
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%s</text>' % (x(i), h - mb + 16, r["case"]))
    for ci, c in enumerate(cols):
        pts = []
        for i, r in enumerate(frames):
            v = r.get(c)
            if v and v[0] in (0, "timeout"):
                pts.append((x(i), y(v[1]), v[0] == "timeout"))
        if pts:
            out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (colors[c], " ".join("%.1f,%.1f" % (a, b) for a, b, _ in pts)))
            for a, b, to in pts:
                out.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (a, b, "white" if to else colors[c]) +
                           ('<title>timeout</title>' if to else ''))
        out.append('<text x="%d" y="%d" fill="%s">%s</text>' % (ml + 10, mt + 14 + 14 * ci, colors[c], names[c]))
    out.append('<text x="%d" y="%d" text-anchor="middle">wall time per problem (log scale; open circles: timeout)</text>' % (w / 2, h - 8))
    out.append("</svg>")
    with open(path, "w") as fh:
        fh.write("\n".join(out))


if __name__ == "__main__":
    main()
