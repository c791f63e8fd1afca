#!/bin/sh
# debian-symbols.sh MAP HEADER - prints the dpkg symbols file of the shared
# library (debian/libwheelsetMAJOR.symbols) from the version script MAP:
# every global symbol with the release that introduced it, which is its
# node's (WHEELSET_M.N -> M.N.0), and each node's own symbol.  The package
# name and soname come from HEADER's WHEELSET_VERSION_MAJOR.  Never edit the
# symbols file by hand: `make debian-files` writes it, `make check-debian`
# fails when it and MAP disagree.
here=$(dirname "$0")
map=$1 hdr=$2
major=$(sed -n 's/^#define WHEELSET_VERSION_MAJOR[[:space:]]*\([0-9][0-9]*\).*/\1/p' "$hdr")
[ -n "$major" ] || { echo "debian-symbols.sh: no WHEELSET_VERSION_MAJOR in $hdr" >&2; exit 1; }
raw=$(sh "$here/map-functions.sh" "$map") || exit 1
echo "libwheelset.so.$major libwheelset$major #MINVER#"
echo "* Build-Depends-Package: libwheelset-dev"
printf '%s\n' "$raw" | awk -v major="$major" '
    function release(node,  v) {
        v = node; sub(/^WHEELSET_/, "", v)
        if (v !~ /^[0-9]+\.[0-9]+$/ || v !~ ("^" major "\\.")) {
            print "debian-symbols.sh: node " node " is not WHEELSET_" major ".N" > "/dev/stderr"; bad = 1
        }
        return v ".0"
    }
    $1 == "node" { print " " $2 "@" $2 " " release($2) }
    $1 == "sym"  { print " " $2 "@" $3 " " release($3) }
    END { exit bad }' | LC_ALL=C sort
