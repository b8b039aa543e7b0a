/* test_kin.c - HP6 kinematics against the shared ground-truth vectors, IK
 * round trips, singular poses, RCONF selection, and the --fk/--ik
 * functions of the command line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell.h"
#include "kin_cli.h"
#include "robot.h"
#include "test.h"
#include "vmath.h"

#define FK_CSV "../shared/kinematics/vectors_fk.csv"
#define IK_CSV "../shared/kinematics/vectors_ik.csv"
#define MAXCOL 40
#define MAXROW 2000

/* ==== CSV reading ==== */

/* Numeric rows of a CSV file: '#' lines and the header (first field not a
 * number) are skipped. Returns the row count, or -1 when the file cannot be
 * read or a row has a column count other than ncol. */
static int read_csv(const char *path, int ncol, double (*rows)[MAXCOL], int maxrow)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        fprintf(stderr, "%s: cannot open\n", path);
        return -1;
    }
    char line[4096];
    int n = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n')
            continue;
        char *p = line, *end;
        strtod(p, &end);
        if (end == p)
            continue;               /* header */
        if (n >= maxrow) {
            fclose(f);
            return -1;
        }
        int c = 0;
        for (;;) {
            double v = strtod(p, &end);
            if (end == p || c >= MAXCOL)
                break;
            rows[n][c++] = v;
            p = end;
            if (*p != ',')
                break;
            p++;
        }
        if (c != ncol) {
            fprintf(stderr, "%s: row %d has %d columns, expected %d\n", path, n, c, ncol);
            fclose(f);
            return -1;
        }
        n++;
    }
    fclose(f);
    return n;
}

/* The pose of a vectors row: position at col, 9 matrix entries after it. */
static xform_t row_pose(const double *row, int col)
{
    xform_t x;
    x.p = vm_v3(row[col], row[col + 1], row[col + 2]);
    for (int i = 0; i < 9; i++)
        x.r.m[i / 3][i % 3] = row[col + 3 + i];
    return x;
}

static robot_model_t hp6(void)
{
    robot_model_t m;
    if (robot_model_get("HP6", &m) != 0)
        abort();
    return m;
}

/* Position (mm) and rotation (rad) distance of two poses. */
static double pos_err(const xform_t *a, const xform_t *b)
{
    return vm_norm(vm_sub(a->p, b->p));
}
static double rot_err(const xform_t *a, const xform_t *b)
{
    return vm_mat3_angle(&a->r, &b->r);
}

