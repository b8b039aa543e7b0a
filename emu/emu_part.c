/* emu_part.c - the vacuum gripper and the part (see emu_part.h and
 * doc/emulator-models.md): stack, grip, release, supports, forming, boxes.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "emu_part.h"

/* ==== faults ==== */

/* Clear a fault record. */
void emu_fault_clear(emu_fault_t *f)
{
    if (f) {
        f->code[0] = 0;
        f->msg[0] = 0;
    }
}

/* Fill a fault record; returns -1 for `return emu_fault_set(...)`. */
int emu_fault_set(emu_fault_t *f, const char *code, const char *fmt, ...)
{
    if (!f)
        return -1;
    snprintf(f->code, sizeof f->code, "%s", code);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(f->msg, sizeof f->msg, fmt, ap);
    va_end(ap);
    return -1;
}

/* ==== small geometry helpers ==== */

/* Pure translation. */
static xform_t xf_trans(double x, double y, double z)
{
    xform_t t = vm_xf_identity();
    t.p = vm_v3(x, y, z);
    return t;
}

/* Numeric cell pose as a transform. */
static xform_t xf_pose(const cell_pose_t *p)
{
    return vm_xf_from_pose(p->v);
}

/* Column j of a rotation (the image of axis j). */
static vec3_t col(const mat3_t *r, int j)
{
    return vm_v3(r->m[0][j], r->m[1][j], r->m[2][j]);
}

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* The 8 corners of segment i in frame F (given as inv(F) = finv). */
static void seg_corners(const emu_part_t *pt, int i, const xform_t *finv, vec3_t out[8])
{
    const cell_t *c = pt->cell;
    xform_t m = vm_xf_mul(finv, &pt->seg[i].pose);
    double hw = c->blank[1] / 2;
    for (int k = 0; k < 8; k++) {
        vec3_t p = vm_v3((k & 1) ? pt->seg[i].x1 : pt->seg[i].x0,
                         (k & 2) ? hw : -hw, (k & 4) ? c->thickness : 0.0);
        out[k] = vm_xf_apply(&m, p);
    }
}

/* Axis-aligned bounds of the whole part in frame F: bb = min xyz, max xyz. */
static void part_bounds(const emu_part_t *pt, const xform_t *finv, double bb[6])
{
    bb[0] = bb[1] = bb[2] = INFINITY;
    bb[3] = bb[4] = bb[5] = -INFINITY;
    for (int i = 0; i < pt->nseg; i++) {
        vec3_t q[8];
        seg_corners(pt, i, finv, q);
        for (int k = 0; k < 8; k++) {
            double v[3] = { q[k].x, q[k].y, q[k].z };
            for (int a = 0; a < 3; a++) {
                if (v[a] < bb[a]) bb[a] = v[a];
                if (v[a] > bb[a + 3]) bb[a + 3] = v[a];
            }
        }
    }
}

/* Lowest corner of the part in frame F. */
static vec3_t part_lowest(const emu_part_t *pt, const xform_t *finv)
{
    vec3_t low = vm_v3(0, 0, INFINITY);
    for (int i = 0; i < pt->nseg; i++) {
        vec3_t q[8];
        seg_corners(pt, i, finv, q);
        for (int k = 0; k < 8; k++)
            if (q[k].z < low.z)
                low = q[k];
    }
    return low;
}

/* Move every segment by the world translation d. */
static void part_shift(emu_part_t *pt, vec3_t d)
{
    for (int i = 0; i < pt->nseg; i++)
        pt->seg[i].pose.p = vm_add(pt->seg[i].pose.p, d);
}

/* ==== frames of the cell ==== */

/* Die frame: the press axes on the real bending line, assembly z = pbh
 * (the same frame as cadolp's, cell_die_frame). */
void emu_die_frame(const cell_t *c, xform_t *out)
{
    cell_die_frame(c, out);
}

/* Sheets on the stack, the current one included when it lies there. */
int emu_part_stack_left(const emu_part_t *pt)
{
    int n = pt->cell->stack_count - pt->picked;
    return n > 0 ? n : 0;
}

/* Make the next sheet of the stack the current part (or none). Its lower
 * face lies on the sheets under it: (left - 1) thicknesses above the
 * stack table, so every pick is one thickness lower than the last. */
static void new_sheet(emu_part_t *pt)
{
    const cell_t *c = pt->cell;
    int left = emu_part_stack_left(pt);
    for (int k = 0; k < c->nbends; k++)
        pt->angle[k] = 180.0;
    pt->grip_seg = 0;
    pt->attached = 0;
    if (left <= 0) {
        pt->state = EMU_PART_NONE;
        pt->part_no = 0;
        return;
    }
    pt->state = EMU_PART_STACK;
    pt->part_no = pt->picked + 1;
    xform_t st = xf_pose(&c->stack);
    xform_t up = xf_trans(0, 0, (left - 1) * c->thickness);
    xform_t p = vm_xf_mul(&st, &up);
    for (int i = 0; i < pt->nseg; i++)
        pt->seg[i].pose = p;
}

