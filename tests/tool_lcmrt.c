/* tool_lcmrt.c - round trips emulator -> press -> emulator over the cell
 * bus, for tests/bench_lcm.sh (run inside its network namespace, with a
 * pressbrake node of the same cell on the bus).
 *
 *   tool_lcmrt URL CELL N
 *
 * Sends N commands through the press client of nx100emu (each one an
 * output change, beam_up toggled at UDP, which the press answers without
 * moving) and prints the median and the 90th percentile of the wall time
 * per answered command, in microseconds:
 *   bench: lcm_round_trip_median_us VALUE us
 *   bench: lcm_round_trip_p90_us VALUE us
 * Exit 1 when a command is not answered. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cell.h"
#include "cell_src.h"
#include "emu_lcm.h"
#include "emu_press.h"

/* Wall clock, s. */
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: tool_lcmrt URL CELL N\n");
        return 2;
    }
    int n = atoi(argv[3]);
    static cell_t cell;
    diag_t d;
    diag_init(&d);
    if (n < 1 || cell_load_files(&cell, NULL, argv[2], 0, 0, &d) != 0) {
        diag_print(&d, stderr);
        return 2;
    }
    size_t len;
    char *t = cell_canonical(&cell, &len);
    if (!t)
        return 3;
    emu_lcm_opts_t o;
    emu_lcm_opts_default(&o);
    o.cell_id = cell_fingerprint(t, len);
    free(t);
    char err[256];
    emu_lcm_t *l = emu_lcm_create(argv[1], &o, err, sizeof err);
    const emu_press_ops_t *ops;
    void *impl;
    if (!l || emu_lcm_press_client(l, &cell, &ops, &impl) != 0) {
        fprintf(stderr, "tool_lcmrt: %s\n", l ? "cannot subscribe" : err);
        return 3;
    }
    double *w = malloc((size_t)n * sizeof *w);
    if (!w)
        return 3;
    emu_press_cmd_t out = { 0 };
    emu_press_view_t v;
    emu_fault_t f;
    double vt = 0.0;
    int rc = 0;
    for (int i = 0; i < n + 1; i++) {           /* the first one only synchronises */
        double t0 = now();
        if (ops->step(impl, &out, vt, 0.004, &v, &f) != 0) {
            fprintf(stderr, "tool_lcmrt: %s: %s\n", f.code, f.msg);
            rc = 1;
            break;
        }
        if (i > 0)
            w[i - 1] = (now() - t0) * 1e6;
        vt += 0.004;
        out.beam_up = !out.beam_up;
    }
    emu_lcm_stats_t st;
    emu_lcm_stats(l, &st);
    if (rc == 0 && st.round_trips == n + 1) {
        qsort(w, (size_t)n, sizeof *w, cmp_d);
        printf("bench: lcm_round_trip_median_us %.1f us\n", w[n / 2]);
        printf("bench: lcm_round_trip_p90_us %.1f us\n", w[(n * 9) / 10]);
    } else if (rc == 0) {
        fprintf(stderr, "tool_lcmrt: %ld round trips for %d commands\n", st.round_trips, n + 1);
        rc = 1;
    }
    free(w);
    emu_lcm_destroy(l);
    return rc;
}
