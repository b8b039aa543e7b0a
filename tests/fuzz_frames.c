/* fuzz_frames.c - libFuzzer target: frames_load on arbitrary bytes, in
 * both formats and auto-detected; on success the frames must be proper
 * rigid transforms and the embedded cell range must lie inside the input.
 * Build with `make fuzz`; run build/fuzz/fuzz_frames tests/fixtures/frames. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cell_src.h"
#include "frames.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* One input: AUTO, JSON and CSV loads with a small capacity. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    frame_t f[16];
    char *buf = malloc(size ? size : 1);    /* exact size: overreads trip ASan */
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    for (int fmt = FRAMES_AUTO; fmt <= FRAMES_CSV; fmt++) {
        frames_t fr;
        diag_t d;
        memset(&fr, 0, sizeof fr);
        fr.f = f;
        fr.cap = 16;
        fr.unit = fmt == FRAMES_CSV ? 25.4 : 0.0;
        diag_init(&d);
        int rc = frames_load(&fr, buf, size, (frames_format_t)fmt, "fuzz", &d);
        if (rc == 0 && d.nerr != 0)
            abort();                        /* success with errors */
        if (rc != 0 && d.nerr == 0)
            abort();                        /* failure without a message */
        if (fr.n < 0 || fr.n > fr.cap || fr.cell_end > size || fr.cell_off > fr.cell_end)
            abort();
        if (rc == 0)
            for (int i = 0; i < fr.n; i++)
                if (vm_mat3_check(&f[i].xf.r, 1e-6) != 0 || !f[i].name[0])
                    abort();
        if (rc == 0 && fr.cell_end > fr.cell_off) {
            cell_t c;
            cell_defaults(&c);
            cell_load_json(&c, buf, fr.cell_off, fr.cell_end, "fuzz", &d);
            cell_resolve(&c, &fr, "fuzz", &d);
        }
    }
    free(buf);
    return 0;
}