/* Deterministic uniform numbers for the random tests (xorshift64*). */
static double rnd(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

/* ==== model table ==== */

static int test_model_table(void)
{
    robot_model_t m;
    CHECK(robot_model_get("hp6", &m) == 0);
    CHECK(strcmp(m.model, "HP6") == 0);
    CHECK(m.a1 == 150.0 && m.a2 == -155.0 && m.c2 == 570.0 && m.c3 == 635.0 && m.c4 == 95.0);
    CHECK(m.lim_lo[1] == -90.0 && m.lim_hi[2] == 150.0 && m.vmax[5] == 500.0);
    CHECK(robot_model_get("HP7", &m) == -1);
    CHECK(robot_model_get(NULL, &m) == -1);
    return 0;
}

/* ==== forward kinematics ==== */

static int test_fk_canonical(void)
{
    robot_model_t m = hp6();
    double q0[6] = { 0, 0, 0, 0, 0, 0 }, q1[6] = { 0, 0, 0, 0, -90, 0 }, p[6];
    xform_t f;
    robot_fk(&m, q0, &f);
    CHECK_NEAR(f.p.x, 880.0, 1e-9);
    CHECK_NEAR(f.p.y, 0.0, 1e-9);
    CHECK_NEAR(f.p.z, 725.0, 1e-9);
    CHECK_NEAR(f.r.m[0][2], 1.0, 1e-15);        /* flange z along +X */
    robot_fk(&m, q1, &f);
    vm_pose_from_xf(&f, p);
    CHECK_NEAR(p[0], 785.0, 1e-9);
    CHECK_NEAR(p[2], 630.0, 1e-9);
    CHECK_NEAR(p[3], 180.0, 1e-9);              /* tool down: 180, not -180 */
    CHECK_NEAR(p[4], 0.0, 1e-9);
    CHECK_NEAR(p[5], 0.0, 1e-9);
    /* TCP: 100 mm along the flange z axis */
    double tp[6] = { 0, 0, 100, 0, 0, 0 };
    xform_t tool = vm_xf_from_pose(tp), tcp;
    robot_fk_tcp(&m, q0, &tool, &tcp);
    CHECK_NEAR(tcp.p.x, 980.0, 1e-9);
    CHECK_NEAR(tcp.p.z, 725.0, 1e-9);
    return 0;
}

/* One standard DH link: Rz(th) Tz(d) Tx(a) Rx(al), radians. */
static xform_t dh_link(double th, double d, double a, double al)
{
    xform_t x;
    mat3_t rz = vm_rotz(th), rx = vm_rotx(al);
    x.r = vm_mat3_mul(&rz, &rx);
    x.p = vm_v3(a * cos(th), a * sin(th), d);
    return x;
}

/* FK against an independent chain with libm's trigonometry: the HP6 in
 * standard DH, Yaskawa convention (doc/jbi-format.md), on random joints over two
 * turns each way (every quadrant of the argument reduction). */
static int test_fk_dh(void)
{
    static const double off[6] = { 0, -90, 0, 0, 0, 0 }, d[6] = { 0, 0, 0, -635, 0, -95 };
    static const double a[6] = { 150, 570, 155, 0, 0, 0 }, al[6] = { -90, 180, -90, 90, -90, 180 };
    robot_model_t m = hp6();
    unsigned long long seed = 77;
    for (int t = 0; t < 20000; t++) {
        double q[6];
        xform_t ref = vm_xf_identity(), f;
        for (int j = 0; j < 6; j++) {
            q[j] = 1440.0 * rnd(&seed) - 720.0;
            if (t % 5 == 0)
                q[j] = 45.0 * (double)(int)(32.0 * rnd(&seed) - 16.0);   /* octant edges */
            xform_t l = dh_link((q[j] + off[j]) * VM_DEG, d[j], a[j], al[j] * VM_DEG);
            ref = vm_xf_mul(&ref, &l);
        }
        robot_fk(&m, q, &f);
        CHECK(pos_err(&f, &ref) < 1e-9);
        CHECK(rot_err(&f, &ref) < 1e-13);
    }
    return 0;
}

/* The arm's joint points (for drawing) are the origins of the DH chain's
 * frames: L axis, elbow, the forearm's corner, the wrist centre and the
 * flange, on random joints; p[0] lies on the S axis. */
static int test_fk_points(void)
{
    static const double off[6] = { 0, -90, 0, 0, 0, 0 }, d[6] = { 0, 0, 0, -635, 0, -95 };
    static const double a[6] = { 150, 570, 155, 0, 0, 0 }, al[6] = { -90, 180, -90, 90, -90, 180 };
    static const int pt_of_frame[6] = { 1, 2, 3, 4, 4, 5 };
    robot_model_t m = hp6();
    unsigned long long seed = 99;
    int n = 0;
    for (int t = 0; t < 2000; t++) {
        double q[6];
        vec3_t p[ROBOT_NPTS];
        for (int j = 0; j < 6; j++)
            q[j] = 340.0 * rnd(&seed) - 170.0;
        robot_fk_points(&m, q, p);
        CHECK_NEAR(p[0].x, 0.0, 1e-12);
        CHECK_NEAR(p[0].y, 0.0, 1e-12);
        xform_t ref = vm_xf_identity(), f;
        for (int j = 0; j < 6; j++) {
            xform_t l = dh_link((q[j] + off[j]) * VM_DEG, d[j], a[j], al[j] * VM_DEG);
            ref = vm_xf_mul(&ref, &l);
            vec3_t e = vm_sub(ref.p, p[pt_of_frame[j]]);
            CHECK(vm_norm(e) < 1e-9);
            n++;
        }
        robot_fk(&m, q, &f);
        CHECK(vm_norm(vm_sub(f.p, p[5])) == 0.0);
    }
    CHECK(n == 12000);
    return 0;
}

/* All 200 rows of vectors_fk.csv: position, rotation matrix, flags. */
static int test_fk_vectors(void)
{
    double (*rows)[MAXCOL] = malloc(sizeof(double[MAXROW][MAXCOL]));
    CHECK(rows != NULL);
    int n = read_csv(FK_CSV, 28, rows, MAXROW);
    robot_model_t m = hp6();
    int bad = 0;
    for (int i = 0; i < n && !bad; i++) {
        const double *r = rows[i];
        xform_t f, want = row_pose(r, 7);
        robot_fk(&m, r + 1, &f);
        robot_conf_t c;
        robot_conf(&m, r + 1, &c);
        double p[6];
        vm_pose_from_xf(&f, p);
        mat3_t back = vm_rot_from_rpy_deg(p[3], p[4], p[5]);
        if (pos_err(&f, &want) > 1e-6 || rot_err(&f, &want) > 1e-9
            || vm_mat3_angle(&back, &f.r) > 1e-12) {
            fprintf(stderr, "fk row %d: pos %g rot %g\n", i, pos_err(&f, &want), rot_err(&f, &want));
            bad = 1;
        }
        for (int k = 0; k < 6; k++)
            if (c.f[k] != (int)r[22 + k]) {
                fprintf(stderr, "fk row %d: flag %d is %d\n", i, k, c.f[k]);
                bad = 1;
            }
    }
    free(rows);
    CHECK(n == 200);
    CHECK(!bad);
    return 0;
}

/* ==== inverse kinematics ==== */

/* Every pose of vectors_ik.csv: the solution set equals the file's (each
 * listed one found within 1e-6 deg with equal flags, none extra), and every
 * solution reproduces the pose. */
static int test_ik_vectors(void)
{
    double (*rows)[MAXCOL] = malloc(sizeof(double[MAXROW][MAXCOL]));
    CHECK(rows != NULL);
    int n = read_csv(IK_CSV, 35, rows, MAXROW);
    robot_model_t m = hp6();
    int bad = 0, poses = 0, matched = 0;
    for (int i = 0; i < n && !bad; ) {
        int nsol = (int)rows[i][16], id = (int)rows[i][0];
        /* The file's pose has 6 decimals in mm, which near a straight elbow
         * moves the solutions by more than 1e-6 deg (pose 22: 0.76 deg from
         * straight). The target is therefore FK of the first listed
         * solution (9 decimals), checked to be the file's pose; the file's
         * pose as printed must still give every solution within 1e-4 deg. */
        xform_t file = row_pose(rows[i], 1), want;
        robot_fk(&m, rows[i] + 19, &want);
        if (pos_err(&want, &file) > 1e-6 || rot_err(&want, &file) > 1e-9) {
            fprintf(stderr, "ik pose %d: first solution is not the pose\n", id);
            bad = 1;
        }
        double sols[ROBOT_IK_MAX][6], fsols[ROBOT_IK_MAX][6];
        int ns = robot_ik(&m, &want, sols);
        int nf = robot_ik(&m, &file, fsols);
        if (nf != nsol) {
            fprintf(stderr, "ik pose %d (as printed): %d solutions, file has %d\n", id, nf, nsol);
            bad = 1;
        }
        for (int s = 0; s < nsol && s < nf && i + s < n; s++) {
            int found = 0;
            for (int k = 0; k < nf && !found; k++) {
                found = 1;
                for (int j = 0; j < 6 && found; j++)
                    found = fabs(fsols[k][j] - rows[i + s][19 + j]) <= 1e-4;
            }
            if (!found) {
                fprintf(stderr, "ik pose %d (as printed): solution %d not found\n", id, s);
                bad = 1;
            }
        }
        poses++;
        if (ns != nsol) {
            fprintf(stderr, "ik pose %d: %d solutions, file has %d\n", id, ns, nsol);
            bad = 1;
        }
        int used[ROBOT_IK_MAX] = { 0 };
        for (int s = 0; s < nsol && i + s < n; s++) {
            const double *r = rows[i + s];
            int found = -1;
            for (int k = 0; k < ns && found < 0; k++) {
                int same = !used[k];
                for (int j = 0; j < 6 && same; j++)
                    same = fabs(sols[k][j] - r[19 + j]) <= 1e-6;
                if (same)
                    found = k;
            }
            if (found < 0) {
                fprintf(stderr, "ik pose %d: solution %d not found\n", id, s);
                bad = 1;
                continue;
            }
            used[found] = 1;
            matched++;
            robot_conf_t c;
            robot_conf(&m, sols[found], &c);
            for (int k = 0; k < 6; k++)
                if (c.f[k] != (int)r[25 + k]) {
                    fprintf(stderr, "ik pose %d sol %d: flag %d is %d\n", id, s, k, c.f[k]);
                    bad = 1;
                }
        }
        for (int k = 0; k < ns; k++) {
            xform_t f;
            robot_fk(&m, sols[k], &f);
            if (pos_err(&f, &want) > 1e-6 || rot_err(&f, &want) > 1e-9
                || robot_limit_violation(&m, sols[k]) != -1) {
                fprintf(stderr, "ik pose %d: solution %d is off or outside\n", id, k);
                bad = 1;
            }
        }
        i += nsol > 0 ? nsol : 1;
    }
    free(rows);
    CHECK(n == 827);
    CHECK(poses == 100);
    CHECK(matched == 827);
    CHECK(!bad);
    return 0;
}

static void random_joints(const robot_model_t *m, unsigned long long *s, double q[6])
{
    for (int j = 0; j < 6; j++)
        q[j] = m->lim_lo[j] + (m->lim_hi[j] - m->lim_lo[j]) * rnd(s);
}

/* FK of random joints -> IK contains those joints; every solution is exact
 * and inside the limits; no solution appears twice. Run on the HP6 and on
 * a variant with b != 0, c1 != 0 and other offsets. */
static int roundtrip(const robot_model_t *m, int count)
{
    int full = 0;
    unsigned long long seed = 0x9E3779B97F4A7C15ULL;
    for (int t = 0; t < count; t++) {
        double q[6], sols[ROBOT_IK_MAX][6];
        random_joints(m, &seed, q);
        xform_t f;
        robot_fk(m, q, &f);
        int n = robot_ik(m, &f, sols), found = 0;
        CHECK(n >= 1 && n <= ROBOT_IK_MAX);
        for (int k = 0; k < n; k++) {
            xform_t g;
            robot_fk(m, sols[k], &g);
            CHECK(pos_err(&f, &g) < 1e-7);
            CHECK(rot_err(&f, &g) < 1e-11);
            CHECK(robot_limit_violation(m, sols[k]) == -1);
            double d = 0.0;
            for (int j = 0; j < 6; j++)
                d = fmax(d, fabs(sols[k][j] - q[j]));
            if (d < 1e-7)
                found++;
            for (int l = 0; l < k; l++) {
                double e = 0.0;
                for (int j = 0; j < 6; j++)
                    e = fmax(e, fabs(sols[k][j] - sols[l][j]));
                CHECK(e > 1e-6);
            }
        }
        if (n == ROBOT_IK_MAX) {
            full++;
            continue;               /* wide limits: the table is full */
        }
        CHECK(found == 1);
        /* nearest to the joints themselves is the joints, and so is the
         * nearest with their own configuration */
        double qn[6];
        robot_conf_t c;
        robot_conf(m, q, &c);
        CHECK(robot_ik_nearest(m, &f, q, qn) == 0);
        for (int j = 0; j < 6; j++)
            CHECK_NEAR(qn[j], q[j], 1e-7);
        CHECK(robot_ik_conf(m, &f, &c, q, qn) == 0);
        for (int j = 0; j < 6; j++)
            CHECK_NEAR(qn[j], q[j], 1e-7);
    }
    CHECK(full < count / 20);
    return 0;
}

static int test_ik_roundtrip_hp6(void)
{
    robot_model_t m = hp6();
    return roundtrip(&m, 3000);
}

static int test_ik_roundtrip_variant(void)
{
    robot_model_t m = hp6();
    m.b = 40.0;
    m.c1 = 450.0;
    m.a1 = 180.0;
    m.offset[1] = 10.0;
    m.offset[3] = 30.0;
    m.sign[4] = 1;
    return roundtrip(&m, 2000);
}

/* Wider limits: S and B with 360-degree neighbours, T over three turns
 * (the general candidate paths of the solver). */
static int test_ik_roundtrip_wide(void)
{
    robot_model_t m = hp6();
    m.lim_lo[0] = -190.0;
    m.lim_hi[0] = 190.0;
    m.lim_lo[4] = -200.0;
    m.lim_hi[4] = 200.0;
    m.lim_lo[5] = -540.0;
    m.lim_hi[5] = 540.0;
    return roundtrip(&m, 2000);
}

/* Unreachable and invalid poses give no solution and no NaN. */
static int test_ik_unreachable(void)
{
    robot_model_t m = hp6();
    double sols[ROBOT_IK_MAX][6], q[6];
    double far[6] = { 3000, 0, 0, 0, 0, 0 };
    xform_t f = vm_xf_from_pose(far);
    CHECK(robot_ik(&m, &f, sols) == 0);
    CHECK(robot_ik_nearest(&m, &f, NULL, q) == -1);
    robot_conf_t c = { { 0 } };
    CHECK(robot_ik_conf(&m, &f, &c, NULL, q) == -1);
    f.p.x = (double)NAN;
    CHECK(robot_ik(&m, &f, sols) == 0);
    double nanrot[6] = { 800, 0, 500, (double)NAN, 0, 0 };
    f = vm_xf_from_pose(nanrot);
    CHECK(robot_ik(&m, &f, sols) == 0);
    /* a sweep through and beyond the workspace: finite outputs only */
    unsigned long long seed = 12345;
    for (int t = 0; t < 20000; t++) {
        double p[6] = { -2000 + 4000 * rnd(&seed), -2000 + 4000 * rnd(&seed),
                        -2000 + 4000 * rnd(&seed), -180 + 360 * rnd(&seed),
                        -180 + 360 * rnd(&seed), -180 + 360 * rnd(&seed) };
        if (t % 7 == 0)
            p[0] = p[1] = 0.0;                  /* on the S axis */
        f = vm_xf_from_pose(p);
        int n = robot_ik(&m, &f, sols);
        CHECK(n >= 0 && n <= ROBOT_IK_MAX);
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < 6; j++)
                CHECK(isfinite(sols[k][j]));
            xform_t g;
            robot_fk(&m, sols[k], &g);
            CHECK(pos_err(&f, &g) < 1e-6 && rot_err(&f, &g) < 1e-9);
        }
    }
    return 0;
}

