#!/usr/bin/env python3
"""Deterministic generator of the corpus problems asmplan wrote itself (blocksworld, miconic,
ferry), following the published generators' rules: random initial and goal states from a fixed
seed. Re-running it rewrites the same files byte for byte.

    python3 tests/pddl/generate.py
"""
import random
from pathlib import Path

HERE = Path(__file__).resolve().parent


def towers(rng, blocks):
    """A random arrangement of blocks into towers (bottom first)."""
    order = blocks[:]
    rng.shuffle(order)
    result = []
    for b in order:
        if result and rng.random() < 0.6:
            rng.choice(result).append(b)
        else:
            result.append([b])
    return result


def tower_facts(ts):
    facts = []
    for t in ts:
        facts.append(f"(ontable {t[0]})")
        for below, above in zip(t, t[1:]):
            facts.append(f"(on {above} {below})")
        facts.append(f"(clear {t[-1]})")
    return facts


def blocksworld(n, seed):
    rng = random.Random(seed)
    blocks = [f"b{i}" for i in range(1, n + 1)]
    init = tower_facts(towers(rng, blocks)) + ["(handempty)"]
    while True:
        goal_towers = towers(rng, blocks)
        goal = [f for f in tower_facts(goal_towers) if f.startswith("(on ")]
        if goal and set(goal) - set(init):
            break
    return f"""(define (problem bw-{n:02d})
  (:domain blocksworld-4ops)
  (:objects {' '.join(blocks)})
  (:init {' '.join(init)})
  (:goal (and {' '.join(goal)})))
"""


def miconic(passengers, floors, seed):
    rng = random.Random(seed)
    fs = [f"f{i}" for i in range(floors)]
    ps = [f"p{i}" for i in range(passengers)]
    init = [f"(above {fs[i]} {fs[j]})" for i in range(floors) for j in range(i + 1, floors)]
    for p in ps:
        o, d = rng.sample(fs, 2)
        init += [f"(origin {p} {o})", f"(destin {p} {d})"]
    init.append(f"(lift-at {fs[0]})")
    goal = [f"(served {p})" for p in ps]
    return f"""(define (problem mic-{passengers:02d})
  (:domain miconic)
  (:objects {' '.join(ps)} - passenger {' '.join(fs)} - floor)
  (:init {' '.join(init)})
  (:goal (and {' '.join(goal)})))
"""


def ferry(cars, locations, seed):
    rng = random.Random(seed)
    ls = [f"l{i}" for i in range(locations)]
    cs = [f"c{i}" for i in range(cars)]
    init = [f"(at-ferry {rng.choice(ls)})", "(empty-ferry)"]
    goal = []
    for c in cs:
        a, b = rng.sample(ls, 2)
        init.append(f"(at {c} {a})")
        goal.append(f"(at {c} {b})")
    return f"""(define (problem ferry-{cars:02d})
  (:domain ferry)
  (:objects {' '.join(cs)} - car {' '.join(ls)} - location)
  (:init {' '.join(init)})
  (:goal (and {' '.join(goal)})))
"""


def main():
    for n in [3, 4, 5, 6, 7, 8, 9, 10, 12, 14]:
        (HERE / "blocksworld" / f"prob{n:02d}.pddl").write_text(blocksworld(n, 1000 + n))
    for p in [1, 2, 3, 4, 5, 6, 8, 10]:
        (HERE / "miconic" / f"prob{p:02d}.pddl").write_text(miconic(p, p + 2, 2000 + p))
    for c in [1, 2, 3, 4, 5, 6, 8, 10]:
        (HERE / "ferry" / f"prob{c:02d}.pddl").write_text(ferry(c, 3 + c // 3, 3000 + c))


if __name__ == "__main__":
    main()
