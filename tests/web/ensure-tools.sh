#!/bin/sh
# ensure-tools.sh build|browser - the Debian packages of make web / make check-web.
#   build:   clang, lld (wasm-ld), wasi-libc, libclang-rt-N-dev-wasm32 (N = clang's major)
#   browser: nodejs (node >= 18), chromium
# Missing ones are installed with apt-get when running as root; otherwise the
# script prints the command and fails.  WASM_CC, NODE, CHROMIUM as in mk/web.mk.
set -eu
mode=${1:-build}
cc=${WASM_CC:-clang}
need=
pkg_missing() { [ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null || true)" != "install ok installed" ]; }
case $mode in
build)
    command -v "$cc" >/dev/null 2>&1 || need="$need clang"
    command -v wasm-ld >/dev/null 2>&1 || need="$need lld"
    if command -v dpkg-query >/dev/null 2>&1; then
        pkg_missing wasi-libc && need="$need wasi-libc"
        major=$("$cc" -dumpversion 2>/dev/null | cut -d. -f1 || true)
        [ -n "$major" ] || major=14
        pkg_missing "libclang-rt-$major-dev-wasm32" && need="$need libclang-rt-$major-dev-wasm32"
    fi ;;
browser)
    command -v "${NODE:-node}" >/dev/null 2>&1 || need="$need nodejs"
    command -v "${CHROMIUM:-chromium}" >/dev/null 2>&1 || need="$need chromium" ;;
*) echo "usage: ensure-tools.sh build|browser" >&2; exit 2 ;;
esac
[ -z "$need" ] && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "web: installing$need (apt-get)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $need >/dev/null
else
    echo "web: FAILED: missing$need; install with: sudo apt-get install -y$need" >&2
    exit 1
fi
