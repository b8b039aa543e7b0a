/* emu_lcm.c - the LCM cell bus: the press-brake client of nx100emu, its
 * publisher, and the press-brake node (see emu_lcm.h, doc/lcm.md).
 *
 * The one file that includes LCM. The wall clock is read here only to
 * wait for answers, to send again and to pace (--rate); virtual time and
 * every result come from the messages.
 */
#include "emu_lcm.h"

#include <lcm/lcm.h>    /* lcm_t, lcm_create, lcm_publish, lcm_subscribe */
#include <math.h>       /* INFINITY, floor, fmax */
#include <stdlib.h>     /* calloc, free */
#include <string.h>     /* memcpy, strcmp */
#include <time.h>       /* clock_gettime, clock_nanosleep */
#include <unistd.h>     /* getpid */

#include "cellbus_alarm_t.h"        /* cellbus_alarm_t (generated, emu/msg) */
#include "cellbus_io_t.h"           /* cellbus_io_t */
#include "cellbus_press_cmd_t.h"    /* cellbus_press_cmd_t */
#include "cellbus_press_state_t.h"  /* cellbus_press_state_t */
#include "cellbus_robot_state_t.h"  /* cellbus_robot_state_t */

#define CH_STATE   "NX100_STATE"
#define CH_IO      "NX100_IO"
#define CH_ALARM   "NX100_ALARM"
#define CH_CMD     "PRESS_CMD"
#define CH_PSTATE  "PRESS_STATE"
#define MSG_MAX    1024          /* bytes: every message of ours is smaller */

struct emu_lcm {
    lcm_t *lcm;
    emu_lcm_opts_t opt;
    emu_lcm_stats_t st;
    lcm_subscription_t *sub_state;   /* PRESS_STATE (client) */
    lcm_subscription_t *sub_cmd;     /* PRESS_CMD (node); both on memq:// tests */

    /* client: the press over the bus */
    const cell_t *cell;
    int64_t run, seq;
    emu_press_cmd_t sent;        /* outputs of the last answered command */
    emu_press_view_t view;       /* the press's last answer */
    int have_view;
    int waiting, got;            /* a command is out / its answer came */
    int r_status;
    char r_code[24], r_msg[256];
    emu_press_view_t r_view;
    char last_out[96];           /* the last output change, for the timeout alarm */

    /* publisher */
    int pub_ev, pub_al;
    double next_state;           /* virtual time of the next robot state */
    int paced;
    double wall0;                /* wall time of virtual 0 when pacing */

    /* node: the press model served */
    const cell_t *scell;
    uint64_t scell_id;           /* fingerprint of the node's cell */
    emu_press_t model;
    double model_t;              /* virtual time the model stands at */
    emu_press_cmd_t mprev;       /* outputs it holds */
    int64_t srun, sseq;
    int have_run, manual;
    long ndrop;                  /* answers counted for opt.drop */
    uint8_t reply[MSG_MAX];      /* the encoded answer to sseq */
    int reply_len;
    FILE *log;
};

/* ==== helpers ==== */

/* Wall clock, s (monotonic). */
static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Sleep until wall time w. */
static void sleep_until(double w)
{
    struct timespec ts;
    ts.tv_sec = (time_t)floor(w);
    ts.tv_nsec = (long)((w - floor(w)) * 1e9);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) != 0) {
    }
}

/* Virtual seconds to microseconds. */
static int64_t usec(double t)
{
    return isfinite(t) ? (int64_t)llround(t * 1e6) : 0;
}

/* 1 when two output sets are equal. */
static int cmd_eq(const emu_press_cmd_t *a, const emu_press_cmd_t *b)
{
    return a->beam_down == b->beam_down && a->beam_up == b->beam_up &&
           a->reset_cp == b->reset_cp && a->reset_eob == b->reset_eob &&
           a->change_step == b->change_step;
}

/* Defaults: 5 s answer timeout, 20 ms resend, robot state 10 Hz when
 * paced and 1 Hz free running (virtual), free running. */
void emu_lcm_opts_default(emu_lcm_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->timeout = 5.0;
    o->resend = 0.02;
    o->state_rate = -1.0;
}

