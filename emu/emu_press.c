/* emu_press.c - the press-brake ram and its handshake (see emu_press.h,
 * doc/conventions.md "Press-brake handshake", doc/emulator-models.md).
 *
 * A tick is cut at every phase boundary that falls inside it: the ram moves
 * to the boundary, the transition is taken at its exact time, and the rest
 * of the tick goes on in the new state. Event times therefore do not depend
 * on the tick length.
 */
#include <math.h>
#include <string.h>

#include "emu_press.h"
#include "press_time.h"   /* press_depth, press_mute_pos, press_cp_pos */

#define INF ((double)INFINITY)

/* ==== stroke geometry (src/press_time.c) ==== */

/* Ram height of the mute point (never above UDP). */
static double mute_pos(const cell_t *c)
{
    return press_mute_pos(c);
}

/* Ram height of the clamping point: punch tip on the sheet's upper face. */
static double cp_pos(const cell_t *c)
{
    return press_cp_pos(c);
}

/* Printable state name. */
const char *emu_press_state_name(emu_press_state_t s)
{
    switch (s) {
    case EMU_PRESS_UDP:        return "udp";
    case EMU_PRESS_FAST:       return "fast closing";
    case EMU_PRESS_SLOW:       return "slow closing";
    case EMU_PRESS_CP_HOLD:    return "clamping point";
    case EMU_PRESS_FORMING:    return "forming";
    case EMU_PRESS_EOB_HOLD:   return "end of bend";
    case EMU_PRESS_DECOMPRESS: return "decompression";
    case EMU_PRESS_OPENING:    return "opening";
    case EMU_PRESS_NSTATES:    break;
    }
    return "?";
}

/* ==== state ==== */

/* Set input i to v at time t (remembering when it changed). */
static void set_in(emu_press_t *p, int i, int v, double t)
{
    if (p->in[i] != v) {
        p->in[i] = v;
        p->t_in[i] = t;
    }
}

/* Press at UDP, idle, gauge ready, automatic. */
void emu_press_init(emu_press_t *p, const cell_t *c)
{
    memset(p, 0, sizeof *p);
    p->cell = c;
    p->state = EMU_PRESS_UDP;
    p->ram = c->udp_open;
    p->auto_mode = 1;
    p->t_gauge_done = -INF;
    p->t_decomp_end = INF;
    p->in[EMU_PIN_PRESS_AUTO] = 1;
    p->in[EMU_PIN_UDP] = 1;
    p->in[EMU_PIN_GAUGE_OK] = 1;
    for (int e = 0; e < EMU_PEV_N; e++)
        p->t_ev[e] = NAN;
}

/* Read a press input by its cell signal. */
int emu_press_input(const emu_press_t *p, cell_sig_t sig)
{
    const cell_t *c = p->cell;
    const cell_sig_t *map[EMU_PIN_N] = { &c->sig_press_auto, &c->sig_udp, &c->sig_clamped,
                                         &c->sig_end_bend, &c->sig_gauge_ok };
    for (int i = 0; i < EMU_PIN_N; i++)
        if (map[i]->kind == sig.kind && map[i]->n == sig.n)
            return p->in[i];
    return -1;
}

/* Enter state s at time t. */
static void enter(emu_press_t *p, emu_press_state_t s, double t)
{
    p->state = s;
    p->t_state = t;
}

/* The closing phases that beam_up may abort. */
static int closing(emu_press_state_t s)
{
    return s == EMU_PRESS_FAST || s == EMU_PRESS_SLOW || s == EMU_PRESS_CP_HOLD;
}

/* States in which the ram moves only while beam_down is held. */
static int needs_down(emu_press_state_t s)
{
    return s == EMU_PRESS_FAST || s == EMU_PRESS_SLOW || s == EMU_PRESS_FORMING;
}

/* Ram height where the current phase ends and the ram speed (signed). */
static void phase_target(const emu_press_t *p, double *target, double *speed)
{
    const cell_t *c = p->cell;
    *target = p->ram;
    *speed = 0;
    switch (p->state) {
    case EMU_PRESS_FAST:    *target = mute_pos(c); *speed = -c->fast_speed; break;
    case EMU_PRESS_SLOW:    *target = cp_pos(c); *speed = -c->work_speed; break;
    case EMU_PRESS_FORMING: *target = cp_pos(c) - p->depth; *speed = -c->work_speed; break;
    case EMU_PRESS_OPENING: *target = c->udp_open; *speed = c->return_speed; break;
    default: break;
    }
}

/* Absolute time of the next transition with outputs out held (INFINITY
 * when waiting); t is now.
 * The holds end as soon as their reset level is ON, so a reset held ON
 * gives a zero-length hold (the input still pulses ON). A moving phase ends
 * when the ram reaches its target at the phase speed; with beam_down OFF
 * the ram stands and no end is due. */
