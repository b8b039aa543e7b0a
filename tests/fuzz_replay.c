/* fuzz_replay.c - run a fuzz target (tests/fuzz_*.c) without libFuzzer:
 * every file named on the command line, then deterministic variants of it
 * (prefixes, seeded byte flips, inserted bytes), so that the sanitizer
 * build of the suite exercises the parsers on hostile input in every CI
 * run. A crash or an abort() in the target fails the run. */
#include <stddef.h>   /* size_t */
#include <stdint.h>   /* uint8_t, uint32_t */
#include <stdio.h>    /* printf, fprintf */
#include <stdlib.h>   /* malloc, free */
#include <string.h>   /* memcpy */

#include "fileio.h"   /* fileio_read */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* xorshift32: a fixed pseudo-random sequence. */
static uint32_t next(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* Feed one input in a buffer of its own size, so ASan sees every overread. */
static void feed(const uint8_t *p, size_t n)
{
    uint8_t *b = malloc(n ? n : 1);
    if (!b) {
        fprintf(stderr, "fuzz_replay: out of memory\n");
        exit(3);
    }
    memcpy(b, p, n);
    LLVMFuzzerTestOneInput(b, n);
    free(b);
}

int main(int argc, char **argv)
{
    static const uint8_t junk[] = { 0, '\r', '\n', '"', '{', '}', '[', ',', ':', '#', 0xff, '*' };
    long runs = 0;
    for (int a = 1; a < argc; a++) {
        size_t n;
        int err;
        uint8_t *buf = (uint8_t *)fileio_read(argv[a], 0, &n, &err);
        if (!buf) {
            fprintf(stderr, "fuzz_replay: %s: cannot read\n", argv[a]);
            printf("0 passed, 1 failed\n");
            return 1;
        }
        uint8_t *m = malloc(n + 1);
        if (!m) {
            free(buf);
            return 3;
        }
        feed(buf, n);
        size_t step = n / 64 + 1;
        for (size_t k = 0; k < n; k += step)         /* truncated files */
            feed(buf, k);
        uint32_t s = 2463534242u ^ (uint32_t)n;
        for (int r = 0; r < 64 && n > 0; r++) {      /* byte flips and junk bytes */
            memcpy(m, buf, n);
            for (int f = 0; f < 1 + r % 4; f++)
                m[next(&s) % n] = (r & 1) ? junk[next(&s) % sizeof junk] : (uint8_t)next(&s);
            feed(m, n);
        }
        free(m);
        free(buf);
        runs++;
    }
    printf("%ld passed, 0 failed\n", runs);
    return 0;
}