/* Build the segment chain of the cell's blank and put sheet 1 on the stack. */
int emu_part_init(emu_part_t *pt, const cell_t *c, emu_fault_t *f)
{
    memset(pt, 0, sizeof *pt);
    pt->cell = c;
    emu_fault_clear(f);
    double len = c->blank[0];
    if (!(c->thickness > 0) || !(len > 0) || !(c->blank[1] > 0))
        return emu_fault_set(f, "A_PART_GEOM", "part blank %.3f x %.3f x %.3f is not a solid",
                             len, c->blank[1], c->thickness);              // [bad blank]
    if (c->nbends < 0 || c->nbends > CELL_MAX_BENDS)
        return emu_fault_set(f, "A_PART_GEOM", "%d bends (at most %d)", c->nbends,
                             CELL_MAX_BENDS);                               // [too many bends]
    /* order the bend lines along the blank: rank[k] = place of bend k */
    int order[CELL_MAX_BENDS];
    for (int k = 0; k < c->nbends; k++) {
        double pos = c->bends[k].pos;
        if (!(pos > 0 && pos < len))
            return emu_fault_set(f, "A_PART_GEOM",
                                 "bend %d line at %.3f mm is outside the blank (0..%.3f)",
                                 k + 1, pos, len);                          // [line outside]
        int j = k;
        while (j > 0 && c->bends[order[j - 1]].pos > pos) {
            order[j] = order[j - 1];
            j--;
        }
        order[j] = k;
    }
    for (int j = 1; j < c->nbends; j++)
        if (c->bends[order[j]].pos - c->bends[order[j - 1]].pos < 1e-6)
            return emu_fault_set(f, "A_PART_GEOM", "bends %d and %d are on one line",
                                 order[j - 1] + 1, order[j] + 1);           // [same line]
    pt->nseg = c->nbends + 1;
    for (int i = 0; i < pt->nseg; i++) {
        pt->seg[i].x0 = i == 0 ? -len / 2 : -len / 2 + c->bends[order[i - 1]].pos;
        pt->seg[i].x1 = i == c->nbends ? len / 2 : -len / 2 + c->bends[order[i]].pos;
    }
    for (int j = 0; j < c->nbends; j++) {
        pt->bend_seg[order[j]] = j;
        pt->bend_x[order[j]] = -len / 2 + c->bends[order[j]].pos;
    }
    pt->tcp = vm_xf_identity();
    new_sheet(pt);
    return 0;
}

/* ==== queries ==== */

/* vacuum_ok input level. */
int emu_part_vacuum_ok(const emu_part_t *pt) { return pt->vacuum_ok; }

/* The part moves with (or is held by) the gripper. */
int emu_part_held(const emu_part_t *pt) { return pt->attached; }

/* Segment containing blank x (the lower one on a line). */
static int seg_of_x(const emu_part_t *pt, double x)
{
    for (int i = 0; i < pt->nseg; i++)
        if (x <= pt->seg[i].x1)
            return i;
    return pt->nseg - 1;
}

/* A point of the flat blank, in A. */
vec3_t emu_part_point(const emu_part_t *pt, vec3_t p)
{
    return vm_xf_apply(&pt->seg[seg_of_x(pt, p.x)].pose, p);
}

/* x range [a, b] overlaps a tooling station (any x when there are none). */
static int over_station(const cell_t *c, double a, double b)
{
    if (c->nstations == 0)
        return 1;
    for (int s = 0; s < c->nstations; s++) {
        double lo = fmin(c->stations[s].x[0], c->stations[s].x[1]);
        double hi = fmax(c->stations[s].x[0], c->stations[s].x[1]);
        if (b >= lo && a <= hi)
            return 1;
    }
    return 0;
}

/* Segment i lies flat on the die top across the die line, over a station.
 * *gap gets the height of its downward face above the die top. */
static int seg_on_die(const emu_part_t *pt, int i, const xform_t *dinv, double *gap)
{
    xform_t m = vm_xf_mul(dinv, &pt->seg[i].pose);
    vec3_t n = col(&m.r, 2);
    if (fabs(n.z) < cos(EMU_PART_DIE_ANG_DEG * VM_DEG))
        return 0;                                      // [tilted]
    vec3_t q[8];
    seg_corners(pt, i, dinv, q);
    double zmin = INFINITY, ymin = INFINITY, ymax = -INFINITY, xmin = INFINITY,
           xmax = -INFINITY;
    for (int k = 0; k < 8; k++) {
        zmin = fmin(zmin, q[k].z);
        ymin = fmin(ymin, q[k].y);
        ymax = fmax(ymax, q[k].y);
        xmin = fmin(xmin, q[k].x);
        xmax = fmax(xmax, q[k].x);
    }
    *gap = zmin;
    if (fabs(zmin) > EMU_PART_REST_TOL)
        return 0;                                      // [not at die height]
    if (ymin > EMU_PART_REST_TOL || ymax < -EMU_PART_REST_TOL)
        return 0;                                      // [not across the line]
    return over_station(pt->cell, xmin, xmax);
}

