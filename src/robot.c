/* robot.c - model table, forward and analytic inverse kinematics of
 * ortho-parallel 6R arms with a spherical wrist (the opw form of
 * Brandstoetter et al.), RCONF flags and nearest-solution selection.
 *
 * Joint space is Yaskawa S,L,U,R,B,T in degrees. Internally every joint is
 * mapped to the opw angle  theta = sign*q - offset  (degrees, then radians)
 * and back with  q = (theta + offset)*sign.  Forward kinematics in opw form:
 *
 *   wrist centre in the S frame:  x1 = a1 + c2 sin t2 + c3 sin t23 + a2 cos t23
 *                                 y1 = b
 *                                 z1 = c2 cos t2 + c3 cos t23 - a2 sin t23
 *   R_0c = Rz(t1) Ry(t23),  R_ce = Rz(t4) Ry(t5) Rz(t6),  flange = c + c4 * z_e
 *
 * The trigonometry is local and runs on pairs of doubles (FK: the joints
 * in pairs; IK: the two arms of a side in the two lanes): sincos of a
 * degree argument reduced exactly by multiples of 90, and an atan2 with one
 * division and a fixed polynomial, accurate to a few ulp. libm's general
 * routines dominated the cost of a call; doc/kinematics.md has the figures.
 * Joint angles are expected within +-1e15 degrees (exact reduction).
 */
#include <math.h>
#include <stdint.h>   /* int64_t */
#include <string.h>
#include <strings.h>

#include "robot.h"

/* ==== model table ==== */

/* Built-in models. The HP6 geometry is DESIGN 4 (Robotics Toolbox
 * mdl_MotomanHP6); limits and speeds are plausible figures, and the
 * accelerations (about 4x the speed per second) are unverified guesses. */
static const robot_model_t models[] = {
    { "HP6", 150.0, -155.0, 0.0, 0.0, 570.0, 635.0, 95.0,
      { 0.0, 0.0, -90.0, 0.0, 0.0, 180.0 },
      { 1, 1, -1, -1, -1, -1 },
      { -170.0, -90.0, -85.0, -180.0, -135.0, -360.0 },
      { 170.0, 155.0, 150.0, 180.0, 135.0, 360.0 },
      { 150.0, 160.0, 170.0, 335.0, 335.0, 500.0 },
      { 600.0, 640.0, 680.0, 1340.0, 1340.0, 2000.0 } },
};

/* Look a model up by name, ignoring case. */
int robot_model_get(const char *name, robot_model_t *out)
{
    if (name == NULL)
        return -1;
    for (size_t i = 0; i < sizeof models / sizeof models[0]; i++)
        if (strcasecmp(name, models[i].model) == 0) {
            *out = models[i];
            return 0;
        }
    return -1;                      // [unknown model]
}

/* ==== trigonometry ==== */

/* ---- two-lane vectors ----
 * The trigonometry runs on pairs of doubles (GCC/Clang vector extension;
 * SSE2 on x86-64, NEON on arm64, plain scalar code elsewhere): FK takes the
 * six joints as three pairs, IK the two arms of a side as the two lanes.
 * Every selection is a bit mask, never a branch: with random angles a
 * branch there would be mispredicted half of the time. */
typedef double v2d __attribute__((vector_size(16)));
typedef int64_t v2i __attribute__((vector_size(16)));

static inline v2d vpair(double a, double b)
{
    v2d r = { a, b };
    return r;
}
static inline v2d vb(double a) { return vpair(a, a); }
/* m ? a : b per lane, m all ones or all zeros */
static inline v2d vsel(v2i m, v2d a, v2d b)
{
    return (v2d)(((v2i)a & m) | ((v2i)b & ~m));
}
static inline v2d vabs(v2d a)
{
    return (v2d)((v2i)a & (v2i){ INT64_MAX, INT64_MAX });
}
static inline v2d vsqrt(v2d a) { return vpair(sqrt(a[0]), sqrt(a[1])); }

/* 0x1.8p52: adding and subtracting it rounds to an integer (|x| < 2^51). */
#define ROUND_MAGIC 6755399441055744.0

/* sin and cos of a degrees, per lane (|a| < 1e12; NaN gives NaN). The
 * argument is reduced by the nearest multiple of 90, exact in binary
 * floating point, so only the scaling to radians rounds; the kernels are
 * fdlibm's __kernel_sin/cos polynomials on [-pi/4, pi/4]. */
