/* test_emu_part.c - the gripper and part model: stack picks, grip reach,
 * release on die / station / pallet / mid-air, forming through the press
 * (hand-computed points), the segment chain after two bends, boxes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "emu_part.h"
#include "emu_bend.h"    /* emu_bend_follow */
#include "emu_press.h"
#include "test.h"

/* Cell: press frame = A (die top at z = 1000), stack, station and pallet
 * at round positions; blank 400 x 200 x 2 with bends at 100 and 300. */
static void mkcell(cell_t *c)
{
    memset(c, 0, sizeof *c);
    c->pbh = 1000;
    c->die_v = 16;
    c->udp_open = 150;
    c->mute = 10;
    c->fast_speed = 120;
    c->work_speed = 10;
    c->return_speed = 150;
    c->decompress_time = 0.3;
    c->gauge_time = 1.0;
    c->thickness = 2;
    c->blank[0] = 400;
    c->blank[1] = 200;
    c->nbends = 2;
    c->bends[0].pos = 100;
    c->bends[0].angle = 90;
    c->bends[1].pos = 300;
    c->bends[1].angle = 90;
    c->nstations = 2;
    c->stations[0].x[0] = -900;
    c->stations[0].x[1] = -500;
    c->stations[1].x[0] = -300;
    c->stations[1].x[1] = 300;
    c->grip_time = 0.3;
    c->release_time = 0.2;
    c->grip_reach = 5;
    c->stack_count = 10;
    const double st[6] = { 800, 500, 700, 0, 0, 0 };
    const double rg[6] = { -800, 500, 800, 0, 0, 30 };
    const double pl[6] = { 0, 1500, 500, 0, 0, 0 };
    memcpy(c->stack.v, st, sizeof st);
    memcpy(c->regrasp.v, rg, sizeof rg);
    memcpy(c->pallet.v, pl, sizeof pl);
    c->pallet_rows = 2;
    c->pallet_cols = 1;
    c->pallet_layers = 2;
    c->pallet_pitch[0] = 500;
    c->pallet_pitch[2] = 2;
}

/* The test world: cell, part, press and a clock. */
typedef struct {
    cell_t c;
    emu_part_t pt;
    emu_press_t pr;
    emu_press_cmd_t o;
    emu_press_view_t v;   /* the press as the cell sees it */
    emu_bend_t b;         /* the part through the strokes */
    xform_t tcp;
    int grip;
    double t;
    emu_fault_t f;
} world_t;

/* Fresh world (heap: the part model is a few tens of kB). */
static world_t *mkworld(void (*tweak)(cell_t *))
{
    world_t *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    mkcell(&w->c);
    if (tweak)
        tweak(&w->c);
    if (emu_part_init(&w->pt, &w->c, &w->f)) {
        free(w);
        return NULL;
    }
    emu_press_init(&w->pr, &w->c);
    emu_bend_init(&w->b);
    w->tcp = vm_xf_identity();
    return w;
}

/* Run part then press ticks of 4 ms for s seconds, the cell's part
 * checks after each press tick. */
static int run(world_t *w, double s)
{
    double until = w->t + s;
    while (w->t < until - 1e-12) {
        double dt = fmin(0.004, until - w->t);
        if (emu_part_tick(&w->pt, &w->tcp, w->grip, w->t, dt, &w->f))
            return -1;
        if (emu_press_tick(&w->pr, &w->o, w->t, dt, &w->f))
            return -1;
        emu_press_view(&w->pr, &w->o, w->t + dt, &w->v);
        if (emu_bend_follow(&w->b, &w->c, &w->v, &w->pt, &w->f))
            return -1;
        w->t += dt;
    }
    return 0;
}

/* Translation then rotation about z (deg). */
static xform_t xf(double x, double y, double z, double rz)
{
    xform_t t;
    t.r = vm_rotz(rz * VM_DEG);
    t.p = vm_v3(x, y, z);
    return t;
}

/* TCP gripping the upper face of segment s at blank (bx, by): z into the
 * sheet, tool x along blank x. */
static xform_t tcp_on(const world_t *w, int s, double bx, double by)
{
    xform_t face = vm_xf_identity();
    face.p = vm_v3(bx, by, w->c.thickness);
    face.r = vm_rotx(VM_PI);
    return vm_xf_mul(&w->pt.seg[s].pose, &face);
}

/* TCP that puts segment s of the held part at pose want. */
static xform_t tcp_for(const world_t *w, int s, const xform_t *want)
{
    xform_t ri = vm_xf_inv(&w->pt.rel[s]);
    return vm_xf_mul(want, &ri);
}

static int near3(vec3_t a, vec3_t b, double tol)
{
    return vm_norm(vm_sub(a, b)) <= tol;
}

/* Grip at the current TCP and wait for vacuum OK. */
static int grip(world_t *w)
{
    w->grip = 1;
    if (run(w, 0.304))
        return -1;
    return w->pt.vacuum_ok ? 0 : -1;
}

/* Release and wait until the part is free. */
static int release(world_t *w)
{
    w->grip = 0;
    return run(w, 0.204);
}

/* Put the held part flat with bend k's line on the die line, robot side
 * toward +y (segment s gets pose P = Trans(0, -xb, 1000) Rz(90)). */
static xform_t die_pose(const world_t *w, int k)
{
    return xf(0, -w->pt.bend_x[k], w->c.pbh, 90);
}

/* ---- tests ---- */

