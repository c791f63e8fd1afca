#!/bin/sh
# ensure-fuzzer.sh CC - make sure CC can link -fsanitize=fuzzer,address,undefined.
# As root on Debian it installs clang and libclang-rt-14-dev (the libFuzzer
# runtime of Debian 12's clang 14) with apt-get; otherwise it prints the command.
cc=${1:-clang}
probe() {
    printf '#include <stddef.h>\n#include <stdint.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n' \
        | "$cc" -fsanitize=fuzzer,address,undefined -x c - -o /dev/null 2>/dev/null
}
probe && exit 0
pkgs="clang libclang-rt-14-dev"
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "$cc cannot link libFuzzer: installing $pkgs with apt-get" >&2
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $pkgs) >&2 || exit 1
    probe && exit 0
fi
echo "libFuzzer is missing for $cc. On Debian 12 install it with:" >&2
echo "    sudo apt-get install -y $pkgs" >&2
exit 1