static inline void vsincos_deg(v2d a, v2d *s, v2d *c)
{
    v2d kq = a * vb(1.0 / 90.0) + vb(ROUND_MAGIC);
    v2i q = (v2i)kq & 3;            /* quadrant: low bits of the integer */
    v2d x = (a - vb(90.0) * (kq - vb(ROUND_MAGIC))) * vb(VM_DEG);
    v2d z = x * x;
    v2d sp = x + x * z * (vb(-1.66666666666666324348e-01) + z * (vb(8.33333333332248946124e-03)
           + z * (vb(-1.98412698298579493134e-04) + z * (vb(2.75573137070700676789e-06)
           + z * (vb(-2.50507602534068634195e-08) + z * vb(1.58969099521155010221e-10))))));
    v2d cp = vb(1.0) - vb(0.5) * z + z * z * (vb(4.16666666666666019037e-02)
           + z * (vb(-1.38888888888741095749e-03) + z * (vb(2.48015872894767294178e-05)
           + z * (vb(-2.75573143513906633035e-07) + z * (vb(2.08757232129817482790e-09)
           + z * vb(-1.13596475577881948265e-11))))));
    /* quadrant q: (s, c) = (sp, cp), (cp, -sp), (-sp, -cp), (-cp, sp) */
    v2i swap = -(q & 1);
    *s = (v2d)((v2i)vsel(swap, cp, sp) ^ (((q >> 1) & 1) << 63));
    *c = (v2d)((v2i)vsel(swap, sp, cp) ^ ((((q + 1) >> 1) & 1) << 63));
}

/* Scalar sin and cos of a degrees (lane 0). */
static inline void sincos_deg(double a, double *s, double *c)
{
    v2d vs, vc;
    vsincos_deg(vb(a), &vs, &vc);
    *s = vs[0];
    *c = vc[0];
}

#define TAN_PI_8 0.41421356237309504880

/* atan2(y, x) per lane, radians in (-pi, pi]. One division: the smaller of
 * |x|,|y| over the larger gives t in [0, 1]; t > tan(pi/8) is moved by
 * pi/4 to (t-1)/(t+1). fdlibm's atan polynomial is good to 7/16. */
static inline v2d vatan2(v2d y, v2d x)
{
    v2d ax = vabs(x), ay = vabs(y);
    v2i sw = ax < ay;                               /* octant above 45 deg */
    v2d n = vsel(sw, ax, ay), d = vsel(sw, ay, ax);
    v2i big = vb(TAN_PI_8) * d < n;
    /* big: (n - d) / (n + d), else n / d; d = 0 (only atan2(0, 0)) -> 0 / 1 */
    v2d num = n - (v2d)((v2i)d & big);
    v2d den = d + (v2d)((v2i)n & big) + (v2d)((v2i)vb(1.0) & (d == vb(0.0)));
    v2d t = num / den;
    v2d z = t * t, w = z * z;
    v2d s1 = z * (vb(3.33333333333329318027e-01) + w * (vb(1.42857142725034663711e-01)
           + w * (vb(9.09088713343650656196e-02) + w * (vb(6.66107313738753120669e-02)
           + w * (vb(4.97687799461593236017e-02) + w * vb(1.62858201153657823623e-02))))));
    v2d s2 = w * (vb(-1.99999999998764832476e-01) + w * (vb(-1.11111104054623557880e-01)
           + w * (vb(-7.69187620504482999495e-02) + w * (vb(-5.83357013379057348645e-02)
           + w * vb(-3.65315727442169155270e-02)))));
    v2d r = (v2d)((v2i)vb(0.25 * VM_PI) & big) + (t - t * (s1 + s2));
    r = vsel(sw, vb(0.5 * VM_PI) - r, r);
    r = vsel(x < vb(0.0), vb(VM_PI) - r, r);
    return (v2d)((v2i)r | ((v2i)y & (v2i){ INT64_MIN, INT64_MIN }));
}

/* Scalar atan2 (lane 0). */
static inline double atan2_fast(double y, double x)
{
    return vatan2(vb(y), vb(x))[0];
}
/* A constant in both lanes. */
#define VC(c) ((v2d){ (c), (c) })

