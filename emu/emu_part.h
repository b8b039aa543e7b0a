/* emu_part.h - the vacuum gripper and the sheet-metal part of nx100emu.
 *
 * One emu_part_t models the gripper and the *current* part: the sheet the
 * cell is handling, from the top of the input stack through the press to
 * the output pallet. Sheets still on the stack are one box (count only);
 * parts already put on the pallet are kept as boxes (their bounding box)
 * so that later parts can be stacked on them and collisions can see them.
 * Only one part is handled at a time.
 *
 * The part is a chain of flat segments (flanges) split at the bend lines
 * (doc/conventions.md "Part model"). Every segment has a world pose
 * (assembly frame A, mm) of the *flat-blank coordinates*: a point p given
 * in the blank's part frame (x along L in [-L/2, L/2], y in [-W/2, W/2],
 * lower face z = 0, upper face z = thickness) that belongs to segment i is
 * at seg[i].pose * p in A. An unformed part has all segment poses equal.
 *
 * Time: every tick advances the model from t to t + dt. Output levels are
 * those set by the job at t and held over the tick; timers that expire
 * inside the tick act at their exact time. The TCP pose passed to a tick is
 * the one at t + dt (after the motion update) and is used for every event
 * in that tick.
 *
 * Order in a cell tick: motion, then emu_part_tick (TCP at t + dt), then
 * emu_press_tick (which may form and clamp the part), then read the inputs
 * (emu_part_vacuum_ok, emu_press_t.in[]).
 *
 * Faults: a function that detects a fault fills *f (code and message) and
 * returns -1; the caller raises the alarm (emu_cell_alarm(c, line,
 * f->code, "%s", f->msg)) and stops the run. Codes are listed in
 * doc/emulator-models.md and below.
 *
 * Pure C: depends on cell.h and vmath.h only. No allocation, no globals.
 */
#ifndef CADOLP_EMU_PART_H
#define CADOLP_EMU_PART_H

#include "cell.h"     /* cell_t, CELL_MAX_BENDS */
#include "vmath.h"    /* xform_t, vec3_t */

/* ---------- faults shared by the press, gripper and part models ---------- */

/* A model fault: code like "A_GRIP_NO_PART", code[0] == 0 means none.
 *  Gripper / part (emu_part.c):
 *   A_GRIP_NO_PART    gripper ON with no part surface within gripper.reach
 *                     of the TCP (tool z into the sheet), at the ON edge or
 *                     when the vacuum has built up; stack empty.
 *   A_RELEASE_MIDAIR  vacuum released and the part rests on no support
 *                     (die, re-grasp station, pallet or previous parts,
 *                     stack); the message names the support nearest in
 *                     3-D, its distance, how far beside and above it.
 *   A_PART_PULLED     the gripper holds a part clamped in the press and the
 *                     TCP left the grip point by more than gripper.reach
 *                     (also: lost the flange while bend following).
 *   A_PALLET_FULL     a part put on a pallet that already holds
 *                     rows*cols*layers parts (or EMU_PART_PALLET_MAX).
 *   A_PALLET_OVERLAP  a part released into an earlier part on the pallet
 *                     (their boxes intersect), onto one it does not cover
 *                     (footprints off by more than EMU_PART_LAYER_TOL), or
 *                     onto one as a layer past pallet.layers.
 *   A_PART_GEOM       the cell's part cannot be built (bend line outside
 *                     the blank, two bends on one line, bad thickness).
 *  Press (emu_press.c):
 *   A_PRESS_NO_PART   stroke started (or clamping point reached) with no
 *                     part lying on the die.
 *   A_PRESS_GAUGE     stroke started while the back gauge moves.
 *   A_PRESS_AUTO      stroke requested while the press is not in automatic.
 *   A_PRESS_STEP      change step while the ram is not at UDP.
 *   A_FORM_HELD       forming started (or going on) while the gripper holds
 *                     the part, on a bend that is not a bend-following one.
 *   A_BEND_LINE       the bend to form is not on the die line when forming
 *                     starts (distance or angle), or lies outside every
 *                     tooling station, or the part has no bends.
 *   A_PRESS_INTERNAL  the press state machine did not settle in a tick
 *                     (a model bug, never expected).
 */
typedef struct {
    char code[24];
    char msg[224];
} emu_fault_t;

