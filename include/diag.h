/* diag.h - diagnostics in GCC style: "file:line:col: error: message".
 *
 * A diag_t collects messages in fixed storage (no allocation) so that a
 * program can decide at the end where they go, and tests can read them.
 * Lines and columns count from 1 (bytes); line 0 means "no position".
 */
#ifndef CADOLP_DIAG_H
#define CADOLP_DIAG_H

#include <stddef.h>   /* size_t */
#include <stdio.h>    /* FILE */
#include "config.h"   /* DIAG_MAX, DIAG_MSG_LEN */

typedef struct { const char *file; int line, col; } src_loc_t;

typedef struct {
    int n;                              /* messages stored */
    int dropped;                        /* messages beyond DIAG_MAX */
    int nerr;                           /* errors (stored or not) */
    char msg[DIAG_MAX][DIAG_MSG_LEN];   /* formatted, without newline */
} diag_t;

void diag_init(diag_t *d);
/* Record "file:line:col: error: fmt..." (file:line: when col is 0, file:
 * when line is 0). Returns -1 so that callers can `return diag_error(...)`. */
int diag_error(diag_t *d, const char *file, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
/* Same with severity "warning" or "note"; does not count as an error. */
void diag_warn(diag_t *d, const char *file, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
/* Severity "note": more about the message before it (not an error). */
void diag_note(diag_t *d, const char *file, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
/* Print every message, one per line, to f. */
void diag_print(const diag_t *d, FILE *f);
/* Map byte offset off in buf to a 1-based line and column. */
void diag_loc_from_offset(const char *buf, size_t off, int *line, int *col);

/* The same for many offsets of one buffer: the cursor remembers the last
 * position, so offsets in increasing order cost one pass over buf in all
 * (a 100,000-frame export would otherwise be scanned once per frame). */
typedef struct { const char *buf; size_t off; int line, col; } diag_cursor_t;
void diag_cursor_init(diag_cursor_t *c, const char *buf);
void diag_cursor_loc(diag_cursor_t *c, size_t off, int *line, int *col);

#endif
