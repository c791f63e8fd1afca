#!/bin/sh
# hidden-state.sh "CFLAGS_EXTRA" OBJ... - the library objects have no hidden
# state and depend on libm only:
#   1. no undefined reference to an allocator (malloc, calloc, realloc, free,
#      ...), the printf family or other stdio, exit/abort/assert, errno, or
#      anything else outside libm: every external symbol must be exported by
#      the libm the compiler links (memcpy/memset/memmove/memcmp and the
#      stack protector's __stack_chk_fail, which the compiler may insert, are
#      allowed, and so is the linker's _GLOBAL_OFFSET_TABLE_);
#   2. no writable allocated section (.data, .bss, .tdata, .tbss, COMMON, ...)
#      of non-zero size; .data.rel.ro* (read-only after relocation) is allowed.
# Instrumented builds (sanitizers, coverage) are skipped: the instrumentation
# adds exactly such references.
flags=$1
shift
case " $flags " in
*-fsanitize*|*--coverage*|*-fprofile*|*" -pg "*|*-finstrument*)
    echo "check-hidden-state: skipped for an instrumented build ($flags)"
    exit 0 ;;
esac
[ $# -gt 0 ] || { echo "check-hidden-state: no objects" >&2; exit 1; }
for tool in nm objdump; do
    command -v $tool >/dev/null 2>&1 || { echo "check-hidden-state: $tool (binutils) missing" >&2; exit 1; }
done

tmp=${TMPDIR:-/tmp}/hidden-state.$$
trap 'rm -f "$tmp".*' EXIT INT TERM

# symbols defined by the objects themselves (internal references are fine)
nm --defined-only -g "$@" 2>/dev/null | awk 'NF == 3 { print $3 }' | sort -u >"$tmp.def"

# what libm exports
libm=""
for cand in "$(${CC:-cc} -print-file-name=libm.so.6 2>/dev/null)" /lib/x86_64-linux-gnu/libm.so.6 \
            /usr/lib/x86_64-linux-gnu/libm.so.6 /lib64/libm.so.6 /usr/lib64/libm.so.6; do
    [ -n "$cand" ] && [ -f "$cand" ] && { libm=$cand; break; }
done
if [ -n "$libm" ]; then
    nm -D --defined-only "$libm" | awk 'NF >= 3 { sub(/@.*/, "", $3); print $3 }' | sort -u >"$tmp.libm"
else
    echo "check-hidden-state: libm.so.6 not found, using a built-in list of math functions"
    printf '%s\n' acos asin atan atan2 cos sin tan sincos cosh sinh tanh exp exp2 expm1 log log1p \
        log2 log10 pow sqrt cbrt hypot fabs floor ceil fmod remainder nextafter ldexp frexp \
        copysign fmin fmax round trunc erf erfc | sort -u >"$tmp.libm"
fi
printf '%s\n' memcpy memmove memset memcmp __stack_chk_fail _GLOBAL_OFFSET_TABLE_ >>"$tmp.libm"
sort -u -o "$tmp.libm" "$tmp.libm"

forbidden='^(malloc|calloc|realloc|reallocarray|free|aligned_alloc|posix_memalign|memalign|valloc|pvalloc|strdup|strndup|__libc_malloc|(__)?(v|f|vf|s|vs|sn|vsn|d|vd|as|vas)?printf(_chk)?|puts|fputs|putc|fputc|putchar|fwrite|perror|stdout|stderr|stdin|exit|_exit|_Exit|quick_exit|atexit|abort|__assert_fail|__assert_perror_fail|errno|__errno_location|getenv|setjmp|longjmp|signal|raise|rand|srand|time|clock)$'

bad=0
for o in "$@"; do
    for s in $(nm -u "$o" | awk '{ print $NF }'); do
        if printf '%s\n' "$s" | grep -Eq "$forbidden"; then
            echo "check-hidden-state: $o references $s (allocation, I/O, exit/abort or errno)"
            bad=1
        elif ! grep -qx "$s" "$tmp.def" && ! grep -qx "$s" "$tmp.libm"; then
            echo "check-hidden-state: $o references $s, which libm does not export"
            bad=1
        fi
    done
    # writable allocated sections: ALLOC without READONLY, size > 0
    if ! objdump -h "$o" | awk -v obj="$o" '
        /^ *[0-9]+ / { name = $2; size = $3; next }
        /ALLOC/ && !/READONLY/ {
            if (size !~ /^0+$/ && name !~ /^\.data\.rel\.ro/) {
                printf "check-hidden-state: %s has writable section %s (size 0x%s)\n", obj, name, size
                bad = 1
            }
        }
        END { exit bad }'; then
        bad=1
        nm "$o" | awk '$2 ~ /^[BbCDdVv]$/ { print "    symbol " $3 " (" $2 ")" }'
    fi
done
if [ $bad -ne 0 ]; then
    echo "check-hidden-state: FAILED"
    exit 1
fi
echo "check-hidden-state: $# objects: externals only from libm, no writable data"
