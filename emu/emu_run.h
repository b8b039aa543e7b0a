/* emu_run.h - the run loop of nx100emu (the loop of emu.h with the
 * virtual-time limit, PAUSE handling and idle-tick skipping). */
#ifndef CADOLP_EMU_RUN_H
#define CADOLP_EMU_RUN_H

#include "emu_cell.h"   /* emu_cell_t */
#include "emu_job.h"    /* emu_vm_t */

typedef struct {
    double max_time;        /* virtual-time limit, s (3600): alarm A_TIME_LIMIT */
    double resume_after;    /* < 0: PAUSE ends the run (alarm A_PAUSE); else
                               the job goes on after that many virtual s */
    int skip_idle;          /* 1: advance idle ticks in bulk (same results) */
} emu_run_opts_t;

void emu_run_opts_default(emu_run_opts_t *o);

/* Run the job of vm on cell until END, the first alarm or the limit.
 * Returns 0 when the job reached END without alarm, 1 on an alarm. The
 * cell's steps are closed (emu_cell_finish) and c->t_end set. */
int emu_run(emu_cell_t *c, emu_vm_t *vm, const emu_run_opts_t *o);

#endif
