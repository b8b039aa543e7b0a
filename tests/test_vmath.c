/* test_vmath.c - vectors, rotations, transforms, Yaskawa angles,
 * quaternions and wrapping. */
#include <math.h>
#include <stdio.h>

#include "test.h"
#include "vmath.h"

/* Deterministic uniform numbers in [0, 1) (xorshift64*). */
static double rnd(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

/* A uniformly random rotation (normalised Gaussian-free quaternion by
 * rejection from the unit ball). */
static mat3_t random_rot(unsigned long long *s)
{
    quat_t q;
    double n;
    do {
        q.w = 2 * rnd(s) - 1;
        q.x = 2 * rnd(s) - 1;
        q.y = 2 * rnd(s) - 1;
        q.z = 2 * rnd(s) - 1;
        n = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    } while (n > 1.0 || n < 1e-6);
    return vm_mat3_from_quat(q);
}

static double mat_diff(const mat3_t *a, const mat3_t *b)
{
    double d = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            d = fmax(d, fabs(a->m[i][j] - b->m[i][j]));
    return d;
}

static int test_vectors(void)
{
    vec3_t a = vm_v3(1, 2, 3), b = vm_v3(-4, 5, 0.5);
    vec3_t c = vm_cross(a, b);
    CHECK_NEAR(vm_dot(c, a), 0.0, 1e-12);
    CHECK_NEAR(vm_dot(c, b), 0.0, 1e-12);
    CHECK_NEAR(c.x, 2 * 0.5 - 3 * 5, 1e-12);
    CHECK_NEAR(vm_norm(vm_v3(3, 4, 12)), 13.0, 1e-12);
    vec3_t d = vm_sub(vm_add(a, b), b);
    CHECK(d.x == 1 && d.y == 2 && d.z == 3);
    CHECK_NEAR(vm_scale(a, -2).z, -6.0, 0);
    CHECK_NEAR(vm_dot(a, b), -4 + 10 + 1.5, 1e-12);
    return 0;
}

/* Elementary rotations turn the axes the right way, and compose. */
static int test_rotations(void)
{
    mat3_t rz = vm_rotz(VM_PI / 2), rx = vm_rotx(VM_PI / 2), ry = vm_roty(VM_PI / 2);
    vec3_t v = vm_mat3_apply(&rz, vm_v3(1, 0, 0));
    CHECK_NEAR(v.y, 1.0, 1e-15);
    v = vm_mat3_apply(&rx, vm_v3(0, 1, 0));
    CHECK_NEAR(v.z, 1.0, 1e-15);
    v = vm_mat3_apply(&ry, vm_v3(0, 0, 1));
    CHECK_NEAR(v.x, 1.0, 1e-15);
    mat3_t rzt = vm_mat3_transpose(&rz), id = vm_mat3_mul(&rz, &rzt), eye = vm_mat3_identity();
    CHECK(mat_diff(&id, &eye) < 1e-15);
    CHECK_NEAR(vm_mat3_angle(&eye, &rz), VM_PI / 2, 1e-15);
    mat3_t tiny = vm_rotx(1e-9);
    CHECK_NEAR(vm_mat3_angle(&eye, &tiny), 1e-9, 1e-20);
    mat3_t half = vm_roty(VM_PI);
    CHECK_NEAR(vm_mat3_angle(&eye, &half), VM_PI, 1e-12);
    return 0;
}

static int test_mat3_check(void)
{
    unsigned long long s = 7;
    mat3_t r = random_rot(&s);
    CHECK(vm_mat3_check(&r, 1e-9) == 0);
    mat3_t k = r;                               /* scaled */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            k.m[i][j] *= 1.001;
    CHECK(vm_mat3_check(&k, 1e-9) == 1);
    CHECK(vm_mat3_check(&k, 1e-2) == 0);        /* within a loose tolerance */
    mat3_t mir = r;                             /* mirrored: one column negated */
    for (int i = 0; i < 3; i++)
        mir.m[i][2] = -mir.m[i][2];
    CHECK(vm_mat3_check(&mir, 1e-9) == 2);
    mat3_t sh = r;                              /* sheared */
    sh.m[0][1] += 1e-3;
    CHECK(vm_mat3_check(&sh, 1e-6) == 1);
    mat3_t bad = r;
    bad.m[1][1] = (double)NAN;
    CHECK(vm_mat3_check(&bad, 1e-9) == 1);
    return 0;
}

/* Transform identities: x * x^-1 = I, (a b)^-1 = b^-1 a^-1, apply(a b) =
 * apply(a) after apply(b). */
static int test_transforms(void)
{
    unsigned long long s = 99;
    for (int t = 0; t < 200; t++) {
        xform_t a = { random_rot(&s), vm_v3(1000 * rnd(&s) - 500, 1000 * rnd(&s), -300 * rnd(&s)) };
        xform_t b = { random_rot(&s), vm_v3(100 * rnd(&s), -50 * rnd(&s), 700 * rnd(&s)) };
        xform_t ai = vm_xf_inv(&a), e = vm_xf_mul(&a, &ai), id = vm_xf_identity();
        CHECK(mat_diff(&e.r, &id.r) < 1e-14);
        CHECK_NEAR(vm_norm(e.p), 0.0, 1e-10);
        xform_t ab = vm_xf_mul(&a, &b), abi = vm_xf_inv(&ab), bi = vm_xf_inv(&b);
        xform_t biai = vm_xf_mul(&bi, &ai);
        CHECK(mat_diff(&abi.r, &biai.r) < 1e-14);
        CHECK(vm_norm(vm_sub(abi.p, biai.p)) < 1e-10);
        vec3_t v = vm_v3(rnd(&s) * 10, rnd(&s), -rnd(&s));
        vec3_t p1 = vm_xf_apply(&ab, v), p2 = vm_xf_apply(&a, vm_xf_apply(&b, v));
        CHECK(vm_norm(vm_sub(p1, p2)) < 1e-10);
        vec3_t back = vm_xf_apply(&ai, vm_xf_apply(&a, v));
        CHECK(vm_norm(vm_sub(back, v)) < 1e-10);
    }
    return 0;
}

/* rpy -> matrix is Rz * Ry * Rx. */
static int test_rpy_definition(void)
{
    mat3_t r = vm_rot_from_rpy_deg(10, 20, 30);
    mat3_t x = vm_rotx(10 * VM_DEG), y = vm_roty(20 * VM_DEG), z = vm_rotz(30 * VM_DEG);
    mat3_t zy = vm_mat3_mul(&z, &y), zyx = vm_mat3_mul(&zy, &x);
    CHECK(mat_diff(&r, &zyx) < 1e-15);
    /* the example of doc/conventions.md: tool down is (180, 0, 0) */
    mat3_t down = { { { 1, 0, 0 }, { 0, -1, 0 }, { 0, 0, -1 } } };
    double a[3];
    vm_rpy_deg_from_rot(&down, a);
    CHECK(a[0] == 180.0 && a[1] == 0.0 && a[2] == 0.0);
    CHECK(!signbit(a[1]) && !signbit(a[2]));
    mat3_t eye = vm_mat3_identity();
    vm_rpy_deg_from_rot(&eye, a);
    CHECK(a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0);
    CHECK(!signbit(a[0]) && !signbit(a[1]) && !signbit(a[2]));
    /* -180 about z comes back as 180 */
    mat3_t rz = vm_rot_from_rpy_deg(0, 0, -180);
    vm_rpy_deg_from_rot(&rz, a);
    CHECK_NEAR(a[2], 180.0, 1e-12);
    CHECK(a[2] > 0);
    return 0;
}

/* matrix -> angles -> matrix on random rotations: angles in range, the
 * matrix comes back. */
static int test_rpy_roundtrip(void)
{
    unsigned long long s = 2024;
    for (int t = 0; t < 20000; t++) {
        mat3_t r = random_rot(&s);
        double a[3];
        vm_rpy_deg_from_rot(&r, a);
        for (int i = 0; i < 3; i++)
            CHECK(a[i] > -180.0 && a[i] <= 180.0);
        CHECK(a[1] >= -90.0 && a[1] <= 90.0);
        mat3_t b = vm_rot_from_rpy_deg(a[0], a[1], a[2]);
        CHECK(vm_mat3_angle(&r, &b) < 1e-12);
    }
    /* angles -> matrix -> angles away from gimbal lock gives the angles */
    for (int t = 0; t < 2000; t++) {
        double rx = 359.0 * rnd(&s) - 179.5, ry = 178.0 * rnd(&s) - 89.0, rz = 359.0 * rnd(&s) - 179.5;
        mat3_t r = vm_rot_from_rpy_deg(rx, ry, rz);
        double a[3];
        vm_rpy_deg_from_rot(&r, a);
        CHECK_NEAR(a[0], rx, 1e-9);
        CHECK_NEAR(a[1], ry, 1e-9);
        CHECK_NEAR(a[2], rz, 1e-9);
    }
    return 0;
}

/* |ry| = 90: rx = 0 and the matrix is kept. */
static int test_rpy_gimbal(void)
{
    const double rys[2] = { 90.0, -90.0 };
    const double others[5] = { 0.0, 30.0, -120.0, 180.0, 77.7 };
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < 5; i++)
            for (int j = 0; j < 5; j++) {
                mat3_t r = vm_rot_from_rpy_deg(others[i], rys[k], others[j]);
                double a[3];
                vm_rpy_deg_from_rot(&r, a);
                CHECK(a[0] == 0.0 && !signbit(a[0]));
                CHECK(a[1] == rys[k]);
                CHECK(a[2] > -180.0 && a[2] <= 180.0);
                mat3_t b = vm_rot_from_rpy_deg(a[0], a[1], a[2]);
                CHECK(vm_mat3_angle(&r, &b) < 1e-12);
            }
    /* nearly locked (1e-12 deg off): still a faithful matrix */
    mat3_t r = vm_rot_from_rpy_deg(40, 90 - 1e-12, 10);
    double a[3];
    vm_rpy_deg_from_rot(&r, a);
    mat3_t b = vm_rot_from_rpy_deg(a[0], a[1], a[2]);
    CHECK(vm_mat3_angle(&r, &b) < 1e-9);
    return 0;
}