/* Connect to url. */
emu_lcm_t *emu_lcm_create(const char *url, const emu_lcm_opts_t *o, char *err, size_t errlen)
{
    emu_lcm_t *l = calloc(1, sizeof *l);
    if (!l) {
        snprintf(err, errlen, "out of memory");
        return NULL;                            /* [allocation] */
    }
    if (o)
        l->opt = *o;
    else
        emu_lcm_opts_default(&l->opt);
    if (l->opt.state_rate < 0.0)    /* free running, 10 Hz would flood the bus */
        l->opt.state_rate = l->opt.rate > 0.0 ? 10.0 : 1.0;
    l->lcm = lcm_create(url);
    if (!l->lcm) {
        snprintf(err, errlen, "LCM cannot open '%s' (for udpm: is there a route to the "
                 "multicast group, e.g. 224.0.0.0/4 on lo?)", url);
        free(l);
        return NULL;                            /* [bad URL / no network] */
    }
    return l;
}

/* Close the bus. */
void emu_lcm_destroy(emu_lcm_t *l)
{
    if (!l)
        return;
    if (l->sub_state)
        lcm_unsubscribe(l->lcm, l->sub_state);
    if (l->sub_cmd)
        lcm_unsubscribe(l->lcm, l->sub_cmd);
    lcm_destroy(l->lcm);
    free(l);
}

/* Handle what arrives within ms, then whatever is queued. */
int emu_lcm_handle(emu_lcm_t *l, int ms)
{
    int n = 0, r = lcm_handle_timeout(l->lcm, ms);
    while (r > 0) {
        n++;
        r = lcm_handle_timeout(l->lcm, 0);
    }
    return r < 0 ? -1 : n;
}

/* Publish raw bytes on a channel (tools and tests: foreign messages). */
int emu_lcm_publish_raw(emu_lcm_t *l, const char *channel, const void *buf, int len)
{
    return lcm_publish(l->lcm, channel, buf, (unsigned)len);
}

/* Copy the counters. */
void emu_lcm_stats(const emu_lcm_t *l, emu_lcm_stats_t *s)
{
    *s = l->st;
}

/* Publish an encoded message; counts it. */
static void publish(emu_lcm_t *l, const char *ch, const void *buf, int len)
{
    if (len > 0 && lcm_publish(l->lcm, ch, buf, (unsigned)len) == 0)
        l->st.sent++;
}

/* ==== view <-> press_state_t ==== */

/* Fill the message m from the view v (strings left to the caller). */
static void view_to_msg(const emu_press_view_t *v, cellbus_press_state_t *m)
{
    m->utime = usec(v->t);
    m->t = v->t;
    m->phase = (int8_t)v->state;
    m->stopped = (int8_t)v->stopped;
    m->ram = v->ram;
    m->ram_speed = v->ram_speed;
    m->ram_target = v->ram_target;
    m->t_next = v->t_next;
    m->t_gauge_done = v->t_gauge_done;
    m->t_state = v->t_state;
    m->formed_stroke = (int8_t)v->formed_stroke;
    m->strokes = v->strokes;
    m->formed = v->formed;
    m->bend = v->bend;
    m->depth = v->depth;
    m->auto_mode = (int8_t)v->auto_mode;
    for (int i = 0; i < EMU_PIN_N; i++) {
        m->inputs[i] = (int8_t)v->in[i];
        m->t_in[i] = v->t_in[i];
    }
    for (int e = 0; e < EMU_PEV_N; e++)
        m->t_ev[e] = v->t_ev[e];
}

/* The view from a message; -1 when a field is out of range. */
static int msg_to_view(const cellbus_press_state_t *m, emu_press_view_t *v)
{
    if (m->phase < 0 || m->phase >= EMU_PRESS_NSTATES || m->strokes < 0 || m->formed < 0 ||
        m->bend < 0 || m->bend >= CELL_MAX_BENDS)
        return -1;                              /* [out of range: ignored] */
    v->t = m->t;
    v->state = (emu_press_state_t)m->phase;
    v->stopped = m->stopped != 0;
    v->ram = m->ram;
    v->ram_speed = m->ram_speed;
    v->ram_target = m->ram_target;
    v->t_next = m->t_next;
    v->t_gauge_done = m->t_gauge_done;
    v->t_state = m->t_state;
    v->formed_stroke = m->formed_stroke;
    v->strokes = m->strokes;
    v->formed = m->formed;
    v->bend = m->bend;
    v->depth = m->depth;
    v->auto_mode = m->auto_mode != 0;
    for (int i = 0; i < EMU_PIN_N; i++) {
        v->in[i] = m->inputs[i] != 0;
        v->t_in[i] = m->t_in[i];
    }
    for (int e = 0; e < EMU_PEV_N; e++)
        v->t_ev[e] = m->t_ev[e];
    return 0;
}

