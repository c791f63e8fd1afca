#!/bin/sh
# documented-codes.sh [--list | --header] HEADER - the codes each public
# function may return, read from the one place they are documented: the
# "Error codes:" line of the function's comment in the header.
#
# Form of the line (starts a line of a comment, may continue on the next
# comment lines, ends at the first "."):
#   Error codes: WHEELSET_EINVAL, WHEELSET_EDOMAIN.
#   Error codes of wheelset_f, wheelset_g: WHEELSET_EINVAL.
#   Error codes: none.
# The codes are WHEELSET_E* macros the header defines (WHEELSET_EVENT, the
# positive code of the _until drivers, included), or +1 (the "retry with a
# smaller step" of a wheelset_rhs); WHEELSET_OK is always allowed and not
# listed; "none" says the int result is not a status code.
# A line applies to the WHEELSET_API functions declared after its comment,
# up to the next comment that follows code; "of NAME, ..." restricts it to
# those names (each must be declared there), the plain form covers the
# other functions there.  Every WHEELSET_API function returning int gets
# exactly one list, and every line must apply to some function; anything
# else is an error (exit 1).
#
#   --list    (default) one line per function: NAME CODE... (or NAME none)
#   --header  a C header for the tests: the table ws_doc_table[] of
#             (name, codes), enum WS_DOC_<name> indices into it and, under
#             #ifdef WS_DOC_WRAP, a macro per function that passes its code
#             through ws_doc_checked() (see tests/doc_codes.h).
mode=list
case $1 in
--list) mode=list; shift ;;
--header) mode=header; shift ;;
esac
[ $# -eq 1 ] || { echo "usage: documented-codes.sh [--list | --header] HEADER" >&2; exit 2; }
hdr=$1
[ -r "$hdr" ] || { echo "documented-codes.sh: cannot read $hdr" >&2; exit 1; }

awk -v mode="$mode" -v src="$hdr" '
function fail(msg) { printf "documented-codes.sh: %s:%d: %s\n", src, FNR, msg > "/dev/stderr"; bad = 1 }
function trim(s) { sub(/^[ \t]+/, "", s); sub(/[ \t]+$/, "", s); return s }
# one complete tag text "Error codes[ of N, ...]: LIST" (without the ".")
function add_tag(t,    head, list, names, n, i, k, nm, c) {
    if (!match(t, /^Error codes( of [^:]*)?:/)) { fail("malformed Error codes line: " t); return }
    head = substr(t, 1, RLENGTH - 1); list = trim(substr(t, RLENGTH + 1))
    if (list == "") { fail("empty Error codes list"); return }
    if (list != "none") {
        n = split(list, c, /[ \t]*,[ \t]*/)
        for (i = 1; i <= n; i++) {
            c[i] = trim(c[i])
            if (c[i] != "+1" && !(c[i] in defined)) { fail("not a WHEELSET_E* code of the header: " c[i]); return }
        }
        list = ""
        for (i = 1; i <= n; i++) list = list (i > 1 ? " " : "") c[i]
    }
    ntag++; tag_list[ntag] = list; tag_used[ntag] = 0; tag_line[ntag] = FNR
    if (head ~ / of /) {
        sub(/^Error codes of /, "", head)
        n = split(head, names, /[ \t]*,[ \t]*/)
        tag_names[ntag] = ""
        for (i = 1; i <= n; i++) {
            nm = trim(names[i])
            if (nm !~ /^wheelset_[A-Za-z0-9_]+$/) { fail("not a function name in Error codes of: " nm); return }
            if (nm in named) { fail(nm " has two Error codes lines"); return }
            named[nm] = ntag; tag_names[ntag] = tag_names[ntag] " " nm
        }
    } else {
        if (plain) fail("two plain Error codes lines for the same declarations")
        plain = ntag; tag_names[ntag] = ""
    }
}
function flush(   i, n, k, nm, parts) {
    for (i = 1; i <= ntag; i++) {
        if (!tag_used[i]) {
            bad = 1
            printf "documented-codes.sh: %s:%d: Error codes line applies to no function declared after its comment\n", src, tag_line[i] > "/dev/stderr"
        }
        n = split(tag_names[i], parts, " ")
        for (k = 1; k <= n; k++)
            if (!(parts[k] in declared_here)) {
                bad = 1
                printf "documented-codes.sh: %s:%d: Error codes of %s: not declared after this comment\n", src, tag_line[i], parts[k] > "/dev/stderr"
            }
    }
    ntag = 0; plain = 0
    for (nm in named) delete named[nm]
    for (nm in declared_here) delete declared_here[nm]
}
function declare(name, isint,    t) {
    declared_here[name] = 1
    if (name in codes) { fail(name " declared twice"); return }
    t = (name in named) ? named[name] : (isint ? plain : 0)
    if (!t) {
        if (isint) fail(name " returns int but has no Error codes line")
        return
    }
    tag_used[t] = 1
    codes[name] = tag_list[t]
    order[++nfn] = name
}
BEGIN { incom = 0; seen_code = 0; intag = 0; pending = 0 }
{
    line = $0
    if (!incom && line ~ /^[ \t]*#/) {
        if (match(line, /^[ \t]*#[ \t]*define[ \t]+WHEELSET_E[A-Z0-9_]+[ \t(]/)) {
            d = line; sub(/^[ \t]*#[ \t]*define[ \t]+/, "", d); sub(/[ \t(].*/, "", d); defined[d] = 1
        }
        next
    }
    if (!incom) {
        if (line ~ /^[ \t]*\/\*/) {
            if (seen_code) { flush(); seen_code = 0 }
            incom = 1
        } else if (line ~ /[^ \t]/) {
            seen_code = 1
            if (!pending && line ~ /(^|[^A-Za-z0-9_])WHEELSET_API([^A-Za-z0-9_]|$)/) {
                pending = 1
                pint = line ~ /WHEELSET_API[ \t]+int[ \t]/
            }
            if (pending && match(line, /wheelset_[A-Za-z0-9_]+[ \t]*\(/)) {
                nm = substr(line, RSTART, RLENGTH); sub(/[ \t]*\($/, "", nm)
                declare(nm, pint)
                pending = 0
            }
            next
        }
    }
    if (incom) {
        t = line
        sub(/^[ \t]*\/\*+/, "", t); sub(/^[ \t]*\*+([ \t]|$)/, "", t)
        ends = sub(/\*\/.*$/, "", t)
        t = trim(t)
        if (!intag && index(t, "Error codes") == 1) { intag = 1; buf = "" }
        if (intag) {
            buf = trim(buf " " t)
            if ((p = index(buf, ".")) > 0) { add_tag(substr(buf, 1, p - 1)); intag = 0 }
        }
        if (ends) {
            if (intag) { fail("Error codes line without its final \".\" in the comment"); intag = 0 }
            incom = 0
        }
    }
}
END {
    flush()
    if (bad) exit 1
    if (mode == "list") {
        for (i = 1; i <= nfn; i++) print order[i], (codes[order[i]] == "" ? "none" : codes[order[i]])
        exit 0
    }
    print "/* documented_codes.h - generated by scripts/documented-codes.sh from " src ":"
    print " * the codes each public function may return (besides WHEELSET_OK), from"
    print " * the \"Error codes:\" lines of the header.  Do not edit. */"
    print "#ifndef WHEELSET_DOCUMENTED_CODES_H"
    print "#define WHEELSET_DOCUMENTED_CODES_H"
    print ""
    print "#define WS_DOC_MAXCODES 9"
    print "typedef struct ws_doc_entry {"
    print "    const char *name;"
    print "    int ncodes;"
    print "    int codes[WS_DOC_MAXCODES];"
    print "} ws_doc_entry;"
    print ""
    print "enum ws_doc_index {"
    k = 0
    for (i = 1; i <= nfn; i++) if (codes[order[i]] != "none") print "    WS_DOC_" order[i] " = " k++ ","
    print "    WS_DOC_COUNT = " k
    print "};"
    print ""
    print "static const ws_doc_entry ws_doc_table[WS_DOC_COUNT] = {"
    for (i = 1; i <= nfn; i++) {
        nm = order[i]; if (codes[nm] == "none") continue
        n = split(codes[nm], c, " ")
        if (n > 9) { print "documented-codes.sh: " nm ": more than 9 codes" > "/dev/stderr"; exit 1 }
        s = ""
        for (j = 1; j <= n; j++) s = s (j > 1 ? ", " : "") (c[j] == "+1" ? "1" : c[j])
        printf "    { \"%s\", %d, { %s } },\n", nm, n, s
    }
    print "};"
    print ""
    print "#ifdef WS_DOC_WRAP"
    for (i = 1; i <= nfn; i++) {
        nm = order[i]; if (codes[nm] == "none") continue
        printf "#define %s(...) ws_doc_checked(WS_DOC_%s, (%s)(__VA_ARGS__))\n", nm, nm, nm
    }
    print "#endif"
    print ""
    print "#endif"
}
' "$hdr"
