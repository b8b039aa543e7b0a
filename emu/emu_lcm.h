/* emu_lcm.h - nx100emu and the press-brake node on the LCM cell bus
 * (doc/lcm.md). The only module that talks to LCM; this header does not
 * include LCM, so the rest of the emulator stays pure C.
 *
 * Channels and types (the .lcm files of emu/msg, generated with lcm-gen):
 *   NX100_STATE  cellbus.robot_state_t  robot state at --state-rate (virtual time)
 *   NX100_IO     cellbus.io_t       every IO edge, with a sequence number
 *   NX100_ALARM  cellbus.alarm_t     every alarm
 *   PRESS_CMD    cellbus.press_cmd_t  the press outputs, nx100emu -> pressbrake
 *   PRESS_STATE  cellbus.press_state_t  the press's answer, pressbrake -> nx100emu
 *
 * Virtual time across the two processes: the emulator asks the press
 * only when its outputs changed or when the press said something will
 * change (t_next) inside the tick; in between it follows the ram from the
 * last answer. Every command waits for the answer of the same run and
 * sequence number before any input is read; a lost datagram is repaired
 * by sending the same command again (the press answers a repeated command
 * with the same state), so losses change nothing but the wall time. No
 * answer within the timeout is alarm A_PRESS_TIMEOUT naming the last
 * output. Messages on our channels that do not decode, or belong to
 * another run, are ignored and counted.
 */
#ifndef CADOLP_EMU_LCM_H
#define CADOLP_EMU_LCM_H

#include <stdint.h>      /* uint64_t */
#include <stdio.h>       /* FILE */
#include "cell.h"        /* cell_t */
#include "emu_cell.h"    /* emu_cell_t */
#include "emu_press.h"   /* emu_press_ops_t */

typedef struct emu_lcm emu_lcm_t;

typedef struct {
    double timeout;       /* press: wall s without an answer -> alarm (5) */
    double resend;        /* press: wall s before a command is sent again (0.02) */
    double state_rate;    /* robot state per virtual s (0: every tick; < 0, the
                             default: 10 with rate, 1 without) */
    double rate;          /* pace virtual time to rate x wall time (0: free) */
    uint64_t cell_id;     /* fingerprint of the emulator's cell, sent with every command */
    const char *job;      /* job file the alarms name (the main job's lines) */
    int drop;             /* node: drop every drop-th answer (tests of the resend; 0) */
} emu_lcm_opts_t;

/* Counters of one node. */
typedef struct {
    long sent, received;      /* messages published / handled on our channels */
    long malformed;           /* did not decode as the channel's type */
    long foreign;             /* decoded, but another run or an old sequence */
    long resent;              /* commands sent again (no answer in time) */
    long answered_again;      /* repeated commands answered from the last state */
    long round_trips;         /* commands answered */
} emu_lcm_stats_t;

void emu_lcm_opts_default(emu_lcm_opts_t *o);

/* Connect to url ("udpm://239.255.76.67:7667?ttl=0", "memq://"). NULL
 * with a message in err when LCM refuses the URL or memory runs out. */
emu_lcm_t *emu_lcm_create(const char *url, const emu_lcm_opts_t *o, char *err, size_t errlen);
void emu_lcm_destroy(emu_lcm_t *l);

/* ---- the emulator side ---- */

/* The press brake over the bus, to install with emu_cell_set_press(c,
 * *ops, *impl). cell is the emulator's cell (not owned). */
int emu_lcm_press_client(emu_lcm_t *l, const cell_t *cell, const emu_press_ops_t **ops,
                         void **impl);
/* The cell's on_tick observer (ctx = l): publishes the robot state at its
 * rate, the new IO edges and alarms, and paces virtual time. */
void emu_lcm_on_tick(void *ctx, const emu_cell_t *c);
/* After the run: what is left to publish, and the final robot state. */
void emu_lcm_finish(emu_lcm_t *l, const emu_cell_t *c);

/* ---- the press-brake node ---- */

/* Serve the press model of cell (not owned; cell_id its fingerprint,
 * commands for another cell are refused) on l: from now on emu_lcm_handle
 * answers PRESS_CMD. A new run (seq 1 of a new run id) starts the press
 * afresh at UDP; a command of a run it does not know is answered "unknown
 * run". manual = 1 puts the press in manual mode (press_auto OFF). log:
 * one line per run start (or NULL). */
int emu_lcm_press_serve(emu_lcm_t *l, const cell_t *cell, uint64_t cell_id, int manual,
                        FILE *log);
/* Stop serving (as a node that is gone); not from inside a handler. */
void emu_lcm_press_stop(emu_lcm_t *l);

/* ---- both ---- */

/* Handle the messages that arrive within ms wall milliseconds (0: only
 * those queued). Returns the number handled, -1 on an LCM error. */
int emu_lcm_handle(emu_lcm_t *l, int ms);
void emu_lcm_stats(const emu_lcm_t *l, emu_lcm_stats_t *s);
/* Publish len raw bytes on channel (foreign messages for tests); 0 ok. */
int emu_lcm_publish_raw(emu_lcm_t *l, const char *channel, const void *buf, int len);

#endif