/* Straight wrist (B = 0): R is 0 (robot_ik) or the reference's R, T takes
 * the rest; the pose is kept. */
static int test_ik_wrist_singular(void)
{
    robot_model_t m = hp6();
    double q[6] = { 10, 20, 30, 40, 0, 50 }, sols[ROBOT_IK_MAX][6], qn[6];
    xform_t f;
    robot_fk(&m, q, &f);
    int n = robot_ik(&m, &f, sols), hit = 0;
    CHECK(n > 0);
    for (int k = 0; k < n; k++) {
        xform_t g;
        robot_fk(&m, sols[k], &g);
        CHECK(pos_err(&f, &g) < 1e-7 && rot_err(&f, &g) < 1e-9);
        if (fabs(sols[k][0] - 10) < 1e-9 && fabs(sols[k][1] - 20) < 1e-9 && sols[k][3] == 0.0
            && fabs(sols[k][4]) < 1e-9) {
            CHECK_NEAR(vm_wrap_deg(sols[k][5] - 90.0), 0.0, 1e-9);   /* R + T kept */
            hit++;
        }
    }
    CHECK(hit == 2);                            /* T = 90 and T = -270 */
    CHECK(robot_ik_nearest(&m, &f, q, qn) == 0);
    for (int j = 0; j < 6; j++)
        CHECK_NEAR(qn[j], q[j], 1e-9);
    /* the same from a reference with R = -100: R follows it */
    double ref[6] = { 10, 20, 30, -100, 0, 0 };
    CHECK(robot_ik_nearest(&m, &f, ref, qn) == 0);
    CHECK_NEAR(qn[3], -100.0, 1e-9);
    CHECK_NEAR(vm_wrap_deg(qn[3] + qn[5] - 90.0), 0.0, 1e-9);
    robot_conf_t c;
    robot_conf(&m, qn, &c);
    CHECK(c.f[0] == 0);                         /* B = 0 counts as flip */
    /* nearly straight: every solution still reproduces the pose */
    static const double tiny[] = { 1e-3, 1e-5, 1e-7, 3e-8, 5e-9, 1e-9, -1e-7, 1e-12 };
    for (size_t i = 0; i < sizeof tiny / sizeof tiny[0]; i++) {
        q[4] = tiny[i];
        robot_fk(&m, q, &f);
        n = robot_ik(&m, &f, sols);
        CHECK(n > 0);
        for (int k = 0; k < n; k++) {
            xform_t g;
            robot_fk(&m, sols[k], &g);
            CHECK(pos_err(&f, &g) < 1e-7);
            CHECK(rot_err(&f, &g) < 1e-9);
        }
    }
    return 0;
}

