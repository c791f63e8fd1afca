#!/bin/sh
# run.sh TEST... - runs each cmocka test program, then prints the total as
# "N passed, M failed" (exit status 1 when anything failed).
# WS_JOBS=N runs up to N programs at a time (default 1); each program's
# output is kept whole and printed in the order of the arguments, so the
# log reads the same for any N.
jobs=${WS_JOBS:-1}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/wheelset-run.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
i=0
for t in "$@"; do
    i=$((i + 1))
    printf '%s\n%s\n' "$tmp/$i" "$t"
done | xargs -d '\n' -n 2 -P "$jobs" sh -c '"$1" > "$0.out" 2>&1; echo $? > "$0.rc"'
passed=0
failed=0
bad=""
i=0
for t in "$@"; do
    i=$((i + 1))
    out=$(cat "$tmp/$i.out" 2>/dev/null)
    rc=$(cat "$tmp/$i.rc" 2>/dev/null)
    rc=${rc:-127}
    printf '%s\n' "$out"
    p=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    f=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    passed=$((passed + ${p:-0}))
    failed=$((failed + ${f:-0}))
    if [ "$rc" -ne 0 ] && [ -z "$f" ]; then
        failed=$((failed + 1)) # crashed or failed before its summary
    fi
    [ "$rc" -ne 0 ] && bad="$bad $t"
done
[ -n "$bad" ] && echo "failing programs:$bad"
echo
echo "$passed passed, $failed failed"
[ -z "$bad" ]
