/* press_time.c - modelled durations of the press brake and the gripper
 * (see press_time.h). The emulator's press model and the generator's WAIT
 * timeouts both come from here. */
#include "press_time.h"

#include <math.h>     /* tan, ceil, fmin */
#include <stdio.h>    /* snprintf */

#include "vmath.h"    /* VM_DEG */

/* ==== stroke geometry ==== */

/* Forming depth past the clamping point for included angle a. */
double press_depth(const cell_t *c, double angle)
{
    if (!(angle < 180.0))
        return 0.0;
    return c->die_v / 2 * tan((180.0 - angle) / 2 * VM_DEG);
}

/* Mute point: the press slows down this far above the sheet. */
double press_mute_pos(const cell_t *c)
{
    return fmin(c->udp_open, c->thickness + c->mute);
}

/* Clamping point: punch tip on the sheet's upper face. */
double press_cp_pos(const cell_t *c)
{
    return c->thickness;
}

/* Phase times of one stroke without holds. */
press_stroke_t press_stroke_time(const cell_t *c, double angle)
{
    press_stroke_t s;
    double d = press_depth(c, angle);
    s.depth = d;
    s.fast_mm = c->udp_open - press_mute_pos(c);
    s.slow_mm = press_mute_pos(c) - press_cp_pos(c);
    s.open_mm = c->udp_open - (press_cp_pos(c) - d);
    s.fast = s.fast_mm / c->fast_speed;
    s.slow = s.slow_mm / c->work_speed;
    s.close = s.fast + s.slow;
    s.form = d / c->work_speed;
    s.decompress = c->decompress_time;
    s.open = s.open_mm / c->return_speed;
    s.total = s.close + s.form + s.decompress + s.open;
    return s;
}

/* ==== handshake waits ==== */

/* Duration of wait w from the output that starts it. */
double press_wait_time(const cell_t *c, press_wait_t w, double angle)
{
    press_stroke_t s = press_stroke_time(c, angle);
    switch (w) {
    case PRESS_WAIT_CLAMPED:  return s.close;
    case PRESS_WAIT_END_BEND: return s.form;
    case PRESS_WAIT_UDP:      return s.decompress + s.open;
    case PRESS_WAIT_GAUGE:    return c->gauge_time;
    case PRESS_WAIT_VACUUM:   return c->grip_time;
    case PRESS_WAIT_N:        break;
    }
    return 0.0;
}

/* Modelled duration plus the margin, rounded up to 0.01 s. */
double press_wait_timeout(double d)
{
    return ceil((PRESS_WAIT_FACTOR * d + PRESS_WAIT_ADD) * 100.0 - 1e-6) / 100.0;
}

/* What wait w waits for, with the parameters of its duration. */
const char *press_wait_explain(const cell_t *c, press_wait_t w, double angle, const char **who,
                               char *out, size_t cap)
{
    press_stroke_t s = press_stroke_time(c, angle);
    *who = "the press";
    switch (w) {
    case PRESS_WAIT_CLAMPED:
        snprintf(out, cap, "from beam down to the clamping point (%.1f mm at press.fast_speed "
                 "%g mm/s, %.1f mm at press.work_speed %g mm/s)",
                 s.fast_mm, c->fast_speed, s.slow_mm, c->work_speed);
        break;
    case PRESS_WAIT_END_BEND:
        snprintf(out, cap, "from reset CP to the end of the bend (%.1f mm at press.work_speed "
                 "%g mm/s)", s.depth, c->work_speed);
        break;
    case PRESS_WAIT_UDP:
        snprintf(out, cap, "from reset EOB to the upper dead point (press.decompress_time %g s, "
                 "%.1f mm at press.return_speed %g mm/s)",
                 c->decompress_time, s.open_mm, c->return_speed);
        break;
    case PRESS_WAIT_GAUGE:
        *who = "the back gauge";
        snprintf(out, cap, "from change step to gauge OK (press.gauge_time %g s)", c->gauge_time);
        break;
    case PRESS_WAIT_VACUUM:
    case PRESS_WAIT_N:
        *who = "the gripper";
        snprintf(out, cap, "from gripper ON to vacuum OK (gripper.grip_time %g s)", c->grip_time);
        break;
    }
    return out;
}
