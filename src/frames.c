/* frames.c - the frame table: format detection, names, rotation checks,
 * look-up, reading input files, and resolving the cell's frame-name poses
 * against an export (doc/export.md, doc/cell-file.md).
 */
#include "frames.h"

#include <errno.h>    /* ENOMEM, EFBIG */
#include <math.h>     /* fabs, sqrt, isfinite */
#include <stdlib.h>   /* calloc, free */
#include <string.h>   /* strerror, memcpy, strcmp */

#include "fileio.h"   /* fileio_read */
#include "json.h"     /* json_parse, json_find */

#define ROT_TOL 1e-6   /* doc/export.md: orthonormal and right-handed within 1e-6 */

/* ==== loading ==== */

/* Detect the format from the first non-blank byte after a BOM and load. */
int frames_load(frames_t *fr, const char *buf, size_t len, frames_format_t fmt, const char *file,
                diag_t *d)
{
    fr->n = 0;
    fr->source[0] = 0;
    fr->cell_off = fr->cell_end = 0;
    if (fmt == FRAMES_AUTO) {
        size_t i = 0;
        if (len >= 3 && memcmp(buf, "\xEF\xBB\xBF", 3) == 0)
            i = 3;
        while (i < len && (buf[i] == ' ' || buf[i] == '\t' || buf[i] == '\r' || buf[i] == '\n'))
            i++;
        if (i == len)
            return diag_error(d, file, 0, 0, "empty input");
        /* '{' is JSON (doc/export.md#csv); so is '[': no CSV header starts with
         * one, and "not an object" says more than "unknown column '[1'" */
        fmt = (buf[i] == '{' || buf[i] == '[') ? FRAMES_JSON : FRAMES_CSV;
    }
    if (fmt == FRAMES_JSON)
        return frames_load_json(fr, buf, len, file, d);
    return frames_load_csv(fr, buf, len, file, d);
}

/* Strip ":<digits>", lower-case, check length and characters. */
int frames_name_norm(const char *raw, size_t len, char out[NAME_MAX_LEN])
{
    if (len >= NAME_MAX_LEN)
        return -2;                  // [too long]
    for (size_t i = 0; i < len; i++)
        if ((unsigned char)raw[i] < 32 || raw[i] == 127)
            return -3;              // [control character]
    size_t n = len, k = len;
    while (k > 0 && raw[k - 1] >= '0' && raw[k - 1] <= '9')
        k--;
    if (k < len && k > 0 && raw[k - 1] == ':')
        n = k - 1;                  /* Inventor occurrence suffix "step_2A:1" */
    if (n == 0)
        return -1;                  // [empty name]
    for (size_t i = 0; i < n; i++) {
        char c = raw[i];
        out[i] = (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
    }
    out[n] = 0;
    return 0;
}

/* Largest |r r^T - I| entry (the measure vm_mat3_check uses). */
static double ortho_error(const mat3_t *r)
{
    double err = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double e = r->m[i][0] * r->m[j][0] + r->m[i][1] * r->m[j][1]
                     + r->m[i][2] * r->m[j][2] - (i == j ? 1.0 : 0.0);
            if (!(fabs(e) <= err))
                err = fabs(e);
        }
    return err;
}

/* Classify a rotation that is not proper: mirrored, uniformly scaled, or
 * just not orthonormal. */
int frames_rot_problem(const mat3_t *r, char *msg, size_t cap)
{
    int k = vm_mat3_check(r, ROT_TOL);
    if (k == 0)
        return 0;
    if (k == 2) {
        snprintf(msg, cap, "rotation is mirrored (left-handed, det -1)");
        return 1;
    }
    double n[3], s = 0.0;
    for (int i = 0; i < 3; i++) {
        n[i] = sqrt(r->m[i][0] * r->m[i][0] + r->m[i][1] * r->m[i][1] + r->m[i][2] * r->m[i][2]);
        s += n[i] / 3.0;
    }
    if (isfinite(s) && s > 1e-9 && fabs(n[0] - s) <= ROT_TOL * s && fabs(n[1] - s) <= ROT_TOL * s
        && fabs(n[2] - s) <= ROT_TOL * s) {
        mat3_t q;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                q.m[i][j] = r->m[i][j] / s;
        int k2 = vm_mat3_check(&q, ROT_TOL);
        if (k2 == 0) {
            snprintf(msg, cap, "rotation is scaled by %.6g (a scale transform in the CAD)", s);
            return 1;
        }
        if (k2 == 2) {
            snprintf(msg, cap, "rotation is scaled by %.6g and mirrored (left-handed)", s);
            return 1;
        }
    }
    snprintf(msg, cap, "rotation is not orthonormal (error %.1e)", ortho_error(r));
    return 1;
}

/* Frames are JSON objects or CSV lines: count both, bounded. */
int frames_cap_for(const char *buf, size_t len)
{
    size_t n = 16;
    for (size_t i = 0; i < len && n < FRAMES_MAX; i++)
        n += buf[i] == '{' || buf[i] == '\n';
    return n < FRAMES_MAX ? (int)n : FRAMES_MAX;
}

/* ==== look-up and resolution ==== */

/* First frame with the normalised name. */
const frame_t *frames_find(const frames_t *fr, const char *name)
{
    char key[NAME_MAX_LEN];
    if (frames_name_norm(name, strlen(name), key))
        return NULL;
    for (int i = 0; i < fr->n; i++)
        if (strcmp(fr->f[i].name, key) == 0)
            return &fr->f[i];
    return NULL;
}

/* ==== files ==== */

/* Read path ("-" = standard input) whole, with the error in d. */
char *frames_read_file(const char *path, size_t *len, diag_t *d)
{
    int err;
    const char *name = strcmp(path, "-") == 0 ? "<stdin>" : path;
    char *buf = fileio_read(path, 0, len, &err);
    if (buf)
        return buf;
    if (err == ENOMEM)
        diag_error(d, name, 0, 0, "out of memory (reading the file)"); // [alloc failed]
    else if (err == EFBIG)
        diag_error(d, name, 0, 0, "file too large");                   // [size_t overflow]
    else
        diag_error(d, name, 0, 0, "cannot open: %s", strerror(err));
    return NULL;
}
