/* frames.h - the CAD frame export (doc/export.md): JSON or CSV in, a
 * table of named rigid frames in mm out.
 */
#ifndef CADOLP_FRAMES_H
#define CADOLP_FRAMES_H

#include <stddef.h>   /* size_t */
#include "config.h"   /* NAME_MAX_LEN */
#include "diag.h"     /* diag_t */
#include "vmath.h"    /* xform_t */

typedef struct {
    char name[NAME_MAX_LEN];   /* lower case, ":<n>" suffix stripped */
    char raw[NAME_MAX_LEN];    /* the name as written in the export */
    xform_t xf;                /* placement in A, translation in mm (work point applied) */
    int line, col;             /* where the frame is defined in the input */
} frame_t;

typedef enum { FRAMES_AUTO = 0, FRAMES_JSON, FRAMES_CSV } frames_format_t;

typedef struct {
    frame_t *f;                /* caller-owned storage */
    int n, cap;
    double unit;               /* mm per input unit */
    char source[NAME_MAX_LEN * 2];
    size_t cell_off, cell_end; /* byte range of an embedded "cell" object, or 0,0 */
} frames_t;

/* Parse an export in buf (len bytes; need not be NUL-terminated) named file.
 * fr->f and fr->cap must be set by the caller; a frame beyond cap is an
 * error. All frames are kept (filtering is the generator's job). Returns 0
 * or -1 with every error found in d. */
int frames_load(frames_t *fr, const char *buf, size_t len, frames_format_t fmt,
                const char *file, diag_t *d);

/* A frame-table capacity that holds every frame of the export in buf: one
 * per '{' or line, at most FRAMES_MAX (frames_load reports more). */
int frames_cap_for(const char *buf, size_t len);

/* The frame called name (case-insensitive, suffix-free), or NULL. */
const frame_t *frames_find(const frames_t *fr, const char *name);

/* Read a whole file into a NUL-terminated heap buffer (free() it). NULL
 * with an error in d when it cannot be read. "-" is standard input. */
char *frames_read_file(const char *path, size_t *len, diag_t *d);

/* ---- Loaders with a fixed format, and helpers shared by them ---- */

/* frames_load with the format forced (fr->f, fr->cap set by the caller).
 * CSV lengths are mm unless fr->unit > 0 was preset (mm per unit). */
int frames_load_json(frames_t *fr, const char *buf, size_t len, const char *file, diag_t *d);
int frames_load_csv(frames_t *fr, const char *buf, size_t len, const char *file, diag_t *d);

/* Normalise a frame name: strip one trailing ":<digits>" occurrence
 * suffix, lower-case ASCII. out has NAME_MAX_LEN bytes. 0 ok, -1 empty
 * (after stripping), -2 too long (len >= NAME_MAX_LEN), -3 contains a
 * control character. */
int frames_name_norm(const char *raw, size_t len, char out[NAME_MAX_LEN]);

/* 0 when r is a proper rotation (orthonormal, right-handed within 1e-6),
 * else 1 with the reason in msg ("rotation is not orthonormal (error
 * 3.2e-02)", "rotation is scaled by 10 (...)", "rotation is mirrored
 * (left-handed, det -1)"). */
int frames_rot_problem(const mat3_t *r, char *msg, size_t cap);

#define FRAMES_LEN_MAX 1e7     /* |coordinate| limit after scaling, mm */

#endif
