#!/bin/sh
# debian-changelog.sh HEADER CHANGELOG - when the newest entry of the
# Debian changelog is not the header's version (WHEELSET_VERSION_*), adds
# an entry for it on top (maintainer and distribution as in the newest
# entry).  The package version thus always comes from the header.
hdr=$1 cl=$2
ver=$(sed -n 's/^#define WHEELSET_VERSION_\(MAJOR\|MINOR\|PATCH\)[[:space:]]*\([0-9]*\).*/\2/p' "$hdr" | paste -sd. -)
cver=$(sed -n '1s/^libwheelset (\([^)]*\)).*/\1/p' "$cl")
[ "$cver" = "$ver" ] && exit 0
who=$(sed -n 's/^ -- \(.*>\)  .*/\1/p' "$cl" | head -n 1)
dist=$(sed -n '1s/^[^)]*) \([^;]*\);.*/\1/p' "$cl")
{
    printf 'libwheelset (%s) %s; urgency=medium\n\n' "$ver" "${dist:-unstable}"
    printf '  * Release %s (see CHANGELOG.md).\n\n' "$ver"
    printf ' -- %s  %s\n\n' "$who" "$(LC_ALL=C date -R)"
    cat "$cl"
} > "$cl.tmp" && mv -f "$cl.tmp" "$cl"
echo "debian-changelog.sh: $cl: added $ver"