/* Geometric check: some segment lies flat on the die (gap of the first). */
static int lies_on_die(const emu_part_t *pt, double *gap)
{
    xform_t d, dinv;
    emu_die_frame(pt->cell, &d);
    dinv = vm_xf_inv(&d);
    for (int i = 0; i < pt->nseg; i++)
        if (seg_on_die(pt, i, &dinv, gap))
            return 1;
    return 0;
}

/* The part is on the die (see emu_part.h). */
int emu_part_on_die(const emu_part_t *pt)
{
    double gap;
    if (pt->state == EMU_PART_DIE || pt->clamped)
        return 1;
    if (pt->state != EMU_PART_GRIPPER)
        return 0;
    return lies_on_die(pt, &gap);
}

/* End points of bend k's line in the die frame, on the face of the part
 * that faces the die: the blank's lower face (z = 0) when the segment's
 * z axis points up, its upper face (z = thickness) when the part lies
 * flipped (doc/conventions.md "Part model"). */
static void bend_ends(const emu_part_t *pt, int k, vec3_t e[2])
{
    xform_t d, dinv;
    emu_die_frame(pt->cell, &d);
    dinv = vm_xf_inv(&d);
    xform_t m = vm_xf_mul(&dinv, &pt->seg[pt->bend_seg[k]].pose);
    double hw = pt->cell->blank[1] / 2;
    double z = col(&m.r, 2).z >= 0 ? 0.0 : pt->cell->thickness;
    e[0] = vm_xf_apply(&m, vm_v3(pt->bend_x[k], -hw, z));
    e[1] = vm_xf_apply(&m, vm_v3(pt->bend_x[k], hw, z));
}

/* Distance and angle of bend k's line from the die line. */
int emu_part_bend_to_die(const emu_part_t *pt, int k, double *dist, double *ang_deg)
{
    if (k < 0 || k >= pt->cell->nbends || pt->state == EMU_PART_NONE)
        return -1;
    vec3_t e[2];
    bend_ends(pt, k, e);
    double d0 = hypot(e[0].y, e[0].z), d1 = hypot(e[1].y, e[1].z);
    vec3_t dir = vm_sub(e[1], e[0]);
    double len = vm_norm(dir);
    if (dist)
        *dist = fmax(d0, d1);
    if (ang_deg)
        *ang_deg = len > 0 ? acos(clampd(fabs(dir.x) / len, 0, 1)) / VM_DEG : 90.0;
    return 0;
}

/* The bend nearest to the die line. */
int emu_part_nearest_bend(const emu_part_t *pt, double *dist)
{
    int best = -1;
    double bd = INFINITY;
    for (int k = 0; k < pt->cell->nbends; k++) {
        double d;
        if (emu_part_bend_to_die(pt, k, &d, NULL) == 0 && d < bd) {
            bd = d;
            best = k;
        }
    }
    if (dist)
        *dist = bd;
    return best;
}

/* Printable state name. */
const char *emu_part_state_name(emu_part_state_t s)
{
    switch (s) {
    case EMU_PART_NONE:    return "none";
    case EMU_PART_STACK:   return "stack";
    case EMU_PART_GRIPPER: return "gripper";
    case EMU_PART_DIE:     return "die";
    case EMU_PART_REGRASP: return "re-grasp station";
    case EMU_PART_PALLET:  return "pallet";
    case EMU_PART_FREE:    return "free";
    }
    return "?";
}

/* ==== the gripper ==== */

/* Find the face the TCP can grip: segment index or -1; *dist gets the
 * TCP's distance from the nearest face (for messages).
 * The TCP is expressed in each segment's flat-blank coordinates: it must
 * lie over the segment's rectangle, within reach of the upper (z = t) or
 * the lower (z = 0) face, with the tool z pointing into the sheet from
 * that side (a vacuum cup seals only square to the face). Of several
 * candidates (a TCP on a bend line) the nearest face wins. */
static int find_grip(const emu_part_t *pt, const xform_t *tcp, double *dist, double *ang)
{
    const cell_t *c = pt->cell;
    double hw = c->blank[1] / 2, reach = c->grip_reach;
    double cosmax = cos(EMU_PART_GRIP_ANG_DEG * VM_DEG);
    int best = -1;
    double bd = INFINITY, near = INFINITY, near_ang = 0;
    for (int i = 0; i < pt->nseg; i++) {
        xform_t inv = vm_xf_inv(&pt->seg[i].pose);
        vec3_t q = vm_xf_apply(&inv, tcp->p);
        vec3_t z = vm_mat3_apply(&inv.r, col(&tcp->r, 2));   /* tool z, blank frame */
        /* distance from the TCP to the segment's box */
        double dx = fmax(0, fmax(pt->seg[i].x0 - q.x, q.x - pt->seg[i].x1));
        double dy = fmax(0, fabs(q.y) - hw);
        double dz_up = fabs(q.z - c->thickness), dz_lo = fabs(q.z);
        int up = dz_up <= dz_lo;                 /* nearer face */
        double dz = up ? dz_up : dz_lo;
        double box = sqrt(dx * dx + dy * dy + dz * dz);
        double into = up ? -z.z : z.z;           /* tool z into the sheet */
        double a = acos(clampd(into, -1, 1)) / VM_DEG;
        if (box < near) {
            near = box;
            near_ang = a;
        }
        int over = q.x >= pt->seg[i].x0 - 1e-6 && q.x <= pt->seg[i].x1 + 1e-6
                   && fabs(q.y) <= hw + 1e-6;
        if (over && dz <= reach && into >= cosmax && dz < bd) {
            bd = dz;
            best = i;
        }
    }
    *dist = best >= 0 ? bd : near;
    *ang = near_ang;
    return best;
}