/* Wrap degrees to (-180, 180] per lane for |a| < 1e12 (the IK's own
 * angles), -0 becoming 0; vm_wrap_deg without fmod and branches. */
static inline v2d vwrap180(v2d a)
{
    a -= vb(360.0) * ((a * vb(1.0 / 360.0) + vb(ROUND_MAGIC)) - vb(ROUND_MAGIC));
    a = vsel(a == vb(-180.0), vb(180.0), a);        /* [-180, 180] -> (-180, 180] */
    return a + vb(0.0);
}

/* Scalar wrap (lane 0). */
static inline double wrap180(double a)
{
    return vwrap180(vb(a))[0];
}

/* A cosine within 1e-12 of +-1 becomes exactly +-1: the elbow is taken as
 * straight, so that its two branches coincide instead of differing by
 * rounding noise (the reach is stationary there: the position moves by
 * less than 1e-9 mm). NAN when genuinely out of range. */
static inline double clamp_cos(double u)
{
    if (fabs(u) < 1.0 - 1e-12)
        return u;
    if (fabs(u) <= 1.0 + 1e-12)
        return u > 0.0 ? 1.0 : -1.0;
    return (double)NAN;
}

/* ==== forward kinematics ==== */

/* Flange pose: sincos of the six opw angles, the rest is products. */
void robot_fk(const robot_model_t *m, const double q[ROBOT_NJ], xform_t *f)
{
    v2d sa, ca, sb, cb, sc, cc;     /* the joints in pairs (S,L) (U,R) (B,T) */
    vsincos_deg(vpair(m->sign[0] * q[0] - m->offset[0], m->sign[1] * q[1] - m->offset[1]), &sa, &ca);
    vsincos_deg(vpair(m->sign[2] * q[2] - m->offset[2], m->sign[3] * q[3] - m->offset[3]), &sb, &cb);
    vsincos_deg(vpair(m->sign[4] * q[4] - m->offset[4], m->sign[5] * q[5] - m->offset[5]), &sc, &cc);
    double s[ROBOT_NJ] = { sa[0], sa[1], sb[0], sb[1], sc[0], sc[1] };
    double c[ROBOT_NJ] = { ca[0], ca[1], cb[0], cb[1], cc[0], cc[1] };
    double s23 = s[1] * c[2] + c[1] * s[2], c23 = c[1] * c[2] - s[1] * s[2];
    /* wrist centre in the S frame, then the base frame */
    double x1 = m->a1 + m->c2 * s[1] + m->c3 * s23 + m->a2 * c23;
    double z1 = m->c2 * c[1] + m->c3 * c23 - m->a2 * s23;
    /* R_0c = Rz(t1) Ry(t23) */
    double a00 = c[0] * c23, a01 = -s[0], a02 = c[0] * s23;
    double a10 = s[0] * c23, a11 = c[0], a12 = s[0] * s23;
    double a20 = -s23, /* a21 = 0 */ a22 = c23;
    /* R_ce = Rz(t4) Ry(t5) Rz(t6) */
    double b00 = c[3] * c[4] * c[5] - s[3] * s[5], b01 = -c[3] * c[4] * s[5] - s[3] * c[5];
    double b02 = c[3] * s[4];
    double b10 = s[3] * c[4] * c[5] + c[3] * s[5], b11 = -s[3] * c[4] * s[5] + c[3] * c[5];
    double b12 = s[3] * s[4];
    double b20 = -s[4] * c[5], b21 = s[4] * s[5], b22 = c[4];
    double (*r)[3] = f->r.m;
    r[0][0] = a00 * b00 + a01 * b10 + a02 * b20;
    r[0][1] = a00 * b01 + a01 * b11 + a02 * b21;
    r[0][2] = a00 * b02 + a01 * b12 + a02 * b22;
    r[1][0] = a10 * b00 + a11 * b10 + a12 * b20;
    r[1][1] = a10 * b01 + a11 * b11 + a12 * b21;
    r[1][2] = a10 * b02 + a11 * b12 + a12 * b22;
    r[2][0] = a20 * b00 + a22 * b20;
    r[2][1] = a20 * b01 + a22 * b21;
    r[2][2] = a20 * b02 + a22 * b22;
    f->p.x = x1 * c[0] - m->b * s[0] + m->c4 * r[0][2];
    f->p.y = x1 * s[0] + m->b * c[0] + m->c4 * r[1][2];
    f->p.z = z1 + m->c1 + m->c4 * r[2][2];
}

