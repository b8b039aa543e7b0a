/* emu_cell.h - the cell side of nx100emu: virtual time, the IO arrays and
 * their event log, the robot motion, the press brake, the gripper and the
 * part, alarms and the data of the report (DESIGN 7).
 *
 * One emu_cell_t owns everything the job acts on. It is created once
 * (emu_cell_create: the only allocation, all tables are fixed capacity)
 * and stepped by the run loop (emu_run.c) through the functions of emu.h.
 *
 * The tick (emu_cell_tick) advances, in this order: the motion (one
 * interpolation period), the per-tick checks (hook), the gripper and part
 * (TCP in A = robot base * T_R_tcp), the press; model faults become alarms
 * naming the current job line; then the inputs are updated from the
 * models through the cell's IO map and every change is logged with its
 * exact time.
 */
#ifndef CADOLP_EMU_CELL_H
#define CADOLP_EMU_CELL_H

#include <stdio.h>        /* FILE */
#include "cell.h"         /* cell_t, cell_sig_t */
#include "diag.h"         /* diag_t */
#include "emu.h"          /* emu_cell_t, emu_act_t, emu_target_t */
#include "emu_motion.h"   /* emu_motion_t */
#include "emu_part.h"     /* emu_part_t */
#include "emu_press.h"    /* emu_press_t */

/* ---------- capacities ---------- */
#define EMU_IO_MAX       2048     /* IN#(1..2048), OT#(1..2048) */
#define EMU_MAX_ALARMS   16       /* kept; later ones are counted */
#define EMU_MAX_EVENTS   65536    /* IO edges; a full log is alarm A_LOG_FULL */
#define EMU_MAX_STEPS    4096     /* report steps; full: A_LOG_FULL */
#define EMU_MAX_PATH     32768    /* TCP path points for the SVG (resolution
                                     halves when full, nothing is cut) */
#define EMU_PATH_STEP    1.0      /* mm between recorded path points, at first */
#define EMU_DERIVED_TOL  1.0      /* mm: a release this near a derived support's
                                    * step pose places that support */
#define EMU_CHECK_STEP   5.0      /* mm: the per-tick check hook sees the
                                     robot move at most this far per call */
#define EMU_NSIG         12       /* signals of the IO map */

/* ---------- records ---------- */

/* One IO edge. kind: CELL_SIG_IN or CELL_SIG_OT. */
typedef struct {
    double t;
    int line;             /* job line that set it (outputs) or was running */
    short n;              /* IN#/OT# number */
    unsigned char kind, v;
} emu_event_t;

typedef struct {
    double t;
    int line;
    char code[24];
    char msg[256];
    double tcp[3];        /* TCP in A when raised */
    const char *file;     /* called job's file the line is in; NULL: the main job */
    int joint;            /* motion alarms: the joint concerned (0..5), else -1 */
    double joint_value;   /* its angle (deg) or speed (deg/s) */
} emu_alarm_t;

/* Time breakdown categories (report "motion", "wait_press", ...). */
typedef enum {
    EMU_TB_MOTION = 0,    /* a move runs */
    EMU_TB_WAIT_PRESS,    /* WAIT on a press input, the press not moving */
    EMU_TB_PRESS,         /* the ram or the back gauge moves while the robot waits */
    EMU_TB_GRIPPER,       /* WAIT on vacuum_ok, TIMER right after a gripper change */
    EMU_TB_TIMER,         /* other TIMERs */
    EMU_TB_OTHER,         /* other WAITs, PAUSE */
    EMU_TB_N
} emu_tb_t;

/* A report step: from one banner '***** STEP <id> ******* to the next. */
typedef struct {
    char name[24];        /* "STEP 2", or "start" before the first banner */
    int part;             /* 1-based part (a part starts at each STEP 1), 0 before */
    int line;             /* banner line */
    double start, end;
    double tb[EMU_TB_N];
} emu_step_t;

typedef struct {
    double x, y, z;       /* TCP in A */
    int line;
    int pen;              /* 0: starts a new polyline (after a jump) */
} emu_pathpt_t;

/* A signal of the IO map, for the trace, timeline and SVG. */
typedef struct {
    const char *name;     /* "gripper", "beam_down", ..., "gauge_ok" */
    cell_sig_t sig;
} emu_sigmap_t;

/* Per-tick check (collisions): called after the motion of every tick,
 * with the robot moved from q0 to q1 (sub-steps so that no point moves
 * more than about EMU_CHECK_STEP mm per call). Returns 0, or -1 after
 * raising an alarm with emu_cell_alarm. */
