/* emu_coll.h - gross-motion collision checks of the cell (ODE, collision
 * only, no dynamics): the robot, its gripper and the part against the press
 * brake, the obstacles, the stack and the pallet, and the robot against
 * itself (doc/emulator-models.md "Collisions").
 *
 * Bodies (doc/cell-file.md "Collision bodies"):
 *  - the HP6 links as capsules from the forward kinematics of every link
 *    (robot.link_radius: base, S column, lower arm, U housing, forearm,
 *    wrist, flange; a radius of 0 leaves the link out), the gripper body
 *    (gripper.body) along the tool z from the flange;
 *  - the current part as one box per flat segment in its current shape,
 *    moving with the TCP while held;
 *  - the press: punch, holder and upper beam moving with the ram, die,
 *    lower tool and lower beam fixed (press.punch, press.holder,
 *    press.beam, press.die, press.lower_tool), per tooling station;
 *  - the cell's obstacles, fixed or moving with the ram ("moves": "ram"),
 *    the sheets left on the stack, the parts already on the pallet.
 * Two bodies collide when they come closer than collision.padding.
 *
 * Allowed contacts, by phase: a part segment lying on a support (its
 * lowest point at most 1 mm below the support's top, or below the die top
 * by the forming depth), the punch on the part lying on the die from the
 * slow closing to the end of opening, the gripper on the segment it holds
 * or whose face is within gripper.reach of the TCP, adjacent links. Bodies
 * that never move against each other (press, obstacles, stack, pallet)
 * are not checked.
 *
 * Nothing is missed between ticks: every pair is advanced conservatively
 * (the largest displacement of any point of either body over the step,
 * from the joint deltas and link lengths, the ram travel or the part's
 * motion, against a separation bound computed independently of ODE in
 * emu_geom.c), so a body of any thickness is caught whatever the speed.
 *
 * A contact is the alarm A_COLLISION with time, job line, step, the two
 * bodies, the depth and the point:
 *   job.jbi:42:1: alarm[A_COLLISION]: gripper and punch T1 collide in STEP 3:
 *   depth 12.3 mm at (120.0, 45.2, 1080.3)
 * ("come within 0.8 mm (padding 2.0 mm)" when only the clearance is
 * violated).
 *
 * Use (nx100emu, and any program that runs jobs through an emu_cell_t):
 *     emu_coll_t *w = emu_coll_create(cell, NULL, d);
 *     emu_coll_install(w, c);      the cell's per-tick check hook
 *     ... emu_run(c, vm, &ro) ...
 *     emu_coll_finish(w, c);       (--all-collisions: raise the first one)
 *     emu_coll_destroy(w);
 * This file and emu_coll.c are the only ones that see ODE.
 */
#ifndef CADOLP_EMU_COLL_H
#define CADOLP_EMU_COLL_H

#include "cell.h"       /* cell_t */
#include "diag.h"       /* diag_t */
#include "emu.h"        /* emu_cell_t */
#include "robot.h"      /* ROBOT_NJ */
#include "vmath.h"      /* xform_t */

#define EMU_COLL_MAX_CONTACTS 256   /* kept; later ones are counted */
#define EMU_COLL_NAME_LEN     64

typedef struct emu_coll emu_coll_t;

typedef struct {
    int all;        /* 1: record every contact and go on; the first is
                       raised by emu_coll_finish. 0: the first colliding
                       tick raises A_COLLISION (its contacts are kept). */
} emu_coll_opts_t;

/* One contact: the first time two bodies touched. */
typedef struct {
    double t;                       /* virtual time, s */
    int line;                       /* job line running */
    const char *file;               /* called job's file, NULL: the main job */
    char step[24];                  /* report step ("STEP 3") */
    char a[EMU_COLL_NAME_LEN], b[EMU_COLL_NAME_LEN];   /* "gripper", "punch T1" */
    double depth;                   /* penetration of the bodies, mm; < 0:
                                       only the padding is violated (gap = -depth) */
    double point[3];                /* contact point in A */
    double tcp[3];                  /* TCP in A at the end of that tick */
    double depth_max;               /* deepest while the two stayed in contact
                                       ("all" mode; else = depth) */
} emu_coll_contact_t;

void emu_coll_opts_default(emu_coll_opts_t *o);

/* Build the bodies of the (resolved, checked) cell, which must outlive the
 * result. Returns NULL with an error in d when memory runs out. */
emu_coll_t *emu_coll_create(const cell_t *cell, const emu_coll_opts_t *o, diag_t *d);
/* Install the check on cell c (emu_cell_set_check); w must outlive its use. */
void emu_coll_install(emu_coll_t *w, emu_cell_t *c);
/* After the run: in "all" mode raise A_COLLISION for the first contact
 * (time and line of the contact) unless an alarm already stopped the run.
 * Returns the number of contacts recorded. */
int emu_coll_finish(emu_coll_t *w, emu_cell_t *c);
void emu_coll_destroy(emu_coll_t *w);

/* The contacts recorded (first first) and how many were dropped. */
int emu_coll_ncontacts(const emu_coll_t *w);
const emu_coll_contact_t *emu_coll_contact(const emu_coll_t *w, int i);
int emu_coll_dropped(const emu_coll_t *w);
/* The flange pose in A at joints q from the link chain the bodies are
 * built on (equals robot_fk in the robot's base frame; for tests). */
void emu_coll_flange(const emu_coll_t *w, const double q[ROBOT_NJ], xform_t *flange);
/* Calls of the check that tested pairs, and pair tests done (ODE calls). */
void emu_coll_stats(const emu_coll_t *w, long *checks, long *tests);

/* ---------- a static scene (tests, benchmarks) ---------- */

typedef enum { EMU_COLL_BOX = 0, EMU_COLL_CAPSULE, EMU_COLL_CYLINDER } emu_coll_shape_t;
typedef struct {
    emu_coll_shape_t shape;
    double size[3];     /* box: edge lengths; capsule, cylinder: radius,
                           length (axis = local z, centred; a capsule's
                           length excludes its caps) */
    xform_t pose;       /* centre and axes in A */
} emu_coll_geom_t;

/* The pairs (i < j) of g[0..n) that touch or overlap, by ODE's dCollide:
 * every pair when brute is 1, else only pairs whose bounding boxes overlap
 * (the query the check uses). Writes up to max pairs as i*n+j into out
 * and returns how many there are (-1: out of memory). */
int emu_coll_scene(const emu_coll_geom_t *g, int n, int brute, int *out, int max);

#endif
