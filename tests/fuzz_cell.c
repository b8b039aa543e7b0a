/* fuzz_cell.c - libFuzzer target: cell_load_json on arbitrary bytes, then
 * cell_check on an accepted cell; results and messages must agree and the
 * lists stay inside their capacities. Build with `make fuzz`; run
 * build/fuzz/fuzz_cell tests/fixtures/cell. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cell.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* One input as a whole cell file. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    cell_t c;
    diag_t d;
    char *buf = malloc(size ? size : 1);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    cell_defaults(&c);
    diag_init(&d);
    int rc = cell_load_json(&c, buf, 0, size, "fuzz", &d);
    if ((rc == 0) != (d.nerr == 0))
        abort();                            /* result and messages disagree */
    if (rc == 0) {
        diag_init(&d);
        int ck = cell_check(&c, "fuzz", &d);   /* rules between keys may fail */
        if ((ck == 0) != (d.nerr == 0))
            abort();
        if (c.nstations > CELL_MAX_STATIONS || c.nbends > CELL_MAX_BENDS
            || c.nobstacles > CELL_MAX_OBSTACLES || !memchr(c.job, 0, sizeof c.job)
            || !memchr(c.comment, 0, sizeof c.comment))
            abort();
    }
    free(buf);
    return 0;
}
