/* frames.h - the CAD frame export (DESIGN 2.1, 2.2): JSON or CSV in, a
 * table of named rigid frames in mm out.
 */
#ifndef CADOLP_FRAMES_H
#define CADOLP_FRAMES_H

#include <stddef.h>   /* size_t */
#include "cell.h"     /* cell_t */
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

/* Replace every frame-name pose of c by the pose of that frame; an unknown
 * name is an error naming the cell field. */
int cell_resolve(cell_t *c, const frames_t *fr, const char *file, diag_t *d);

/* Read a whole file into a NUL-terminated heap buffer (free() it). NULL
 * with an error in d when it cannot be read. "-" is standard input. */
char *frames_read_file(const char *path, size_t *len, diag_t *d);

/* Load a cell for the emulator: defaults, then the file at path, which is
 * either a cell file or a frames export with an embedded "cell" (its frames
 * resolve frame names). path NULL: defaults only. 0 or -1. */
int cell_load_file(cell_t *c, const char *path, diag_t *d);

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

/* ---- JSON documents (frames_json.c owns jsmn), used by cell.c ----
 * frames_jparse tokenises buf[off..end) with strict jsmn and checks the
 * syntax jsmn leaves loose (separators, literals, number grammar, depth);
 * the document must be one object (a UTF-8 BOM at off is skipped).
 * Token 0 is the root. Token offsets and all locations count from the
 * start of buf. */
typedef enum { FRAMES_J_OBJECT = 1, FRAMES_J_ARRAY, FRAMES_J_STRING, FRAMES_J_PRIM } frames_jtype_t;

typedef struct {
    const char *buf;           /* the whole input (not owned) */
    const char *file;
    void *tok;                 /* token array (owned, frames_jfree) */
    int ntok;
    diag_cursor_t *cur;        /* location cursor over buf (owned) */
} frames_jdoc_t;

int frames_jparse(frames_jdoc_t *doc, const char *buf, size_t off, size_t end,
                  const char *file, diag_t *d);
void frames_jfree(frames_jdoc_t *doc);
frames_jtype_t frames_jtype(const frames_jdoc_t *doc, int i);
int frames_jsize(const frames_jdoc_t *doc, int i);   /* members or elements */
int frames_jnext(const frames_jdoc_t *doc, int i);   /* token after i's subtree */
int frames_jchild(const frames_jdoc_t *doc, int i, int k);   /* k-th element/value, or -1 */
size_t frames_jstart(const frames_jdoc_t *doc, int i);   /* offsets in buf, quotes and */
size_t frames_jend(const frames_jdoc_t *doc, int i);     /* brackets included */
void frames_jloc(const frames_jdoc_t *doc, int i, int *line, int *col);
/* "an object", "an array", "a string", "a number", "a boolean", "null" */
const char *frames_jtypename(const frames_jdoc_t *doc, int i);
/* Decoded string value into out (cap bytes). 0, -1 not a string, -2 too
 * long, -3 contains \u0000. *len gets the decoded length (may be NULL). */
int frames_jstr(const frames_jdoc_t *doc, int i, char *out, size_t cap, size_t *len);
/* The following report their own errors as "<what>: ..." at token i. */
int frames_jget_str(const frames_jdoc_t *doc, int i, const char *what, char *out,
                    size_t cap, diag_t *d);
int frames_jget_num(const frames_jdoc_t *doc, int i, const char *what, double *v, diag_t *d);
int frames_jget_int(const frames_jdoc_t *doc, int i, const char *what, int *v, diag_t *d);
int frames_jget_bool(const frames_jdoc_t *doc, int i, const char *what, int *v, diag_t *d);
/* An array of exactly n numbers. */
int frames_jget_nums(const frames_jdoc_t *doc, int i, const char *what, double *v, int n,
                     diag_t *d);
/* Error "fmt..." at token i (file:line:col). Returns -1. */
int frames_jerror(const frames_jdoc_t *doc, diag_t *d, int i, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* Member value of object obj whose key is key, or -1. keytok gets the key
 * token (may be NULL). */
int frames_jfind(const frames_jdoc_t *doc, int obj, const char *key, int *keytok);
/* Report unknown and duplicate keys of object obj: known is a NULL-ended
 * list; what prefixes the messages ("frame 'x'", "press"). Returns the
 * number of errors. */
int frames_jcheck_keys(const frames_jdoc_t *doc, int obj, const char *const *known,
                       const char *what, diag_t *d);

#endif
