/* emu_html.h - nx100emu --html: the 3-D replay page of a run (format in
 * doc/emulator.md). One self-contained HTML file: the page template with
 * three.js inlined at build time, and the run itself as JSON.
 *
 * The recorder sees every tick (it is a trace function of the cell) and
 * keeps, per tick, the joints, the ram, the stack and the part's segment
 * poses. It keeps a tick only where the motion changes: a tick is left
 * out when the straight line between the ticks kept on either side of it
 * passes within the tolerances of emu_html_tol_t of every value it had (the
 * page interpolates along that line). Nothing is made up between ticks.
 * The arm's link points are computed with robot_fk_points at the ticks
 * kept.
 */
#ifndef CADOLP_EMU_HTML_H
#define CADOLP_EMU_HTML_H

#include <stdio.h>        /* FILE */
#include "emu_cell.h"     /* emu_cell_t */
#include "emu_report.h"   /* emu_report_info_t */

/* Decimation tolerances (the page reproduces every tick within them). */
#define EMU_HTML_TOL_Q     0.001    /* joints, deg */
#define EMU_HTML_TOL_RAM   0.001    /* punch tip height, mm */
#define EMU_HTML_TOL_POS   0.01     /* part segment origins, mm */
#define EMU_HTML_TOL_QUAT  1e-5     /* part segment orientation (quaternion parts) */
#define EMU_HTML_CHUNK     4096     /* ticks decimated at a time (a tick is kept
                                       at least every CHUNK ticks) */

typedef struct emu_html emu_html_t;

/* A recorder for the run of c (nothing recorded yet). NULL when out of
 * memory. */
emu_html_t *emu_html_create(const emu_cell_t *c);
void emu_html_destroy(emu_html_t *h);

/* Record the state of c after a tick (an emu_cell_trace_fn with the
 * recorder as ctx; call it once at t = 0 too). An allocation failure is
 * remembered and makes emu_html_write fail. */
void emu_html_record(void *h, const emu_cell_t *c);

/* Write the page of the finished run. 0, -1 on a write error or when the
 * recorder ran out of memory. */
int emu_html_write(FILE *f, emu_html_t *h, const emu_cell_t *c, const emu_report_info_t *in);

#endif