/* ==== the emulator side: the press over the bus ==== */

/* PRESS_STATE: the answer to the command out, anything else is counted. */
static void on_state(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    (void)ch;
    emu_lcm_t *l = user;
    cellbus_press_state_t m;
    memset(&m, 0, sizeof m);
    if (cellbus_press_state_t_decode(rb->data, 0, (int)rb->data_size, &m) < 0) {
        l->st.malformed++;
        return;                                 /* [does not decode] */
    }
    l->st.received++;
    emu_press_view_t v;
    if (!l->waiting || l->got || m.run != l->run || m.seq != l->seq ||
        msg_to_view(&m, &v) != 0) {
        l->st.foreign++;                        /* [another run, an old answer] */
        cellbus_press_state_t_decode_cleanup(&m);
        return;
    }
    l->r_view = v;
    l->r_status = m.status;
    snprintf(l->r_code, sizeof l->r_code, "%s", m.code ? m.code : "");
    snprintf(l->r_msg, sizeof l->r_msg, "%s", m.msg ? m.msg : "");
    l->got = 1;
    cellbus_press_state_t_decode_cleanup(&m);
}

/* Encode and publish the command seq with outputs out over [t, t + dt]. */
static void send_cmd(emu_lcm_t *l, const emu_press_cmd_t *out, double t, double dt)
{
    cellbus_press_cmd_t m;
    uint8_t buf[MSG_MAX];
    m.utime = usec(t);
    m.run = l->run;
    m.seq = l->seq;
    m.cell = (int64_t)l->opt.cell_id;
    m.t = t;
    m.dt = dt;
    m.beam_down = (int8_t)out->beam_down;
    m.beam_up = (int8_t)out->beam_up;
    m.reset_cp = (int8_t)out->reset_cp;
    m.reset_eob = (int8_t)out->reset_eob;
    m.change_step = (int8_t)out->change_step;
    publish(l, CH_CMD, buf, cellbus_press_cmd_t_encode(buf, 0, sizeof buf, &m));
}

/* Remember which output changed last (the timeout alarm names it). */
static void note_outputs(emu_lcm_t *l, const emu_press_cmd_t *out, double t)
{
    static const char names[5][12] = { "beam_down", "beam_up", "reset_cp", "reset_eob",
                                       "change_step" };
    const int a[5] = { out->beam_down, out->beam_up, out->reset_cp, out->reset_eob,
                       out->change_step };
    const int b[5] = { l->sent.beam_down, l->sent.beam_up, l->sent.reset_cp,
                       l->sent.reset_eob, l->sent.change_step };
    for (int i = 0; i < 5; i++)
        if (a[i] != b[i])
            snprintf(l->last_out, sizeof l->last_out, "%s %s at t=%.3f s", names[i],
                     a[i] ? "ON" : "OFF", t);
}

/* A press fault from the node's answer, or what kept it from answering. */
static int answer_fault(emu_lcm_t *l, double t, emu_fault_t *f)
{
    switch (l->r_status) {
    case CELLBUS_PRESS_STATE_T_STATUS_OK:
        return 0;
    case CELLBUS_PRESS_STATE_T_STATUS_FAULT:
        return emu_fault_set(f, l->r_code[0] ? l->r_code : "A_PRESS", "%s", l->r_msg);
    case CELLBUS_PRESS_STATE_T_STATUS_CELL:
        return emu_fault_set(f, "A_PRESS_CELL", "%s", l->r_msg);   // [other cell]
    default:
        return emu_fault_set(f, "A_PRESS_LOST",
                             "the press-brake node does not know this run (restarted?) at "
                             "command %lld, t=%.3f s: restart the job",
                             (long long)l->seq, t);                 // [node restarted]
    }
}

/* Ask the press: command out over [t, t + dt], wait for its answer,
 * sending again while none comes. 0 with l->r_*, or -1 with f. */