/* Fault for a grip with nothing in reach. */
static int no_part(const emu_part_t *pt, const xform_t *tcp, const char *when, emu_fault_t *f)
{
    double d, a;
    if (pt->state == EMU_PART_NONE || pt->state == EMU_PART_PALLET)
        return emu_fault_set(f, "A_GRIP_NO_PART", "%s: no part left on the stack",
                             when);                                         // [stack empty]
    find_grip(pt, tcp, &d, &a);
    return emu_fault_set(f, "A_GRIP_NO_PART",
                         "%s: no part within %.1f mm of the TCP (part %d on the %s, "
                         "%.1f mm away, tool z %.1f deg off the face normal)",
                         when, pt->cell->grip_reach, pt->part_no, emu_part_state_name(pt->state),
                         d, a);                                             // [out of reach]
}

/* Tie the part to the TCP. */
static void attach(emu_part_t *pt, const xform_t *tcp, int seg)
{
    xform_t inv = vm_xf_inv(tcp);
    for (int i = 0; i < pt->nseg; i++)
        pt->rel[i] = vm_xf_mul(&inv, &pt->seg[i].pose);
    if (pt->state == EMU_PART_STACK)
        pt->picked++;
    pt->state = EMU_PART_GRIPPER;
    pt->grip_seg = seg;
    pt->attached = 1;
}

/* Part support footprint test: |x|,|y| within e of the box [x0,x1]x[y0,y1]. */
static int in_area(vec3_t p, double x0, double x1, double y0, double y1, double e)
{
    return p.x >= x0 - e && p.x <= x1 + e && p.y >= y0 - e && p.y <= y1 + e;
}

/* How far a released part is from resting on a support, for the mid-air
 * message: beside = horizontal distance of the point tested from the
 * support's footprint, gap = its height above the support (negative:
 * below), dist = the 3-D distance sqrt(beside^2 + gap^2). */
typedef struct {
    double dist, beside, gap;
    vec3_t normal;             /* the support's z axis in A */
} miss_t;

/* Fill m from the horizontal miss (dx, dy) and the height gap. */
static void set_miss(miss_t *m, double dx, double dy, double gap)
{
    m->beside = sqrt(dx * dx + dy * dy);
    m->gap = gap;
    m->dist = sqrt(m->beside * m->beside + gap * gap);
}

/* Distance of v outside [lo, hi] (0 inside). */
static double outside(double v, double lo, double hi)
{
    return v < lo ? lo - v : v > hi ? v - hi : 0.0;
}

/* Rest the part on the plane z = h of support frame S if its lowest point is
 * within tolerance; shifts it down onto the plane. *m gets how far the
 * lowest point is from the footprint and the plane.
 * The footprint (the box x0..x1, y0..y1 grown by the blank's longer side)
 * stands in for the support's size, which the cell file does not give. */
static int rest_on_plane(emu_part_t *pt, const xform_t *s, double h,
                         double x0, double x1, double y0, double y1, miss_t *m)
{
    xform_t sinv = vm_xf_inv(s);
    vec3_t low = part_lowest(pt, &sinv);
    double e = fmax(pt->cell->blank[0], pt->cell->blank[1]);
    set_miss(m, outside(low.x, x0 - e, x1 + e), outside(low.y, y0 - e, y1 + e), low.z - h);
    m->normal = col(&s->r, 2);
    if (!in_area(low, x0, x1, y0, y1, e) || fabs(low.z - h) > EMU_PART_REST_TOL)
        return 0;
    part_shift(pt, vm_scale(col(&s->r, 2), h - low.z));
    return 1;
}

/* How far the part is from lying on the die (the nearest segment within
 * the die's flatness tolerance): its downward face above the die top, its
 * press-y extent beside the die line, its x extent beside every station.
 * dist is INFINITY when no segment is flat enough to lie there. */