/* The first sheet is the top one; pick it, then the next one is 2 mm lower. */
static int test_stack_pick(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    CHECK(w->pt.state == EMU_PART_STACK && w->pt.part_no == 1 && w->pt.nseg == 3);
    CHECK(emu_part_stack_left(&w->pt) == 10);
    vec3_t p0 = emu_part_point(&w->pt, vm_v3(0, 0, 0));
    CHECK(near3(p0, vm_v3(800, 500, 700 + 9 * 2), 1e-9));
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK_NEAR(w->tcp.p.z, 720, 1e-9);
    w->grip = 1;
    CHECK(run(w, 0.296) == 0);
    CHECK(!w->pt.vacuum_ok && !emu_part_held(&w->pt));
    CHECK_NEAR(emu_part_next_event(&w->pt, 1, w->t), 0.004, 1e-9);
    CHECK(run(w, 0.008) == 0);
    CHECK(w->pt.vacuum_ok && emu_part_held(&w->pt) && w->pt.state == EMU_PART_GRIPPER);
    CHECK_NEAR(w->pt.t_vacuum, 0.3, 1e-12);
    CHECK(emu_part_stack_left(&w->pt) == 9);
    /* the part moves rigidly with the TCP */
    w->tcp.p.z += 100;
    w->tcp.p.x -= 50;
    CHECK(run(w, 0.004) == 0);
    CHECK(near3(emu_part_point(&w->pt, vm_v3(0, 0, 0)), vm_v3(750, 500, 818), 1e-9));
    CHECK(near3(emu_part_point(&w->pt, vm_v3(200, 100, 2)), vm_v3(950, 600, 820), 1e-9));
    /* put it on the pallet, then the next grip takes sheet 2, 2 mm lower */
    xform_t pal = xf(0, 1500, 500, 0);
    w->tcp = tcp_for(w, 0, &pal);
    CHECK(run(w, 0.004) == 0);
    CHECK(release(w) == 0);
    CHECK(w->pt.state == EMU_PART_PALLET && w->pt.on_pallet == 1);
    w->tcp = xf(800, 500, 700 + 8 * 2 + 2, 0);
    w->tcp.r = vm_rotx(VM_PI);
    CHECK(grip(w) == 0);
    CHECK(w->pt.part_no == 2 && emu_part_stack_left(&w->pt) == 8);
    w->tcp.p.z += 50;
    CHECK(run(w, 0.004) == 0);
    CHECK(near3(emu_part_point(&w->pt, vm_v3(0, 0, 0)), vm_v3(800, 500, 766), 1e-9));
    free(w);
    return 0;
}

/* One long tick (idle skip) over the build-up: vacuum OK at its exact time. */
static int test_long_tick(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(emu_part_next_event(&w->pt, 1, 0.0) == 0);
    CHECK(emu_part_tick(&w->pt, &w->tcp, 1, 2.0, 1.0, &w->f) == 0);
    CHECK(w->pt.vacuum_ok && emu_part_held(&w->pt));
    CHECK_NEAR(w->pt.t_vacuum, 2.3, 1e-12);
    CHECK(emu_part_next_event(&w->pt, 1, 3.0) == (double)INFINITY);
    CHECK(emu_part_tick(&w->pt, &w->tcp, 0, 3.0, 0.1, &w->f) == 0);
    CHECK(w->pt.grip == EMU_GRIP_RELEASE && emu_part_held(&w->pt));
    CHECK_NEAR(emu_part_next_event(&w->pt, 0, 3.1), 0.1, 1e-12);
    CHECK(emu_part_tick(&w->pt, &w->tcp, 0, 3.1, 5.0, &w->f) == 0);
    CHECK(w->pt.state == EMU_PART_STACK && !emu_part_held(&w->pt));
    CHECK(emu_part_stack_left(&w->pt) == 10);
    free(w);
    return 0;
}

/* Reach: 4 mm above the face grips, 6 mm does not, nor a tilted tool. */
static int test_grip_reach(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 0, -150, 0);
    w->tcp.p.z += 6;
    w->grip = 1;
    CHECK(run(w, 0.004) == -1);
    CHECK(strcmp(w->f.code, "A_GRIP_NO_PART") == 0);
    CHECK(strstr(w->f.msg, "6.0 mm away") != NULL);
    free(w);

    w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 0, -150, 0);
    w->tcp.p.z += 4;
    CHECK(grip(w) == 0);
    CHECK(w->pt.grip_seg == 0);
    free(w);

    w = mkworld(NULL);                      /* tool z 20 degrees off */
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    w->tcp.r = vm_rotx(160 * VM_DEG);
    w->grip = 1;
    CHECK(run(w, 0.004) == -1);
    CHECK(strcmp(w->f.code, "A_GRIP_NO_PART") == 0);
    free(w);

    w = mkworld(NULL);                      /* moved away during build-up */
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    w->grip = 1;
    CHECK(run(w, 0.1) == 0);
    w->tcp.p.z += 20;
    CHECK(run(w, 0.3) == -1);
    CHECK(strcmp(w->f.code, "A_GRIP_NO_PART") == 0);
    CHECK(strstr(w->f.msg, "build-up") != NULL);
    free(w);

    w = mkworld(NULL);                      /* beside the sheet */
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 2, 0, 0);
    w->tcp.p.x += 250;
    w->grip = 1;
    CHECK(run(w, 0.004) == -1);
    free(w);
    return 0;
}

/* The grip tolerances bracketed: the tool z 9.9 degrees off the face
 * normal grips, 10.1 degrees is A_GRIP_NO_PART (EMU_PART_GRIP_ANG_DEG);
 * the TCP 4.99 mm above the face grips, 5.01 mm does not (gripper.reach). */
static int grip_try(double tilt_deg, double dz, char *msg, size_t cap)
{
    world_t *w = mkworld(NULL);
    if (!w)
        return -1;
    w->tcp = tcp_on(w, 1, 0, 0);
    w->tcp.r = vm_rotx((180.0 - tilt_deg) * VM_DEG);
    w->tcp.p.z += dz;
    w->grip = 1;
    int r = run(w, 0.304);
    snprintf(msg, cap, "%s: %s", r ? w->f.code : (w->pt.vacuum_ok ? "GRIPPED" : "-"), r ? w->f.msg : "");
    free(w);
    return 0;
}