/* TCP pose = flange * tool. */
void robot_fk_tcp(const robot_model_t *m, const double q[ROBOT_NJ],
                  const xform_t *tool, xform_t *tcp)
{
    xform_t f;
    robot_fk(m, q, &f);
    *tcp = vm_xf_mul(&f, tool);
}

/* ==== configuration ==== */

/* Joint values within this many degrees of a flag threshold count as past
 * it, so that a solution computed at exactly R = 180 or B = 0 gets the same
 * flags whichever way rounding went. */
#define FLAG_EPS 1e-9

/* U angle (deg) at which the elbow is straight: t3 = -atan2(a2, c3). */
static double elbow_straight_u(const robot_model_t *m)
{
    return (-atan2(m->a2, m->c3) / VM_DEG + m->offset[2]) * m->sign[2];
}

/* RCONF flags (NX100 order) of joints q, DESIGN 4 and doc/kinematics.md. */
void robot_conf(const robot_model_t *m, const double q[ROBOT_NJ], robot_conf_t *c)
{
    double s2, c2, s23, c23;
    sincos_deg(m->sign[1] * q[1] - m->offset[1], &s2, &c2);
    sincos_deg(m->sign[1] * q[1] - m->offset[1] + m->sign[2] * q[2] - m->offset[2],
               &s23, &c23);
    double xw = m->a1 + m->c2 * s2 + m->c3 * s23 + m->a2 * c23;
    c->f[0] = q[4] < -FLAG_EPS;                                   /* no-flip */
    c->f[1] = vm_wrap_deg(q[2] - elbow_straight_u(m)) >= -FLAG_EPS;  /* lower arm */
    c->f[2] = xw < -FLAG_EPS;                                     /* rear */
    c->f[3] = fabs(q[3]) >= 180.0 - FLAG_EPS;
    c->f[4] = fabs(q[5]) >= 180.0 - FLAG_EPS;
    c->f[5] = fabs(q[0]) >= 180.0 - FLAG_EPS;
}

/* ==== limits ==== */

/* First joint outside [lo, hi] (NaN counts as outside), or -1. */
int robot_limit_violation(const robot_model_t *m, const double q[ROBOT_NJ])
{
    for (int j = 0; j < ROBOT_NJ; j++)
        if (!(q[j] >= m->lim_lo[j] && q[j] <= m->lim_hi[j]))
            return j;
    return -1;
}

/* A value this close outside a limit (deg) is taken as on the limit and
 * snapped to it: IK results at exactly +-180 come out a few ulp either
 * side. */
#define LIM_EPS 1e-9

/* One joint's limits prepared for the IK: the limits widened by LIM_EPS,
 * and how many 360-degree neighbours of a base angle in (-180, 180] can lie
 * inside them. */
typedef struct {
    double lo, hi, loe, hie;
    int kind;           /* 0: only the base; 1: base and +-360; 2: a loop */
} jlim_t;

/* Prepare the limits of model m. */
static void lims_init(const robot_model_t *m, jlim_t l[ROBOT_NJ])
{
    for (int j = 0; j < ROBOT_NJ; j++) {
        double lo = m->lim_lo[j], hi = m->lim_hi[j];
        l[j].lo = lo;
        l[j].hi = hi;
        l[j].loe = lo - LIM_EPS;
        l[j].hie = hi + LIM_EPS;
        l[j].kind = lo < -540.0 + LIM_EPS || hi > 540.0 - LIM_EPS ? 2
                  : lo < -180.0 + LIM_EPS || hi > 180.0 - LIM_EPS ? 1 : 0;
    }
}

/* Snap v onto [lo, hi] (maxsd, minsd). */
static inline double snap(double v, const jlim_t *l)
{
    v = v > l->lo ? v : l->lo;
    return v < l->hi ? v : l->hi;
}

/* The values base + k*360 inside limits l (base in (-180, 180]), snapped
 * onto [lo, hi]; at most 4 (limits spanning more than three turns lose the
 * highest). Returns how many. */
