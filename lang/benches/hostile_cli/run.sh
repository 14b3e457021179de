#!/bin/bash
# Usage: run.sh BINARY — time, peak RSS and output bytes of `check` and `check --json`.
B=$1; cd "${DIR:-/tmp/hb}"
printf "%-18s %-6s %9s %9s %9s\n" input mode wall_s rss_MiB out_bytes
for f in errors longline chain cycle closers; do for s in 10 100 1000; do
  if [ $f = closers ]; then args="domain.pddl closers-$s.pddl"; else args="$f-$s.asm"; fi
  for mode in text json; do
    j=""; [ $mode = json ] && j="--json"
    /usr/bin/time -f "%e %M" -o t.txt timeout ${LIMIT:-120} $B check $j $args > out.txt 2> err.txt
    read w m < <(tail -1 t.txt)
    o=$(( $(stat -c %s out.txt) + $(stat -c %s err.txt) ))
    printf "%-18s %-6s %9s %9.1f %9s\n" "$f-$s" $mode $w $(echo "$m/1024" | bc -l) $o
  done
done; done
