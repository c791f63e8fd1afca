#!/bin/sh
# ensure-cmocka.sh CC - make sure cmocka's header and library are usable.
# Run as root on Debian/Ubuntu without cmocka it installs libcmocka-dev with
# apt-get; otherwise it prints the exact command and fails.
cc=${1:-cc}
probe() {
    printf '#include <stdarg.h>\n#include <stddef.h>\n#include <stdint.h>\n#include <setjmp.h>\n#include <cmocka.h>\nint main(void) { return 0; }\n' \
        | "$cc" -x c - -lcmocka -o /dev/null 2>/dev/null
}
probe && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "cmocka not found: installing libcmocka-dev with apt-get" >&2
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libcmocka-dev) >&2 || exit 1
    probe && exit 0
fi
echo "cmocka is missing. On Debian/Ubuntu install it with:" >&2
echo "    sudo apt-get install -y libcmocka-dev" >&2
exit 1
