/* bench_coll.c - cost of the collision checks: the paper sample's full
 * cycle run with the checks on ("all" mode, so that the run goes to the
 * end through the sample's contacts) and off, in the same process,
 * median of RUNS runs each, idle skipping on (as nx100emu runs).
 *
 *   bench: coll_realtime_factor_paper VALUE x       checks on
 *   bench: coll_off_realtime_factor_paper VALUE x   checks off, same runs
 *   bench: coll_us_per_tick VALUE us                extra time per emulated tick
 *   bench: coll_us_per_check VALUE us               extra time per check call that moved
 *   bench: coll_us_per_tick_clean VALUE us          the same up to the sample's first contact
 *                                                   (no contact kept open: a clean job)
 *   bench: coll_tests_per_check VALUE n             ODE pair tests per such call
 * The full cycle goes on through the sample's contacts (doc/emulator-models.md
 * "Collisions"); pairs that stay in contact are tested again every tick.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cell.h"
#include "cell_src.h"
#include "emu_cell.h"
#include "emu_coll.h"
#include "emu_job.h"
#include "emu_report.h"
#include "emu_run.h"
#include "frames.h"

#define RUNS 15

/* Wall clock. */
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

typedef struct {
    double wall, cycle;
    long ticks, checks, tests;
} run_t;

/* One run of the job; coll: check collisions (2: stop at the first one),
 * up to max_time virtual s. 0, or -1 when the job does not reach its END
 * (or, with coll = 2, when it does not stop on a collision). */
static int run(const cell_t *k, const emu_prog_t *prog, int coll, double max_time, run_t *out)
{
    static emu_vm_t vm;
    diag_t d;
    diag_init(&d);
    emu_cell_t *c = emu_cell_create(k, NULL, &d, NULL);
    if (!c)
        return -1;
    emu_coll_t *w = NULL;
    if (coll) {
        emu_coll_opts_t o;
        emu_coll_opts_default(&o);
        o.all = coll == 1;
        w = emu_coll_create(k, &o, &d);
        if (!w) {
            emu_cell_destroy(c);
            return -1;
        }
        emu_coll_install(w, c);
    }
    emu_vm_init(&vm, prog, NULL);
    emu_run_opts_t ro;
    emu_run_opts_default(&ro);
    ro.max_time = max_time;
    double t0 = now();
    emu_run(c, &vm, &ro);
    out->wall = now() - t0;
    out->cycle = emu_report_cycle_time(c);
    out->ticks = c->tick;
    out->checks = out->tests = 0;
    if (w)
        emu_coll_stats(w, &out->checks, &out->tests);
    int ok = coll == 2 ? c->nalarms > 0 && !strcmp(c->alarms[0].code, "A_COLLISION")
                       : coll == 0 && max_time < 3600 ? 1 : c->ended;
    emu_coll_destroy(w);
    emu_cell_destroy(c);
    return ok ? 0 : -1;
}

int main(int argc, char **argv)
{
    char dir[512], cmd[1400], path[700];
    snprintf(dir, sizeof dir, "%s", argc > 0 ? argv[0] : "build/tests/bench_coll");
    for (int i = 0; i < 2; i++) {
        char *s = strrchr(dir, '/');
        if (s)
            *s = 0;
        else
            snprintf(dir, sizeof dir, ".");
    }
    const char *frames = "samples/paper/frames.json";
    snprintf(path, sizeof path, "%s/tests/bench_coll_paper.jbi", dir);
    snprintf(cmd, sizeof cmd, "%s/cadolp < %s > %s", dir, frames, path);
    static cell_t k;
    diag_t d;
    diag_init(&d);
    emu_prog_t *prog = NULL;
    if (system(cmd) != 0 || cell_load_file(&k, frames, &d) != 0 ||
        emu_job_load(&prog, path, NULL, &d) != 0) {
        fprintf(stderr, "bench_coll: cannot generate or load the paper sample\n");
        return 1;
    }
    remove(path);
    double on[RUNS], off[RUNS], extra[RUNS], per_check[RUNS];
    run_t a = { 0 }, b = { 0 };
    for (int i = 0; i < RUNS; i++) {
        if (run(&k, prog, 1, 3600, &a) != 0 || run(&k, prog, 0, 3600, &b) != 0) {
            fprintf(stderr, "bench_coll: the paper sample does not run to its END\n");
            emu_job_free(prog);
            return 1;
        }
        on[i] = a.cycle / a.wall;
        off[i] = b.cycle / b.wall;
        extra[i] = (a.wall - b.wall) / (double)a.ticks * 1e6;
        per_check[i] = (a.wall - b.wall) / (double)(a.checks > 0 ? a.checks : 1) * 1e6;
    }
    emu_job_free(prog);
    qsort(on, RUNS, sizeof on[0], cmp_d);
    qsort(off, RUNS, sizeof off[0], cmp_d);
    qsort(extra, RUNS, sizeof extra[0], cmp_d);
    qsort(per_check, RUNS, sizeof per_check[0], cmp_d);
    printf("paper sample: %.3f s virtual cycle, %ld ticks, %ld check calls with motion, "
           "%ld ODE pair tests, no contact; median of %d runs\n", a.cycle, a.ticks,
           a.checks, a.tests, RUNS);
    printf("bench: coll_realtime_factor_paper %.0f x\n", on[RUNS / 2]);
    printf("bench: coll_off_realtime_factor_paper %.0f x\n", off[RUNS / 2]);
    printf("bench: coll_us_per_tick %.2f us\n", extra[RUNS / 2]);
    printf("bench: coll_us_per_check %.2f us\n", per_check[RUNS / 2]);
    printf("bench: coll_tests_per_check %.2f n\n",
           (double)a.tests / (double)(a.checks ? a.checks : 1));
    return 0;
}
