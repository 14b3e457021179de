#!/usr/bin/env bash
# Plans asmplan writes are checked by independent readers:
#  1. every corpus problem (tests/pddl/*/) is planned with `asmplan plan DOMAIN PROBLEM -o PLAN`
#     and the plan is validated by `pyval` (pddl-pyvalidator, unified-planning's parser);
#  2. every examples/*.asm is exported with `asmplan export`, planned both from the exported PDDL
#     and from the .asm itself, and both plans are validated against the exported PDDL;
#     examples named no_plan_* must be reported unsolvable (exit 3) both ways;
#  3. Fast Downward's plan reader (its driver's plan manager) must accept asmplan's plan files,
#     and Fast Downward's own plan for the same problems must pass pyval too.
# Fails on any rejection, crash or unexpected exit code. A problem that hits the time limit is
# reported, not failed (up to MAX_LIMITED of them).
#
# Environment: PDDL_VENV (default target/pddl-venv; created with pip if missing),
#   ASMPLAN (a built binary; default: cargo build --release), PLAN_TIMEOUT (s, default 60),
#   MAX_LIMITED (default 3).
set -uo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
VENV="${PDDL_VENV:-$TARGET/pddl-venv}"
PLAN_TIMEOUT="${PLAN_TIMEOUT:-60}"
MAX_LIMITED="${MAX_LIMITED:-3}"

say() { printf '%s\n' "$*"; }

if [ ! -x "$VENV/bin/pyval" ] || [ ! -d "$VENV/lib" ] || ! ls "$VENV"/lib/python3*/site-packages/up_fast_downward >/dev/null 2>&1; then
  say "== creating $VENV with pddl-pyvalidator and up-fast-downward"
  python3 -m venv "$VENV" || { say "FAIL: cannot create a venv (python3 -m venv)"; exit 1; }
  "$VENV/bin/pip" install -q --disable-pip-version-check pddl-pyvalidator up-fast-downward \
    || { say "FAIL: pip install pddl-pyvalidator up-fast-downward"; exit 1; }
fi
PYVAL="$VENV/bin/pyval"
FD_DIR="$(ls -d "$VENV"/lib/python3*/site-packages/up_fast_downward/downward 2>/dev/null | head -1)"

if [ -z "${ASMPLAN:-}" ]; then
  say "== cargo build --release --bin asmplan"
  cargo build --release --quiet --bin asmplan || { say "FAIL: build"; exit 1; }
  ASMPLAN="$TARGET/release/asmplan"
fi

WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
pass=0; fail=0; limited=0
failures=()

# pyval reads `(in ?obj ?obj)` (logistics) as a one-argument predicate: give it a copy with
# distinct names (see tests/pddl/README.md). Other readers, asmplan included, read the original.
pyval_domain() {
  local domain="$1" copy="$WORK/pyval-domain-$2.pddl"
  sed -e 's/(in ?obj ?obj)/(in ?obj1 ?obj2)/' "$domain" > "$copy"
  printf '%s' "$copy"
}

# validate NAME DOMAIN PROBLEM PLAN
validate() {
  local name="$1" domain="$2" problem="$3" plan="$4" out
  out="$(timeout 120 "$PYVAL" "$(pyval_domain "$domain" "$pass-$fail")" "$problem" "$plan" 2>&1)"
  if [ $? -eq 0 ] && grep -q "Plan is VALID" <<<"$out"; then
    return 0
  fi
  say "  pyval rejects $name:"; tail -5 <<<"$out" | sed 's/^/    /'
  return 1
}

# plan_and_validate NAME DOMAIN PROBLEM [ASM]: plan (from ASM when given, else the PDDL pair)
plan_and_validate() {
  local name="$1" domain="$2" problem="$3" asm="${4:-}" plan="$WORK/plan.$RANDOM" rc t0 t1
  t0=$(date +%s%N)
  if [ -n "$asm" ]; then
    timeout $((PLAN_TIMEOUT + 30)) "$ASMPLAN" --color never plan "$asm" -o "$plan" --timeout "$PLAN_TIMEOUT" >"$WORK/stdout" 2>"$WORK/stderr"
  else
    timeout $((PLAN_TIMEOUT + 30)) "$ASMPLAN" --color never plan "$domain" "$problem" -o "$plan" --timeout "$PLAN_TIMEOUT" >"$WORK/stdout" 2>"$WORK/stderr"
  fi
  rc=$?
  t1=$(date +%s%N)
  local ms=$(( (t1 - t0) / 1000000 ))
  local secs="$((ms / 1000)).$(printf '%03d' $((ms % 1000)))"
  local expect_unsolvable=0
  case "$name" in *no_plan_*) expect_unsolvable=1 ;; esac
  if [ $expect_unsolvable -eq 1 ]; then
    if [ $rc -eq 3 ]; then say "ok    $name: unsolvable, as expected (${secs}s)"; pass=$((pass + 1));
    else say "FAIL  $name: expected unsolvable (exit 3), got exit $rc"; fail=$((fail + 1)); failures+=("$name"); fi
    return
  fi
  case $rc in
    0)
      local n; n=$(grep -c '^(' "$plan")
      if validate "$name" "$domain" "$problem" "$plan"; then
        say "ok    $name: $n actions, valid (${secs}s)"; pass=$((pass + 1))
      else
        say "FAIL  $name: plan rejected"; fail=$((fail + 1)); failures+=("$name")
      fi
      ;;
    4|124)
      say "limit $name: no plan within ${PLAN_TIMEOUT}s (exit $rc)"; limited=$((limited + 1)) ;;
    *)
      say "FAIL  $name: asmplan exit $rc"; sed 's/^/    /' "$WORK/stderr" | tail -5
      fail=$((fail + 1)); failures+=("$name") ;;
  esac
}

