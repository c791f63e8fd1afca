#!/bin/sh
# man-links.sh PAGE... - prints "NAME.3 PAGE.3" for every name a page
# documents (its .Nm lines in section NAME) other than the page's own name:
# the links `make install` creates so that `man NAME` finds the page.
for page in "$@"; do
    base=$(basename "$page")
    awk -v base="$base" '
        /^\.Sh / { insec = ($2 == "NAME"); next }
        insec && /^\.Nm / { n = $2; if (n ".3" != base) print n ".3", base }
    ' "$page"
done