static double next_boundary(const emu_press_t *p, const emu_press_cmd_t *out, double t)
{
    if (closing(p->state) && out->beam_up)
        return t;                                  /* beam up: back to UDP */
    switch (p->state) {
    case EMU_PRESS_UDP:
        return INF;
    case EMU_PRESS_CP_HOLD:
        return out->reset_cp && out->beam_down ? t : INF;
    case EMU_PRESS_EOB_HOLD:
        return out->reset_eob ? t : INF;
    case EMU_PRESS_DECOMPRESS:
        return p->t_decomp_end;
    default:
        break;
    }
    if (needs_down(p->state) && !out->beam_down)
        return INF;                           /* stopped */
    double target, speed;
    phase_target(p, &target, &speed);
    double rest = (target - p->ram) / speed;
    return t + (rest > 0 ? rest : 0);
}

/* Move the ram over tau seconds. The ram
 * never passes the target of its phase: the transition sets the exact
 * position, so rounding cannot build up over a stroke. */
static void advance(emu_press_t *p, const emu_press_cmd_t *out, double tau)
{
    if (tau <= 0)
        return;
    if (needs_down(p->state) && !out->beam_down) {
        p->stopped = 1;
        return;
    }
    p->stopped = 0;
    double target, speed;
    phase_target(p, &target, &speed);
    if (speed == 0)
        return;
    p->ram += speed * tau;
    if ((speed < 0 && p->ram < target) || (speed > 0 && p->ram > target))
        p->ram = target;
}

/* Take the transition due at time t. Returns 0 or -1 with f. */
static void transition(emu_press_t *p, const emu_press_cmd_t *out, double t)
{
    const cell_t *c = p->cell;
    if (closing(p->state) && out->beam_up) {        /* rule 4: abort the closing */
        p->stopped = 0;
        if (p->state == EMU_PRESS_CP_HOLD)
            set_in(p, EMU_PIN_CLAMPED, 0, t);
        p->t_ev[EMU_PEV_OPEN] = t;
        enter(p, EMU_PRESS_OPENING, t);
        return;
    }
    switch (p->state) {
    case EMU_PRESS_FAST:
        p->ram = mute_pos(c);
        p->t_ev[EMU_PEV_MUTE] = t;
        enter(p, EMU_PRESS_SLOW, t);
        return;
    case EMU_PRESS_SLOW:
        /* the punch touches the sheet (whether one lies there is the
         * cell's check, emu_bend.c): clamped until the opening starts */
        p->ram = cp_pos(c);
        p->t_ev[EMU_PEV_CP] = t;
        set_in(p, EMU_PIN_CLAMPED, 1, t);
        enter(p, EMU_PRESS_CP_HOLD, t);
        return;
    case EMU_PRESS_CP_HOLD:                          /* rule 2: reset CP, form */
        p->formed_stroke = 1;
        p->t_ev[EMU_PEV_FORM] = t;
        enter(p, EMU_PRESS_FORMING, t);
        return;
    case EMU_PRESS_FORMING:
        p->ram = cp_pos(c) - p->depth;
        p->formed++;
        p->t_ev[EMU_PEV_EOB] = t;
        set_in(p, EMU_PIN_END_BEND, 1, t);
        enter(p, EMU_PRESS_EOB_HOLD, t);
        return;
    case EMU_PRESS_EOB_HOLD:                         /* rule 3: reset EOB, open */
        p->t_decomp_end = t + c->decompress_time;
        enter(p, EMU_PRESS_DECOMPRESS, t);
        return;
    case EMU_PRESS_DECOMPRESS:
        /* the punch leaves the sheet: clamped drops */
        p->t_decomp_end = INF;
        p->t_ev[EMU_PEV_OPEN] = t;
        set_in(p, EMU_PIN_CLAMPED, 0, t);
        enter(p, EMU_PRESS_OPENING, t);
        return;
    case EMU_PRESS_OPENING:
        p->ram = c->udp_open;
        p->t_ev[EMU_PEV_UDP] = t;
        set_in(p, EMU_PIN_END_BEND, 0, t);
        set_in(p, EMU_PIN_UDP, 1, t);
        enter(p, EMU_PRESS_UDP, t);
        return;
    default:
        return;
    }
}

/* Rule 1: a beam_down rising edge at UDP starts a stroke (checks first). */
static int start_stroke(emu_press_t *p, double t, emu_fault_t *f)
{
    const cell_t *c = p->cell;
    if (!p->auto_mode)
        return emu_fault_set(f, "A_PRESS_AUTO",
                             "beam down requested, press not in automatic");   // [manual]
    if (!p->in[EMU_PIN_GAUGE_OK])
        return emu_fault_set(f, "A_PRESS_GAUGE",
                             "beam down requested while the back gauge is moving (in position "
                             "at t=%.3f s)",
                             p->t_gauge_done);                              // [gauge moving]
    /* the k-th forming forms bends[k mod nbends] (conventions "Part
     * model"); fixed now, so the depth of the whole stroke is known */
    p->strokes++;
    p->bend = c->nbends > 0 ? p->formed % c->nbends : 0;
    p->depth = c->nbends > 0 ? press_depth(c, c->bends[p->bend].angle) : 0.0;
    p->formed_stroke = 0;
    p->stopped = 0;
    for (int e = 0; e < EMU_PEV_N; e++)
        p->t_ev[e] = NAN;
    p->t_ev[EMU_PEV_START] = t;
    set_in(p, EMU_PIN_UDP, 0, t);
    enter(p, EMU_PRESS_FAST, t);
    return 0;
}

