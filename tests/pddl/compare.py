#!/usr/bin/env python3
"""Compare asmplan with Fast Downward (lama-first for satisficing, astar(lmcut()) for optimal
plan length) on the PDDL corpus: solved within the time limit, wall time, plan length.
Writes the table to docs/benchmarks-ipc.md (with the date and the machine).

    tests/pddl/compare.py [--limit 60] [--venv /work/venv] [--asmplan target/release/asmplan] [--only gripper]

The venv needs `up-fast-downward` (Fast Downward's driver and binaries). Every run is a fresh
process with a wall-clock limit; a run that does not finish in time counts as unsolved.
"""
import argparse
import datetime
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CORPUS = ROOT / "tests" / "pddl"


def problems(only):
    for d in sorted(p for p in CORPUS.iterdir() if (p / "domain.pddl").is_file()):
        if only and d.name not in only:
            continue
        probs = sorted(p for p in d.glob("*.pddl") if p.name != "domain.pddl")
        # Natural order: prob2 before prob10, logistics-4 before logistics-10.
        probs.sort(key=lambda p: [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", p.name)])
        for p in probs:
            yield d / "domain.pddl", p


def run(cmd, limit, cwd):
    t0 = time.monotonic()
    try:
        proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=limit + 5)
        code = proc.returncode
        out = proc.stdout + proc.stderr
    except subprocess.TimeoutExpired:
        code, out = None, ""
    return code, time.monotonic() - t0, out


def plan_length(path):
    if not path.is_file():
        return None
    return sum(1 for line in path.read_text().splitlines() if line.startswith("("))


def asmplan(binary, domain, problem, limit, work):
    plan = work / "asmplan.plan"
    plan.unlink(missing_ok=True)
    code, secs, out = run([str(binary), "--color", "never", "plan", str(domain), str(problem), "-o", str(plan),
                           "--force", "--timeout", str(limit)], limit, work)
    steps = re.search(r"plan: (\d+) steps", out)
    engine = re.search(r"\(engine (\w+)", out)
    bounds = re.search(r"bounds\s+lower (\d+) \(([^)]+)\)(?:, upper \d+)?(: optimal)?", out)
    proof = "—"
    if bounds:
        proof = f"optimal ({bounds.group(2)})" if bounds.group(3) else f"≥ {bounds.group(1)} steps"
    if code == 0 and secs <= limit:
        return {"solved": True, "time": secs, "len": plan_length(plan), "proof": proof,
                "steps": int(steps.group(1)) if steps else None, "engine": engine.group(1) if engine else "?"}
    return {"solved": False, "time": secs, "code": code}


def fast_downward(venv, domain, problem, limit, work, search):
    fd = next(Path(venv).glob("lib/python3*/site-packages/up_fast_downward/downward/fast-downward.py"))
    for f in work.glob("sas_plan*"):
        f.unlink()
    cmd = [str(Path(venv) / "bin" / "python"), str(fd), "--overall-time-limit", f"{limit}s"]
    if search == "lama-first":
        cmd += ["--alias", "lama-first", str(domain), str(problem)]
    else:
        cmd += [str(domain), str(problem), "--search", search]
    code, secs, _ = run(cmd, limit, work)
    n = plan_length(work / "sas_plan")
    if code == 0 and n is not None and secs <= limit:
        return {"solved": True, "time": secs, "len": n}
    return {"solved": False, "time": secs, "code": code}


def cell(r, with_steps=False):
    if not r["solved"]:
        return "—", "—"
    length = str(r["len"])
    if with_steps and r.get("steps") is not None:
        length += f" ({r['steps']} steps)"
    return f"{r['time']:.2f}", length


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=int, default=60)
    ap.add_argument("--venv", default=os.environ.get("PDDL_VENV", "/work/venv"))
    ap.add_argument("--asmplan", default=str(ROOT / "target" / "release" / "asmplan"), type=lambda p: str(Path(p).resolve()))
    ap.add_argument("--only", nargs="*", default=None, help="domain directories to run")
    ap.add_argument("--out", default=str(ROOT / "docs" / "benchmarks-ipc.md"))
    args = ap.parse_args()

    rows = []
    load0 = os.getloadavg()[0]
    totals = {"asmplan": 0, "lama": 0, "lmcut": 0}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for domain, problem in problems(args.only):
            name = f"{domain.parent.name}/{problem.stem}"
            a = asmplan(args.asmplan, domain, problem, args.limit, work)
            lama = fast_downward(args.venv, domain, problem, args.limit, work, "lama-first")
            opt = fast_downward(args.venv, domain, problem, args.limit, work, "astar(lmcut())")
            for key, r in (("asmplan", a), ("lama", lama), ("lmcut", opt)):
                totals[key] += r["solved"]
            print(f"{name:40} asmplan {cell(a, True)} {a.get('engine', '')}  lama {cell(lama)}  lmcut {cell(opt)}",
                  flush=True)
            rows.append((name, a, lama, opt))

    n = len(rows)
    both = [(a, lama) for _, a, lama, _ in rows if a["solved"] and lama["solved"]]
    within = sum(1 for a, lama in both if a["len"] <= 1.1 * lama["len"])
    faster = sum(1 for a, lama in both if a["time"] <= lama["time"])
    lines = [
        "# asmplan and Fast Downward on the IPC corpus",
        "",
        f"Measured {datetime.date.today().isoformat()} on {machine()}, by `tests/pddl/compare.py`"
        f" (limit {args.limit} s wall clock per run, one run at a time; load average {load0:.1f} at the start"
        f" and {os.getloadavg()[0]:.1f} at the end on this shared machine: times are indicative).",
        "asmplan: `asmplan plan DOMAIN PROBLEM --timeout "
        f"{args.limit}` (release build, default engine `auto`: FF with the goal agenda and plan post-processing,"
        " then Graphplan between the bounds within a budget of work; `proof` is what the bounds show).",
        "Fast Downward (the `up-fast-downward` wheel): `--alias lama-first`, and `--search \"astar(lmcut())\"`"
        " whose length is the optimal sequential plan length.",
        "Times are wall-clock seconds of the whole process, parsing and grounding included; lengths count actions"
        " (asmplan's parallel steps in brackets). — means not solved within the limit.",
        "Corpus: `tests/pddl/` (gripper and logistics from the IPC; blocksworld, miconic and ferry written for asmplan).",
        "",
        f"Solved: asmplan {totals['asmplan']}/{n}, lama-first {totals['lama']}/{n}, astar(lmcut()) {totals['lmcut']}/{n}."
        f" Of the {len(both)} both solve, asmplan's plan is within 10% of lama-first's length on {within}"
        f" and asmplan is no slower on {faster}.",
        "",
        "| problem | asmplan s | asmplan length | proof | engine | lama-first s | lama-first length | lmcut s | optimal length |",
        "|---|---:|---:|---|---|---:|---:|---:|---:|",
    ]
    for name, a, lama, opt in rows:
        at, al = cell(a, True)
        lt, ll = cell(lama)
        ot, ol = cell(opt)
        lines.append(f"| {name} | {at} | {al} | {a.get('proof', '—')} | {a.get('engine', '—') if a['solved'] else '—'} | {lt} | {ll} | {ot} | {ol} |")
    Path(args.out).write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out}: asmplan {totals['asmplan']}/{n}, lama {totals['lama']}/{n}, lmcut {totals['lmcut']}/{n}")


if __name__ == "__main__":
    sys.exit(main())