say "== corpus (tests/pddl)"
for dir in tests/pddl/*/; do
  [ -f "$dir/domain.pddl" ] || continue
  for problem in "$dir"*.pddl; do
    [ "$(basename "$problem")" = domain.pddl ] && continue
    plan_and_validate "${problem#tests/pddl/}" "$dir/domain.pddl" "$problem"
  done
done

say "== examples exported to PDDL"
for asm in examples/*.asm; do
  stem="$(basename "$asm" .asm)"
  out="$WORK/export/$stem"
  if ! "$ASMPLAN" --color never export "$asm" --pddl "$out" --force >/dev/null 2>"$WORK/stderr"; then
    say "FAIL  $stem: export"; sed 's/^/    /' "$WORK/stderr" | tail -5; fail=$((fail + 1)); failures+=("$stem export"); continue
  fi
  plan_and_validate "export/$stem (from PDDL)" "$out/domain.pddl" "$out/problem.pddl"
  plan_and_validate "export/$stem (from .asm)" "$out/domain.pddl" "$out/problem.pddl" "$asm"
done

say "== Fast Downward reads asmplan's plan files"
FD_CASES=("tests/pddl/gripper/domain.pddl tests/pddl/gripper/prob01.pddl"
          "tests/pddl/blocksworld/domain.pddl tests/pddl/blocksworld/prob05.pddl"
          "tests/pddl/ferry/domain.pddl tests/pddl/ferry/prob03.pddl")
if [ -z "$FD_DIR" ]; then
  say "FAIL  Fast Downward is not installed in $VENV"; fail=$((fail + 1)); failures+=("fast downward")
else
  for case in "${FD_CASES[@]}"; do
    set -- $case
    name="fd/${2#tests/pddl/}"
    ours="$WORK/ours.plan"; rm -f "$ours"
    "$ASMPLAN" --color never plan "$1" "$2" -o "$ours" --timeout "$PLAN_TIMEOUT" >/dev/null 2>&1
    (cd "$WORK" && rm -f sas_plan && timeout 120 "$VENV/bin/python" "$FD_DIR/fast-downward.py" --alias lama-first "$ROOT/$1" "$ROOT/$2" >fd.log 2>&1)
    # The driver's own plan reader: it accepts a plan file only if its last line is `; cost = N (unit cost)`.
    verdict="$(cd "$FD_DIR" && "$VENV/bin/python" - "$ours" "$WORK/sas_plan" <<'PY'
import sys, re
from pathlib import Path
from driver import plan_manager
action = re.compile(r"^\([^\s()]+( [^\s()]+)*\)$")
for label, path in (("asmplan", sys.argv[1]), ("fast-downward", sys.argv[2])):
    p = Path(path)
    if not p.is_file():
        print(f"{label}: no plan file"); sys.exit(1)
    lines = [l for l in p.read_text().splitlines() if l.strip()]
    bad = [l for l in lines if not (action.match(l) or l.startswith(";"))]
    if bad:
        print(f"{label}: lines FD does not write: {bad[:2]}"); sys.exit(1)
    cost, kind = plan_manager._parse_plan(p)
    n = sum(1 for l in lines if l.startswith("("))
    if cost is None:
        print(f"{label}: Fast Downward's plan manager rejects it (last line must be `; cost = N (unit cost)`)"); sys.exit(1)
    if cost != n:
        print(f"{label}: cost line says {cost}, the plan has {n} actions"); sys.exit(1)
print("ok")
PY
)"
    if [ "$verdict" = ok ] && validate "$name (FD's plan)" "$1" "$2" "$WORK/sas_plan"; then
      say "ok    $name: FD reads asmplan's plan; FD's plan passes pyval"; pass=$((pass + 1))
    else
      say "FAIL  $name: $verdict"; fail=$((fail + 1)); failures+=("$name")
    fi
  done
fi

say ""
say "validate.sh: $pass passed, $fail failed, $limited hit the ${PLAN_TIMEOUT}s limit"
if [ $fail -gt 0 ]; then
  say "failed: ${failures[*]}"
  exit 1
fi
if [ $limited -gt "$MAX_LIMITED" ]; then
  say "FAIL: more than $MAX_LIMITED problems hit the time limit"
  exit 1
fi
exit 0
