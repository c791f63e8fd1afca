#!/bin/sh
# cmake.sh - the CMake package files: make install into a temporary DESTDIR
# (PREFIX=/usr/local, LIBDIR=PREFIX/lib/<multiarch> as on Debian), then a tiny CMake project that
# calls find_package(wheelset MAJOR.MINOR CONFIG REQUIRED) and links one
# program to wheelset::wheelset and one to wheelset::wheelset_static; both
# run, the shared one loads libwheelset.so.MAJOR from the staging tree, the
# static one needs no libwheelset at run time.  Then the same after moving
# the staging tree elsewhere (relocatable), and find_package rejects a
# higher minor and another major (SameMajorVersion).
# Env: MAKE, CC, BUILD, CMAKE.  SKIPPED when cmake is missing, unless
# WHEELSET_REQUIRE_TOOLS=1.
set -e
MAKE=${MAKE:-make}
CC=${CC:-cc}
BUILD=${BUILD:-build}
CMAKE=${CMAKE:-cmake}
say() { echo "check-cmake: $*"; }
die() { echo "check-cmake: FAILED: $*" >&2; exit 1; }
if ! command -v "$CMAKE" >/dev/null 2>&1; then
    [ -z "$WHEELSET_REQUIRE_TOOLS" ] || die "$CMAKE is not installed (apt-get install -y cmake)"
    say "SKIPPED: $CMAKE is not installed (apt-get install -y cmake)"; exit 0
fi
root=$(mktemp -d "${TMPDIR:-/tmp}/wheelset-cmake.XXXXXX")
trap 'rm -rf "$root"' EXIT INT TERM
prefix=/usr/local
# a multiarch LIBDIR (as Debian's), which find_package searches as lib/<arch>
arch=$("$CC" -print-multiarch 2>/dev/null || true)
libdir=$prefix/lib${arch:+/$arch}
ver=$(sed -n 's/^#define WHEELSET_VERSION_\(MAJOR\|MINOR\|PATCH\)[[:space:]]*\([0-9]*\).*/\2/p' include/wheelset.h | paste -sd. -)
major=${ver%%.*}
mm=${ver%.*}
minor=${mm#*.}

$MAKE --no-print-directory -s BUILD="$BUILD" CC="$CC" DESTDIR="$root/dest" PREFIX=$prefix LIBDIR=$libdir \
    PYTHONDIR= install > "$root/install.log" 2>&1 || { cat "$root/install.log" >&2; die "make install"; }
cdir=$root/dest$libdir/cmake/wheelset
for f in wheelsetConfig.cmake wheelsetConfigVersion.cmake; do
    [ -f "$cdir/$f" ] || die "not installed: $libdir/cmake/wheelset/$f"
done
grep -q "$root" "$cdir/wheelsetConfig.cmake" && die "wheelsetConfig.cmake contains DESTDIR"
grep -q "$prefix" "$cdir/wheelsetConfig.cmake" && die "wheelsetConfig.cmake contains the prefix (not relocatable)"

mkdir -p "$root/src"
cat > "$root/src/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.5)
project(wheelset_consumer C)
find_package(wheelset ${WANT} CONFIG REQUIRED)
message(STATUS "wheelset ${wheelset_VERSION} from ${wheelset_DIR}")
add_executable(consumer_shared consumer.c)
target_link_libraries(consumer_shared PRIVATE wheelset::wheelset)
add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE wheelset::wheelset_static)
CM
cat > "$root/src/consumer.c" <<'C'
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

# consume TREE WANT: configure, build and run both programs against TREE
consume() {
    tree=$1 want=$2 b=$root/b-$(basename "$tree")
    rm -rf "$b"
    CC="$CC" "$CMAKE" -S "$root/src" -B "$b" -DWANT="$want" -DCMAKE_PREFIX_PATH="$tree$prefix" \
        -DCMAKE_FIND_USE_CMAKE_SYSTEM_PATH=OFF -DCMAKE_BUILD_TYPE=Release > "$b.log" 2>&1 \
        || { cat "$b.log" >&2; die "cmake configure against $tree"; }
    "$CMAKE" --build "$b" >> "$b.log" 2>&1 || { cat "$b.log" >&2; die "cmake --build against $tree"; }
    from=$(sed -n 's/^-- wheelset \([^ ]*\) from \(.*\)/\1 \2/p' "$b.log")
    [ "$from" = "$ver $tree$libdir/cmake/wheelset" ] || die "found: $from"
    out=$(LD_LIBRARY_PATH="$tree$libdir" "$b/consumer_shared") || die "consumer_shared failed"
    loaded=$(LD_LIBRARY_PATH="$tree$libdir" LD_TRACE_LOADED_OBJECTS=1 "$b/consumer_shared" | awk '/libwheelset/ { print $1 " => " $3 }')
    [ "$loaded" = "libwheelset.so.$major => $tree$libdir/libwheelset.so.$major" ] || die "consumer_shared loads: $loaded"
    readelf -d "$b/consumer_static" | grep -q 'NEEDED.*libwheelset' && die "consumer_static needs libwheelset.so"
    out2=$("$b/consumer_static") || die "consumer_static failed"
    [ "$out2" = "$out" ] || die "consumer_static: $out2, consumer_shared: $out"
}
consume "$root/dest" "$major.$minor"
say "find_package(wheelset $major.$minor CONFIG) in DESTDIR: wheelset::wheelset ($loaded) and wheelset::wheelset_static run: $out"
mv "$root/dest" "$root/moved"
consume "$root/moved" "$major"
say "the same after moving the installed tree (find_package(wheelset $major))"

# SameMajorVersion: a newer minor and the next major are rejected
for bad in "$major.$((minor + 1))" "$((major + 1)).0"; do
    b=$root/b-bad
    rm -rf "$b"
    if CC="$CC" "$CMAKE" -S "$root/src" -B "$b" -DWANT="$bad" -DCMAKE_PREFIX_PATH="$root/moved$prefix" \
        -DCMAKE_FIND_USE_CMAKE_SYSTEM_PATH=OFF > "$b.log" 2>&1; then
        die "find_package(wheelset $bad) accepted version $ver"
    fi
done
say "find_package(wheelset $major.$((minor + 1))) and ($((major + 1)).0) reject $ver ($($CMAKE --version | sed -n '1s/^cmake version //p'))"
