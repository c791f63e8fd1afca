#!/bin/sh
# amalgamation.sh - the single-file build: build/amalgamation/wheelset.c
# compiles alone (C99, the library's warnings, -Werror), the tool built on it
# alone prints the same report (`wheelset analyze`, make demo's) as the tool
# built on libwheelset.a, every
# test program passes when linked with it instead of the library (with
# WHEELSET_AMALG_SUITE=1), and with
# WHEELSET_API defined as static an including file gets no global symbol.
# Env: CC, BUILD, PYTHON, WHEELSET_AMALG_SUITE (1: also the test suite,
# about 30 s; make packaging-check sets it).
set -e
CC=${CC:-cc}
BUILD=${BUILD:-build}
PYTHON=${PYTHON:-python3}
dir=$BUILD/amalgamation
work=$BUILD/amalgamation-test
rm -rf "$work"
mkdir -p "$work"
warn="-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror"

echo "check-amalgamation: $CC -std=c99 $warn -c $dir/wheelset.c"
"$CC" -std=c99 -O2 -ffp-contract=off $warn -I"$dir" -c "$dir/wheelset.c" -o "$work/wheelset.o"
"$CC" -std=c99 -O2 -ffp-contract=off $warn -I"$dir" -Itools tools/wheelset.c tools/report.c "$dir/wheelset.c" -lm -o "$work/wheelset"
"$work/wheelset" analyze > "$work/demo.amalgamation"
"$BUILD/wheelset" analyze > "$work/demo.library"
if command -v "$PYTHON" >/dev/null 2>&1; then
    "$PYTHON" tests/gates/numdiff.py 1e-12 "$work/demo.library" "$work/demo.amalgamation"
else
    cmp "$work/demo.library" "$work/demo.amalgamation"
fi

printf '#define WHEELSET_API static\n#include "wheelset.c"\nint embed_probe(void);\nint embed_probe(void) { return wheelset_version(); }\n' > "$work/embed.c"
"$CC" -std=c99 -O2 -ffp-contract=off -Wall -Wextra -Wno-unused-function -Werror -I"$dir" -c "$work/embed.c" -o "$work/embed.o"
globals=$(nm -g --defined-only "$work/embed.o" | awk 'NF >= 3 { print $3 }' | tr '\n' ' ')
if [ "$globals" != "embed_probe " ]; then
    echo "check-amalgamation: FAILED: with WHEELSET_API=static the globals are: $globals" >&2
    exit 1
fi
# the whole test suite, linked with the amalgamation instead of libwheelset.a
suite=""
if [ -z "$WHEELSET_AMALG_SUITE" ]; then
    suite=" (WHEELSET_AMALG_SUITE=1, as in make packaging-check, also runs the test suite on it)"
elif sh tests/ensure-cmocka.sh "$CC" >/dev/null 2>&1; then
    for o in tests/oracle/*.c; do
        "$CC" -std=c99 -O2 -g -ffp-contract=off -Iinclude -Itests -c "$o" -o "$work/oracle_$(basename "$o" .c).o"
    done
    np=0
    sh scripts/documented-codes.sh --header include/wheelset.h > "$work/documented_codes.h" || exit 1
    nw=0
    for t in tests/test_*.c; do
        b=$(basename "$t" .c)
        # white-box tests call the library's internal functions, which the
        # amalgamation makes static: they run on libwheelset.a only
        if grep -q '^#define WS_WHITE_BOX' "$t"; then
            nw=$((nw + 1))
            continue
        fi
        "$CC" -std=c99 -O2 -g -ffp-contract=off -I"$dir" -Itests -I"$work" "$t" "$work"/oracle_*.o "$work/wheelset.o" \
            -lcmocka -lm -pthread -o "$work/$b"
        "$work/$b" > "$work/$b.log" 2>&1 || { cat "$work/$b.log"; echo "check-amalgamation: FAILED: $b on the amalgamation" >&2; exit 1; }
        np=$((np + 1))
    done
    suite="; the $np test programs pass on it ($nw white-box test programs, which call internal functions, run on libwheelset.a only)"
else
    suite="; cmocka missing: the test suite was not run on it"
fi
funcs=$(nm -g --defined-only "$work/wheelset.o" | grep -c ' T wheelset_')
echo "check-amalgamation: $dir/wheelset.c ($(wc -l < "$dir/wheelset.c" | tr -d ' ') lines) compiles alone and defines $funcs API functions; wheelset analyze on it matches the library's$suite; WHEELSET_API=static leaves no global symbol"