static void die_miss(const emu_part_t *pt, miss_t *m)
{
    xform_t d, dinv;
    emu_die_frame(pt->cell, &d);
    dinv = vm_xf_inv(&d);
    const cell_t *c = pt->cell;
    m->dist = m->beside = m->gap = INFINITY;
    for (int i = 0; i < pt->nseg; i++) {
        xform_t r = vm_xf_mul(&dinv, &pt->seg[i].pose);
        if (fabs(col(&r.r, 2).z) < cos(EMU_PART_DIE_ANG_DEG * VM_DEG))
            continue;                                  /* tilted: cannot lie flat */
        vec3_t q[8];
        seg_corners(pt, i, &dinv, q);
        double b[6] = { INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY };
        for (int k = 0; k < 8; k++) {
            double v[3] = { q[k].x, q[k].y, q[k].z };
            for (int a = 0; a < 3; a++) {
                b[a] = fmin(b[a], v[a]);
                b[a + 3] = fmax(b[a + 3], v[a]);
            }
        }
        double dx = c->nstations ? (double)INFINITY : 0.0;
        for (int st = 0; st < c->nstations; st++) {
            double lo = fmin(c->stations[st].x[0], c->stations[st].x[1]);
            double hi = fmax(c->stations[st].x[0], c->stations[st].x[1]);
            dx = fmin(dx, b[0] > hi ? b[0] - hi : b[3] < lo ? lo - b[3] : 0.0);
        }
        miss_t mi;
        set_miss(&mi, dx, outside(0.0, b[1], b[4]), b[2]);
        mi.normal = col(&d.r, 2);
        if (mi.dist < m->dist)
            *m = mi;
    }
}

/* Footprints of two pallet-frame boxes overlap by more than the tolerance. */
static int footprints_overlap(const double *a, const double *b)
{
    return a[0] < b[3] - EMU_PART_REST_TOL && a[3] > b[0] + EMU_PART_REST_TOL
           && a[1] < b[4] - EMU_PART_REST_TOL && a[4] > b[1] + EMU_PART_REST_TOL;
}

/* Pallet: capacity, footprint of the pattern and stacking on earlier parts.
 * The pitches run along the pallet frame's own axes (row x, column y), so
 * the slot origins bound the pattern directly in that frame. An earlier part supports the new one
 * when their footprints overlap by more than the tolerance: its top is then
 * the support height (the next layer). A part that overlaps an earlier one
 * in space (released into it), that rests on one it does not cover (off
 * its footprint by more than EMU_PART_LAYER_TOL) or that would be one
 * layer too many is A_PALLET_OVERLAP: a stack the pattern does not make. */
static int rest_on_pallet(emu_part_t *pt, miss_t *m, emu_fault_t *f, int *fault)
{
    const cell_t *c = pt->cell;
    xform_t pal = xf_pose(&c->pallet), pinv = vm_xf_inv(&pal);
    double bb[6];
    part_bounds(pt, &pinv, bb);
    /* footprint: the pattern's slot origins in the pallet frame */
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    int nr = c->pallet_rows > 1 ? c->pallet_rows : 1, nc = c->pallet_cols > 1 ? c->pallet_cols : 1;
    int nl = c->pallet_layers > 1 ? c->pallet_layers : 1;
    for (int k = 0; k < 4; k++) {
        vec3_t q = vm_v3(((k & 1) ? nr - 1 : 0) * c->pallet_pitch[0],
                         ((k & 2) ? nc - 1 : 0) * c->pallet_pitch[1], 0);
        x0 = fmin(x0, q.x); x1 = fmax(x1, q.x);
        y0 = fmin(y0, q.y); y1 = fmax(y1, q.y);
    }
    /* support height: the pallet top or the top of earlier parts under it;
     * an earlier part the new one reaches into is an overlap at once */
    double h = 0;
    int under = -1, into = -1;
    int n = pt->on_pallet < EMU_PART_PALLET_MAX ? pt->on_pallet : EMU_PART_PALLET_MAX;
    for (int j = 0; j < n; j++) {
        const double *o = pt->pallet_bb[j];
        if (!footprints_overlap(bb, o))
            continue;
        if (bb[2] < o[5] - EMU_PART_REST_TOL && bb[5] > o[2] + EMU_PART_REST_TOL
            && (into < 0 || o[5] > pt->pallet_bb[into][5]))
            into = j;
        if (under < 0 || o[5] > h) {
            h = o[5];
            under = j;
        }
    }
    if (into >= 0) {
        *fault = emu_fault_set(f, "A_PALLET_OVERLAP",
                               "part %d overlaps part %d on the pallet: released %.1f mm below "
                               "its top, into it", pt->part_no, pt->pallet_no[into],
                               pt->pallet_bb[into][5] - bb[2]);            // [into a part]
        return 0;
    }
    if (!rest_on_plane(pt, &pal, h, x0, x1, y0, y1, m))
        return 0;
    long cap = (long)nr * nc * nl;
    if (cap > EMU_PART_PALLET_MAX)
        cap = EMU_PART_PALLET_MAX;
    if (pt->on_pallet >= cap) {
        *fault = emu_fault_set(f, "A_PALLET_FULL", "part %d put on a full pallet (%ld parts)",
                               pt->part_no, cap);                          // [pallet full]
        return 0;
    }
    if (under >= 0) {
        const double *o = pt->pallet_bb[under];
        double ox = fmax(fabs(bb[0] - o[0]), fabs(bb[3] - o[3]));
        double oy = fmax(fabs(bb[1] - o[1]), fabs(bb[4] - o[4]));
        if (ox > EMU_PART_LAYER_TOL || oy > EMU_PART_LAYER_TOL) {
            *fault = emu_fault_set(f, "A_PALLET_OVERLAP",
                                   "part %d overlaps part %d on the pallet: it lies on it "
                                   "%.1f mm off its footprint in x, %.1f mm in y (pallet frame)",
                                   pt->part_no, pt->pallet_no[under], ox, oy); // [off the part]
            return 0;
        }
        if (pt->pallet_layer[under] + 1 > nl) {
            *fault = emu_fault_set(f, "A_PALLET_OVERLAP",
                                   "part %d overlaps part %d on the pallet: it lies on it as "
                                   "layer %d, the pallet has %d", pt->part_no,
                                   pt->pallet_no[under], pt->pallet_layer[under] + 1,
                                   nl);                                     // [layer too many]
            return 0;
        }
    }
    part_bounds(pt, &pinv, pt->pallet_bb[pt->on_pallet]);
    pt->pallet_no[pt->on_pallet] = pt->part_no;
    pt->pallet_layer[pt->on_pallet] = under >= 0 ? pt->pallet_layer[under] + 1 : 1;
    pt->on_pallet++;
    return 1;
}

