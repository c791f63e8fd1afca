#!/bin/sh
# deb.sh TARBALL - the Debian packages, built from the release tarball as a
# user would: unpacked in a temporary directory, `dpkg-buildpackage -us -uc
# -b` (which runs make check through dh_auto_test), lintian on the four
# packages (any E: or W: fails; --display-info shows the rest), their file
# lists (dpkg -c), then, as root, apt-get install of the .deb files, a
# pkg-config consumer and a CMake consumer (both targets) built against the
# system copy, `python3 -c 'import wheelset'`, the binding's tests on the
# installed module, `wheelset analyze`; finally apt-get purge, and no file
# of the packages is left.  Needs root (apt-get, dpkg) and the tools of
# .ci/packaging.sh (debhelper, dh-python, lintian, cmake, pkg-config).
# Env: CC, DEB_OUT (keep the .deb files and logs there).
set -e
CC=${CC:-cc}
tarball=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
say() { echo "deb: $*"; }
die() { echo "deb: FAILED: $*" >&2; exit 1; }
pkgs="libwheelset1 libwheelset-dev python3-wheelset wheelset-tools"
[ "$(id -u)" = 0 ] || die "must run as root (apt-get install, dpkg --purge)"
for p in $pkgs; do
    if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
        die "$p is already installed: purge it first"
    fi
done
work=$(mktemp -d "${TMPDIR:-/tmp}/wheelset-deb.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM
name=$(basename "$tarball" .tar.gz)
tar -xzf "$tarball" -C "$work"
t0=$(date +%s)
( cd "$work/$name" && env -u BUILD -u MAKEFLAGS -u MAKELEVEL dpkg-buildpackage -us -uc -b ) > "$work/build.log" 2>&1 \
    || { tail -n 60 "$work/build.log" >&2; die "dpkg-buildpackage -us -uc -b"; }
say "dpkg-buildpackage -us -uc -b: $(( $(date +%s) - t0 )) s; dh_auto_test: $(grep -E '^tests?:|passed' "$work/build.log" | tail -n 1)"
debs=""
for p in $pkgs; do
    f=$(ls "$work/${p}_"*.deb 2>/dev/null | head -n 1)
    [ -n "$f" ] || die "no ${p}_*.deb"
    debs="$debs $f"
done

t0=$(date +%s)
lintian --display-info --pedantic --fail-on error,warning $debs > "$work/lintian.log" 2>&1 || {
    cat "$work/lintian.log" >&2; die "lintian reports errors or warnings"; }
grep -v '^running with root privileges' "$work/lintian.log" > "$work/lintian.tags" || true
say "lintian --display-info --pedantic ($(lintian --version | cut -d' ' -f2), $(( $(date +%s) - t0 )) s): $(grep -c . "$work/lintian.tags" | tr -d ' ') tags"
sed 's/^/deb: lintian: /' "$work/lintian.tags"
for f in $debs; do
    echo "deb: dpkg -c $(basename "$f"):"
    dpkg -c "$f" | awk '{ l = $6; for (i = 7; i <= NF; i++) l = l " " $i; print "    " $1 " " l }'
    dpkg -I "$f" | sed -n 's/^ \(Depends\|Multi-Arch\|Architecture\): /    \1: /p'
done

t0=$(date +%s)
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $debs > "$work/install.log" 2>&1 || { cat "$work/install.log" >&2; die "apt-get install ./*.deb"; }
say "apt-get install of the 4 packages: $(( $(date +%s) - t0 )) s"
dpkg -L $pkgs | LC_ALL=C sort -u > "$work/owned"
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
for f in /usr/include/wheelset.h /usr/lib/$multiarch/libwheelset.so.1 /usr/lib/$multiarch/libwheelset.a \
         /usr/lib/$multiarch/pkgconfig/wheelset.pc /usr/lib/$multiarch/cmake/wheelset/wheelsetConfig.cmake \
         /usr/lib/python3/dist-packages/wheelset.py /usr/bin/wheelset; do
    [ -e "$f" ] || die "not installed: $f"
done

mkdir "$work/c"
cat > "$work/c/consumer.c" <<'C'
#include <stdio.h>
#include <wheelset.h>
int main(void)
{
    wheelset_geometry g = { 0.46, 0.025, 0.3, 0.75, 30.0 };
    wheelset_model m;
    double omega;
    if (wheelset_version() != WHEELSET_VERSION_NUMBER) return 2;
    if (wheelset_model_from_geometry(&g, &m) != WHEELSET_OK) return 3;
    if (wheelset_omega(&m, &omega) != WHEELSET_OK) return 4;
    printf("omega %.12g\n", omega);
    return 0;
}
C
"$CC" -std=c99 -Wall -Werror "$work/c/consumer.c" $(pkg-config --cflags --libs wheelset) -o "$work/c/pc" || die "pkg-config consumer"
out=$("$work/c/pc") || die "pkg-config consumer failed"
loaded=$(LD_TRACE_LOADED_OBJECTS=1 "$work/c/pc" | awk '/libwheelset/ { print $3 }')
say "pkg-config consumer ($(pkg-config --cflags --libs wheelset)): $out, loads $loaded"
cat > "$work/c/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.5)
project(consumer C)
find_package(wheelset 1 CONFIG REQUIRED)
message(STATUS "wheelset ${wheelset_VERSION} from ${wheelset_DIR}")
add_executable(consumer_shared consumer.c)
target_link_libraries(consumer_shared PRIVATE wheelset::wheelset)
add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE wheelset::wheelset_static)
CM
( CC="$CC" cmake -S "$work/c" -B "$work/c/b" && cmake --build "$work/c/b" ) > "$work/cmake.log" 2>&1 || { cat "$work/cmake.log" >&2; die "CMake consumer"; }
[ "$("$work/c/b/consumer_shared")" = "$out" ] || die "CMake consumer_shared"
[ "$("$work/c/b/consumer_static")" = "$out" ] || die "CMake consumer_static"
say "CMake consumer: $(sed -n 's/^-- wheelset //p' "$work/cmake.log"): wheelset::wheelset and wheelset::wheelset_static print the same"
py=$(cd "$work" && /usr/bin/python3 -c 'import wheelset; print(wheelset.__file__, wheelset.library_path, wheelset.version())') || die "python3 -c 'import wheelset'"
say "python3 -c 'import wheelset': $py"
mkdir "$work/t" && cp "$work/$name/bindings/python/test_wheelset.py" "$work/t/"
( cd "$work/t" && /usr/bin/python3 test_wheelset.py ) > "$work/pytest.log" 2>&1 || { tail -n 30 "$work/pytest.log" >&2; die "the binding's tests on the installed package"; }
say "the binding's tests on /usr/lib/python3/dist-packages/wheelset.py: $(tail -n 1 "$work/pytest.log")"
wheelset analyze > "$work/analyze.out" || die "wheelset analyze"
say "wheelset analyze: $(wc -l < "$work/analyze.out" | tr -d ' ') lines, first: $(head -n 1 "$work/analyze.out")"