static int test_grip_bracket(void)
{
    char msg[256];
    CHECK(grip_try(9.9, 0, msg, sizeof msg) == 0);
    CHECK(strcmp(msg, "GRIPPED: ") == 0);
    CHECK(grip_try(10.1, 0, msg, sizeof msg) == 0);
    CHECK(strcmp(msg, "A_GRIP_NO_PART: gripper on: no part within 5.0 mm of the TCP (part 1 on "
                      "the stack, 0.0 mm away, tool z 10.1 deg off the face normal)") == 0);
    CHECK(grip_try(0, 4.99, msg, sizeof msg) == 0);
    CHECK(strcmp(msg, "GRIPPED: ") == 0);
    CHECK(grip_try(0, 5.01, msg, sizeof msg) == 0);
    CHECK(strcmp(msg, "A_GRIP_NO_PART: gripper on: no part within 5.0 mm of the TCP (part 1 on "
                      "the stack, 5.0 mm away, tool z 0.0 deg off the face normal)") == 0);
    return 0;
}

/* Release on the die, on the station, on the pallet, in mid-air. */
static int test_release(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    CHECK(emu_part_on_die(&w->pt));
    double dist, ang;
    CHECK(emu_part_bend_to_die(&w->pt, 0, &dist, &ang) == 0);
    CHECK_NEAR(dist, 0, 1e-9);
    CHECK_NEAR(ang, 0, 1e-6);
    CHECK(emu_part_nearest_bend(&w->pt, &dist) == 0);
    CHECK(emu_part_bend_to_die(&w->pt, 1, &dist, &ang) == 0);
    CHECK_NEAR(dist, 200, 1e-9);
    w->grip = 0;                            /* exactly release_time later */
    CHECK(run(w, 0.2) == 0);
    CHECK(w->pt.state == EMU_PART_DIE && emu_part_on_die(&w->pt));
    CHECK(!w->pt.vacuum_ok);
    CHECK_NEAR(w->pt.t_vacuum, 0.308, 1e-9);    /* vacuum OFF at the edge */

    /* re-grasp station (rotated 30 deg about z): lies there */
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t rg = xf(-800, 500, 800, 30);
    w->tcp = tcp_for(w, 1, &rg);
    CHECK(run(w, 0.004) == 0);
    CHECK(!emu_part_on_die(&w->pt));
    CHECK(release(w) == 0);
    CHECK(w->pt.state == EMU_PART_REGRASP);

    /* 0.5 mm above the station: drops onto it (within tolerance) */
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    w->tcp.p.z += 0.5;
    CHECK(run(w, 0.004) == 0);
    CHECK(release(w) == 0);
    CHECK(w->pt.state == EMU_PART_REGRASP);
    CHECK_NEAR(emu_part_point(&w->pt, vm_v3(0, 0, 0)).z, 800, 1e-9);

    /* mid-air: 30 mm above the station */
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    w->tcp.p.z += 30;
    CHECK(run(w, 0.004) == 0);
    w->grip = 0;
    CHECK(run(w, 0.3) == -1);
    CHECK(strcmp(w->f.code, "A_RELEASE_MIDAIR") == 0);
    /* the blank (400 x 200) lies on the station rotated 30 deg; its first
     * corner (-200, -100) is at (-800 - 200 cos30 + 100 sin30,
     * 500 - 200 sin30 - 100 cos30) = (-923.2, 313.4) */
    CHECK(strcmp(w->f.msg, "part 1 released in mid-air: lowest point (-923.2, 313.4, 830.0) "
                           "rests on no support (nearest: re-grasp station, 30.0 mm away: "
                           "0.0 mm beside it, 30.0 mm above it)") == 0);
    CHECK(w->pt.state == EMU_PART_FREE);
    free(w);

    /* 3 mm above the die line is mid-air too */
    w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    dp = die_pose(w, 0);
    dp.p.z += 3;
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    CHECK(!emu_part_on_die(&w->pt));
    CHECK(release(w) == -1);
    CHECK(strcmp(w->f.code, "A_RELEASE_MIDAIR") == 0);
    /* part x along +y from y = -100, lower face at 1003: the die is nearest */
    CHECK(strcmp(w->f.msg, "part 1 released in mid-air: lowest point (100.0, -100.0, 1003.0) "
                           "rests on no support (nearest: die, 3.0 mm away: 0.0 mm beside it, "
                           "3.0 mm above it)") == 0);
    free(w);

    /* over the die but beside every station (x 350..550): not on the die */
    w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    dp = die_pose(w, 0);
    dp.p.x = 450;
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    CHECK(!emu_part_on_die(&w->pt));
    free(w);
    return 0;
}

/* Flat parts (no bends) on a 2 x 1 x 2 pallet: slots at +500 x, layers on
 * top of the previous parts; a fifth part finds the pallet full. */
static void flat(cell_t *c) { c->nbends = 0; }

/* TCP on the upper face of the top sheet of the stack, tool z down. */
static xform_t tcp_stack_top(const world_t *w)
{
    int below = emu_part_stack_left(&w->pt) - (w->pt.state == EMU_PART_STACK ? 1 : 0);
    xform_t t = xf(800, 500, 700 + below * w->c.thickness + w->c.thickness, 0);
    t.r = vm_rotx(VM_PI);
    return t;
}

static int place(world_t *w, double x, double y, double z)
{
    w->tcp = tcp_stack_top(w);
    if (grip(w))
        return -1;
    xform_t p = xf(x, y, z, 0);
    w->tcp = tcp_for(w, 0, &p);
    if (run(w, 0.004))
        return -1;
    return release(w);
}

