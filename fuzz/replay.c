/* replay.c - a main() for the fuzz harnesses without libFuzzer: runs
 * LLVMFuzzerTestOneInput once on each file named on the command line (the
 * seed corpus and the crash reproducers in fuzz/corpus/NAME/).  Built with
 * any compiler by `make fuzz-replay`, part of `make check`, so that every
 * input that ever found a bug stays a regression test.  A contract violation
 * aborts with its message. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int main(int argc, char **argv)
{
    static uint8_t buf[1 << 16];
    int i, n = 0;
    for (i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        size_t len;
        if (!f) {
            fprintf(stderr, "replay: cannot open %s\n", argv[i]);
            return 2;
        }
        len = fread(buf, 1, sizeof buf, f);
        fclose(f);
        (void)LLVMFuzzerTestOneInput(buf, len);
        n++;
    }
    printf("replay %s: %d inputs, no contract violation\n", argc > 0 ? argv[0] : "?", n);
    return 0;
}