static int test_pose(void)
{
    double p[6] = { 100.5, -20, 300, 10, -45, 170 }, q[6];
    xform_t x = vm_xf_from_pose(p);
    vm_pose_from_xf(&x, q);
    for (int i = 0; i < 6; i++)
        CHECK_NEAR(q[i], p[i], 1e-9);
    double z[6] = { -0.0, 0, -0.0, 0, 0, 0 };
    x = vm_xf_from_pose(z);
    vm_pose_from_xf(&x, q);
    for (int i = 0; i < 6; i++)
        CHECK(q[i] == 0.0 && !signbit(q[i]));
    return 0;
}

static int test_quat(void)
{
    unsigned long long s = 5;
    for (int t = 0; t < 5000; t++) {
        mat3_t r = random_rot(&s);
        quat_t q = vm_quat_from_mat3(&r);
        CHECK_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-14);
        CHECK(q.w >= 0.0);
        mat3_t b = vm_mat3_from_quat(q);
        CHECK(mat_diff(&r, &b) < 1e-14);
    }
    /* half turns: trace -1, the branches away from w */
    mat3_t h[3] = { vm_rotx(VM_PI), vm_roty(VM_PI), vm_rotz(VM_PI) };
    for (int i = 0; i < 3; i++) {
        quat_t q = vm_quat_from_mat3(&h[i]);
        mat3_t b = vm_mat3_from_quat(q);
        CHECK(mat_diff(&h[i], &b) < 1e-15);
    }
    return 0;
}