static inline int cands(double base, const jlim_t *l, double out[4])
{
    if (l->kind == 0) {             /* the usual joint: one test */
        out[0] = snap(base, l);
        return (base >= l->loe) & (base <= l->hie);
    }
    int n = 0;
    if (l->kind == 1) {
        out[0] = snap(base - 360.0, l);
        n = base - 360.0 >= l->loe;
        out[n] = snap(base, l);
        n += (base >= l->loe) & (base <= l->hie);
        out[n] = snap(base + 360.0, l);
        n += base + 360.0 <= l->hie;
        return n;
    }
    double v = base - 360.0 * (double)(long)((base - l->lo) / 360.0 + 1.0);
    for (; v <= l->hie && n < 4; v += 360.0)
        if (v >= l->loe)
            out[n++] = snap(v, l);
    return n;
}

/* Per lane: all ones when a lies within limits l (widened by LIM_EPS). */
static inline v2i vin(v2d a, const jlim_t *l)
{
    return (a >= vb(l->loe)) & (a <= vb(l->hie));
}

/* ==== inverse kinematics ==== */

/* sin(B) below which the wrist counts as straight (B = 0 or 180): R and T
 * turn about one axis and only their sum (or difference) is defined. */
#define WRIST_EPS 1e-10
/* Wrist-centre distance (mm) from the S axis below which S is undefined. */
#define AXIS_EPS 1e-9

/* Candidate lists of the six joints of one branch. */
typedef struct {
    double v[ROBOT_NJ][4];
    int n[ROBOT_NJ];
} cset_t;

/* Append every combination of the candidates in c to sols[n..] (T varies
 * fastest); returns the new count, never more than ROBOT_IK_MAX. */
static int emit(const cset_t *c, double sols[ROBOT_IK_MAX][ROBOT_NJ], int n)
{
    for (int i0 = 0; i0 < c->n[0]; i0++)
    for (int i1 = 0; i1 < c->n[1]; i1++)
    for (int i2 = 0; i2 < c->n[2]; i2++)
    for (int i3 = 0; i3 < c->n[3]; i3++)
    for (int i4 = 0; i4 < c->n[4]; i4++)
    for (int i5 = 0; i5 < c->n[5]; i5++) {
        if (n >= ROBOT_IK_MAX)
            return n;               // [capacity: ROBOT_IK_MAX]
        double *q = sols[n++];
        q[0] = c->v[0][i0];
        q[1] = c->v[1][i1];
        q[2] = c->v[2][i2];
        q[3] = c->v[3][i3];
        q[4] = c->v[4][i4];
        q[5] = c->v[5][i5];
    }
    return n;
}

/* Every solution inside the limits, in the order: side (S from the wrist
 * centre, then S + 180), arm (upper before lower, opw i/ii and iii/iv),
 * wrist (t5 >= 0 first, then the flipped form), 360-degree equivalents
 * ascending (T fastest). Where a joint is undefined (wrist centre on the S
 * axis; straight wrist) the choice is taken from qref (0 when qref is
 * NULL): S = qref S; R = qref R with T taking the rest. A side whose S is
 * outside the limits is dropped before its arms are solved; L, U and B are
 * tested once both arms of a side are known. */
