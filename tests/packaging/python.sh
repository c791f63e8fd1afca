#!/bin/sh
# python.sh - the Python routes, each followed by the binding's tests run
# against the installed copy (test_wheelset.py copied alone into a temporary
# directory, so that `import wheelset` cannot find bindings/python):
#   1. pip: a venv (--system-site-packages), `pip install --no-build-isolation ./bindings/python`
#      with the network off (PIP_NO_INDEX), the library from
#      WHEELSET_LIBRARY_PATH=$BUILD;
#   2. make install PREFIX=<temporary prefix>: the module in PYTHONDIR finds
#      the library through the directory make install wrote into it, with
#      no variable set;
#   then pip uninstall and make uninstall leave nothing.
# Env: MAKE, CC, BUILD, PYTHON (python3).
set -e
MAKE=${MAKE:-make}
CC=${CC:-cc}
BUILD=${BUILD:-build}
PYTHON=${PYTHON:-python3}
say() { echo "check-python-install: $*"; }
die() { echo "check-python-install: FAILED: $*" >&2; exit 1; }
root=$(mktemp -d "${TMPDIR:-/tmp}/wheelset-python.XXXXXX")
trap 'rm -rf "$root"' EXIT INT TERM
ver=$(sed -n 's/^#define WHEELSET_VERSION_\(MAJOR\|MINOR\|PATCH\)[[:space:]]*\([0-9]*\).*/\2/p' include/wheelset.h | paste -sd. -)
mkdir "$root/t"
cp bindings/python/test_wheelset.py "$root/t/"
lib=$(cd "$BUILD" && pwd)

# 1. pip into a venv, offline
# --system-site-packages: setuptools < 70.1 builds wheels with the separate
# wheel package, which Debian 12 has as python3-wheel (a dependency of
# python3-pip), outside the venv
"$PYTHON" -m venv --system-site-packages "$root/venv" || die "$PYTHON -m venv (apt-get install -y python3-venv)"
"$root/venv/bin/python" -c 'import setuptools, wheel' 2>/dev/null \
    || "$root/venv/bin/python" -c 'import setuptools, sys; sys.exit(tuple(map(int, setuptools.__version__.split(".")[:2])) < (70, 1))' \
    || die "the venv of $PYTHON ($("$PYTHON" -c 'import sys; print(sys.executable)' 2>/dev/null)) has no setuptools with bdist_wheel (Debian: apt-get install -y python3-setuptools python3-wheel, and PYTHON=/usr/bin/python3 if another python3 comes first in PATH)"
cp -R bindings/python "$root/pysrc"   # pip builds in the source directory: keep the tree clean
PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 "$root/venv/bin/python" -m pip install -q --no-build-isolation "$root/pysrc" \
    > "$root/pip.log" 2>&1 || { cat "$root/pip.log" >&2; die "pip install --no-build-isolation ./bindings/python"; }
got=$("$root/venv/bin/python" -m pip show wheelset 2>/dev/null | sed -n 's/^Version: //p')
[ "$got" = "$ver" ] || die "pip show wheelset: version '$got', wheelset.h says $ver"
where=$(cd "$root/t" && WHEELSET_LIBRARY_PATH="$lib" "$root/venv/bin/python" -c 'import wheelset; print(wheelset.__file__)')
case $where in "$root/venv/"*) ;; *) die "the venv imports wheelset from $where" ;; esac
(cd "$root/t" && WHEELSET_LIBRARY_PATH="$lib" "$root/venv/bin/python" test_wheelset.py) > "$root/t1.log" 2>&1 \
    || { tail -n 30 "$root/t1.log" >&2; die "the binding's tests on the pip-installed copy"; }
say "pip install --no-build-isolation ./bindings/python (offline, $("$root/venv/bin/python" -m pip --version | cut -d' ' -f1-2)): wheelset $got in ${where#$root/}; $(tail -n 1 "$root/t1.log")"
"$root/venv/bin/python" -m pip uninstall -q -y wheelset > /dev/null 2>&1 || die "pip uninstall"
left=$(cd "$root/venv" && find . -name 'wheelset*' | tr '\n' ' ')
[ -z "$left" ] || die "left in the venv after pip uninstall: $left"

# 2. make install into a real (temporary) prefix, no DESTDIR
prefix=$root/prefix
$MAKE --no-print-directory -s BUILD="$BUILD" CC="$CC" PYTHON="$PYTHON" PREFIX="$prefix" install > "$root/install.log" 2>&1 \
    || { cat "$root/install.log" >&2; die "make install PREFIX=$prefix"; }
pydir=$("$PYTHON" scripts/python-sitedir.py "$prefix")
[ -f "$pydir/wheelset.py" ] || die "make install did not write $pydir/wheelset.py"
grep -qx "_CONFIGURED_LIBDIR = '$prefix/lib'" "$pydir/wheelset.py" || die "$pydir/wheelset.py does not name $prefix/lib"
loaded=$(cd "$root/t" && env -u WHEELSET_LIBRARY_PATH -u WHEELSET_LIBRARY -u LD_LIBRARY_PATH PYTHONPATH="$pydir" \
    "$PYTHON" -c 'import wheelset; print(wheelset.library_path)')
[ "$loaded" = "$prefix/lib/libwheelset.so.1" ] || die "the make-installed module loads '$loaded'"
(cd "$root/t" && env -u WHEELSET_LIBRARY_PATH -u WHEELSET_LIBRARY -u LD_LIBRARY_PATH PYTHONPATH="$pydir" \
    "$PYTHON" test_wheelset.py) > "$root/t2.log" 2>&1 || { tail -n 30 "$root/t2.log" >&2; die "the binding's tests on the make-installed copy"; }
say "make install PREFIX=...: ${pydir#$root/} loads ${loaded#$root/} with no variable set; $(tail -n 1 "$root/t2.log")"
$MAKE --no-print-directory -s BUILD="$BUILD" CC="$CC" PYTHON="$PYTHON" PREFIX="$prefix" uninstall > /dev/null 2>&1 || die "make uninstall"
left=$(find "$prefix" -type f -o -type l | tr '\n' ' ')
[ -z "$left" ] || die "left after make uninstall: $left"
# leave $BUILD's generated files as a plain build writes them (default paths)
$MAKE --no-print-directory -s BUILD="$BUILD" CC="$CC" all >/dev/null 2>&1 || true
