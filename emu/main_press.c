/* main_press.c - pressbrake: the press-brake model of a cell as its own
 * node on the LCM cell bus (doc/lcm.md). nx100emu --press lcm talks to it.
 *
 *   pressbrake --lcm URL --cell FILE [--frames FILE --units U] [--manual]
 *
 * Runs until SIGINT or SIGTERM. Exit: 0 stopped by a signal, 2 bad input,
 * 3 the bus could not be opened.
 */
#include <signal.h>   /* sigaction, sig_atomic_t */
#include <stdio.h>    /* fprintf */
#include <stdlib.h>   /* malloc, strtol */
#include <string.h>   /* strcmp */

#include "cell.h"         /* cell_t */
#include "cell_src.h"     /* cell_load_files, cell_has_press, cell_canonical */
#include "diag.h"         /* diag_t */
#include "emu_lcm.h"      /* emu_lcm_* */

static volatile sig_atomic_t stop;

static const char usage[] =
    "usage: pressbrake --lcm URL --cell FILE [options]\n"
    "  --lcm URL           the cell bus, e.g. udpm://239.255.76.67:7667?ttl=0\n"
    "  --cell FILE         cell file, or frames export with an embedded cell: the\n"
    "                      same one nx100emu runs (its fingerprint is checked)\n"
    "  --frames FILE       the frames export (JSON or CSV) the cell's frame names use\n"
    "  --units mm|cm|m|in  CSV length unit of --frames (default mm)\n"
    "  --manual            the press in manual mode (press_auto OFF)\n"
    "  --drop N            drop every N-th answer (to try the emulator's resend)\n"
    "  -q                  no log lines\n";

/* SIGINT / SIGTERM: leave the loop. */
static void on_signal(int sig)
{
    (void)sig;
    stop = 1;
}

/* Parse the options, load the cell, serve its press until a signal. */
int main(int argc, char **argv)
{
    const char *url = NULL, *cell_path = NULL, *frames_path = NULL;
    double unit = 0.0;
    int manual = 0, quiet = 0;
    emu_lcm_opts_t lo;
    emu_lcm_opts_default(&lo);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(a, "--manual")) {
            manual = 1;
        } else if (!strcmp(a, "-q")) {
            quiet = 1;
        } else if (a[0] == '-' && !v) {
            fprintf(stderr, "pressbrake: error: %s needs a value\n%s", a, usage);
            return 2;
        } else if (!strcmp(a, "--lcm")) {
            url = argv[++i];
        } else if (!strcmp(a, "--cell")) {
            cell_path = argv[++i];
        } else if (!strcmp(a, "--frames")) {
            frames_path = argv[++i];
        } else if (!strcmp(a, "--units")) {
            unit = !strcmp(v, "mm") ? 1.0 : !strcmp(v, "cm") ? 10.0 : !strcmp(v, "m") ? 1000.0
                 : !strcmp(v, "in") ? 25.4 : 0.0;
            if (unit == 0.0) {
                fprintf(stderr, "pressbrake: error: --units \"%s\": use mm, cm, m or in\n", v);
                return 2;
            }
            i++;
        } else if (!strcmp(a, "--drop")) {
            char *end;
            long n = strtol(v, &end, 10);
            if (end == v || *end || n < 2 || n > 1000000) {
                fprintf(stderr, "pressbrake: error: --drop: expected a count >= 2, got '%s'\n", v);
                return 2;
            }
            lo.drop = (int)n;
            i++;
        } else {
            fprintf(stderr, "pressbrake: error: unknown argument %s\n%s", a, usage);
            return 2;
        }
    }
    if (!url || (!cell_path && !frames_path)) {
        fprintf(stderr, "pressbrake: error: give --lcm URL and --cell FILE\n%s", usage);
        return 2;
    }
    diag_t *d = malloc(sizeof *d);
    cell_t *cell = malloc(sizeof *cell);
    if (!d || !cell) {
        fprintf(stderr, "pressbrake: error: out of memory\n");
        free(d);
        free(cell);
        return 3;
    }
    diag_init(d);
    int rc = 2;
    emu_lcm_t *l = NULL;
    if (cell_load_files(cell, frames_path, cell_path, unit, 0, d) != 0) {
        diag_print(d, stderr);
        goto out;
    }
    if (!cell_has_press(cell)) {
        fprintf(stderr, "%s: error: the cell has no press brake (press.* keys)\n",
                cell_path ? cell_path : frames_path);
        goto out;
    }
    size_t n;
    char *t = cell_canonical(cell, &n);
    if (!t) {
        fprintf(stderr, "pressbrake: error: out of memory\n");
        rc = 3;
        goto out;
    }
    lo.cell_id = cell_fingerprint(t, n);
    free(t);
    char err[256];
    l = emu_lcm_create(url, &lo, err, sizeof err);
    if (!l || emu_lcm_press_serve(l, cell, lo.cell_id, manual, quiet ? NULL : stderr) != 0) {
        fprintf(stderr, "pressbrake: error: --lcm: %s\n", l ? "cannot subscribe" : err);
        rc = 3;
        goto out;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    if (!quiet)
        fprintf(stderr, "pressbrake: serving the press of cell %016llx on %s\n",
                (unsigned long long)lo.cell_id, url);
    while (!stop)
        if (emu_lcm_handle(l, 100) < 0 && !stop) {
            fprintf(stderr, "pressbrake: error: LCM receive failed\n");
            rc = 3;
            goto out;
        }
    emu_lcm_stats_t st;
    emu_lcm_stats(l, &st);
    if (!quiet)
        fprintf(stderr, "pressbrake: %ld commands answered, %ld answered again; ignored %ld "
                "malformed and %ld foreign messages\n", st.round_trips, st.answered_again,
                st.malformed, st.foreign);
    rc = 0;
out:
    emu_lcm_destroy(l);
    free(cell);
    free(d);
    return rc;
}