static int ik_solve(const robot_model_t *m, const xform_t *f, const double *qref,
                    double sols[ROBOT_IK_MAX][ROBOT_NJ])
{
    const double (*r)[3] = f->r.m;
    for (int i = 0; i < 3; i++)
        if (!isfinite(r[i][0] + r[i][1] + r[i][2]))
            return 0;               // [NaN or infinite pose]
    if (!isfinite(f->p.x + f->p.y + f->p.z))
        return 0;
    jlim_t lim[ROBOT_NJ];
    lims_init(m, lim);
    /* q = (theta + offset) * sign in degrees: q = theta_rad * ks + kb */
    double ks[ROBOT_NJ], kb[ROBOT_NJ];
    for (int j = 0; j < ROBOT_NJ; j++) {
        ks[j] = m->sign[j] * (1.0 / VM_DEG);
        kb[j] = m->offset[j] * m->sign[j];
    }

    /* wrist centre */
    double cx = f->p.x - m->c4 * r[0][2];
    double cy = f->p.y - m->c4 * r[1][2];
    double cz = f->p.z - m->c4 * r[2][2];
    double rho2 = cx * cx + cy * cy, bb = m->b * m->b;
    if (rho2 < bb)
        return 0;                   // [inside the b offset cylinder]
    double nxa = sqrt(rho2 - bb);   /* nx1 + a1 */
    double nx1 = nxa - m->a1;

    /* S: t1 = phi - beta (side i) and phi + beta - pi (side ii) */
    double t1[2], s1[2], c1[2];
    /* the forearm angle psi = atan2(a2, c3) shares a call with S */
    v2d psi_t1 = vatan2(vpair(m->a2, cy), vpair(m->c3, cx));
    double beta = 0.0;
    if (m->b != 0.0)
        beta = atan2_fast(m->b, nxa);
    if (rho2 < AXIS_EPS * AXIS_EPS && m->b == 0.0) {
        double th = m->sign[0] * (qref ? qref[0] : 0.0) - m->offset[0];
        sincos_deg(th, &s1[0], &c1[0]);
        t1[0] = th * VM_DEG;
    } else {
        t1[0] = psi_t1[1] - beta;
        c1[0] = (cx * nxa + cy * m->b) / rho2;
        s1[0] = (cy * nxa - cx * m->b) / rho2;
    }
    t1[1] = t1[0] + 2.0 * beta - VM_PI;
    if (m->b == 0.0) {
        c1[1] = -c1[0];
        s1[1] = -s1[0];
    } else {
        sincos_deg(t1[1] / VM_DEG, &s1[1], &c1[1]);
    }

    double tz = cz - m->c1;
    double k2 = m->a2 * m->a2 + m->c3 * m->c3, k = sqrt(k2), c2sq = m->c2 * m->c2;
    double psi = psi_t1[0], spsi = m->a2 / k, cpsi = m->c3 / k;
    double t4ref = (m->sign[3] * (qref ? qref[3] : 0.0) - m->offset[3]) * VM_DEG;
    /* the angle of the wrist centre seen from the L axis, both sides */
    v2d gams = vatan2(vpair(nx1, nx1 + 2.0 * m->a1), vb(tz));
    cset_t cs;
    int n = 0;
    /* the usual arm: only R and T can have 360-degree equivalents */
    int fast = (lim[0].kind | lim[1].kind | lim[2].kind | lim[4].kind) == 0;
    for (int side = 0; side < 2; side++) {
        cs.n[0] = cands(wrap180(t1[side] * ks[0] + kb[0]), &lim[0], cs.v[0]);
        if (cs.n[0] == 0)
            continue;               // [S outside its limits]
        /* L and U: the triangle L axis - elbow - wrist centre (opw) */
        double nx = side == 0 ? nx1 : nx1 + 2.0 * m->a1;
        double d2 = nx * nx + tz * tz, d = sqrt(d2);
        double u2 = clamp_cos((d2 + c2sq - k2) / (2.0 * d * m->c2));
        double u3 = clamp_cos((d2 - c2sq - k2) / (2.0 * m->c2 * k));
        if (!(fabs(u2) <= 1.0) || !(fabs(u3) <= 1.0))
            continue;               // [out of reach]
        double v2 = sqrt((1.0 - u2) * (1.0 + u2)), v3 = sqrt((1.0 - u3) * (1.0 + u3));
        v2d acs = vatan2(vpair(v3, v2), vpair(u3, u2));   /* acos(u3), acos(u2) */
        double a_u = acs[0], a_el = acs[1];
        double gam = gams[side];
        double sg = nx / d, cg = tz / d, sgn = side == 0 ? 1.0 : -1.0, sb = sgn * sg;
        /* Both arms are computed at once, as the two lanes, and with their
         * wrists before any limit test: independent chains keep the
         * pipeline full, where a test after each step would wait for it
         * and then often mispredict.
         * lane 0: t2 = sgn*gam - a_el, t3 = a_u - psi (opw i / iii);
         * lane 1: t2 = sgn*gam + a_el, t3 = -a_u - psi (opw ii / iv). */
        v2d se = vpair(-1.0, 1.0);
        v2d th2 = vb(sgn * gam) + se * vb(a_el), th3 = -se * vb(a_u) - vb(psi);
        /* sin/cos of t2 and t3 from their parts, no further trig */
        v2d st2 = vb(sb * u2) + vb(cg * v2) * se, ct2 = vb(cg * u2) - vb(sb * v2) * se;
        v2d sa = -se * vb(v3);                     /* sin(t3 + psi) */
        v2d st3 = sa * vb(cpsi) - vb(u3 * spsi), ct3 = vb(u3 * cpsi) + sa * vb(spsi);
        v2d s23 = st2 * ct3 + ct2 * st3, c23 = ct2 * ct3 - st2 * st3;

        /* wrist: R_ce = R_0c^T R = Rz(t4) Ry(t5) Rz(t6) */
        v2d cc = vb(c1[side]), ss = vb(s1[side]);
        v2d e0x = cc * c23, e0y = ss * c23, e0z = -s23;          /* R_0c columns */
        v2d e1x = -ss, e1y = cc;
        v2d e2x = cc * s23, e2y = ss * s23, e2z = c23;
        v2d m02 = e0x * vb(r[0][2]) + e0y * vb(r[1][2]) + e0z * vb(r[2][2]);
        v2d m12 = e1x * vb(r[0][2]) + e1y * vb(r[1][2]);
        v2d m22 = e2x * vb(r[0][2]) + e2y * vb(r[1][2]) + e2z * vb(r[2][2]);
        v2d m00 = e0x * vb(r[0][0]) + e0y * vb(r[1][0]) + e0z * vb(r[2][0]);
        v2d m01 = e0x * vb(r[0][1]) + e0y * vb(r[1][1]) + e0z * vb(r[2][1]);
        v2d m10 = e1x * vb(r[0][0]) + e1y * vb(r[1][0]);
        v2d m11 = e1x * vb(r[0][1]) + e1y * vb(r[1][1]);
        v2d s5 = vsqrt(m02 * m02 + m12 * m12);
        v2d t5 = vatan2(s5, m22), t4 = vatan2(m12, m02);
        /* straight wrist (sin t5 tiny): R from the reference */
        t4 = vsel(s5 <= VC(WRIST_EPS), vb(t4ref), t4);
        /* T from the well-conditioned combination, whatever the split:
         * (1 + cos t5) (cos, sin)(t4 + t6) = (m00 + m11, m10 - m01), and
         * (1 - cos t5) (cos, sin)(t4 - t6) = (m11 - m00, -(m01 + m10)).
         * Near B = 0 the noise of t4 then moves the pose by only
         * (noise x sin t5), and the straight wrist needs no case. */
        v2i up = m22 >= VC(0.0);
        v2d sum_or_dif = vatan2(vsel(up, m10 - m01, -(m01 + m10)), vsel(up, m00 + m11, m11 - m00));
        v2d t6 = vsel(up, sum_or_dif - t4, t4 - sum_or_dif);
        v2d ql = vwrap180(th2 * vb(ks[1]) + vb(kb[1]));
        v2d qu = vwrap180(th3 * vb(ks[2]) + vb(kb[2]));
        v2d qr = vwrap180(t4 * vb(ks[3]) + vb(kb[3]));
        v2d qbb = t5 * vb(ks[4]);
        v2d qt = vwrap180(t6 * vb(ks[5]) + vb(kb[5]));
        /* the flipped wrist (t4 + pi, -t5, t6 - pi) moves R and T by 180 */
        v2d qb1 = vwrap180(qbb + vb(kb[4])), qb2 = vwrap180(vb(kb[4]) - qbb);
        v2d qr2 = vwrap180(qr + vb(180.0)), qt2 = vwrap180(qt + vb(180.0));
        /* A straight elbow (v2 = v3 = 0) makes the two arms one. */
        int ne = v2 == 0.0 && v3 == 0.0 ? 1 : 2;
        if (fast) {
            /* S, L, U, B have one value each: test both lanes at once and
             * list only the values of R and T */
            v2i ok1 = vin(ql, &lim[1]) & vin(qu, &lim[2]);
            v2i okb[2] = { ok1 & vin(qb1, &lim[4]), ok1 & vin(qb2, &lim[4]) };
            double qs = cs.v[0][0];
            for (int e = 0; e < ne; e++)
                for (int w = 0; w < 2; w++) {
                    if (!okb[w][e])
                        continue;   // [L, U or B outside its limits]
                    double rv[4], tv[4];
                    int nr = cands(w ? qr2[e] : qr[e], &lim[3], rv);
                    int nt = cands(w ? qt2[e] : qt[e], &lim[5], tv);
                    double ql1 = snap(ql[e], &lim[1]), qu1 = snap(qu[e], &lim[2]);
                    double qb = snap(w ? qb2[e] : qb1[e], &lim[4]);
                    for (int i = 0; i < nr; i++)
                        for (int it = 0; it < nt && n < ROBOT_IK_MAX; it++) {
                            double *q = sols[n++];
                            q[0] = qs;
                            q[1] = ql1;
                            q[2] = qu1;
                            q[3] = rv[i];
                            q[4] = qb;
                            q[5] = tv[it];
                        }
                }
            continue;
        }
        for (int e = 0; e < ne; e++) {
            cs.n[1] = cands(ql[e], &lim[1], cs.v[1]);
            cs.n[2] = cands(qu[e], &lim[2], cs.v[2]);
            if (cs.n[1] * cs.n[2] == 0)
                continue;           // [L or U outside its limits]
            for (int w = 0; w < 2; w++) {
                cs.n[4] = cands(w ? qb2[e] : qb1[e], &lim[4], cs.v[4]);
                if (cs.n[4] == 0)
                    continue;       // [B outside its limits]
                cs.n[3] = cands(w ? qr2[e] : qr[e], &lim[3], cs.v[3]);
                cs.n[5] = cands(w ? qt2[e] : qt[e], &lim[5], cs.v[5]);
                n = emit(&cs, sols, n);
            }
        }
    }
    return n;
}

