#!/bin/sh
# map-functions.sh MAP - reads the version script MAP and prints
#   "sym NAME NODE" for every global symbol, in file order,
#   "node NODE PARENT" for every version node (PARENT "-" for none).
# Comments (/* ... */, also over several lines) are ignored.
awk '
BEGIN { text = "" }
{ text = text " " $0 }
END {
    while ((i = index(text, "/*")) > 0) {
        rest = substr(text, i + 2); j = index(rest, "*/")
        if (j == 0) { print "map-functions.sh: unterminated comment" > "/dev/stderr"; exit 1 }
        text = substr(text, 1, i - 1) " " substr(rest, j + 2)
    }
    gsub(/\{/, " { ", text); gsub(/\}/, " } ", text); gsub(/;/, " ; ", text)
    gsub(/global:/, " global: ", text); gsub(/local:/, " local: ", text)
    n = split(text, t, /[ \t\n]+/)
    node = ""; scope = ""; after = 0
    for (i = 1; i <= n; i++) {
        w = t[i]; if (w == "") continue
        if (after) {                       # after "}": optional parent, then ";"
            if (w == ";") { print "node " node " " (parent == "" ? "-" : parent); node = ""; after = 0 }
            else parent = w
            continue
        }
        if (node == "") {
            if (t[i + 1] == "{" || (t[i + 1] == "" && t[i + 2] == "{")) { node = w; scope = ""; parent = ""; i++; continue }
            print "map-functions.sh: unexpected token " w > "/dev/stderr"; exit 1
        }
        if (w == "{") continue
        if (w == "global:" || w == "local:") { scope = w; continue }
        if (w == "}") { after = 1; continue }
        if (w == ";") continue
        if (scope == "global:") print "sym " w " " node
    }
}
' "$1"