/* Wrist centre on the S axis: S is 0 (robot_ik) or the reference's S. */
static int test_ik_axis_singular(void)
{
    robot_model_t m = hp6();
    /* flange straight up above the base, wrist centre at (0, 0, 800) */
    double p[6] = { 0, 0, 800 + 95, 0, 0, 0 }, sols[ROBOT_IK_MAX][6], qn[6];
    xform_t f = vm_xf_from_pose(p);
    int n = robot_ik(&m, &f, sols);
    CHECK(n > 0);
    for (int k = 0; k < n; k++) {
        xform_t g;
        robot_fk(&m, sols[k], &g);
        CHECK(pos_err(&f, &g) < 1e-7 && rot_err(&f, &g) < 1e-9);
        CHECK(sols[k][0] == 0.0);               /* S +-180 is outside the box */
    }
    double ref[6] = { 35, 0, 0, 0, -90, 0 };
    CHECK(robot_ik_nearest(&m, &f, ref, qn) == 0);
    CHECK_NEAR(qn[0], 35.0, 1e-12);
    xform_t g;
    robot_fk(&m, qn, &g);
    CHECK(pos_err(&f, &g) < 1e-7 && rot_err(&f, &g) < 1e-9);
    robot_conf_t c;
    robot_conf(&m, qn, &c);
    CHECK(c.f[2] == 0);                         /* on the axis is front */
    return 0;
}

