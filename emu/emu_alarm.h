/* emu_alarm.h - every alarm code the emulator raises, in one table
 * (emu_alarm.c; doc/emulator-models.md and doc/emulator-jobs.md describe
 * each): the code, the output signal whose last change is the job line the
 * alarm is reported at (a model fault happens later than the line that
 * caused it), and what it means in a few words.
 */
#ifndef CADOLP_EMU_ALARM_H
#define CADOLP_EMU_ALARM_H

typedef struct {
    const char *code;          /* "A_PRESS_NO_PART" */
    const char *sig;           /* IO map name ("beam_down"), or NULL: the current line */
    const char *what;          /* a few words */
} emu_alarm_def_t;

/* The entry of code, or NULL for a code not in the table. */
const emu_alarm_def_t *emu_alarm_def(const char *code);
/* Entry i (0..), NULL past the end. */
const emu_alarm_def_t *emu_alarm_def_at(int i);

#endif
