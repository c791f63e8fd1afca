#!/bin/sh
# run-fuzz.sh DIR SECONDS MAXLEN NAME... - runs each libFuzzer harness
# DIR/fuzzbin/NAME for SECONDS seconds on a working corpus DIR/work/NAME
# seeded from fuzz/corpus/NAME (read only), then prints per harness the
# executions, executions per second, coverage and new corpus units, and
# writes them to DIR/fuzz-summary.txt.  A crash, a timeout, a leak or a
# contract violation (abort) leaves its input in DIR/artifacts/ and fails
# the run; copy it to fuzz/corpus/NAME/ to keep it as a regression input.
dir=$1
secs=$2
maxlen=$3
shift 3
mkdir -p "$dir/work" "$dir/artifacts" "$dir/logs"
summary="$dir/fuzz-summary.txt"
printf '%-12s %12s %10s %8s %8s %8s  %s\n' harness executions exec/s cov ft "+units" result >"$summary"
fail=0
for name in "$@"; do
    bin="$dir/fuzzbin/$name"
    work="$dir/work/$name"
    log="$dir/logs/$name.log"
    mkdir -p "$work" "fuzz/corpus/$name"
    echo "== fuzz $name: ${secs}s"
    ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "$bin" -max_total_time="$secs" -max_len="$maxlen" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$dir/artifacts/$name-" "$work" "fuzz/corpus/$name" \
        >"$log" 2>&1
    rc=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
    units=$(sed -n 's/^stat::new_units_added: *//p' "$log" | tail -n 1)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | sed 's/cov: //')
    ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n 1 | sed 's/ft: //')
    if [ $rc -eq 0 ]; then
        result="no crash"
    else
        result="FAILED (exit $rc)"
        fail=1
        grep -E 'CONTRACT VIOLATION|ERROR: |runtime error|SUMMARY|Test unit written' "$log" | head -n 20
        tail -n 40 "$log"
    fi
    printf '%-12s %12s %10s %8s %8s %8s  %s\n' "$name" "${execs:-?}" "${rate:-?}" "${cov:-?}" \
        "${ft:-?}" "${units:-?}" "$result" >>"$summary"
done
echo
cat "$summary"
if [ $fail -ne 0 ]; then
    echo "fuzz: FAILED; reproducers in $dir/artifacts/"
    exit 1
fi
echo "fuzz: $# harnesses, ${secs}s each, no crash, no contract violation"