/* Straight elbow (U = u*): upper and lower arm coincide and are given once. */
static int test_ik_elbow_singular(void)
{
    robot_model_t m = hp6();
    double ustar = atan2(635.0, 155.0) / VM_DEG;
    double q[6] = { 0, 30, ustar, 20, -60, 10 }, sols[ROBOT_IK_MAX][6];
    xform_t f;
    robot_fk(&m, q, &f);
    int n = robot_ik(&m, &f, sols), hit = 0;
    CHECK(n > 0);
    for (int k = 0; k < n; k++) {
        xform_t g;
        robot_fk(&m, sols[k], &g);
        CHECK(pos_err(&f, &g) < 1e-6 && rot_err(&f, &g) < 1e-9);
        for (int l = 0; l < k; l++) {
            double e = 0.0;
            for (int j = 0; j < 6; j++)
                e = fmax(e, fabs(sols[k][j] - sols[l][j]));
            CHECK(e > 1e-6);
        }
        double d = 0.0;
        for (int j = 0; j < 6; j++)
            d = fmax(d, fabs(sols[k][j] - q[j]));
        hit += d < 1e-3;
    }
    CHECK(hit == 1);
    robot_conf_t c;
    robot_conf(&m, q, &c);
    CHECK(c.f[1] == 1);                         /* straight counts as lower */
    return 0;
}

/* RCONF of known joints and selection by configuration. */
static int test_conf(void)
{
    robot_model_t m = hp6();
    robot_conf_t c;
    double q[6] = { -175 + 360, 0, 0, -180, -10, 200 };
    robot_conf(&m, q, &c);
    CHECK(c.f[0] == 1 && c.f[1] == 0 && c.f[2] == 0 && c.f[3] == 1 && c.f[4] == 1 && c.f[5] == 1);
    double q2[6] = { 0, 0, 100, 179.9, 10, -179.9 };
    robot_conf(&m, q2, &c);
    CHECK(c.f[0] == 0 && c.f[1] == 1 && c.f[3] == 0 && c.f[4] == 0 && c.f[5] == 0);
    /* pose 1 of the IK vectors: ask for each of its configurations */
    double pj[6] = { 30, 20, -10, 45, -60, 90 }, sols[ROBOT_IK_MAX][6], qc[6];
    xform_t f;
    robot_fk(&m, pj, &f);
    int n = robot_ik(&m, &f, sols);
    CHECK(n == 12);
    for (int k = 0; k < n; k++) {
        robot_conf(&m, sols[k], &c);
        CHECK(robot_ik_conf(&m, &f, &c, sols[k], qc) == 0);
        for (int j = 0; j < 6; j++)
            CHECK_NEAR(qc[j], sols[k][j], 1e-9);
    }
    /* rear + R>=180 does not exist for this pose */
    robot_conf_t none = { { 1, 0, 1, 1, 0, 0 } };
    CHECK(robot_ik_conf(&m, &f, &none, NULL, qc) == -1);
    return 0;
}

static int test_limit_violation(void)
{
    robot_model_t m = hp6();
    double q[6] = { 170, -90, 150, -180, 135, 360 };
    CHECK(robot_limit_violation(&m, q) == -1);
    q[2] = 150.000001;
    CHECK(robot_limit_violation(&m, q) == 2);
    q[2] = 0;
    q[5] = (double)NAN;
    CHECK(robot_limit_violation(&m, q) == 5);
    q[5] = 0;
    q[0] = -170.5;
    CHECK(robot_limit_violation(&m, q) == 0);
    return 0;
}

/* ==== the solver against a plain reference ==== */

/* The joint values base + k*360 inside limits [lo, hi] (each widened by
 * 1e-9 deg and snapped onto it), ascending. */
static int ref_cands(double base, double lo, double hi, double out[8])
{
    int n = 0;
    for (int k = -3; k <= 3; k++) {
        double v = base + 360.0 * k;
        if (v >= lo - 1e-9 && v <= hi + 1e-9 && n < 8)
            out[n++] = fmin(fmax(v, lo), hi);
    }
    return n;
}

/* Every solution of an opw arm with b = 0 as doc/kinematics.md describes
 * it (order, singular choices, limits), written plainly: libm's
 * trigonometry, one branch at a time, candidates by a loop over turns. */
