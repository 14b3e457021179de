#!/usr/bin/env bash
# The welding series for docs/benchmarks.md: genframes K (4 corner goals per frame, one robot)
# planned by `asmplan plan` (default engine auto), as PDDL (welding-domain.pddl: no `uses`, so
# steps are parallel) and as .asm (one arm used by every action; reach lowered to 5000 mm for
# K <= 25, where the fixtures stay inside the sandbox's ±20 m; past that the cell is planned
# with W0507 warnings: `asmplan run` would refuse it). Prints one markdown row per run: K,
# goals, input, wall s, peak MiB, steps, actions, optimal or not, exit status.
#
#   planner/benches/welding_series.sh [TIMEOUT_S] [K...]     (default 60; 1 3 10 25 100 250 2500)
set -uo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
ASMPLAN="${ASMPLAN:-$ROOT/target/release/asmplan}"
SHARED="${ASMPLAN_SHARED:-$(dirname "$ROOT")/shared}"
[ -d "$SHARED/bench" ] || SHARED=/work/shared
TIMEOUT="${1:-60}"; shift || true
KS=("$@"); [ ${#KS[@]} -gt 0 ] || KS=(1 3 10 25 100 250 2500)
OUT="$(mktemp -d)"; trap 'rm -rf "$OUT"' EXIT
row() { # row K INPUT-LABEL FILES...
  local k="$1" label="$2"; shift 2
  /usr/bin/time -f "%e %M" -o "$OUT/time" timeout "$TIMEOUT" "$ASMPLAN" --color never plan "$@" >"$OUT/out" 2>&1
  local rc=$?
  read -r wall kb < <(tail -1 "$OUT/time")
  local steps actions opt
  steps=$(grep -oE '^plan: [0-9]+ steps' "$OUT/out" | grep -oE '[0-9]+')
  actions=$(grep -oE '^plan: [0-9]+ steps, [0-9]+ actions' "$OUT/out" | grep -oE '[0-9]+ actions' | grep -oE '[0-9]+')
  if grep -q '^plan:.*the step count is proven optimal' "$OUT/out"; then opt=yes; else opt=no; fi
  [ -n "$steps" ] || { steps=—; actions=—; opt=—; }
  printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$k" $((4 * k)) "$label" "$wall" $((kb / 1024)) "$steps" "$actions" "$opt" "$rc"
}
echo "| K | goals | input | wall s | peak MiB | steps | actions | optimal | exit |"
echo "|---:|---:|---|---:|---:|---:|---:|---|---:|"
for k in "${KS[@]}"; do
  python3 "$SHARED/bench/genframes.py" "$k" "$OUT" >/dev/null
  row "$k" PDDL "$SHARED/bench/welding-domain.pddl" "$OUT/frames-$k.pddl"
  if [ "$k" -le 25 ]; then
    sed 's/reach: 100000/reach: 5000/' "$OUT/frames-$k.asm" > "$OUT/frames-$k-r.asm"
    row "$k" ".asm" "$OUT/frames-$k-r.asm"
  else
    row "$k" ".asm" "$OUT/frames-$k.asm"
  fi
done