static int test_pallet(void)
{
    world_t *w = mkworld(flat);
    CHECK(w != NULL);
    CHECK(w->pt.nseg == 1);
    CHECK(place(w, 0, 1500, 500) == 0);
    CHECK(w->pt.state == EMU_PART_PALLET && w->pt.on_pallet == 1);
    CHECK(place(w, 500, 1500, 500) == 0);
    CHECK(w->pt.on_pallet == 2 && w->pt.part_no == 2);
    /* layer 2 on top of part 1 */
    CHECK(place(w, 0, 1500, 502) == 0);
    CHECK(w->pt.on_pallet == 3);
    /* layer 2 put 3 mm above part 2: not a rest */
    w->tcp = tcp_stack_top(w);
    CHECK(grip(w) == 0);
    xform_t p = xf(500, 1500, 505, 0);
    w->tcp = tcp_for(w, 0, &p);
    CHECK(run(w, 0.004) == 0);
    CHECK(release(w) == -1);
    CHECK(strcmp(w->f.code, "A_RELEASE_MIDAIR") == 0);
    CHECK(strcmp(w->f.msg, "part 4 released in mid-air: lowest point (300.0, 1400.0, 505.0) "
                           "rests on no support (nearest: pallet, 3.0 mm away: 0.0 mm beside "
                           "it, 3.0 mm above it)") == 0);
    free(w);

    /* 2 m beside the pallet (y 3500, the pattern's y is 1500) at pallet
     * height: the distance is 3-D, not the height gap alone. The corner
     * (50, 3400) is 1500 mm past the footprint (1500 + 400 of the blank). */
    w = mkworld(flat);
    CHECK(w != NULL);
    CHECK(place(w, 250, 3500, 500) == -1);
    CHECK(strcmp(w->f.code, "A_RELEASE_MIDAIR") == 0);
    CHECK(strcmp(w->f.msg, "part 1 released in mid-air: lowest point (50.0, 3400.0, 500.0) "
                           "rests on no support (nearest: pallet, 1500.0 mm away: 1500.0 mm "
                           "beside it, 0.0 mm above it)") == 0);
    CHECK(w->pt.state == EMU_PART_FREE && w->pt.on_pallet == 0);
    free(w);

    /* into an earlier part: part 2 put where part 1 lies */
    w = mkworld(flat);
    CHECK(w != NULL);
    CHECK(place(w, 0, 1500, 500) == 0);
    CHECK(place(w, 0, 1500, 500) == -1);
    CHECK(strcmp(w->f.code, "A_PALLET_OVERLAP") == 0);
    CHECK(strcmp(w->f.msg, "part 2 overlaps part 1 on the pallet: released 2.0 mm below its "
                           "top, into it") == 0);
    CHECK(w->pt.on_pallet == 1);
    free(w);

    /* onto an earlier part it does not cover: 200 mm off in x */
    w = mkworld(flat);
    CHECK(w != NULL);
    CHECK(place(w, 0, 1500, 500) == 0);
    CHECK(place(w, 500, 1500, 500) == 0);
    CHECK(place(w, 200, 1500, 502) == -1);
    CHECK(strcmp(w->f.code, "A_PALLET_OVERLAP") == 0);
    CHECK(strcmp(w->f.msg, "part 3 overlaps part 1 on the pallet: it lies on it 200.0 mm off "
                           "its footprint in x, 0.0 mm in y (pallet frame)") == 0);
    free(w);
    return 0;
}

/* One layer: a part stacked on an earlier one is a stack the pattern does
 * not make, even squarely on top. */
static void one_layer(cell_t *c)
{
    c->nbends = 0;
    c->pallet_layers = 1;
}

static int test_pallet_one_layer(void)
{
    world_t *w = mkworld(one_layer);
    CHECK(w != NULL);
    CHECK(place(w, 0, 1500, 500) == 0);
    CHECK(place(w, 0, 1500, 502) == -1);
    CHECK(strcmp(w->f.code, "A_PALLET_OVERLAP") == 0);
    CHECK(strcmp(w->f.msg, "part 2 overlaps part 1 on the pallet: it lies on it as layer 2, "
                           "the pallet has 1") == 0);
    free(w);
    /* the second slot is free: a part there is fine */
    w = mkworld(one_layer);
    CHECK(w != NULL);
    CHECK(place(w, 0, 1500, 500) == 0);
    CHECK(place(w, 500, 1500, 500) == 0);
    CHECK(w->pt.on_pallet == 2);
    free(w);

    w = mkworld(flat);
    CHECK(w != NULL);
    CHECK(place(w, 0, 1500, 500) == 0);
    CHECK(place(w, 500, 1500, 500) == 0);
    CHECK(place(w, 0, 1500, 502) == 0);
    CHECK(place(w, 500, 1500, 502) == 0);
    CHECK(w->pt.on_pallet == 4);
    /* boxes: the last part (current) + stack of 6 + 3 earlier pallet parts */
    emu_box_t b[16];
    int n = emu_part_boxes(&w->pt, b, 16);
    CHECK(n == 1 + 1 + 3);
    CHECK(b[1].kind == EMU_BOX_STACK);
    CHECK_NEAR(b[1].size[2], 12, 1e-9);
    CHECK(b[4].kind == EMU_BOX_PALLET && b[4].index == 3);
    CHECK(near3(b[4].pose.p, vm_v3(0, 1500, 503), 1e-9));
    CHECK_NEAR(b[4].size[0], 400, 1e-9);
    CHECK(place(w, 0, 1500, 504) == -1);
    CHECK(strcmp(w->f.code, "A_PALLET_FULL") == 0);
    free(w);

    /* put back on the stack: lies there again, the stack count is whole */
    w = mkworld(flat);
    CHECK(w != NULL);
    CHECK(place(w, 800, 500, 718) == 0);
    CHECK(w->pt.state == EMU_PART_STACK && emu_part_stack_left(&w->pt) == 10);
    free(w);
    return 0;
}

/* Bend 1 through the press: the point (100, 50, 0) of the robot-side flange
 * lies at (-50, 200, 1000) before forming; after the 90-degree bend
 * (d = 8, phi = 45 deg) it is Trans(0,0,-8) Rx(45) of that in the die
 * frame: (-50, 200 cos45, 1000 - 8 + 200 sin45). */
static int form_first(world_t *w)
{
    w->tcp = tcp_on(w, 1, 0, 0);
    if (grip(w))
        return -1;
    xform_t dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    if (run(w, 0.004))
        return -1;
    w->o.beam_down = 1;
    if (run(w, 2.2))                        /* CP at 2.15 s after the edge */
        return -1;
    if (w->pr.state != EMU_PRESS_CP_HOLD || !w->pt.clamped)
        return -1;
    if (release(w) || w->pt.state != EMU_PART_DIE)
        return -1;
    w->tcp.p.z += 100;                      /* clear of the flange */
    w->o.reset_cp = 1;
    w->o.reset_eob = 1;
    return run(w, 1.0);
}