t0=$(date +%s)
DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq $pkgs > "$work/purge.log" 2>&1 || { cat "$work/purge.log" >&2; die "apt-get purge"; }
left=""
while read -r f; do
    [ -d "$f" ] && continue        # shared directories (/usr/lib/python3/dist-packages, ...)
    if [ -e "$f" ] || [ -L "$f" ]; then left="$left $f"; fi
done < "$work/owned"
[ -z "$left" ] || die "left after purge:$left"
for d in /usr/lib/$multiarch/cmake/wheelset /usr/share/doc/libwheelset1 /usr/share/doc/libwheelset-dev \
         /usr/share/doc/python3-wheelset /usr/share/doc/wheelset-tools; do
    [ ! -e "$d" ] || die "left after purge: $d"
done
for p in $pkgs; do
    st=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null || true)
    case $st in ""|"un "*|"pn "*) ;; *) die "$p still known to dpkg: $st" ;; esac
done
[ -z "$(ls /usr/lib/python3/dist-packages/__pycache__/wheelset.* 2>/dev/null)" ] || die "byte code of wheelset left"
say "apt-get purge: $(grep -c . "$work/owned" | tr -d ' ') paths of the packages, none left ($(( $(date +%s) - t0 )) s)"
if [ -n "$DEB_OUT" ]; then mkdir -p "$DEB_OUT"; cp $debs "$work"/*.log "$DEB_OUT/"; fi
