/* emu_press.h - the press-brake model of nx100emu (doc/emulator-models.md,
 * doc/conventions.md "Press-brake handshake").
 *
 * The ram position is the punch tip's height above the die top (mm):
 * udp_open at the upper dead point (UDP), thickness at the clamping point
 * (CP: punch tip on the sheet's upper face), thickness - d at the end of
 * forming, with d = (V/2) * tan((180 - angle)/2) for the bend's included
 * angle. Phases:
 *
 *   UDP --beam_down edge--> FAST (fast_speed, to the mute point:
 *   thickness + mute) --> SLOW (work_speed, to CP) --> CP_HOLD (clamped ON;
 *   waits for reset_cp) --> FORMING (work_speed, depth d) --> EOB_HOLD
 *   (end_bend ON; waits for reset_eob) --> DECOMPRESS (decompress_time) -->
 *   OPENING (return_speed, clamped OFF) --> UDP (udp ON)
 *
 * beam_down is a level that must stay ON through FAST, SLOW and FORMING:
 * OFF stops the ram where it is (the state is kept, `stopped` is set), ON
 * again continues. A stroke starts only on a beam_down rising edge at UDP
 * (a level held from the previous stroke does not start another one).
 * beam_up ON during FAST, SLOW or CP_HOLD sends the ram back to UDP
 * (OPENING without forming; the stroke does not count). change_step rising
 * edge at UDP drops gauge_ok for gauge_time. reset_cp / reset_eob are
 * levels: held ON they remove the stop.
 *
 * The k-th forming (k = strokes formed so far, from 0) forms the cell's
 * bends[k mod nbends]; forming moves the part through emu_part_form*().
 *
 * Ticks are exact at phase boundaries: a tick is split at every boundary
 * inside it, so event times do not depend on dt. Events and input changes
 * carry their exact times (t_in[], t_ev[]).
 *
 * The positions and phase times come from press_time.h, the formulas the
 * generator writes its WAIT timeouts from.
 *
 * Pure C: depends on cell.h, press_time.h, vmath.h and emu_part.h only.
 */
#ifndef CADOLP_EMU_PRESS_H
#define CADOLP_EMU_PRESS_H

#include "cell.h"       /* cell_t */
#include "emu_part.h"   /* emu_part_t, emu_fault_t */
#include "press_time.h" /* press_stroke_t, press_stroke_time (stroke phases) */

/* Ram states. */
typedef enum {
    EMU_PRESS_UDP = 0,   /* open and idle */
    EMU_PRESS_FAST,      /* fast closing to the mute point */
    EMU_PRESS_SLOW,      /* slow closing to the clamping point */
    EMU_PRESS_CP_HOLD,   /* at the clamping point, waiting for reset_cp */
    EMU_PRESS_FORMING,   /* forming to depth d */
    EMU_PRESS_EOB_HOLD,  /* end of bend, waiting for reset_eob */
    EMU_PRESS_DECOMPRESS,
    EMU_PRESS_OPENING,   /* back to UDP at return_speed */
    EMU_PRESS_NSTATES
} emu_press_state_t;

/* Outputs of the robot that the press reads (levels, 0/1). */
typedef struct {
    int beam_down, beam_up, reset_cp, reset_eob, change_step;
} emu_press_cmd_t;

/* Inputs the press drives, index into emu_press_t.in[] / t_in[]. */
enum {
    EMU_PIN_PRESS_AUTO = 0,
    EMU_PIN_UDP,
    EMU_PIN_CLAMPED,
    EMU_PIN_END_BEND,
    EMU_PIN_GAUGE_OK,
    EMU_PIN_N
};

/* Events of the current/last stroke, index into t_ev[] (absolute times,
 * NAN when not reached in this stroke). */
enum {
    EMU_PEV_START = 0,   /* beam_down edge accepted at UDP */
    EMU_PEV_MUTE,        /* mute point reached */
    EMU_PEV_CP,          /* clamping point reached */
    EMU_PEV_FORM,        /* forming started (left CP) */
    EMU_PEV_EOB,         /* end of forming */
    EMU_PEV_OPEN,        /* decompression done, opening starts */
    EMU_PEV_UDP,         /* back at UDP */
    EMU_PEV_N
};

typedef struct {
    const cell_t *cell;  /* not owned */
    emu_press_state_t state;
    int stopped;         /* beam_down dropped in FAST/SLOW/FORMING */
    int formed_stroke;   /* the current stroke reached forming */
    double ram;          /* punch tip above the die top, mm */
    double depth;        /* forming depth d of the current stroke */
    int bend;            /* bend index of the current/next forming */
    int strokes;         /* strokes started (accepted beam_down edges) */
    int formed;          /* formings completed (counts the bend index) */
    double t_state;      /* time the current state was entered */
    double t_decomp_end; /* end of decompression (absolute) */
    double t_gauge_done; /* back gauge in position from then on */
    int auto_mode;       /* 1: press in automatic (default); 0 manual */
    emu_press_cmd_t prev;  /* outputs at the previous tick (edges) */
    int in[EMU_PIN_N];   /* the inputs, 0/1 */
    double t_in[EMU_PIN_N];   /* exact time each input last changed */
    double t_ev[EMU_PEV_N];   /* events of the current/last stroke */
} emu_press_t;

/* Press at UDP, idle, gauge in position, automatic mode, counters 0. */
void emu_press_init(emu_press_t *p, const cell_t *c);

/* Advance the press from t to t + dt with the robot outputs out (levels as
 * set at t, held over the tick; edges against the previous tick's levels
 * are taken at t). part is the gripper/part model (forming, clamping,
 * checks); NULL runs the press alone (no part checks, nothing formed).
 * Any dt works, 0 included (takes the edges only). Returns 0, or -1 with f
 * filled (A_PRESS_NO_PART, A_PRESS_GAUGE, A_PRESS_AUTO, A_PRESS_STEP,
 * A_FORM_HELD, A_BEND_LINE, or the part's A_BEND_LINE from forming). */
int emu_press_tick(emu_press_t *p, const emu_press_cmd_t *out, emu_part_t *part,
                   double t, double dt, emu_fault_t *f);

/* Time from t until the next state or input change if out stays as it is
 * (0 when an edge in out is pending, INFINITY when idle). */
double emu_press_next_event(const emu_press_t *p, const emu_press_cmd_t *out, double t);

/* Read an input by its cell signal: returns 0/1 when sig is one of the
 * press inputs of c (press_auto, udp, clamped, end_bend, gauge_ok), -1
 * otherwise. */
int emu_press_input(const emu_press_t *p, cell_sig_t sig);

/* "udp", "fast closing", ... */
const char *emu_press_state_name(emu_press_state_t s);

#endif