static int test_form_point(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    CHECK(near3(emu_part_point(&w->pt, vm_v3(100, 50, 0)), vm_v3(-50, 200, 1000), 1e-9));
    free(w);

    w = mkworld(NULL);
    CHECK(w != NULL);
    CHECK(form_first(w) == 0);
    CHECK(w->pr.state == EMU_PRESS_UDP || w->pr.state == EMU_PRESS_OPENING
          || w->pr.state == EMU_PRESS_DECOMPRESS);
    CHECK(w->pr.formed == 1);
    double s = sqrt(0.5);
    vec3_t a = emu_part_point(&w->pt, vm_v3(100, 50, 0));
    CHECK(near3(a, vm_v3(-50, 200 * s, 992 + 200 * s), 1e-9));
    /* on the upper face (z = 2): y = 200c - 2s, z = 200s + 2c */
    vec3_t b = emu_part_point(&w->pt, vm_v3(100, 50, 2));
    CHECK(near3(b, vm_v3(-50, 198 * s, 992 + 202 * s), 1e-9));
    /* the far-side flange: (-150, 0, 0) at (0, -50, 1000) -> Rx(-45) */
    vec3_t c = emu_part_point(&w->pt, vm_v3(-150, 0, 0));
    CHECK(near3(c, vm_v3(0, -50 * s, 992 + 50 * s), 1e-9));
    /* the bend line went down by d */
    vec3_t l = emu_part_point(&w->pt, vm_v3(-100, 30, 0));
    CHECK(near3(l, vm_v3(-30, 0, 992), 1e-9));
    CHECK_NEAR(w->pt.angle[0], 90, 1e-9);
    CHECK_NEAR(w->pt.angle[1], 180, 0);
    /* part still in the die; the press opens and leaves it there */
    CHECK(run(w, 2.0) == 0);
    CHECK(w->pr.state == EMU_PRESS_UDP);
    CHECK(w->pt.state == EMU_PART_DIE && !w->pt.clamped);
    free(w);
    return 0;
}

/* Halfway through forming the flange has turned by atan(2x/V). */
static int test_form_partial(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    CHECK(form_first(w) == 0);
    /* repeat by hand on a copy: depth 4 -> atan(0.5) */
    world_t *v = mkworld(NULL);
    CHECK(v != NULL);
    v->tcp = tcp_on(v, 1, 0, 0);
    CHECK(grip(v) == 0);
    xform_t dp = die_pose(v, 0);
    v->tcp = tcp_for(v, 1, &dp);
    CHECK(run(v, 0.004) == 0);
    CHECK(release(v) == 0);
    CHECK(emu_part_form_begin(&v->pt, 0, &v->f) == 0);
    emu_part_form(&v->pt, 4);
    double ph = atan(0.5);
    vec3_t a = emu_part_point(&v->pt, vm_v3(100, 50, 0));
    CHECK(near3(a, vm_v3(-50, 200 * cos(ph), 996 + 200 * sin(ph)), 1e-9));
    /* exact from the snapshot: going 8 then back to 4 gives the same */
    emu_part_form(&v->pt, 8);
    emu_part_form(&v->pt, 4);
    CHECK(near3(emu_part_point(&v->pt, vm_v3(100, 50, 0)), a, 1e-12));
    emu_part_form(&v->pt, 8);
    emu_part_form_end(&v->pt);
    CHECK(near3(emu_part_point(&v->pt, vm_v3(100, 50, 0)),
                emu_part_point(&w->pt, vm_v3(100, 50, 0)), 1e-9));
    free(v);
    free(w);
    return 0;
}

/* Second bend: grip the middle segment, put bend 2's line on the die with
 * the middle flat (the first flange up), form: a U channel. */
static int test_two_bends(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    CHECK(form_first(w) == 0);
    CHECK(run(w, 2.0) == 0);
    CHECK(w->pr.state == EMU_PRESS_UDP);
    w->o = (emu_press_cmd_t){ 0 };
    CHECK(run(w, 0.004) == 0);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    w->tcp.p.z += 100;
    CHECK(run(w, 0.004) == 0);
    xform_t dp = die_pose(w, 1);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    CHECK(emu_part_on_die(&w->pt));
    CHECK(emu_part_nearest_bend(&w->pt, NULL) == 1);
    CHECK(release(w) == 0);
    CHECK(w->pt.state == EMU_PART_DIE);
    w->tcp.p.z += 200;
    w->o.beam_down = 1;
    w->o.reset_cp = 1;
    w->o.reset_eob = 1;
    CHECK(run(w, 5.0) == 0);
    CHECK(w->pr.formed == 2 && w->pr.state == EMU_PRESS_UDP);
    CHECK_NEAR(w->pt.angle[1], 90, 1e-9);
    /* chain: neighbours meet on the bend lines */
    for (int k = 0; k < 2; k++) {
        int s = w->pt.bend_seg[k];
        for (int j = -1; j <= 1; j += 2) {
            vec3_t q = vm_v3(w->pt.bend_x[k], j * 100.0, 0);
            vec3_t a = vm_xf_apply(&w->pt.seg[s].pose, q);
            vec3_t b = vm_xf_apply(&w->pt.seg[s + 1].pose, q);
            CHECK(near3(a, b, 1e-9));
        }
    }
    /* the face normals: 90 deg between neighbours, 180 between the flanges */
    vec3_t n[3];
    for (int i = 0; i < 3; i++)
        n[i] = vm_v3(w->pt.seg[i].pose.r.m[0][2], w->pt.seg[i].pose.r.m[1][2],
                     w->pt.seg[i].pose.r.m[2][2]);
    CHECK_NEAR(vm_dot(n[0], n[1]), 0, 1e-9);
    CHECK_NEAR(vm_dot(n[1], n[2]), 0, 1e-9);
    CHECK_NEAR(vm_dot(n[0], n[2]), -1, 1e-9);
    /* both flanges point up: their free edges are above the die */
    CHECK(emu_part_point(&w->pt, vm_v3(-200, 0, 0)).z > 1100);
    CHECK(emu_part_point(&w->pt, vm_v3(200, 0, 0)).z > 1050);
    /* the middle segment moved down by 8 in each stroke relative to the die */
    CHECK_NEAR(emu_part_point(&w->pt, vm_v3(100, 0, 0)).z, 992, 1e-9);
    free(w);
    return 0;
}