typedef int (*emu_cell_check_fn)(void *ctx, emu_cell_t *c, const double q0[ROBOT_NJ],
                                 const double q1[ROBOT_NJ]);
/* Trace writer, called after every tick (and once at t = 0). */
typedef void (*emu_cell_trace_fn)(void *ctx, const emu_cell_t *c);

typedef struct {
    double period;            /* interpolation period, s (0.004) */
    int has_start;            /* start at start[] instead of robot.home */
    double start[ROBOT_NJ];
} emu_cell_opts_t;

struct emu_cell {
    const cell_t *cell;       /* &cellv */
    cell_t cellv;             /* the cell's copy: derived supports get their height at
                               * the first release on them (doc/own-cell.md) */
    int has_press, has_part;  /* the cell gives a press / a part: those models run */
    emu_cell_opts_t opt;
    long tick;                /* ticks done; time = tick * period */
    double t;
    unsigned char in[EMU_IO_MAX + 1], out[EMU_IO_MAX + 1];
    int out_line[EMU_IO_MAX + 1];   /* job line of each output's last change */

    emu_motion_t mo;
    int mo_line;              /* line of the running move */
    xform_t base;             /* ROBOT frame in A */
    emu_press_t press;
    emu_part_t part;

    int line;                 /* current job line (last call of the VM) */
    const char *job_file;     /* file of the called job running, NULL: main job */
    int act, act_arg, act_line;   /* what the VM is blocked on */
    int grip_changed;         /* the last IO action changed the gripper */
    int grip_timer;           /* the running TIMER follows a gripper change */

    emu_alarm_t alarms[EMU_MAX_ALARMS];
    int nalarms, alarms_dropped;
    int alarmed;

    emu_event_t ev[EMU_MAX_EVENTS];
    int nev;
    emu_step_t steps[EMU_MAX_STEPS];
    int nsteps, part_no;
    emu_pathpt_t path[EMU_MAX_PATH];
    int npath;
    double path_step;         /* current decimation distance, mm */

    char msg[128];            /* last MSG text */
    int msg_line;
    int ended;                /* the job reached END */
    double t_end;             /* time of END (or of the first alarm) */

    emu_sigmap_t sig[EMU_NSIG];
    emu_cell_check_fn check;  /* NULL: no per-tick check */
    void *check_ctx;
    emu_cell_trace_fn trace;  /* NULL: no trace */
    void *trace_ctx;
    long ticks_skipped;       /* idle ticks advanced in bulk */
};

/* Defaults: period 4 ms, start at robot.home. */
void emu_cell_opts_default(emu_cell_opts_t *o);

/* New cell state for the (resolved, checked) cell description cell (copied): robot at home (or o->start), part on the stack, press at
 * UDP, t = 0. Returns NULL with an error in d when the start joints are
 * outside the limits, the part cannot be built or memory runs out
 * (*oom set to 1 then; oom may be NULL). */
emu_cell_t *emu_cell_create(const cell_t *cell, const emu_cell_opts_t *o, diag_t *d, int *oom);
void emu_cell_destroy(emu_cell_t *c);

/* Install the per-tick check (collisions): fn(ctx, c, q0, q1) after the
 * motion of every tick; NULL removes it. */
void emu_cell_set_check(emu_cell_t *c, emu_cell_check_fn fn, void *ctx);

/* Advance n >= 1 ticks at once while only waiting (no move running): the
 * same as n calls of emu_cell_tick when nothing happens inside them. */
void emu_cell_advance_idle(emu_cell_t *c, long n);
/* Time until the next event of the press or the gripper (INFINITY when
 * idle), for skipping idle ticks. */
double emu_cell_next_event(const emu_cell_t *c);

/* The current joints and TCP (ROBOT frame) and the TCP in A. */
const double *emu_cell_joints(const emu_cell_t *c);
void emu_cell_tcp(const emu_cell_t *c, xform_t *tcp_robot, xform_t *tcp_world);

/* Close the open step at the current time (end of the run). */
void emu_cell_finish(emu_cell_t *c);

/* Name of a category ("motion", "wait_press", "press", "gripper", "timer",
 * "other"). */
const char *emu_cell_tb_name(int tb);
/* Map name of IN#/OT# n ("clamped"), or NULL when not in the map. */
const char *emu_cell_sig_name(const emu_cell_t *c, int kind, int n);

#endif
