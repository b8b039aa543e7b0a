/* bench_kin.c - time per FK call, per IK call (all solutions) and per
 * nearest-solution call of the HP6, as medians over batches; joints uniform
 * in the limit box, IK targets are FK of those joints (so every target is
 * reachable). The nearest-solution figure is the emulator's per-tick call:
 * robot_ik_nearest on the +-180 limit box (T keeps +-360), from the joints
 * of the previous pose. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "robot.h"
#include "vmath.h"

#define NPOSE 4096
#define BATCHES 201
#define CALLS 20000

/* Wall time in ns. */
static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Deterministic uniform numbers in [0, 1) (xorshift64*). */
static double rnd(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

int main(void)
{
    robot_model_t m;
    if (robot_model_get("HP6", &m) != 0)
        return 3;
    double (*q)[ROBOT_NJ] = malloc(sizeof(double[NPOSE][ROBOT_NJ]));
    xform_t *pose = malloc(sizeof(xform_t[NPOSE]));
    double *t_fk = malloc(sizeof(double[BATCHES])), *t_ik = malloc(sizeof(double[BATCHES]));
    double *t_nr = malloc(sizeof(double[BATCHES]));
    if (!q || !pose || !t_fk || !t_ik || !t_nr) {
        fprintf(stderr, "bench_kin: out of memory\n");
        return 3;
    }
    robot_model_t wide = m;     /* as emu_motion_init widens the limits */
    for (int j = 0; j < ROBOT_NJ; j++) {
        if (wide.lim_lo[j] > -180.0)
            wide.lim_lo[j] = -180.0;
        if (wide.lim_hi[j] < 180.0)
            wide.lim_hi[j] = 180.0;
    }
    unsigned long long seed = 0x2545F4914F6CDD1DULL;
    for (int i = 0; i < NPOSE; i++) {
        for (int j = 0; j < ROBOT_NJ; j++)
            q[i][j] = m.lim_lo[j] + (m.lim_hi[j] - m.lim_lo[j]) * rnd(&seed);
        robot_fk(&m, q[i], &pose[i]);
    }

    volatile double sink = 0.0;
    long nsol = 0;
    for (int b = 0; b < BATCHES; b++) {
        double acc = 0.0;
        double t0 = now_ns();
        for (int i = 0; i < CALLS; i++) {
            xform_t f;
            robot_fk(&m, q[i & (NPOSE - 1)], &f);
            acc += f.p.x;
        }
        double t1 = now_ns();
        for (int i = 0; i < CALLS; i++) {
            double sols[ROBOT_IK_MAX][ROBOT_NJ];
            int n = robot_ik(&m, &pose[i & (NPOSE - 1)], sols);
            nsol += n;
            if (n > 0)
                acc += sols[0][0];
        }
        double t2 = now_ns();
        for (int i = 0; i < CALLS; i++) {
            double qn[ROBOT_NJ];
            if (robot_ik_nearest(&wide, &pose[i & (NPOSE - 1)], q[(i - 1) & (NPOSE - 1)], qn) == 0)
                acc += qn[0];
        }
        double t3 = now_ns();
        sink = sink + acc;
        t_fk[b] = (t1 - t0) / CALLS;
        t_ik[b] = (t2 - t1) / CALLS;
        t_nr[b] = (t3 - t2) / CALLS;
    }
    qsort(t_fk, BATCHES, sizeof *t_fk, cmp_double);
    qsort(t_ik, BATCHES, sizeof *t_ik, cmp_double);
    qsort(t_nr, BATCHES, sizeof *t_nr, cmp_double);
    printf("HP6 kinematics: %d batches x %d calls, %d random poses in the limit box,\n"
           "%.2f solutions per IK call on average (360-degree equivalents included)\n",
           BATCHES, CALLS, NPOSE, (double)nsol / ((double)BATCHES * CALLS));
    printf("fastest batch: fk %.1f ns, ik %.1f ns (the medians below are the figures)\n",
           t_fk[0], t_ik[0]);
    printf("bench: fk_ns %.1f ns\n", t_fk[BATCHES / 2]);
    printf("bench: ik_all_solutions_ns %.1f ns\n", t_ik[BATCHES / 2]);
    printf("bench: ik_nearest_wide_ns %.1f ns\n", t_nr[BATCHES / 2]);
    free(q);
    free(pose);
    free(t_fk);
    free(t_ik);
    free(t_nr);
    return sink == 12345.678 ? 1 : 0;   /* keeps the results alive */
}
