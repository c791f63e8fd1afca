#!/bin/sh
# amalgamate.sh SRCDIR OUT - writes the whole library as one C file OUT
# (next to a copy of wheelset.h): the internal headers inlined once, at
# their first #include, then every SRCDIR/*.c in name order, as it is: plain
# concatenation.  That works because the file-scope names of each file
# (static functions and objects, typedefs, struct tags, enumerators and
# macros) carry the file's own prefix (ode_, rk45_/RK45_, dop_/DOP_, ws_,
# ...), so that none reaches into another file; this script checks it and
# fails on a clash: a file-scope name of one file that occurs as an
# identifier in the code of another file (comments and strings aside), which
# in the shared translation unit would be a redefinition, a macro expanded
# where it was not meant, or a -Wshadow warning.  The internal functions that
# files share (ws_*, declared in the internal headers) become static, so
# the file exports only the API.  The result compiles alone as C99 with the
# library's warnings; a firmware build adds it to its sources (or #includes
# it, with WHEELSET_API defined as static to keep every function local).  At
# its end the files' own macros are #undef'd, so that they do not reach a
# file that includes it.  WS_NAMES_OUT=FILE: also write every file-scope
# name of SRCDIR, the internal headers' included ("name file" lines;
# tests/single/names.sh checks their prefixes).
set -e
src=$1 out=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/wheelset-amalg.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
files=$(ls "$src"/*.c | LC_ALL=C sort)
hdrs=$(ls "$src"/*.h 2>/dev/null | LC_ALL=C sort || true)

# each file's code without comments, string and character literals
# (NAME.code for NAME.c, NAME.hcode for NAME.h)
for f in $files $hdrs; do
    case $f in *.h) code=$tmp/$(basename "$f" .h).hcode ;; *) code=$tmp/$(basename "$f" .c).code ;; esac
    awk '
        BEGIN { inc = 0 }
        {
            line = $0; o = ""; i = 1; n = length(line)
            while (i <= n) {
                c = substr(line, i, 1); c2 = substr(line, i, 2)
                if (inc) { if (c2 == "*/") { inc = 0; i += 2 } else i++; continue }
                if (c2 == "/*") { inc = 1; i += 2; o = o " "; continue }
                if (c2 == "//") break
                if (c == "\"" || c == "\047") {
                    q = c; i++
                    while (i <= n && substr(line, i, 1) != q) i += (substr(line, i, 1) == "\\") ? 2 : 1
                    i++; o = o " "; continue
                }
                o = o c; i++
            }
            print o
        }' "$f" > "$code"
done