static int round_trip(emu_lcm_t *l, const emu_press_cmd_t *out, double t, double dt,
                      emu_fault_t *f)
{
    note_outputs(l, out, t);
    l->seq++;
    l->waiting = 1;
    l->got = 0;
    send_cmd(l, out, t, dt);
    double w0 = wall(), sent_at = w0;
    while (!l->got) {
        double now = wall();
        if (now - w0 >= l->opt.timeout) {
            l->waiting = 0;
            return emu_fault_set(f, "A_PRESS_TIMEOUT",
                                 "the press-brake node did not answer within %.1f s (last "
                                 "output: %s; command %lld at t=%.3f s)",
                                 l->opt.timeout, l->last_out[0] ? l->last_out : "none yet",
                                 (long long)l->seq, t);     // [no answer]
        }
        if (now - sent_at >= l->opt.resend) {
            send_cmd(l, out, t, dt);                    /* lost on the way: again */
            l->st.resent++;
            sent_at = now;
        }
        double left = fmin(l->opt.resend - (now - sent_at), l->opt.timeout - (now - w0));
        int ms = (int)ceil(left * 1000.0);
        if (lcm_handle_timeout(l->lcm, ms < 1 ? 1 : ms) < 0) {
            l->waiting = 0;
            return emu_fault_set(f, "A_PRESS_TIMEOUT", "LCM receive failed at command %lld, "
                                 "t=%.3f s", (long long)l->seq, t);   // [LCM error]
        }
    }
    l->waiting = 0;
    l->st.round_trips++;
    return 0;
}

/* The press step of emu_press_ops_t: follow the last answer while it
 * holds, else ask the node. */
static int client_step(void *impl, const emu_press_cmd_t *out, double t, double dt,
                       emu_press_view_t *v, emu_fault_t *f)
{
    emu_lcm_t *l = impl;
    double t1 = t + dt;
    if (l->have_view && cmd_eq(out, &l->sent) && l->view.t_next > t1 + EMU_T_EPS &&
        t1 >= l->view.t) {
        /* nothing changes before t_next: the ram moves on at its speed */
        *v = l->view;
        v->t = t1;
        if (v->ram_speed != 0.0) {
            v->ram = l->view.ram + v->ram_speed * (t1 - l->view.t);
            if ((v->ram_speed < 0 && v->ram < v->ram_target) ||
                (v->ram_speed > 0 && v->ram > v->ram_target))
                v->ram = v->ram_target;
        }
        return 0;
    }
    if (round_trip(l, out, t, dt, f) != 0)
        return -1;
    l->sent = *out;
    if (l->r_status == CELLBUS_PRESS_STATE_T_STATUS_OK ||
        l->r_status == CELLBUS_PRESS_STATE_T_STATUS_FAULT) {
        l->view = l->r_view;
        l->have_view = 1;
        *v = l->view;
    }
    return answer_fault(l, t, f);
}

/* Time to the next change of the press: from its last answer. */
static double client_next(void *impl, const emu_press_cmd_t *out, double t)
{
    const emu_lcm_t *l = impl;
    if (!l->have_view || !cmd_eq(out, &l->sent))
        return 0.0;                             /* the press must be asked now */
    if (l->view.t_next == (double)INFINITY)
        return (double)INFINITY;
    return fmax(0.0, l->view.t_next - t);
}

static const emu_press_ops_t client_ops = { "lcm", client_step, client_next };

/* The press over the bus. */
int emu_lcm_press_client(emu_lcm_t *l, const cell_t *cell, const emu_press_ops_t **ops,
                         void **impl)
{
    l->cell = cell;
    /* a run id that a restarted job does not repeat */
    l->run = (int64_t)(((uint64_t)getpid() << 40) ^ (uint64_t)(wall() * 1e6));
    l->seq = 0;
    memset(&l->sent, 0, sizeof l->sent);
    l->have_view = 0;                           /* the first step asks the press */
    if (!l->sub_state)
        l->sub_state = lcm_subscribe(l->lcm, CH_PSTATE, on_state, l);
    if (!l->sub_state)
        return -1;                              /* [LCM refused] */
    lcm_subscription_set_queue_capacity(l->sub_state, 0);   /* no answer dropped in the queue */
    *ops = &client_ops;
    *impl = l;
    return 0;
}

/* ==== the emulator side: publishing ==== */