/* Clear f (code[0] = 0). */
void emu_fault_clear(emu_fault_t *f);
/* Fill f with code and a printf-style message; returns -1. f may be NULL. */
int emu_fault_set(emu_fault_t *f, const char *code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* ---------- capacities and tolerances ---------- */

#define EMU_PART_MAX_SEG      (CELL_MAX_BENDS + 1)
#define EMU_PART_PALLET_MAX   256     /* parts kept as boxes on the pallet */
#define EMU_PART_MAX_BOXES    (EMU_PART_MAX_SEG + 1 + EMU_PART_PALLET_MAX)
#define EMU_PART_REST_TOL     1.0     /* mm: lowest point vs support plane */
#define EMU_PART_LAYER_TOL    5.0     /* mm: a part on an earlier pallet part
                                         vs that part's footprint */
#define EMU_PART_GRIP_ANG_DEG 10.0    /* tool z vs the face normal at a grip */
#define EMU_PART_DIE_ANG_DEG  1.0     /* a segment lying on the die: tilt */
#define EMU_PART_LINE_TOL     0.5     /* mm: bend line vs die line */
#define EMU_PART_LINE_ANG_DEG 0.5     /* bend line vs die line direction */
/* s: a timer or phase end within this of the tick end acts in that tick
 * (t + 0.2 and k * 0.004 differ in the last bit). */
#define EMU_T_EPS             1e-9

/* ---------- state ---------- */

typedef enum {
    EMU_PART_NONE = 0,   /* no current part: the stack is empty */
    EMU_PART_STACK,      /* lying on top of the input stack */
    EMU_PART_GRIPPER,    /* held by the gripper (moves with the TCP) */
    EMU_PART_DIE,        /* lying on (or formed in) the die */
    EMU_PART_REGRASP,    /* lying on the re-grasp station */
    EMU_PART_PALLET,     /* put on the pallet (done); the next grip takes
                            the next sheet from the stack */
    EMU_PART_FREE        /* released in mid-air (after A_RELEASE_MIDAIR) */
} emu_part_state_t;

/* Gripper (vacuum) phases. */
typedef enum {
    EMU_GRIP_OFF = 0,    /* output OFF, nothing held */
    EMU_GRIP_BUILD,      /* output ON, vacuum building up (grip_time) */
    EMU_GRIP_ON,         /* part held, vacuum OK */
    EMU_GRIP_RELEASE     /* output OFF, vacuum releasing (release_time);
                            the part is still held */
} emu_grip_phase_t;

/* One flat segment of the part: blank x in [x0, x1]. */
typedef struct {
    double x0, x1;       /* extent along the blank's length, part frame */
    xform_t pose;        /* world pose of the flat-blank coordinates */
} emu_seg_t;

/* A collision box: centre pose in A and edge lengths. */
typedef enum { EMU_BOX_PART = 0, EMU_BOX_STACK, EMU_BOX_PALLET } emu_box_kind_t;
typedef struct {
    xform_t pose;        /* box centre and axes in A */
    double size[3];      /* edge lengths along the box axes */
    emu_box_kind_t kind;
    int index;           /* segment (PART) or pallet part number (PALLET) */
} emu_box_t;

typedef struct {
    const cell_t *cell;  /* not owned; must outlive the model */

    /* the current part */
    emu_part_state_t state;
    int part_no;         /* 1-based number of the current part, 0 = none */
    int nseg;            /* nbends + 1 */
    emu_seg_t seg[EMU_PART_MAX_SEG];   /* sorted along the blank's x */
    int bend_seg[CELL_MAX_BENDS];      /* bend k separates seg s and s+1 */
    double bend_x[CELL_MAX_BENDS];     /* bend k's line, blank x */
    double angle[CELL_MAX_BENDS];      /* included angle now, 180 = flat */

    /* gripper */
    emu_grip_phase_t grip;
    int out_prev;        /* gripper output level at the previous tick */
    int vacuum_ok;       /* the vacuum_ok input */
    double t_grip_done;  /* end of build-up or release (absolute time) */
    double t_vacuum;     /* exact time vacuum_ok last changed */
    int attached;        /* the part moves with the TCP (or is held while
                            clamped): grip ON or RELEASE */
    int grip_seg;        /* segment the gripper holds */
    xform_t rel[EMU_PART_MAX_SEG];     /* inv(T_tcp) * seg pose at attach */
    xform_t tcp;         /* TCP of the last tick */

    /* press interplay (set by emu_press.c) */
    int clamped;         /* pinched between punch and die */
    int forming;         /* a forming is in progress */
    int form_bend;       /* bend being formed */
    int form_sign[EMU_PART_MAX_SEG];   /* +1 robot side, -1 far side */
    xform_t form_snap[EMU_PART_MAX_SEG];  /* segment poses at forming start */
    double form_angle0;  /* included angle of the bend at forming start */
    double form_x;       /* current depth past the clamping point */

    /* stack and pallet */
    int picked;          /* sheets taken off the stack so far */
    int on_pallet;       /* parts put on the pallet */
    double pallet_bb[EMU_PART_PALLET_MAX][6];  /* pallet-frame AABBs:
                            xmin,ymin,zmin,xmax,ymax,zmax of each part */
    int pallet_no[EMU_PART_PALLET_MAX];     /* part_no of each, for messages */
    int pallet_layer[EMU_PART_PALLET_MAX];  /* 1: on the pallet top, 2: on a
                            part of layer 1, ... */

    /* the nearest support a release in mid-air missed (A_RELEASE_MIDAIR),
     * for the message and the verifier's hint */
    const char *miss_name;   /* "re-grasp station", "pallet", "stack"; NULL none */
    double miss_gap;         /* lowest point above (+) or below (-) its plane, mm */
    vec3_t miss_normal;      /* the plane's normal (support z) in A */
    int miss_inside;         /* the part was over its footprint */
} emu_part_t;

/* ---------- API ---------- */

/* The frame of the real bending line: the press frame's axes with the
 * origin moved along press z to assembly z = pbh (cell_die_frame: on the
 * die top, x along the line, y toward the robot). */
void emu_die_frame(const cell_t *c, xform_t *out);

/* Put the first sheet on the stack: the top one of stack.count sheets
 * (lower face at stack z + (count-1)*thickness), flat, blank centred on
 * the stack pose. The cell's poses must be numeric (resolved). Returns 0,
 * or -1 with A_PART_GEOM in f. */
int emu_part_init(emu_part_t *pt, const cell_t *c, emu_fault_t *f);

/* Advance the gripper and the part from t to t + dt with the gripper output
 * level gripper_out and the TCP at tcp_world (TCP in A at t + dt).
 *  - OFF->ON edge: the TCP must be within gripper.reach of a face of the
 *    current part (A_GRIP_NO_PART); after grip_time the reach is checked
 *    again, the part is attached and vacuum_ok goes ON.
 *  - ON->OFF edge: vacuum_ok OFF at once; after release_time the part is
 *    free and must rest on a support (A_RELEASE_MIDAIR). Resting on the
 *    pallet counts the part as done.
 *  - while attached the part moves rigidly with the TCP, except while
 *    clamped by the press, where the TCP must stay at the grip point
 *    (A_PART_PULLED).
 * Returns 0 or -1 with f filled. */
int emu_part_tick(emu_part_t *pt, const xform_t *tcp_world, int gripper_out,
                  double t, double dt, emu_fault_t *f);

/* Time from t until the next gripper timer expires with gripper_out
 * unchanged, or INFINITY (for skipping idle ticks). */
double emu_part_next_event(const emu_part_t *pt, int gripper_out, double t);

/* Queries. */
int emu_part_vacuum_ok(const emu_part_t *pt);       /* vacuum_ok input */
int emu_part_held(const emu_part_t *pt);            /* attached to the TCP */
/* The part lies on the die: state DIE, clamped by the press, or held with
 * a segment lying flat on the die top (its downward face at pbh) across the
 * die line over a tooling station. */
int emu_part_on_die(const emu_part_t *pt);
/* Distance (mm, the farther end point) and angle (deg) of bend k's line
 * from the die line; -1 when k is out of range. */
int emu_part_bend_to_die(const emu_part_t *pt, int k, double *dist, double *ang_deg);
/* The bend whose line is nearest the die line (dist filled), -1 if none. */
int emu_part_nearest_bend(const emu_part_t *pt, double *dist);
/* Point p (flat-blank coordinates of the part frame) in A, taken on the
 * segment that contains blank x = p.x. */
vec3_t emu_part_point(const emu_part_t *pt, vec3_t p);
/* Sheets left on the stack (including the current one when on it). */
int emu_part_stack_left(const emu_part_t *pt);

/* ---------- forming (called by emu_press.c) ---------- */

/* The press pinches the part (on) or lets it go (off). While clamped an
 * attached part does not follow the TCP. */
void emu_part_set_clamped(emu_part_t *pt, int on);
/* Start forming bend k: checks its line is on the die line over a station
 * (A_BEND_LINE), saves the segment poses and decides which side of the
 * line faces the robot (press y > 0). Returns 0 or -1. */
int emu_part_form_begin(emu_part_t *pt, int k, emu_fault_t *f);
/* Punch depth x (0..d) past the clamping point: every segment becomes
 * Trans(0,0,-x) * Rx(+-atan(2x/V)) (die frame) of its saved pose, exactly
 * (no accumulation). Robot-side points use +, far-side points -. */
void emu_part_form(emu_part_t *pt, double x);
/* End forming at the current depth: the bend's included angle becomes
 * angle0 - 2*atan(2x/V) (degrees). */
void emu_part_form_end(emu_part_t *pt);

/* ---------- collision boxes ---------- */

/* Write the boxes of the current part (one per segment, thickness as the
 * z size), the remaining stack (one box) and the parts on the pallet
 * (their axis-aligned boxes in the pallet frame) to out[0..max). Returns
 * the number of boxes there are (may exceed max: only max are written). */
int emu_part_boxes(const emu_part_t *pt, emu_box_t *out, int max);

/* The part's lowest point in A (where it touches a support it is put
 * down on). */
vec3_t emu_part_lowest_point(const emu_part_t *pt);

/* Name of a state / grip phase, for reports ("stack", "gripper"...). */
const char *emu_part_state_name(emu_part_state_t s);

#endif