/* Slerp: endpoints, the midpoint of a 90-degree turn, the shorter arc when
 * the quaternions lie in opposite hemispheres, nearly equal inputs. */
static int test_slerp(void)
{
    mat3_t ra = vm_rotz(0.0), rb = vm_rotz(VM_PI / 2), mid = vm_rotz(VM_PI / 4);
    quat_t a = vm_quat_from_mat3(&ra), b = vm_quat_from_mat3(&rb);
    mat3_t r0 = vm_mat3_from_quat(vm_quat_slerp(a, b, 0.0));
    mat3_t r1 = vm_mat3_from_quat(vm_quat_slerp(a, b, 1.0));
    mat3_t rm = vm_mat3_from_quat(vm_quat_slerp(a, b, 0.5));
    CHECK(vm_mat3_angle(&r0, &ra) < 1e-14);
    CHECK(vm_mat3_angle(&r1, &rb) < 1e-14);
    CHECK(vm_mat3_angle(&rm, &mid) < 1e-14);
    quat_t nb = { -b.w, -b.x, -b.y, -b.z };     /* same rotation as b */
    mat3_t rn = vm_mat3_from_quat(vm_quat_slerp(a, nb, 0.5));
    CHECK(vm_mat3_angle(&rn, &mid) < 1e-14);    /* not the long way round */
    /* 170 degrees apart: the midpoint is 85 degrees from both */
    mat3_t rc = vm_rotx(170 * VM_DEG);
    quat_t c = vm_quat_from_mat3(&rc);
    mat3_t rcm = vm_mat3_from_quat(vm_quat_slerp(a, c, 0.5));
    CHECK_NEAR(vm_mat3_angle(&ra, &rcm), 85 * VM_DEG, 1e-12);
    CHECK_NEAR(vm_mat3_angle(&rc, &rcm), 85 * VM_DEG, 1e-12);
    /* nearly equal: uniform progress along the arc */
    mat3_t rd = vm_rotz(1e-6);
    quat_t dq = vm_quat_from_mat3(&rd);
    mat3_t rdm = vm_mat3_from_quat(vm_quat_slerp(a, dq, 0.25));
    CHECK_NEAR(vm_mat3_angle(&ra, &rdm), 0.25e-6, 1e-15);
    return 0;
}

