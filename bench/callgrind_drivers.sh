#!/bin/sh
# callgrind_drivers.sh BUILD - instructions per step of the adaptive drivers
# and of their plain baselines (bench/bench_drivers.c), tol 1e-8: total and
# beyond the RHS (the RHS's inclusive count subtracted).  Repeatable, unlike
# wall time on a loaded machine.  Needs valgrind; not part of make check.
set -e
B=${1:-build}/bench/bench_drivers
out=$(mktemp -d)
printf '| run | steps | RHS calls | Ir per step | Ir per step beyond the RHS |\n|---|---:|---:|---:|---:|\n'
for w in lib_rk45_X dp5_X stages_X lib_dop853_X dop853_X lib_rk45_H dp5_H stages_H lib_dop853_H dop853_H; do
    line=$(valgrind --tool=callgrind --toggle-collect=cg_run --callgrind-out-file="$out/$w" "$B" cg "$w" 2>"$out/log") || {
        tail -3 "$out/log" >&2
        echo "callgrind_drivers.sh: valgrind failed on $B (clang: build with CFLAGS_EXTRA=-gdwarf-4)" >&2
        exit 1
    }
    steps=$(echo "$line" | awk '{print $3}')
    nfev=$(echo "$line" | awk '{print $5}')
    case $w in *_X) rhs=wheelset_rhs_X ;; *) rhs=rhs_harmonic ;; esac
    ann=$(callgrind_annotate --inclusive=yes "$out/$w" 2>/dev/null)
    total=$(echo "$ann" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1; exit}')
    frhs=$(echo "$ann" | awk -v f="$rhs" '$0 ~ (":" f " ") || $0 ~ (":" f "$") {gsub(",", "", $1); print $1; exit}')
    awk -v w="$w" -v s="$steps" -v n="$nfev" -v t="$total" -v r="${frhs:-0}" \
        'BEGIN { printf "| %s | %d | %d | %.0f | %.0f |\n", w, s, n, t / s, (t - r) / s }'
done
rm -rf "$out"