/* Boxes of a flat part on the stack. */
static int test_boxes(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    emu_box_t b[8];
    CHECK(emu_part_boxes(&w->pt, b, 8) == 4);
    CHECK(emu_part_boxes(&w->pt, b, 2) == 4);   /* counts beyond max */
    CHECK(emu_part_boxes(&w->pt, b, 8) == 4);
    const double len[3] = { 100, 200, 100 }, cx[3] = { -150, 0, 150 };
    for (int i = 0; i < 3; i++) {
        CHECK(b[i].kind == EMU_BOX_PART && b[i].index == i);
        CHECK_NEAR(b[i].size[0], len[i], 1e-9);
        CHECK_NEAR(b[i].size[1], 200, 0);
        CHECK_NEAR(b[i].size[2], 2, 0);
        CHECK(near3(b[i].pose.p, vm_v3(800 + cx[i], 500, 719), 1e-9));
    }
    CHECK(b[3].kind == EMU_BOX_STACK);
    CHECK_NEAR(b[3].size[2], 18, 1e-9);
    CHECK(near3(b[3].pose.p, vm_v3(800, 500, 709), 1e-9));
    /* after forming, segment boxes follow the segments */
    CHECK(form_first(w) == 0);
    CHECK(emu_part_boxes(&w->pt, b, 8) == 4);
    double s = sqrt(0.5);
    /* segment 2 (x 100..200) centre (150, 0, 1) -> y: 250, robot side */
    vec3_t want = vm_v3(0, 250 * s - 1 * s, 992 + 250 * s + 1 * s);
    CHECK(near3(b[2].pose.p, want, 1e-9));
    free(w);
    return 0;
}

/* Alarms of the press with the part model. */
static int test_form_held(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    w->o = (emu_press_cmd_t){ .beam_down = 1, .reset_cp = 1 };
    CHECK(run(w, 3.0) == -1);
    CHECK(strcmp(w->f.code, "A_FORM_HELD") == 0);
    CHECK_NEAR(w->pr.t_ev[EMU_PEV_CP], 0.308 + 2.15, 1e-9);
    free(w);
    return 0;
}

static int test_bend_line(void)
{
    /* 10 mm off the die line (still across it, so the part lies on the die) */
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    dp.p.y += 10;
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    CHECK(emu_part_on_die(&w->pt));
    CHECK(release(w) == 0);
    w->o = (emu_press_cmd_t){ .beam_down = 1, .reset_cp = 1 };
    CHECK(run(w, 3.0) == -1);
    CHECK(strcmp(w->f.code, "A_BEND_LINE") == 0);
    CHECK(strstr(w->f.msg, "10.00 mm") != NULL);
    free(w);

    /* turned 2 degrees about z */
    w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    dp = xf(0, 0, 1000, 92);
    xform_t sh = xf(100, 0, 0, 0);        /* bend 1 line (blank x -100) at the origin */
    dp = vm_xf_mul(&dp, &sh);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    double dist, ang;
    CHECK(emu_part_bend_to_die(&w->pt, 0, &dist, &ang) == 0);
    CHECK_NEAR(ang, 2, 1e-6);
    CHECK(release(w) == 0);
    w->o = (emu_press_cmd_t){ .beam_down = 1, .reset_cp = 1 };
    CHECK(run(w, 3.0) == -1);
    CHECK(strcmp(w->f.code, "A_BEND_LINE") == 0);
    free(w);
    return 0;
}

/* The bend-line tolerance bracketed (EMU_PART_LINE_TOL 0.5 mm,
 * doc/emulator-models.md): 0.49 mm off the die line forms, 0.51 mm is
 * A_BEND_LINE with the distance and the tolerance in the message. */
static int line_off(double off, int *alarm, char *msg, size_t cap)
{
    world_t *w = mkworld(NULL);
    if (!w)
        return -1;
    w->tcp = tcp_on(w, 1, 0, 0);
    xform_t dp = die_pose(w, 0);
    int r = grip(w);
    dp.p.y += off;
    w->tcp = tcp_for(w, 1, &dp);
    if (!r)
        r = run(w, 0.004);
    if (!r && emu_part_on_die(&w->pt))
        r = release(w);
    else
        r = -1;
    if (!r) {
        w->o = (emu_press_cmd_t){ .beam_down = 1, .reset_cp = 1 };
        *alarm = run(w, 3.0) != 0;
        snprintf(msg, cap, "%s: %s", *alarm ? w->f.code : "-", *alarm ? w->f.msg : "");
    }
    free(w);
    return r;
}

static int test_bend_line_bracket(void)
{
    int alarm = -1;
    char msg[256];
    CHECK(line_off(0.49, &alarm, msg, sizeof msg) == 0);
    CHECK(alarm == 0);
    CHECK(line_off(-0.49, &alarm, msg, sizeof msg) == 0);
    CHECK(alarm == 0);
    CHECK(line_off(0.51, &alarm, msg, sizeof msg) == 0);
    CHECK(alarm == 1);
    CHECK(strcmp(msg, "A_BEND_LINE: bend 1 line is 0.51 mm and 0.00 deg off the die line at "
                      "forming start (tolerance 0.50 mm, 0.50 deg)") == 0);
    CHECK(line_off(-0.51, &alarm, msg, sizeof msg) == 0);
    CHECK(alarm == 1);
    CHECK(strstr(msg, "A_BEND_LINE: bend 1 line is 0.51 mm") == msg);
    return 0;
}

/* The rest tolerance bracketed (EMU_PART_REST_TOL 1.0 mm): released 0.99 mm
 * above the re-grasp station the part drops onto it; 1.01 mm above it is
 * A_RELEASE_MIDAIR with the exact message. */