/* Publish the robot state now. */
static void pub_state(emu_lcm_t *l, const emu_cell_t *c)
{
    cellbus_robot_state_t m;
    uint8_t buf[MSG_MAX];
    xform_t tr;
    emu_cell_tcp(c, &tr, NULL);
    double pose[6];
    vm_pose_from_xf(&tr, pose);
    const double *q = emu_cell_joints(c);
    m.utime = usec(c->t);
    m.t = c->t;
    m.line = c->line;
    for (int j = 0; j < 6; j++) {
        m.q[j] = q[j];
        m.tcp[j] = pose[j];
    }
    m.mode = c->alarmed ? CELLBUS_ROBOT_STATE_T_MODE_ALARM
           : c->ended ? CELLBUS_ROBOT_STATE_T_MODE_ENDED
           : c->act == EMU_ACT_WAIT ? CELLBUS_ROBOT_STATE_T_MODE_WAIT
           : c->act == EMU_ACT_TIMER ? CELLBUS_ROBOT_STATE_T_MODE_TIMER
           : CELLBUS_ROBOT_STATE_T_MODE_RUN;
    publish(l, CH_STATE, buf, cellbus_robot_state_t_encode(buf, 0, sizeof buf, &m));
}

/* Publish the IO edges and alarms not yet published. */
static void pub_new(emu_lcm_t *l, const emu_cell_t *c)
{
    uint8_t buf[MSG_MAX];
    for (; l->pub_ev < c->nev; l->pub_ev++) {
        const emu_event_t *e = &c->ev[l->pub_ev];
        const char *name = emu_cell_sig_name(c, e->kind, e->n);
        cellbus_io_t m;
        m.utime = usec(e->t);
        m.t = e->t;
        m.seq = l->pub_ev + 1;
        m.line = e->line;
        m.kind = e->kind == CELL_SIG_IN ? CELLBUS_IO_T_KIND_IN : CELLBUS_IO_T_KIND_OT;
        m.n = e->n;
        m.value = (int8_t)e->v;
        m.name = (char *)(name ? name : "");
        publish(l, CH_IO, buf, cellbus_io_t_encode(buf, 0, sizeof buf, &m));
    }
    for (; l->pub_al < c->nalarms; l->pub_al++) {
        const emu_alarm_t *a = &c->alarms[l->pub_al];
        cellbus_alarm_t m;
        m.utime = usec(a->t);
        m.t = a->t;
        m.line = a->line;
        m.file = (char *)(a->file ? a->file : (l->opt.job ? l->opt.job : ""));
        m.code = (char *)a->code;
        m.msg = (char *)a->msg;
        publish(l, CH_ALARM, buf, cellbus_alarm_t_encode(buf, 0, sizeof buf, &m));
    }
}

/* After every advance of virtual time. */
void emu_lcm_on_tick(void *ctx, const emu_cell_t *c)
{
    emu_lcm_t *l = ctx;
    pub_new(l, c);
    if (l->opt.state_rate <= 0.0 || c->t >= l->next_state - 1e-9) {
        pub_state(l, c);
        if (l->opt.state_rate > 0.0)
            l->next_state = (floor(c->t * l->opt.state_rate + 1e-9) + 1.0) / l->opt.state_rate;
    }
    if (l->opt.rate > 0.0) {
        if (!l->paced) {
            l->paced = 1;
            l->wall0 = wall() - c->t / l->opt.rate;
        }
        double w = l->wall0 + c->t / l->opt.rate;
        if (w > wall())
            sleep_until(w);
    }
}

/* What is left, and the final state. */
void emu_lcm_finish(emu_lcm_t *l, const emu_cell_t *c)
{
    pub_new(l, c);
    pub_state(l, c);
}

/* ==== the press-brake node ==== */

/* Encode the answer (run, seq) with the model's view; keep it for a
 * repeated command. */
static void answer(emu_lcm_t *l, int64_t run, int64_t seq, int status, const char *code,
                   const char *msg, int keep)
{
    cellbus_press_state_t m;
    memset(&m, 0, sizeof m);
    emu_press_view_t v;
    emu_press_view(&l->model, &l->mprev, l->model_t, &v);
    view_to_msg(&v, &m);
    m.run = run;
    m.seq = seq;
    m.status = (int8_t)status;
    m.code = (char *)code;
    m.msg = (char *)msg;
    uint8_t buf[MSG_MAX];
    int n = cellbus_press_state_t_encode(buf, 0, sizeof buf, &m);
    if (n <= 0)
        return;
    if (keep) {
        memcpy(l->reply, buf, (size_t)n);
        l->reply_len = n;
        if (l->opt.drop > 0 && ++l->ndrop % l->opt.drop == 0)
            return;                             /* a loss on purpose (--drop) */
    }
    publish(l, CH_PSTATE, buf, n);
}