/* Keep m as the nearest miss when it is nearer than *best. */
static void keep_nearest(miss_t *best, const char **near, const miss_t *m, const char *name)
{
    if (m->dist < best->dist) {
        *best = *m;
        *near = name;
    }
}

/* The vacuum is gone: find the support the part rests on, or fault.
 * The die comes first (a part clamped or lying across the die line), then
 * the re-grasp station, the pallet and the stack; the support nearest in
 * 3-D is kept for the message, with how far beside it and how far above or
 * below it the part is, so that a wrong height or place is easy to see. */
static int settle(emu_part_t *pt, emu_fault_t *f)
{
    const cell_t *c = pt->cell;
    double gap;
    miss_t m, best = { INFINITY, INFINITY, INFINITY, { 0.0, 0.0, 1.0 } };
    const char *near = NULL;
    int fault = 0;
    pt->attached = 0;
    if (pt->clamped) {
        pt->state = EMU_PART_DIE;     /* pinched by the punch */
        return 0;
    }
    if (lies_on_die(pt, &gap)) {
        xform_t d;
        emu_die_frame(c, &d);
        part_shift(pt, vm_scale(col(&d.r, 2), -gap));
        pt->state = EMU_PART_DIE;
        return 0;
    }
    die_miss(pt, &m);
    keep_nearest(&best, &near, &m, "die");
    xform_t rg = xf_pose(&c->regrasp);     /* a support the cell lacks (frame name
                                            * left) is not there */
    if (!c->regrasp.frame[0] && rest_on_plane(pt, &rg, 0, 0, 0, 0, 0, &m)) {
        pt->state = EMU_PART_REGRASP;
        return 0;
    }
    keep_nearest(&best, &near, &m, "re-grasp station");
    if (!c->pallet.frame[0] && rest_on_pallet(pt, &m, f, &fault)) {
        pt->state = EMU_PART_PALLET;
        return 0;
    }
    if (fault) {
        pt->state = EMU_PART_FREE;
        return -1;
    }
    keep_nearest(&best, &near, &m, "pallet");
    xform_t st = xf_pose(&c->stack);
    int below = c->stack_count - pt->picked;      /* sheets under this part */
    if (below < 0)
        below = 0;
    if (rest_on_plane(pt, &st, below * c->thickness, 0, 0, 0, 0, &m)) {
        pt->picked--;
        pt->state = EMU_PART_STACK;
        return 0;
    }
    keep_nearest(&best, &near, &m, "stack");
    pt->state = EMU_PART_FREE;
    pt->miss_name = near;                    /* for the verifier's hint */
    pt->miss_gap = best.gap;
    pt->miss_normal = best.normal;
    pt->miss_inside = best.beside <= 0.0;
    xform_t id = vm_xf_identity();
    vec3_t low = part_lowest(pt, &id);
    return emu_fault_set(f, "A_RELEASE_MIDAIR",
                         "part %d released in mid-air: lowest point (%.1f, %.1f, %.1f) rests on "
                         "no support (nearest: %s, %.1f mm away: %.1f mm beside it, %.1f mm %s "
                         "it)", pt->part_no, low.x, low.y, low.z, near ? near : "none",
                         best.dist, best.beside, fabs(best.gap),
                         best.gap <= -0.05 ? "below" : "above");            // [mid-air]
}

/* Gripper ON edge at time t. */
static int grip_on(emu_part_t *pt, const xform_t *tcp, double t, emu_fault_t *f)
{
    if (pt->grip == EMU_GRIP_RELEASE) {          /* part still held: rebuild */
        pt->grip = EMU_GRIP_BUILD;
        pt->t_grip_done = t + pt->cell->grip_time;
        return 0;
    }
    if (pt->state == EMU_PART_PALLET || pt->state == EMU_PART_NONE)
        new_sheet(pt);                           /* the next sheet of the stack */
    double d, a;
    if (pt->state == EMU_PART_NONE || find_grip(pt, tcp, &d, &a) < 0)
        return no_part(pt, tcp, "gripper on", f);
    pt->grip = EMU_GRIP_BUILD;
    pt->t_grip_done = t + pt->cell->grip_time;
    return 0;
}