static int rest_above(double dz, char *code, char *msg, size_t cap)
{
    world_t *w = mkworld(NULL);
    if (!w)
        return -1;
    w->tcp = tcp_on(w, 1, 0, 0);
    int r = grip(w);
    xform_t rg = xf(-800, 500, 800 + dz, 30);   /* the re-grasp station, dz above */
    w->tcp = tcp_for(w, 1, &rg);
    if (!r)
        r = run(w, 0.004);
    if (!r) {
        w->grip = 0;
        int a = run(w, 0.3);
        snprintf(code, 32, "%s", a ? w->f.code : (w->pt.state == EMU_PART_REGRASP ? "REGRASP" : "?"));
        snprintf(msg, cap, "%s", a ? w->f.msg : "");
    }
    free(w);
    return r;
}

static int test_rest_bracket(void)
{
    char code[32], msg[256];
    CHECK(rest_above(0.99, code, msg, sizeof msg) == 0);
    CHECK(strcmp(code, "REGRASP") == 0);
    CHECK(rest_above(1.01, code, msg, sizeof msg) == 0);
    CHECK(strcmp(code, "A_RELEASE_MIDAIR") == 0);
    CHECK(strcmp(msg, "part 1 released in mid-air: lowest point (-923.2, 313.4, 801.0) "
                      "rests on no support (nearest: re-grasp station, 1.0 mm away: "
                      "0.0 mm beside it, 1.0 mm above it)") == 0);
    return 0;
}

/* The die is at assembly z = pbh whatever the press frame's z (the press
 * frame gives the axes and the place along x and y only). */
static int test_die_frame(void)
{
    cell_t c;
    mkcell(&c);
    const double pf[6] = { 100, 50, 300, 0, 0, 20 };
    memcpy(c.press_frame.v, pf, sizeof pf);
    xform_t d, p = vm_xf_from_pose(pf);
    emu_die_frame(&c, &d);
    CHECK(near3(d.p, vm_v3(100, 50, 1000), 1e-9));
    CHECK(vm_mat3_angle(&d.r, &p.r) < 1e-12);
    return 0;
}

/* Bend 1 of a part lying upside down (its upper face z = t on the die):
 * its line is measured on that face, so it is on the die line and forms;
 * laid as if the lower face were down it is t off, and refused. */
static int test_flipped(void)
{
    for (int wrong = 0; wrong < 2; wrong++) {
        world_t *w = mkworld(NULL);
        CHECK(w != NULL);
        w->tcp = tcp_on(w, 1, 0, 0);
        CHECK(grip(w) == 0);
        double t = w->c.thickness;
        xform_t dp = vm_xf_identity();     /* blank x -> +y, blank z -> -z */
        dp.r.m[0][0] = 0; dp.r.m[0][1] = 1;
        dp.r.m[1][0] = 1; dp.r.m[1][1] = 0;
        dp.r.m[2][2] = -1;
        dp.p = vm_v3(0, -w->pt.bend_x[0], w->c.pbh + (wrong ? 0 : t));
        w->tcp = tcp_for(w, 1, &dp);
        CHECK(run(w, 0.004) == 0);
        double dist, ang;
        CHECK(emu_part_bend_to_die(&w->pt, 0, &dist, &ang) == 0);
        CHECK_NEAR(dist, wrong ? t : 0, 1e-9);
        CHECK_NEAR(ang, 0, 1e-9);
        if (wrong) {                       /* sunk t into the die: no rest */
            CHECK(!emu_part_on_die(&w->pt));
            free(w);
            continue;
        }
        CHECK(emu_part_on_die(&w->pt));
        CHECK(run(w, 0.3) == 0);
        w->o.beam_down = 1;
        CHECK(run(w, 2.2) == 0);
        CHECK(w->pt.clamped);
        CHECK(release(w) == 0);
        w->tcp.p.z += 100;
        w->o.reset_cp = 1;
        w->o.reset_eob = 1;
        CHECK(run(w, 1.0) == 0);
        CHECK(w->pr.formed == 1);
        CHECK_NEAR(w->pt.angle[0], 90, 1e-9);
        /* the line on the die face went down by d = 8: blank (-100, 30, t) */
        vec3_t l = emu_part_point(&w->pt, vm_v3(-100, 30, t));
        CHECK(near3(l, vm_v3(30, 0, 992), 1e-9));
        free(w);
    }
    return 0;
}

/* Part removed from the die during closing: alarm at the clamping point. */
static int test_no_part_at_cp(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    w->o.beam_down = 1;
    CHECK(run(w, 1.0) == 0);
    w->tcp.p.y += 300;                      /* takes it away while holding */
    CHECK(run(w, 2.0) == -1);
    CHECK(strcmp(w->f.code, "A_PRESS_NO_PART") == 0);
    CHECK(strstr(w->f.msg, "clamping point") != NULL);
    free(w);
    return 0;
}

/* The part left in the die after bend 1: the next stroke forms bend 2,
 * whose line is far from the die line. A held part that is not flat on
 * the die is refused at beam down, naming the bend to form. */
static int test_left_in_die(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    CHECK(form_first(w) == 0);
    CHECK(run(w, 2.0) == 0);
    CHECK(w->pr.state == EMU_PRESS_UDP && w->pt.state == EMU_PART_DIE);
    w->o = (emu_press_cmd_t){ 0 };
    CHECK(run(w, 0.004) == 0);
    w->o = (emu_press_cmd_t){ .beam_down = 1, .reset_cp = 1 };
    CHECK(run(w, 3.0) == -1);
    CHECK(strcmp(w->f.code, "A_BEND_LINE") == 0);
    /* bend 2's line rose with the robot-side flange: 200 mm along 45 deg
     * from the bend 1 line, which sank by 8 */
    double dist, s = sqrt(0.5);
    CHECK(emu_part_bend_to_die(&w->pt, 1, &dist, NULL) == 0);
    CHECK_NEAR(dist, hypot(200 * s, 200 * s - 8), 1e-9);
    CHECK(strstr(w->f.msg, "bend 2 line is 194.43 mm") != NULL);
    free(w);

    w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    dp.p.z += 40;                           /* 40 mm above the die */
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    w->o.beam_down = 1;
    CHECK(run(w, 0.004) == -1);
    CHECK(strcmp(w->f.code, "A_PRESS_NO_PART") == 0);
    CHECK(strstr(w->f.msg, "bend 1's line 40.0 mm off") != NULL);
    CHECK(w->pr.strokes == 1);   /* the press took the stroke: the check is the cell's */
    free(w);
    return 0;
}