static int ref_ik(const robot_model_t *m, const xform_t *f, double sols[ROBOT_IK_MAX][6])
{
    const double (*r)[3] = f->r.m;
    double cx = f->p.x - m->c4 * r[0][2], cy = f->p.y - m->c4 * r[1][2];
    double cz = f->p.z - m->c4 * r[2][2];
    double rho = hypot(cx, cy), tz = cz - m->c1;
    double k = hypot(m->a2, m->c3), psi = atan2(m->a2, m->c3);
    double t4ref = (0.0 - m->offset[3]) * VM_DEG;
    int n = 0;
    for (int side = 0; side < 2; side++) {
        double t1 = rho < 1e-9 ? -m->offset[0] * m->sign[0] * VM_DEG : atan2(cy, cx);
        double nx = rho - m->a1;
        if (side == 1) {
            t1 -= VM_PI;
            nx = rho + m->a1;
        }
        double d2 = nx * nx + tz * tz, d = sqrt(d2);
        double u2 = (d2 + m->c2 * m->c2 - k * k) / (2.0 * d * m->c2);
        double u3 = (d2 - m->c2 * m->c2 - k * k) / (2.0 * m->c2 * k);
        if (fabs(u2) > 1.0 + 1e-12 || fabs(u3) > 1.0 + 1e-12)
            continue;
        if (fabs(u2) >= 1.0 - 1e-12)
            u2 = u2 > 0.0 ? 1.0 : -1.0;
        if (fabs(u3) >= 1.0 - 1e-12)
            u3 = u3 > 0.0 ? 1.0 : -1.0;
        double gam = atan2(nx, tz), sgn = side == 0 ? 1.0 : -1.0;
        int straight = fabs(u2) == 1.0 && fabs(u3) == 1.0;
        for (int arm = 0; arm < (straight ? 1 : 2); arm++) {
            double e = arm == 0 ? -1.0 : 1.0;
            double t2 = sgn * gam + e * acos(u2), t3 = -e * acos(u3) - psi;
            mat3_t rz = vm_rotz(t1), ry = vm_roty(t2 + t3);
            mat3_t r0c = vm_mat3_mul(&rz, &ry), r0ct = vm_mat3_transpose(&r0c);
            mat3_t w = vm_mat3_mul(&r0ct, &f->r);
            double (*q)[3] = w.m;
            double s5 = hypot(q[0][2], q[1][2]);
            double t5 = atan2(s5, q[2][2]);
            double t4 = s5 <= 1e-10 ? t4ref : atan2(q[1][2], q[0][2]);
            double t6 = q[2][2] >= 0.0 ? atan2(q[1][0] - q[0][1], q[0][0] + q[1][1]) - t4
                                       : t4 - atan2(-(q[0][1] + q[1][0]), q[1][1] - q[0][0]);
            for (int flip = 0; flip < 2; flip++) {
                double th[6] = { t1, t2, t3, t4 + flip * VM_PI, flip ? -t5 : t5, t6 + flip * VM_PI };
                double c[6][8];
                int nc[6], total = 1;
                for (int j = 0; j < 6; j++) {
                    double qj = vm_wrap_deg((th[j] / VM_DEG + m->offset[j]) * m->sign[j]);
                    nc[j] = ref_cands(qj, m->lim_lo[j], m->lim_hi[j], c[j]);
                    total *= nc[j];
                }
                for (int i = 0; i < total && n < ROBOT_IK_MAX; i++) {
                    int rest = i;
                    for (int j = 5; j >= 0; j--) {   /* T fastest */
                        sols[n][j] = c[j][rest % nc[j]];
                        rest /= nc[j];
                    }
                    n++;
                }
            }
        }
    }
    return n;
}

/* 100 000 poses, a quarter of them at or near a singularity (straight or
 * almost straight wrist, straight elbow, wrist centre on the S axis), on
 * the HP6 and on the +-180 limit box: robot_ik gives the reference's
 * solutions in its order. S, L, U, B agree within 1e-9 deg; R and T, which
 * alone are ill-conditioned by 1 / sin(B) near a straight wrist, within
 * 1e-9 + 1e-10 / |sin B| deg; the poses within 1e-7 mm and 1e-9 rad. */
static int test_ik_reference(void)
{
    robot_model_t hp = hp6(), wide = hp6();
    for (int j = 0; j < 5; j++) {
        wide.lim_lo[j] = -180.0;
        wide.lim_hi[j] = 180.0;
    }
    static const double tiny_b[] = { 0.0, 1e-7, -1e-6, 1e-4, 0.01 };
    double ustar = atan2(635.0, 155.0) / VM_DEG;
    unsigned long long seed = 0xD1B54A32D192ED03ULL;
    long total = 0, bad = 0;
    for (int t = 0; t < 100000; t++) {
        const robot_model_t *m = t & 1 ? &wide : &hp;
        double q[6];
        random_joints(m, &seed, q);
        int kind = t % 16;
        if (kind == 1 || kind == 2) {
            q[4] = tiny_b[(t / 16) % 5];
        } else if (kind == 3) {
            q[2] = ustar;
        }
        xform_t f;
        robot_fk(m, q, &f);
        if (kind == 4) {        /* flange up above the base: centre on the S axis */
            double p[6] = { 0, 0, 300 + 700 * rnd(&seed), 0, 0, 360 * rnd(&seed) - 180 };
            f = vm_xf_from_pose(p);
        }
        double a[ROBOT_IK_MAX][6], b[ROBOT_IK_MAX][6];
        int na = robot_ik(m, &f, a), nb = ref_ik(m, &f, b);
        total += na;
        int ok = na == nb;
        for (int k = 0; k < na && ok; k++) {
            /* R and T alone are ill-conditioned by 1 / sin(B) */
            double rt_tol = 1e-9 + 1e-10 / fmax(fabs(sin(a[k][4] * VM_DEG)), 1e-12);
            for (int j = 0; j < 6; j++)
                ok &= fabs(a[k][j] - b[k][j]) <= (j == 3 || j == 5 ? rt_tol : 1e-9);
            xform_t ga, gb;
            robot_fk(m, a[k], &ga);
            robot_fk(m, b[k], &gb);
            ok &= pos_err(&ga, &gb) < 1e-7 && rot_err(&ga, &gb) < 1e-9;
        }
        if (!ok && bad++ < 5)
            fprintf(stderr, "reference pose %d: %d solutions, reference %d\n", t, na, nb);
    }
    CHECK(bad == 0);
    CHECK(total > 100000L * 6);   /* about 8 per pose: the comparison is not empty */
    return 0;
}

/* ==== command line functions ==== */

/* A cell with the HP6 and a tool-down home, built by hand. */
static void test_cell(cell_t *c)
{
    memset(c, 0, sizeof *c);
    c->model = hp6();
    double home[6] = { 0, 0, 0, 0, -90, 0 };
    memcpy(c->home, home, sizeof home);
}