# file-scope names of one file's code CODE: "name LABEL"
file_names() {
    awk -v file="$1" '
        /^(static|WS_ALWAYS_INLINE|WS_NOINLINE)[ \t]/ {
            d = $0
            while (d !~ /[(\[=;{]/ && (getline l) > 0) d = d " " l
            sub(/[(\[=;{].*/, "", d)
            n = split(d, w, /[^A-Za-z0-9_]+/)
            while (n > 0 && w[n] == "") n--
            if (n > 0) print w[n], file
        }
        /^typedef[ \t]/ { intd = 1; depth = 0; fp = "" }
        intd {
            t = $0; o = gsub(/\{/, "{", t); c = gsub(/\}/, "}", t); depth += o - c
            # a function pointer type: the name is the one in (*name)
            if (depth == 0 && fp == "" && match($0, /\([ \t]*\*[ \t]*[A-Za-z_][A-Za-z0-9_]*[ \t]*\)/)) {
                fp = substr($0, RSTART, RLENGTH); gsub(/[^A-Za-z0-9_]/, "", fp)
            }
            if (depth == 0 && $0 ~ /;[ \t]*$/) {
                l = $0; sub(/;[ \t]*$/, "", l); n = split(l, w, /[^A-Za-z0-9_]+/)
                while (n > 0 && w[n] == "") n--
                if (fp != "") print fp, file
                else if (n > 0) print w[n], file
                intd = 0
            }
        }
        /^(typedef[ \t]+)?enum([ \t]+[A-Za-z_][A-Za-z0-9_]*)?[ \t]*\{?[ \t]*$/ || /^(typedef[ \t]+)?enum[^;]*\{/ { inenum = 1; body = "" }
        inenum {
            body = body " " $0
            if ($0 ~ /\}/) {
                inenum = 0
                sub(/^[^{]*\{/, "", body); sub(/\}.*/, "", body)
                k = split(body, items, ",")
                for (i = 1; i <= k; i++) {
                    it = items[i]; sub(/=.*/, "", it); gsub(/[^A-Za-z0-9_]/, " ", it)
                    split(it, w, " "); if (w[1] != "") print w[1], file
                }
            }
        }
        /^(typedef[ \t]+)?(struct|union|enum)[ \t]+[A-Za-z_][A-Za-z0-9_]*/ {
            l = $0; sub(/^typedef[ \t]+/, "", l); split(l, w, /[^A-Za-z0-9_]+/); print w[2], file
        }
        /^[ \t]*#[ \t]*define[ \t]+[A-Za-z_]/ {
            l = $0; sub(/^[ \t]*#[ \t]*define[ \t]+/, "", l); sub(/[^A-Za-z0-9_].*/, "", l); print l, file
        }
    ' "$2"
}
for f in $files; do b=$(basename "$f" .c); file_names "$b" "$tmp/$b.code"; done | LC_ALL=C sort -u > "$tmp/names"
# the internal headers' names too, for WS_NAMES_OUT (every file-scope name
# of the library, "name file": tests/single/names.sh checks their prefixes)
for f in $hdrs; do b=$(basename "$f" .h); file_names "$b.h" "$tmp/$b.hcode"; done | LC_ALL=C sort -u > "$tmp/hnames"
[ -z "${WS_NAMES_OUT:-}" ] || cat "$tmp/names" "$tmp/hnames" > "$WS_NAMES_OUT"
# one pass over every file's identifiers (what grep -w would match)
codes=""
for f in $files; do codes="$codes $tmp/$(basename "$f" .c).code"; done
# shellcheck disable=SC2086
awk '
    FNR == NR { own[$1] = own[$1] " " $2 " "; next }
    FNR == 1 { ob = FILENAME; sub(/.*\//, "", ob); sub(/\.code$/, "", ob) }
    {
        k = split($0, w, /[^A-Za-z0-9_]+/)
        for (i = 1; i <= k; i++) {
            t = w[i]
            if (t == "" || !(t in own)) continue
            m = split(own[t], fs, " ")
            for (j = 1; j <= m; j++)
                if (fs[j] != ob) print "  " t " of src/" fs[j] ".c occurs in src/" ob ".c"
        }
    }' "$tmp/names" $codes | LC_ALL=C sort -u > "$tmp/clash"
if [ -s "$tmp/clash" ]; then
    echo "amalgamate: FAILED: file-scope names clash in one translation unit (give them the file's prefix):" >&2
    cat "$tmp/clash" >&2
    exit 1
fi

{
    echo "/*"
    echo " * wheelset.c - libwheelset $(sed -n 's/^#define WHEELSET_VERSION_\(MAJOR\|MINOR\|PATCH\)[[:space:]]*\([0-9]*\).*/\2/p' include/wheelset.h 2>/dev/null | paste -sd. -) as a single C99 file (generated by"
    echo " * scripts/amalgamate.sh from src/; do not edit).  Compile it together with"
    echo " * wheelset.h; it needs only libm.  Build flags of the library:"
    echo " *   -std=c99 -O2 -ffp-contract=off (never -ffast-math)."
    echo " */"
    echo "#define WHEELSET_AMALGAMATION 1"
    echo "#include \"wheelset.h\""
    done_h=""
    for f in $files; do
        b=$(basename "$f" .c)
        echo
        echo "/* ======================================================== src/$b.c */"
        awk -v srcdir="$src" -v done_h="$done_h" '
            BEGIN { split(done_h, d, " "); for (i in d) seen[d[i]] = 1 }
            /^[ \t]*#[ \t]*include[ \t]*"wheelset\.h"/ { next }
            /^[ \t]*#[ \t]*include[ \t]*"[^"]*"/ {
                h = $0; sub(/^[^"]*"/, "", h); sub(/".*/, "", h)
                if (!(h in seen)) {
                    seen[h] = 1
                    print "/* ---------------------------------------- src/" h " */"
                    while ((getline l < (srcdir "/" h)) > 0) {
                        if (l ~ /^[ \t]*#[ \t]*include[ \t]*"wheelset\.h"/) continue
                        # internal functions shared by several files become
                        # static: their later definitions inherit the linkage
                        if (l ~ /^[A-Za-z_]/ && l !~ /^(static|typedef|struct|union|enum|extern|WS_ALWAYS_INLINE|WS_NOINLINE)[ \t]/ &&
                            l ~ /(^|[^A-Za-z0-9_])ws_[A-Za-z0-9_]*[ \t]*\(/)
                            l = "static " l
                        print l
                    }
                    close(srcdir "/" h)
                    print "/* ---------------------------------------- end of src/" h " */"
                }
                next
            }
            { print }
        ' "$f"
        for h in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" | grep -v '^wheelset\.h$' || true); do
            case " $done_h " in *" $h "*) ;; *) done_h="$done_h $h" ;; esac
        done
    done
    # the files' own macros end with the library (an including file, e.g.
    # the single header's WHEELSET_IMPLEMENTATION unit, does not see them)
    echo
    echo "/* ============================================ end of the files' macros */"
    for f in $files; do
        sed -n 's/^[[:space:]]*#[[:space:]]*define[[:space:]]\{1,\}\([A-Za-z_][A-Za-z0-9_]*\).*/\1/p' "$f"
    done | LC_ALL=C sort -u | sed 's/^/#undef /'
} > "$tmp/out.c"
mv -f "$tmp/out.c" "$out"
echo "amalgamate: $out from $(echo $files | wc -w | tr -d ' ') files ($(wc -l < "$out" | tr -d ' ') lines; $(wc -l < "$tmp/names" | tr -d ' ') file-scope names, no clash)"