/* Holding the clamped part and moving away: pulled. */
static int test_pulled(void)
{
    world_t *w = mkworld(NULL);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 1, 0, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    w->o.beam_down = 1;
    CHECK(run(w, 2.2) == 0);
    CHECK(w->pt.clamped);
    vec3_t before = emu_part_point(&w->pt, vm_v3(0, 0, 0));
    w->tcp.p.z += 3;                        /* within reach: the part stays */
    CHECK(run(w, 0.004) == 0);
    CHECK(near3(emu_part_point(&w->pt, vm_v3(0, 0, 0)), before, 1e-12));
    w->tcp.p.z += 3;
    CHECK(run(w, 0.004) == -1);
    CHECK(strcmp(w->f.code, "A_PART_PULLED") == 0);
    free(w);
    return 0;
}

/* Bend following: the robot keeps the grip and follows the flange. */
static void follow(cell_t *c) { c->bends[0].follow = 1; }

static int test_follow(void)
{
    world_t *w = mkworld(follow);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 2, 150, 0);
    CHECK(grip(w) == 0);
    xform_t dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    w->o = (emu_press_cmd_t){ .beam_down = 1, .reset_cp = 1, .reset_eob = 1 };
    /* follow: TCP = grip segment * inv(rel) after every tick */
    for (int i = 0; i < 1000 && w->pr.state != EMU_PRESS_EOB_HOLD
                    && w->pr.state != EMU_PRESS_DECOMPRESS; i++) {
        CHECK(run(w, 0.004) == 0);
        w->tcp = tcp_for(w, w->pt.grip_seg, &w->pt.seg[w->pt.grip_seg].pose);
    }
    CHECK(w->pr.formed == 1 && emu_part_held(&w->pt));
    CHECK_NEAR(w->pt.angle[0], 90, 1e-9);
    /* after opening the part moves with the TCP again */
    CHECK(run(w, 2.0) == 0);
    CHECK(!w->pt.clamped);
    vec3_t a = emu_part_point(&w->pt, vm_v3(150, 0, 0));
    w->tcp.p.y += 100;
    CHECK(run(w, 0.004) == 0);
    CHECK(near3(emu_part_point(&w->pt, vm_v3(150, 0, 0)), vm_v3(a.x, a.y + 100, a.z), 1e-9));
    free(w);

    /* not following: the flange runs away from the TCP */
    w = mkworld(follow);
    CHECK(w != NULL);
    w->tcp = tcp_on(w, 2, 150, 0);
    CHECK(grip(w) == 0);
    dp = die_pose(w, 0);
    w->tcp = tcp_for(w, 1, &dp);
    CHECK(run(w, 0.004) == 0);
    w->o = (emu_press_cmd_t){ .beam_down = 1, .reset_cp = 1, .reset_eob = 1 };
    CHECK(run(w, 4.0) == -1);
    CHECK(strcmp(w->f.code, "A_PART_PULLED") == 0);
    free(w);
    return 0;
}

/* Bad geometry and an empty stack. */
static void bad_line(cell_t *c) { c->bends[1].pos = 400; }
static void same_line(cell_t *c) { c->bends[1].pos = 100; }
static void one_sheet(cell_t *c) { c->stack_count = 1; c->nbends = 0; }

static int test_geom_and_empty(void)
{
    emu_part_t *pt = malloc(sizeof *pt);
    CHECK(pt != NULL);
    cell_t c;
    emu_fault_t f;
    mkcell(&c);
    bad_line(&c);
    CHECK(emu_part_init(pt, &c, &f) == -1);
    CHECK(strcmp(f.code, "A_PART_GEOM") == 0);
    mkcell(&c);
    same_line(&c);
    CHECK(emu_part_init(pt, &c, &f) == -1);
    CHECK(strcmp(f.code, "A_PART_GEOM") == 0);
    free(pt);
    /* bends given out of order along the blank */
    mkcell(&c);
    c.bends[0].pos = 300;
    c.bends[1].pos = 100;
    pt = malloc(sizeof *pt);
    CHECK(pt != NULL);
    CHECK(emu_part_init(pt, &c, &f) == 0);
    CHECK(pt->bend_seg[0] == 1 && pt->bend_seg[1] == 0);
    CHECK_NEAR(pt->seg[1].x0, -100, 0);
    CHECK_NEAR(pt->seg[1].x1, 100, 0);
    free(pt);

    world_t *w = mkworld(one_sheet);
    CHECK(w != NULL);
    CHECK(place(w, 0, 1500, 500) == 0);
    w->tcp = xf(800, 500, 702, 0);
    w->tcp.r = vm_rotx(VM_PI);
    w->grip = 1;
    CHECK(run(w, 0.004) == -1);
    CHECK(strcmp(w->f.code, "A_GRIP_NO_PART") == 0);
    CHECK(strstr(w->f.msg, "no part left") != NULL);
    free(w);
    return 0;
}

int main(void)
{
    RUN(test_stack_pick);
    RUN(test_long_tick);
    RUN(test_grip_reach);
    RUN(test_grip_bracket);
    RUN(test_release);
    RUN(test_pallet);
    RUN(test_pallet_one_layer);
    RUN(test_form_point);
    RUN(test_form_partial);
    RUN(test_two_bends);
    RUN(test_boxes);
    RUN(test_form_held);
    RUN(test_bend_line);
    RUN(test_bend_line_bracket);
    RUN(test_rest_bracket);
    RUN(test_die_frame);
    RUN(test_flipped);
    RUN(test_no_part_at_cp);
    RUN(test_left_in_die);
    RUN(test_pulled);
    RUN(test_follow);
    RUN(test_geom_and_empty);
    return TEST_END();
}