/* Run fn and capture what it prints on out and err. */
typedef int (*cli_fn)(const cell_t *, const char *, const char *, int, FILE *, FILE *);
static int capture_in(cli_fn fn, const cell_t *c, const char *arg, const char *tool,
                      int cell_frames, char *out, size_t outsz, char *err, size_t errsz)
{
    FILE *fo = tmpfile(), *fe = tmpfile();
    if (fo == NULL || fe == NULL)
        abort();
    int rc = fn(c, arg, tool, cell_frames, fo, fe);
    rewind(fo);
    rewind(fe);
    size_t n = fread(out, 1, outsz - 1, fo);
    out[n] = 0;
    n = fread(err, 1, errsz - 1, fe);
    err[n] = 0;
    fclose(fo);
    fclose(fe);
    return rc;
}

/* capture_in in the ROBOT frame (no --cell). */
static int capture(cli_fn fn, const cell_t *c, const char *arg, const char *tool,
                   char *out, size_t outsz, char *err, size_t errsz)
{
    return capture_in(fn, c, arg, tool, 0, out, outsz, err, errsz);
}

static int test_cli_fk(void)
{
    cell_t *c = malloc(sizeof *c);
    CHECK(c != NULL);
    test_cell(c);
    char out[4096], err[1024];
    int rc = capture(kin_cli_fk, c, "0,0,0,0,0,0", NULL, out, sizeof out, err, sizeof err);
    int r1 = rc == 0 && strcmp(out, "880.000000 0.000000 725.000000 0.000000 -90.000000 180.000000 0,0,0,0,0,0\n") == 0;
    rc = capture(kin_cli_fk, c, "0,0,0,0,-90,0", NULL, out, sizeof out, err, sizeof err);
    int r2 = rc == 0 && strcmp(out, "785.000000 0.000000 630.000000 180.000000 0.000000 0.000000 1,0,0,0,0,0\n") == 0;
    rc = capture(kin_cli_fk, c, " 0, 0,0,0,0,0", "0,0,100,0,0,0", out, sizeof out, err, sizeof err);
    int r3 = rc == 0 && strncmp(out, "980.000000 0.000000 725.000000 ", 31) == 0;
    rc = capture(kin_cli_fk, c, "1,2,3", NULL, out, sizeof out, err, sizeof err);
    int r4 = rc == 2 && out[0] == 0 && strstr(err, "expected 6 numbers") != NULL;
    rc = capture(kin_cli_fk, c, "1,2,x,4,5,6", NULL, out, sizeof out, err, sizeof err);
    int r5 = rc == 2 && out[0] == 0 && strstr(err, "not a number") != NULL;
    rc = capture(kin_cli_fk, c, "nan,0,0,0,0,0", NULL, out, sizeof out, err, sizeof err);
    int r6 = rc == 2 && out[0] == 0 && strstr(err, "not a finite number") != NULL;
    rc = capture(kin_cli_fk, c, "0,0,0,0,0,0,0", NULL, out, sizeof out, err, sizeof err);
    int r7 = rc == 2 && out[0] == 0;
    rc = capture(kin_cli_fk, c, "0,0,0,0,0,", NULL, out, sizeof out, err, sizeof err);
    int r8 = rc == 2 && out[0] == 0;
    rc = capture(kin_cli_fk, c, "0,0,0,0,0,0", "1,2", out, sizeof out, err, sizeof err);
    int r9 = rc == 2 && out[0] == 0 && strstr(err, "--tool") != NULL;
    free(c);
    CHECK(r1);
    CHECK(r2);
    CHECK(r3);
    CHECK(r4);
    CHECK(r5);
    CHECK(r6);
    CHECK(r7);
    CHECK(r8);
    CHECK(r9);
    return 0;
}

#define HOME_LINE "0.000000 0.000000 0.000000 0.000000 -90.000000 0.000000 1,0,0,0,0,0\n"

static int test_cli_ik(void)
{
    cell_t *c = malloc(sizeof *c);
    CHECK(c != NULL);
    test_cell(c);
    char out[4096], err[1024];
    /* pose 0 of the IK vectors: 7 solutions, home itself first */
    int rc = capture(kin_cli_ik, c, "785,0,630,180,0,0", NULL, out, sizeof out, err, sizeof err);
    int lines = 0;
    for (const char *p = out; *p; p++)
        lines += *p == '\n';
    int r1 = rc == 0 && lines == 7
          && strncmp(out, HOME_LINE, strlen(HOME_LINE)) == 0
          && strstr(out, "-0.000000") == NULL;
    /* every printed solution goes back to the pose */
    int r2 = 1;
    const char *p = out;
    for (int l = 0; l < lines && r2; l++) {
        double q[6];
        char *end;
        for (int j = 0; j < 6; j++) {
            q[j] = strtod(p, &end);
            p = end;
        }
        xform_t f;
        robot_fk(&c->model, q, &f);
        r2 = fabs(f.p.x - 785) < 1e-5 && fabs(f.p.z - 630) < 1e-5 && fabs(f.r.m[2][2] + 1) < 1e-9;
        p = strchr(p, '\n') + 1;
    }
    rc = capture(kin_cli_ik, c, "3000,0,0,0,0,0", NULL, out, sizeof out, err, sizeof err);
    int r3 = rc == 1 && out[0] == 0;
    rc = capture(kin_cli_ik, c, "785,0,630,180,0", NULL, out, sizeof out, err, sizeof err);
    int r4 = rc == 2 && out[0] == 0 && strstr(err, "--ik") != NULL;
    rc = capture(kin_cli_ik, c, "785,0,630,180,0,inf", NULL, out, sizeof out, err, sizeof err);
    int r5 = rc == 2 && out[0] == 0;
    /* with a tool: the TCP pose of FK at joints q gives q back */
    rc = capture(kin_cli_ik, c, "785,0,530,180,0,0", "0,0,100,0,0,0", out, sizeof out, err, sizeof err);
    int r6 = rc == 0 && strncmp(out, HOME_LINE, strlen(HOME_LINE)) == 0;
    free(c);
    CHECK(r1);
    CHECK(r2);
    CHECK(r3);
    CHECK(r4);
    CHECK(r5);
    CHECK(r6);
    return 0;
}

