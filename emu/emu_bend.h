/* emu_bend.h - what the press brake's signals do to the part: the cell's
 * side of a stroke (doc/emulator-models.md "Press brake").
 *
 * The press (emu_press.h) reads outputs and drives inputs and its ram; it
 * knows nothing of the sheet. After every press step the cell hands the
 * press's view to emu_bend_follow, which takes the stroke's new events in
 * their order and acts on the part model:
 *
 *   start (beam down accepted)  the part must lie on the die  A_PRESS_NO_PART
 *   clamping point              again, then the part is pinched
 *   forming starts              the bend's line on the die line (A_BEND_LINE), the
 *                               gripper not holding a non-following bend (A_FORM_HELD)
 *   forming                     the part follows the punch depth (ram), A_FORM_HELD
 *   end of bend                 the bend is made at the stroke's depth
 *   opening starts              the part is free of the punch again
 *
 * The same code runs for the in-process press and for the press-brake
 * node on the cell bus, so both give the same part and the same alarms.
 */
#ifndef CADOLP_EMU_BEND_H
#define CADOLP_EMU_BEND_H

#include "cell.h"        /* cell_t */
#include "emu_part.h"    /* emu_part_t, emu_fault_t */
#include "emu_press.h"   /* emu_press_view_t */

/* Which events of which stroke the part has been through. */
typedef struct {
    int strokes;          /* stroke count of the view last followed */
    unsigned seen;        /* bit e: event e (EMU_PEV_*) of that stroke done */
} emu_bend_t;

void emu_bend_init(emu_bend_t *b);

/* Apply the press's new events and ram in v to the part pt of cell c.
 * Returns 0, or -1 with f (A_PRESS_NO_PART, A_FORM_HELD, A_BEND_LINE). */
int emu_bend_follow(emu_bend_t *b, const cell_t *c, const emu_press_view_t *v,
                    emu_part_t *pt, emu_fault_t *f);

#endif
