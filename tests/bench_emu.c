/* bench_emu.c - emulator speed: virtual seconds per wall second for the
 * full cycle of the generated sample jobs (no collision checks), median
 * of 31 runs, with and without skipping idle ticks.
 *
 *   bench: emu_realtime_factor VALUE x           (minimal sample, idle skip on)
 *   bench: emu_realtime_factor_noskip VALUE x    (every tick run)
 *   bench: emu_realtime_factor_paper VALUE x     (paper sample, when it runs)
 * and the same per CPU second (_cpu): on a shared machine the wall figure
 * includes the time other processes hold the CPU.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cell.h"
#include "emu_cell.h"
#include "emu_job.h"
#include "emu_report.h"
#include "emu_run.h"
#include "cell_src.h"
#include "frames.h"

#define RUNS 31

/* Wall clock (clock_id CLOCK_MONOTONIC) or the process's CPU time. */
static double now(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median realtime factor of RUNS runs of job on cell; < 0 when the job
 * does not run to its END. */
static double factor(const cell_t *k, const emu_prog_t *prog, int skip, double *cycle,
                     double *cpu)
{
    static emu_vm_t vm;
    double f[RUNS], g[RUNS];
    emu_run_opts_t ro;
    emu_run_opts_default(&ro);
    ro.skip_idle = skip;
    for (int i = 0; i < RUNS; i++) {
        diag_t d;
        diag_init(&d);
        emu_cell_t *c = emu_cell_create(k, NULL, &d, NULL);
        if (!c)
            return -1.0;
        emu_vm_init(&vm, prog, NULL);
        double t0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
        int r = emu_run(c, &vm, &ro);
        double t1 = now(CLOCK_MONOTONIC), c1 = now(CLOCK_PROCESS_CPUTIME_ID);
        *cycle = emu_report_cycle_time(c);
        emu_cell_destroy(c);
        if (r != 0)
            return -1.0;
        f[i] = *cycle / (t1 - t0 > 1e-9 ? t1 - t0 : 1e-9);
        g[i] = *cycle / (c1 - c0 > 1e-9 ? c1 - c0 : 1e-9);
    }
    qsort(f, RUNS, sizeof f[0], cmp_d);
    qsort(g, RUNS, sizeof g[0], cmp_d);
    *cpu = g[RUNS / 2];
    return f[RUNS / 2];
}

/* Generate and load a sample job; NULL on failure. */
static emu_prog_t *load_sample(const char *dir, const char *sample, cell_t *k)
{
    char cmd[1400], path[700], frames[200];
    snprintf(frames, sizeof frames, "samples/%s/frames.json", sample);
    snprintf(path, sizeof path, "%s/tests/bench_emu_%s.jbi", dir, sample);
    snprintf(cmd, sizeof cmd, "%s/cadolp < %s > %s", dir, frames, path);
    if (system(cmd) != 0)
        return NULL;
    diag_t d;
    diag_init(&d);
    if (cell_load_file(k, frames, &d) != 0)
        return NULL;
    emu_prog_t *prog = NULL;
    if (emu_job_load(&prog, path, NULL, &d) != 0)
        return NULL;
    remove(path);
    return prog;
}

int main(int argc, char **argv)
{
    char dir[512];
    snprintf(dir, sizeof dir, "%s", argc > 0 ? argv[0] : "build/tests/bench_emu");
    for (int i = 0; i < 2; i++) {
        char *s = strrchr(dir, '/');
        if (s)
            *s = 0;
        else
            snprintf(dir, sizeof dir, ".");
    }
    static cell_t k;
    emu_prog_t *prog = load_sample(dir, "minimal", &k);
    if (!prog) {
        fprintf(stderr, "bench_emu: cannot generate or load the minimal sample\n");
        return 1;
    }
    double cyc = 0.0, fc, gc, hc;
    double f = factor(&k, prog, 1, &cyc, &fc);
    double g = factor(&k, prog, 0, &cyc, &gc);
    emu_job_free(prog);
    if (f < 0.0 || g < 0.0) {
        fprintf(stderr, "bench_emu: the minimal sample does not run to its END\n");
        return 1;
    }
    printf("minimal sample: %.3f s virtual cycle, median of %d runs\n", cyc, RUNS);
    printf("bench: emu_realtime_factor %.0f x\n", f);
    printf("bench: emu_realtime_factor_cpu %.0f x\n", fc);
    printf("bench: emu_realtime_factor_noskip %.0f x\n", g);
    printf("bench: emu_realtime_factor_noskip_cpu %.0f x\n", gc);
    prog = load_sample(dir, "paper", &k);
    if (prog) {
        double h = factor(&k, prog, 1, &cyc, &hc);
        emu_job_free(prog);
        if (h > 0.0) {
            printf("paper sample: %.3f s virtual cycle\n", cyc);
            printf("bench: emu_realtime_factor_paper %.0f x\n", h);
            printf("bench: emu_realtime_factor_paper_cpu %.0f x\n", hc);
        }
        else
            printf("paper sample: ends on an alarm, not timed\n");
    }
    return 0;
}