/* Advance the press over [t, t+dt]. */
int emu_press_tick(emu_press_t *p, const emu_press_cmd_t *out, double t, double dt,
                   emu_fault_t *f)
{
    const cell_t *c = p->cell;
    double now = t, t_end = t + dt;
    int down_edge = out->beam_down && !p->prev.beam_down;
    int step_edge = out->change_step && !p->prev.change_step;
    p->prev = *out;
    set_in(p, EMU_PIN_PRESS_AUTO, p->auto_mode != 0, t);
    /* rule 5: change step at UDP moves the back gauge */
    if (step_edge) {
        if (p->state != EMU_PRESS_UDP)
            return emu_fault_set(f, "A_PRESS_STEP",
                                 "change step while the ram is not at UDP (%s)",
                                 emu_press_state_name(p->state));           // [step not at UDP]
        p->t_gauge_done = t + c->gauge_time;
        if (c->gauge_time > 0)
            set_in(p, EMU_PIN_GAUGE_OK, 0, t);
    }
    if (down_edge && p->state == EMU_PRESS_UDP)
        if (start_stroke(p, t, f))
            return -1;
    /* Cut the tick at every boundary inside it: a stroke has at most a
     * dozen transitions, the guard only protects against a model bug. */
    for (int guard = 0; guard < 64; guard++) {
        double tb = next_boundary(p, out, now);
        double tg = p->in[EMU_PIN_GAUGE_OK] ? INF : p->t_gauge_done;
        double tn = fmin(tb, tg);
        if (tn > t_end + EMU_T_EPS) {
            advance(p, out, t_end - now);
            return 0;
        }
        if (tn > now) {
            advance(p, out, tn - now);
            now = tn;
        }
        if (tg <= now && !p->in[EMU_PIN_GAUGE_OK])
            set_in(p, EMU_PIN_GAUGE_OK, 1, tg);
        if (tb <= now)
            transition(p, out, now);
    }
    return emu_fault_set(f, "A_PRESS_INTERNAL", "press model did not settle at t=%.6f s",
                         now);                                             // [internal]
}

/* Time to the next state or input change with out unchanged. */
double emu_press_next_event(const emu_press_t *p, const emu_press_cmd_t *out, double t)
{
    if ((out->beam_down && !p->prev.beam_down) || (out->change_step && !p->prev.change_step))
        return 0;
    double tb = next_boundary(p, out, t);
    double tg = p->in[EMU_PIN_GAUGE_OK] ? INF : p->t_gauge_done;
    double tn = fmin(tb, tg);
    return tn == INF ? INF : fmax(0, tn - t);
}

/* ==== the press behind its signals ==== */

/* What the cell sees of the press at time t with the outputs out held. */
void emu_press_view(const emu_press_t *p, const emu_press_cmd_t *out, double t,
                    emu_press_view_t *v)
{
    v->t = t;
    v->state = p->state;
    v->stopped = p->stopped;
    v->ram = p->ram;
    phase_target(p, &v->ram_target, &v->ram_speed);
    if (needs_down(p->state) && !out->beam_down)
        v->ram_speed = 0;                     /* stopped: the ram stands */
    double dn = emu_press_next_event(p, out, t);
    v->t_next = dn == INF ? INF : t + dn;
    v->t_gauge_done = p->t_gauge_done;
    v->t_state = p->t_state;
    v->formed_stroke = p->formed_stroke;
    v->strokes = p->strokes;
    v->formed = p->formed;
    v->bend = p->bend;
    v->depth = p->depth;
    v->auto_mode = p->auto_mode;
    memcpy(v->in, p->in, sizeof v->in);
    memcpy(v->t_in, p->t_in, sizeof v->t_in);
    memcpy(v->t_ev, p->t_ev, sizeof v->t_ev);
}

/* In-process step: tick the model, then look at it. */
static int local_step(void *impl, const emu_press_cmd_t *out, double t, double dt,
                      emu_press_view_t *v, emu_fault_t *f)
{
    emu_press_t *p = impl;
    int r = emu_press_tick(p, out, t, dt, f);
    emu_press_view(p, out, t + dt, v);
    return r;
}

/* In-process time to the next event. */
static double local_next(void *impl, const emu_press_cmd_t *out, double t)
{
    return emu_press_next_event(impl, out, t);
}

const emu_press_ops_t emu_press_local = { "in-process", local_step, local_next };