/* PRESS_CMD: advance the model and answer. */
static void on_cmd(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    (void)ch;
    emu_lcm_t *l = user;
    cellbus_press_cmd_t m;
    if (cellbus_press_cmd_t_decode(rb->data, 0, (int)rb->data_size, &m) < 0) {
        l->st.malformed++;
        return;                                 /* [does not decode] */
    }
    l->st.received++;
    if (!(isfinite(m.t) && isfinite(m.dt) && m.t >= 0 && m.dt >= 0 && m.seq >= 1)) {
        l->st.foreign++;
        return;                                 /* [nonsense times] */
    }
    if (l->scell_id && m.cell && (uint64_t)m.cell != l->scell_id) {
        char msg[200];
        snprintf(msg, sizeof msg, "the press-brake node runs cell %016llx, the emulator's cell "
                 "is %016llx: start pressbrake with the job's cell",
                 (unsigned long long)l->scell_id, (unsigned long long)(uint64_t)m.cell);
        answer(l, m.run, m.seq, CELLBUS_PRESS_STATE_T_STATUS_CELL, "A_PRESS_CELL", msg, 0);
        return;                                 /* [other cell] */
    }
    if (!l->have_run || m.run != l->srun) {
        if (m.seq != 1) {
            l->st.foreign++;
            answer(l, m.run, m.seq, CELLBUS_PRESS_STATE_T_STATUS_UNKNOWN_RUN, "", "", 0);
            return;                             /* [a run started before us] */
        }
        emu_press_init(&l->model, l->scell);    /* a new run: the press at UDP */
        l->model.auto_mode = !l->manual;
        l->model_t = 0.0;
        memset(&l->mprev, 0, sizeof l->mprev);
        l->srun = m.run;
        l->sseq = 0;
        l->have_run = 1;
        if (l->log) {
            fprintf(l->log, "pressbrake: run %016llx started\n", (unsigned long long)m.run);
            fflush(l->log);
        }
    }
    if (m.seq == l->sseq) {                     /* the answer was lost: again */
        publish(l, CH_PSTATE, l->reply, l->reply_len);
        l->st.answered_again++;
        return;
    }
    if (m.seq != l->sseq + 1 || m.t + 1e-12 < l->model_t) {
        l->st.foreign++;
        return;                                 /* [old or out of order] */
    }
    emu_press_cmd_t out = { m.beam_down != 0, m.beam_up != 0, m.reset_cp != 0,
                            m.reset_eob != 0, m.change_step != 0 };
    emu_fault_t f;
    emu_fault_clear(&f);
    int r = 0;
    if (m.t > l->model_t)                       /* the outputs held until t */
        r = emu_press_tick(&l->model, &l->mprev, l->model_t, m.t - l->model_t, &f);
    if (r == 0)
        r = emu_press_tick(&l->model, &out, m.t, m.dt, &f);
    l->model_t = m.t + m.dt;
    l->mprev = out;
    l->sseq = m.seq;
    l->st.round_trips++;
    answer(l, m.run, m.seq, r ? CELLBUS_PRESS_STATE_T_STATUS_FAULT
                              : CELLBUS_PRESS_STATE_T_STATUS_OK,
           r ? f.code : "", r ? f.msg : "", 1);
}

/* Stop serving (between handler calls only). */
void emu_lcm_press_stop(emu_lcm_t *l)
{
    if (l->sub_cmd)
        lcm_unsubscribe(l->lcm, l->sub_cmd);
    l->sub_cmd = NULL;
}

/* Serve the press of cell. */
int emu_lcm_press_serve(emu_lcm_t *l, const cell_t *cell, uint64_t cell_id, int manual,
                        FILE *log)
{
    l->scell = cell;
    l->scell_id = cell_id;
    l->manual = manual;
    l->log = log;
    l->have_run = 0;
    emu_press_init(&l->model, cell);
    l->model.auto_mode = !manual;
    if (!l->sub_cmd)
        l->sub_cmd = lcm_subscribe(l->lcm, CH_CMD, on_cmd, l);
    if (!l->sub_cmd)
        return -1;                              /* [LCM refused] */
    lcm_subscription_set_queue_capacity(l->sub_cmd, 0);
    return 0;
}
