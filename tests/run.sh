#!/bin/sh
# run.sh TEST... - runs each cmocka test program, then prints the total as
# "N passed, M failed" (exit status 1 when anything failed).
passed=0
failed=0
bad=""
for t in "$@"; do
    out=$("$t" 2>&1)
    rc=$?
    printf '%s\n' "$out"
    p=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    f=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9][0-9]*\) test.*/\1/p' | tail -n 1)
    passed=$((passed + ${p:-0}))
    failed=$((failed + ${f:-0}))
    if [ $rc -ne 0 ] && [ -z "$f" ]; then
        failed=$((failed + 1)) # crashed or failed before its summary
    fi
    [ $rc -ne 0 ] && bad="$bad $t"
done
[ -n "$bad" ] && echo "failing programs:$bad"
echo
echo "$passed passed, $failed failed"
[ -z "$bad" ]