/* With the cell's frames (--cell): poses of the cell's tool in A through
 * robot.base; no solution: exit 1 and one line on stderr saying why. */
static int test_cli_cell(void)
{
    cell_t *c = malloc(sizeof *c);
    CHECK(c != NULL);
    test_cell(c);
    const double base[6] = { 100, 200, 300, 0, 0, 90 }, tool[6] = { 0, 0, 100, 0, 0, 0 };
    memcpy(c->base.v, base, sizeof base);
    memcpy(c->tool, tool, sizeof tool);
    char out[4096], err[1024];
    /* home: flange (785, 0, 630) tool down, TCP (785, 0, 530) in ROBOT,
     * turned 90 deg about z and moved by the base */
    int rc = capture_in(kin_cli_fk, c, "0,0,0,0,-90,0", NULL, 1, out, sizeof out, err, sizeof err);
    int r1 = rc == 0 && strcmp(out, "100.000000 985.000000 830.000000 180.000000 0.000000 "
                                    "90.000000 1,0,0,0,0,0\n") == 0;
    rc = capture_in(kin_cli_ik, c, "100,985,830,180,0,90", NULL, 1, out, sizeof out, err, sizeof err);
    int r2 = rc == 0 && strncmp(out, HOME_LINE, strlen(HOME_LINE)) == 0;
    /* --tool wins over robot.tool; the base still applies */
    rc = capture_in(kin_cli_fk, c, "0,0,0,0,-90,0", "0,0,0,0,0,0", 1, out, sizeof out, err,
                    sizeof err);
    int r3 = rc == 0 && strncmp(out, "100.000000 985.000000 930.000000 ", 33) == 0;
    /* without the cell's frames the same joints give the ROBOT-frame flange */
    rc = capture_in(kin_cli_fk, c, "0,0,0,0,-90,0", NULL, 0, out, sizeof out, err, sizeof err);
    int r4 = rc == 0 && strncmp(out, "785.000000 0.000000 630.000000 ", 31) == 0;
    /* a base that names an export frame cannot be used without the export */
    snprintf(c->base.frame, sizeof c->base.frame, "robot_base");
    rc = capture_in(kin_cli_fk, c, "0,0,0,0,-90,0", NULL, 1, out, sizeof out, err, sizeof err);
    int r5 = rc == 2 && out[0] == 0
          && strcmp(err, "cadolp: error: --fk --cell: robot.base names the export frame "
                         "\"robot_base\": give the export too (cadolp --fk ... --cell FILE "
                         "frames.json) or robot.base as six numbers\n") == 0;
    c->base.frame[0] = 0;
    /* out of reach, and reachable only past a limit (S at 90 against 89.99:
     * printed with the decimals that show it) */
    rc = capture(kin_cli_ik, c, "3000,0,0,0,0,0", NULL, out, sizeof out, err, sizeof err);
    int r6 = rc == 1 && out[0] == 0
          && strcmp(err, "cadolp: --ik 3000,0,0,0,0,0: no solution within the joint limits "
                         "(out of reach)\n") == 0;
    c->model.lim_lo[0] = -10;
    c->model.lim_hi[0] = 89.99;
    rc = capture(kin_cli_ik, c, "0,785,630,180,0,0", NULL, out, sizeof out, err, sizeof err);
    int r7 = rc == 1 && out[0] == 0
          && strcmp(err, "cadolp: --ik 0,785,630,180,0,0: no solution within the joint limits "
                         "(joint S would be at 90.00 deg, limits -10.00..89.99)\n") == 0;
    if (!r7)
        fprintf(stderr, "got: %s", err);
    free(c);
    CHECK(r1);
    CHECK(r2);
    CHECK(r3);
    CHECK(r4);
    CHECK(r5);
    CHECK(r6);
    CHECK(r7);
    return 0;
}

/* Decimals that tell a value near a limit apart from it. */
static int test_limit_decimals(void)
{
    CHECK(robot_limit_decimals(-85.02, -85.0, 150.0, 1) == 2);
    CHECK(robot_limit_decimals(-140.0, -135.0, 135.0, 1) == 1);
    CHECK(robot_limit_decimals(150.0004, -85.0, 150.0, 2) == 4);
    CHECK(robot_limit_decimals(172.0, -170.0, 170.0, 0) == 0);
    CHECK(robot_limit_decimals(170.5, -170.0, 170.0, 0) == 1);     /* %.0f: "170" */
    CHECK(robot_limit_decimals(150.0 + 1e-12, -85.0, 150.0, 1) == ROBOT_LIM_DEC_MAX);
    return 0;
}

int main(void)
{
    RUN(test_model_table);
    RUN(test_fk_points);
    RUN(test_fk_canonical);
    RUN(test_fk_dh);
    RUN(test_fk_vectors);
    RUN(test_ik_vectors);
    RUN(test_ik_roundtrip_hp6);
    RUN(test_ik_roundtrip_variant);
    RUN(test_ik_roundtrip_wide);
    RUN(test_ik_unreachable);
    RUN(test_ik_wrist_singular);
    RUN(test_ik_axis_singular);
    RUN(test_ik_elbow_singular);
    RUN(test_conf);
    RUN(test_limit_violation);
    RUN(test_ik_reference);
    RUN(test_cli_fk);
    RUN(test_cli_ik);
    RUN(test_cli_cell);
    RUN(test_limit_decimals);
    return TEST_END();
}
