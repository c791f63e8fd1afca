#!/bin/sh
# check-man.sh HEADER PAGE... - the man pages cover the header exactly:
# every WHEELSET_API function is named (.Nm in section NAME) by exactly one
# page and no page names a function the header lacks; and each page's
# SYNOPSIS prototype (.Ft + .Fn) is the header's declaration, parameter names
# included (whitespace aside).  mandoc's lint runs separately (make check-man).
here=$(dirname "$0")
hdr=$1; shift
tmp=$(mktemp -d "${TMPDIR:-/tmp}/wheelset-man.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
err() { echo "check-man: $*" >&2; fail=1; }
[ $# -gt 0 ] || { echo "check-man: FAILED: no man pages" >&2; exit 1; }

sh "$here/header-functions.sh" "$hdr" > "$tmp/header" || fail=1
# normalised prototypes "name|ret name(args)" of the header
awk '
/^[ \t]*#/ { next }
!acc && /(^|[^A-Za-z0-9_])WHEELSET_API[ \t]/ { acc = 1; d = "" }
acc { d = d " " $0; if ($0 ~ /;/) { acc = 0; sub(/;.*/, "", d); sub(/.*WHEELSET_API[ \t]*/, "", d); print d } }
' "$hdr" > "$tmp/hproto.raw"
norm() { sed -e 's/[[:space:]]\{1,\}/ /g' -e 's/^ //' -e 's/ $//' -e 's/ *( */(/g' -e 's/ *) */)/g' \
             -e 's/ *, */, /g' -e 's/\* /*/g' -e 's/ \*/ */g'; }
norm < "$tmp/hproto.raw" | awk '{ n = $0; sub(/\(.*/, "", n); sub(/.*[ *]/, "", n); print n "|" $0 }' \
    | LC_ALL=C sort > "$tmp/hproto"

: > "$tmp/named"
: > "$tmp/mproto.raw"
for page in "$@"; do
    base=$(basename "$page" .3)
    awk -v page="$base" '
        /^\.Sh / { sec = $0; sub(/^\.Sh /, "", sec); next }
        sec == "NAME" && /^\.Nm / { print $2, page > "/dev/stderr" }
        sec == "SYNOPSIS" && /^\.Ft / { ft = $0; sub(/^\.Ft /, "", ft) }
        sec == "SYNOPSIS" && /^\.Fn / {
            line = substr($0, 5); name = line; sub(/[ \t].*/, "", name)
            rest = substr(line, length(name) + 1); args = ""; n = 0
            while (match(rest, /"[^"]*"|[^ \t"]+/)) {
                a = substr(rest, RSTART, RLENGTH); rest = substr(rest, RSTART + RLENGTH)
                gsub(/"/, "", a); args = args (n++ ? ", " : "") a
            }
            sep = (ft ~ /\*$/) ? "" : " "
            print ft sep name "(" args ")"
        }
    ' "$page" >> "$tmp/mproto.raw" 2>> "$tmp/named"
done
awk '{ print $1 }' "$tmp/named" | LC_ALL=C sort > "$tmp/named.all"
LC_ALL=C sort -u "$tmp/named.all" > "$tmp/named.set"
dups=$(LC_ALL=C comm -23 "$tmp/named.all" "$tmp/named.set" | grep '^wheelset_' | tr '\n' ' ')
[ -z "$dups" ] || err "named by more than one page: $dups"
grep '^wheelset_' "$tmp/named.set" > "$tmp/named.fn"
missing=$(LC_ALL=C comm -23 "$tmp/header" "$tmp/named.fn" | tr '\n' ' ')
[ -z "$missing" ] || err "no man page names (.Nm in NAME): $missing"
extra=$(LC_ALL=C comm -13 "$tmp/header" "$tmp/named.fn" | tr '\n' ' ')
[ -z "$extra" ] || err "pages name functions the header lacks: $extra"

# every cross reference .Xr NAME 3 resolves to a page or a link
for page in "$@"; do awk '/^\.Xr [A-Za-z0-9_]+ 3/ { print $2 }' "$page"; done | LC_ALL=C sort -u > "$tmp/xr"
dangling=$(LC_ALL=C comm -23 "$tmp/xr" "$tmp/named.set" | tr '\n' ' ')
[ -z "$dangling" ] || err "cross references to no page: $dangling"

norm < "$tmp/mproto.raw" | awk '{ n = $0; sub(/\(.*/, "", n); sub(/.*[ *]/, "", n); print n "|" $0 }' \
    | LC_ALL=C sort -u > "$tmp/mproto"
while IFS='|' read -r name proto; do
    m=$(awk -F'|' -v n="$name" '$1 == n { print $2 }' "$tmp/mproto")
    if [ -z "$m" ]; then
        grep -qx "$name" "$tmp/named.fn" && err "$name: no .Fn prototype in its page's SYNOPSIS"
    elif [ "$m" != "$proto" ]; then
        err "$name: SYNOPSIS says '$m', the header says '$proto'"
    fi
done < "$tmp/hproto"

[ $fail -eq 0 ] || { echo "check-man: FAILED" >&2; exit 1; }
echo "check-man: $(wc -l < "$tmp/header" | tr -d ' ') header functions, each named by one of $# pages with the header's prototype"