/* Vacuum built up at time t: attach (checking the reach again). */
static int grip_done(emu_part_t *pt, const xform_t *tcp, double t, emu_fault_t *f)
{
    if (!pt->attached) {
        double d, a;
        int s = find_grip(pt, tcp, &d, &a);
        if (s < 0)
            return no_part(pt, tcp, "gripper on, at vacuum build-up", f);
        attach(pt, tcp, s);
    }
    pt->grip = EMU_GRIP_ON;
    pt->vacuum_ok = 1;
    pt->t_vacuum = t;
    return 0;
}

/* Advance gripper and part over [t, t+dt].
 * Order: output edges at t, the build-up timer (the part attaches where
 * the TCP is), the rigid follow (or the grip check while clamped), then the
 * release timer, so that a released part settles where the TCP left it. */
int emu_part_tick(emu_part_t *pt, const xform_t *tcp_world, int gripper_out,
                  double t, double dt, emu_fault_t *f)
{
    double t_end = t + dt;
    gripper_out = gripper_out != 0;
    pt->tcp = *tcp_world;
    if (gripper_out && !pt->out_prev) {
        pt->out_prev = 1;
        if (grip_on(pt, tcp_world, t, f))
            return -1;
    } else if (!gripper_out && pt->out_prev) {
        pt->out_prev = 0;
        if (pt->vacuum_ok)
            pt->t_vacuum = t;
        pt->vacuum_ok = 0;
        if (pt->attached) {
            pt->grip = EMU_GRIP_RELEASE;
            pt->t_grip_done = t + pt->cell->release_time;
        } else {
            pt->grip = EMU_GRIP_OFF;             /* build-up abandoned */
        }
    }
    if (pt->grip == EMU_GRIP_BUILD && pt->t_grip_done <= t_end + EMU_T_EPS)
        if (grip_done(pt, tcp_world, pt->t_grip_done, f))
            return -1;
    /* an attached part follows the TCP, or holds it while clamped */
    if (pt->attached) {
        if (pt->clamped) {
            xform_t ri = vm_xf_inv(&pt->rel[pt->grip_seg]);
            xform_t want = vm_xf_mul(&pt->seg[pt->grip_seg].pose, &ri);
            double dev = vm_norm(vm_sub(want.p, tcp_world->p));
            if (dev > pt->cell->grip_reach)
                return emu_fault_set(f, "A_PART_PULLED",
                                     "the gripper holds part %d clamped in the press and the TCP "
                                     "is %.1f mm from the grip point (reach %.1f)",
                                     pt->part_no, dev, pt->cell->grip_reach);   // [pulled]
        } else {
            for (int i = 0; i < pt->nseg; i++)
                pt->seg[i].pose = vm_xf_mul(tcp_world, &pt->rel[i]);
        }
    }
    if (pt->grip == EMU_GRIP_RELEASE && pt->t_grip_done <= t_end + EMU_T_EPS) {
        pt->grip = EMU_GRIP_OFF;
        if (settle(pt, f))
            return -1;
    }
    return 0;
}

/* Time to the next gripper timer. */
double emu_part_next_event(const emu_part_t *pt, int gripper_out, double t)
{
    if ((gripper_out != 0) != pt->out_prev)
        return 0;
    if (pt->grip == EMU_GRIP_BUILD || pt->grip == EMU_GRIP_RELEASE)
        return fmax(0, pt->t_grip_done - t);
    return INFINITY;
}

/* ==== forming ==== */

/* Press pinches or lets go; an attached part is re-tied to the TCP. */
void emu_part_set_clamped(emu_part_t *pt, int on)
{
    on = on != 0;
    if (pt->clamped && !on && pt->attached) {
        xform_t inv = vm_xf_inv(&pt->tcp);
        for (int i = 0; i < pt->nseg; i++)
            pt->rel[i] = vm_xf_mul(&inv, &pt->seg[i].pose);
    }
    pt->clamped = on;
}