static int test_wrap(void)
{
    CHECK(vm_wrap_deg(180.0) == 180.0);
    CHECK(vm_wrap_deg(-180.0) == 180.0);
    CHECK(vm_wrap_deg(540.0) == 180.0);
    CHECK(vm_wrap_deg(-540.0) == 180.0);
    CHECK(vm_wrap_deg(190.0) == -170.0);
    CHECK(vm_wrap_deg(-190.0) == 170.0);
    CHECK(vm_wrap_deg(720.0) == 0.0 && !signbit(vm_wrap_deg(720.0)));
    CHECK(vm_wrap_deg(-0.0) == 0.0 && !signbit(vm_wrap_deg(-0.0)));
    CHECK(vm_wrap_deg(-360.0) == 0.0 && !signbit(vm_wrap_deg(-360.0)));
    CHECK_NEAR(vm_wrap_deg(1e6 + 0.5), vm_wrap_deg(fmod(1e6, 360.0) + 0.5), 1e-9);
    CHECK(isnan(vm_wrap_deg((double)NAN)));
    CHECK(vm_wrap_rad(VM_PI) == VM_PI);
    CHECK(vm_wrap_rad(-VM_PI) == VM_PI);
    CHECK_NEAR(vm_wrap_rad(3 * VM_PI / 2), -VM_PI / 2, 1e-15);
    CHECK(vm_wrap_rad(-0.0) == 0.0 && !signbit(vm_wrap_rad(-0.0)));
    return 0;
}

int main(void)
{
    RUN(test_vectors);
    RUN(test_rotations);
    RUN(test_mat3_check);
    RUN(test_transforms);
    RUN(test_rpy_definition);
    RUN(test_rpy_roundtrip);
    RUN(test_rpy_gimbal);
    RUN(test_pose);
    RUN(test_quat);
    RUN(test_slerp);
    RUN(test_wrap);
    return TEST_END();
}
