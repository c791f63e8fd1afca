#!/bin/sh
# header-functions.sh HEADER - prints, one per line and sorted, the names of
# the functions the header declares with WHEELSET_API (the exported API).
# The name is the first wheelset_* identifier followed by "(" on the
# WHEELSET_API line or on the lines after it, up to the declaration's end.
awk '
/^[ \t]*#/ { next }
{
    line = $0
    if (!pending) {
        if (line !~ /(^|[^A-Za-z0-9_])WHEELSET_API([^A-Za-z0-9_]|$)/) next
        pending = 1
    }
    if (match(line, /wheelset_[A-Za-z0-9_]+[ \t]*\(/)) {
        name = substr(line, RSTART, RLENGTH)
        sub(/[ \t]*\($/, "", name)
        print name
        pending = 0
    } else if (line ~ /;/) {
        print "header-functions.sh: WHEELSET_API declaration without a wheelset_ name: " line > "/dev/stderr"
        bad = 1
        pending = 0
    }
}
END { exit bad }
' "$1" | LC_ALL=C sort -u