/* Start forming bend k (checks the line, saves the poses, sides). */
int emu_part_form_begin(emu_part_t *pt, int k, emu_fault_t *f)
{
    const cell_t *c = pt->cell;
    double dist, ang;
    if (emu_part_bend_to_die(pt, k, &dist, &ang) < 0)
        return emu_fault_set(f, "A_BEND_LINE", "bend %d does not exist on part %d", k + 1,
                             pt->part_no);                                  // [no bend]
    if (dist > EMU_PART_LINE_TOL || ang > EMU_PART_LINE_ANG_DEG)
        return emu_fault_set(f, "A_BEND_LINE",
                             "bend %d line is %.2f mm and %.2f deg off the die line at forming "
                             "start (tolerance %.2f mm, %.2f deg)",
                             k + 1, dist, ang, EMU_PART_LINE_TOL,
                             EMU_PART_LINE_ANG_DEG);                        // [off the line]
    vec3_t e[2];
    bend_ends(pt, k, e);
    if (!over_station(c, fmin(e[0].x, e[1].x), fmax(e[0].x, e[1].x)))
        return emu_fault_set(f, "A_BEND_LINE",
                             "bend %d line (x %.1f..%.1f) lies outside every tooling station",
                             k + 1, fmin(e[0].x, e[1].x), fmax(e[0].x, e[1].x));  // [no station]
    /* which side of the line faces the robot: press y of the two
     * neighbouring segments' centres. The whole chain on that side turns
     * with Rx(+phi), the other with Rx(-phi): a rigid flange keeps its
     * earlier bends even if it curls back over the die line. */
    xform_t d, dinv;
    emu_die_frame(c, &d);
    dinv = vm_xf_inv(&d);
    int s = pt->bend_seg[k];
    double y[2];
    for (int j = 0; j < 2; j++) {
        const emu_seg_t *g = &pt->seg[s + j];
        xform_t m = vm_xf_mul(&dinv, &g->pose);
        y[j] = vm_xf_apply(&m, vm_v3((g->x0 + g->x1) / 2, 0, c->thickness / 2)).y;
    }
    int low_sign = y[0] >= y[1] ? 1 : -1;
    for (int i = 0; i < pt->nseg; i++) {
        pt->form_sign[i] = i <= s ? low_sign : -low_sign;
        pt->form_snap[i] = pt->seg[i].pose;
    }
    pt->forming = 1;
    pt->form_bend = k;
    pt->form_angle0 = pt->angle[k];
    pt->form_x = 0;
    return 0;
}

/* Depth x: every segment = D * Trans(0,0,-x) * Rx(+-phi) * inv(D) * saved. */
void emu_part_form(emu_part_t *pt, double x)
{
    if (!pt->forming)
        return;
    const cell_t *c = pt->cell;
    double phi = atan(2 * x / c->die_v);
    xform_t d, dinv;
    emu_die_frame(c, &d);
    dinv = vm_xf_inv(&d);
    xform_t w[2];
    for (int j = 0; j < 2; j++) {
        xform_t m = xf_trans(0, 0, -x);
        m.r = vm_rotx(j == 0 ? phi : -phi);
        xform_t dm = vm_xf_mul(&d, &m);
        w[j] = vm_xf_mul(&dm, &dinv);
    }
    for (int i = 0; i < pt->nseg; i++)
        pt->seg[i].pose = vm_xf_mul(&w[pt->form_sign[i] > 0 ? 0 : 1], &pt->form_snap[i]);
    pt->form_x = x;
}

/* Forming done: record the included angle. */
void emu_part_form_end(emu_part_t *pt)
{
    if (!pt->forming)
        return;
    double phi = atan(2 * pt->form_x / pt->cell->die_v);
    pt->angle[pt->form_bend] = pt->form_angle0 - 2 * phi / VM_DEG;
    pt->forming = 0;
}

/* ==== boxes ==== */

/* Collision boxes: segments, remaining stack, pallet parts. */
int emu_part_boxes(const emu_part_t *pt, emu_box_t *out, int max)
{
    const cell_t *c = pt->cell;
    int n = 0;
    if (!c)
        return 0;                  /* a robot-only cell: no part, stack or pallet */
    if (pt->state != EMU_PART_NONE) {
        for (int i = 0; i < pt->nseg; i++, n++) {
            if (n >= max)
                continue;
            const emu_seg_t *g = &pt->seg[i];
            xform_t ctr = xf_trans((g->x0 + g->x1) / 2, 0, c->thickness / 2);
            out[n].pose = vm_xf_mul(&g->pose, &ctr);
            out[n].size[0] = g->x1 - g->x0;
            out[n].size[1] = c->blank[1];
            out[n].size[2] = c->thickness;
            out[n].kind = EMU_BOX_PART;
            out[n].index = i;
        }
    }
    int sheets = emu_part_stack_left(pt) - (pt->state == EMU_PART_STACK ? 1 : 0);
    if (sheets > 0) {
        if (n < max) {
            xform_t st = xf_pose(&c->stack), ctr = xf_trans(0, 0, sheets * c->thickness / 2);
            out[n].pose = vm_xf_mul(&st, &ctr);
            out[n].size[0] = c->blank[0];
            out[n].size[1] = c->blank[1];
            out[n].size[2] = sheets * c->thickness;
            out[n].kind = EMU_BOX_STACK;
            out[n].index = 0;
        }
        n++;
    }
    int np = pt->on_pallet - (pt->state == EMU_PART_PALLET ? 1 : 0);
    xform_t pal = xf_pose(&c->pallet);
    for (int j = 0; j < np && j < EMU_PART_PALLET_MAX; j++, n++) {
        if (n >= max)
            continue;
        const double *b = pt->pallet_bb[j];
        xform_t ctr = xf_trans((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
        out[n].pose = vm_xf_mul(&pal, &ctr);
        for (int a = 0; a < 3; a++)
            out[n].size[a] = b[a + 3] - b[a];
        out[n].kind = EMU_BOX_PALLET;
        out[n].index = j + 1;
    }
    return n;
}

vec3_t emu_part_lowest_point(const emu_part_t *pt)
{
    xform_t id = vm_xf_identity();
    return part_lowest(pt, &id);
}