/* Every solution inside the limits (see robot.h); singular choices 0. */
int robot_ik(const robot_model_t *m, const xform_t *flange,
             double sols[ROBOT_IK_MAX][ROBOT_NJ])
{
    return ik_solve(m, flange, NULL, sols);
}

/* Distance of two joint vectors: the time of the slowest joint (max of
 * |dq|/vmax), ties broken by the weighted sum of squares. */
static void joint_dist(const robot_model_t *m, const double *a, const double *b,
                       double *dmax, double *dsum)
{
    *dmax = 0.0;
    *dsum = 0.0;
    for (int j = 0; j < ROBOT_NJ; j++) {
        double v = m->vmax[j] > 0.0 ? m->vmax[j] : 1.0;
        double d = fabs(a[j] - b[j]) / v;
        if (d > *dmax)
            *dmax = d;
        *dsum += d * d;
    }
}

/* Index of the solution nearest qref among sols[0..n) whose flags equal c
 * (c NULL: any); -1 when none. */
static int pick(const robot_model_t *m, double sols[][ROBOT_NJ], int n,
                const robot_conf_t *c, const double *qref)
{
    static const double zero[ROBOT_NJ] = { 0 };
    const double *ref = qref ? qref : zero;
    int best = -1;
    double bmax = 0.0, bsum = 0.0;
    for (int i = 0; i < n; i++) {
        if (c) {
            robot_conf_t ci;
            robot_conf(m, sols[i], &ci);
            if (memcmp(ci.f, c->f, sizeof ci.f) != 0)
                continue;
        }
        double dmax, dsum;
        joint_dist(m, sols[i], ref, &dmax, &dsum);
        if (best < 0 || dmax < bmax - 1e-12 || (dmax <= bmax + 1e-12 && dsum < bsum)) {
            best = i;
            bmax = dmax;
            bsum = dsum;
        }
    }
    return best;
}

/* The solution with flags c nearest qref. */
int robot_ik_conf(const robot_model_t *m, const xform_t *flange,
                  const robot_conf_t *c, const double qref[ROBOT_NJ],
                  double q[ROBOT_NJ])
{
    double sols[ROBOT_IK_MAX][ROBOT_NJ];
    int n = ik_solve(m, flange, qref, sols);
    int i = pick(m, sols, n, c, qref);
    if (i < 0)
        return -1;                  // [no solution with that configuration]
    memcpy(q, sols[i], sizeof sols[i]);
    return 0;
}

/* The solution nearest qref. */
int robot_ik_nearest(const robot_model_t *m, const xform_t *flange,
                     const double qref[ROBOT_NJ], double q[ROBOT_NJ])
{
    double sols[ROBOT_IK_MAX][ROBOT_NJ];
    int n = ik_solve(m, flange, qref, sols);
    int i = pick(m, sols, n, NULL, qref);
    if (i < 0)
        return -1;                  // [unreachable]
    memcpy(q, sols[i], sizeof sols[i]);
    return 0;
}
