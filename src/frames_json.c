/* frames_json.c - the JSON frame export (doc/export.md), read through
 * json.h.
 */
#include "frames.h"

#include <math.h>     /* fabs */
#include <stdio.h>    /* snprintf */
#include <stdlib.h>   /* malloc, free */
#include <string.h>   /* memchr, memcmp, strlen */

#include "json.h"     /* json_doc_t, json_* */

/* ==== the frame export ==== */

/* Unit name -> mm per unit, or 0. */
static double unit_scale(const char *u)
{
    static const struct { const char *name; double mm; } units[] = {
        {"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"in", 25.4},
    };
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcmp(units[i].name, u) == 0)
            return units[i].mm;
    return 0.0;
}

/* One length (already scaled) against the absurdity limit. */
static int check_len(const json_doc_t *doc, int tok, const char *what, double v, diag_t *d)
{
    if (fabs(v) > FRAMES_LEN_MAX)
        return json_error(doc, d, tok, "%s: %.10g mm is out of range (|v| <= 1e7 mm)", what, v);
    return 0;
}

/* frame -> {"name": s, "matrix": [12|16 numbers], "workpoint"?: [x,y,z]}
 * Appends the frame when it is valid. */
static int load_frame(frames_t *fr, const json_doc_t *doc, int obj, int idx, double unit,
                      diag_t *d)
{
    static const char *const keys[] = {"name", "matrix", "workpoint", NULL};
    char label[NAME_MAX_LEN + 16], w[NAME_MAX_LEN + 40];
    char raw[NAME_MAX_LEN], name[NAME_MAX_LEN] = "";
    int errs = 0, nt, line, col;
    snprintf(label, sizeof label, "frames[%d]", idx);
    if (json_type(doc, obj) != JSON_OBJECT)
        return json_error(doc, d, obj, "%s: expected an object, got %s", label,
                             json_typename(doc, obj));
    int vn = json_find(doc, obj, "name", NULL);
    raw[0] = 0;
    if (vn < 0) {
        errs += json_error(doc, d, obj, "%s: missing \"name\"", label) < 0;
    } else {
        size_t len;
        int r = json_str(doc, vn, raw, sizeof raw, &len);
        if (r == -1) {
            errs += json_error(doc, d, vn, "%s: name: expected a string, got %s", label,
                                  json_typename(doc, vn)) < 0;
        } else if (r == -2) {
            errs += json_error(doc, d, vn, "%s: name is too long (at most %d bytes)", label,
                                  NAME_MAX_LEN - 1) < 0;
        } else {
            int q = r ? -3 : frames_name_norm(raw, len, name);
            if (q == -1)
                errs += json_error(doc, d, vn, "%s: empty name", label) < 0;
            else if (q == -3)
                errs += json_error(doc, d, vn, "%s: control character in name", label) < 0;
            else if (q == 0)
                snprintf(label, sizeof label, "frame '%s'", raw);
            if (q)
                raw[0] = 0;
        }
    }
    errs += json_check_keys(doc, obj, keys, label, d);
    int vm = json_find(doc, obj, "matrix", NULL);
    double m[16];
    mat3_t r = vm_mat3_identity();
    vec3_t p = vm_v3(0, 0, 0);
    if (vm < 0) {
        errs += json_error(doc, d, obj, "%s: missing \"matrix\"", label) < 0;
    } else if (json_type(doc, vm) != JSON_ARRAY) {
        errs += json_error(doc, d, vm, "%s: matrix: expected an array of 12 or 16 numbers, got %s",
                              label, json_typename(doc, vm)) < 0;
    } else if ((nt = json_size(doc, vm)) != 12 && nt != 16) {
        errs += json_error(doc, d, vm, "%s: matrix has %d numbers, expected 12 or 16", label,
                              nt) < 0;
    } else {
        snprintf(w, sizeof w, "%s: matrix", label);
        if (json_get_nums(doc, vm, w, m, nt, d)) {
            errs++;
        } else {
            if (nt == 16 && (fabs(m[12]) > 1e-9 || fabs(m[13]) > 1e-9 || fabs(m[14]) > 1e-9
                             || fabs(m[15] - 1.0) > 1e-9))
                errs += json_error(doc, d, vm + 13,
                                      "%s: matrix: last row is [%g, %g, %g, %g], expected [0, 0, 0, 1]",
                                      label, m[12], m[13], m[14], m[15]) < 0;
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    r.m[a][b] = m[a * 4 + b];
            char why[120];
            if (frames_rot_problem(&r, why, sizeof why))
                errs += json_error(doc, d, obj, "%s: %s", label, why) < 0;
            p = vm_v3(m[3] * unit, m[7] * unit, m[11] * unit);
            snprintf(w, sizeof w, "%s: translation", label);
            errs += check_len(doc, vm + 4, w, p.x, d) < 0;
            errs += check_len(doc, vm + 8, w, p.y, d) < 0;
            errs += check_len(doc, vm + 12, w, p.z, d) < 0;
        }
    }
    int vw = json_find(doc, obj, "workpoint", NULL);
    if (vw >= 0) {
        double wp[3];
        snprintf(w, sizeof w, "%s: workpoint", label);
        if (json_get_nums(doc, vw, w, wp, 3, d)) {
            errs++;
        } else {
            p = vm_v3(wp[0] * unit, wp[1] * unit, wp[2] * unit);
            errs += check_len(doc, vw + 1, w, p.x, d) < 0;
            errs += check_len(doc, vw + 2, w, p.y, d) < 0;
            errs += check_len(doc, vw + 3, w, p.z, d) < 0;
        }
    }
    if (errs || !raw[0])
        return -1;
    frame_t *f = &fr->f[fr->n++];
    memcpy(f->raw, raw, sizeof raw);
    memcpy(f->name, name, sizeof name);
    f->xf.r = r;
    f->xf.p = p;
    json_loc(doc, obj, &line, &col);
    f->line = line;
    f->col = col;
    return 0;
}

/* export -> {"format"?, "units", "source"?, "frames": [frame...], "cell"?} */
int frames_load_json(frames_t *fr, const char *buf, size_t len, const char *file, diag_t *d)
{
    static const char *const keys[] = {"format", "units", "source", "frames", "cell", NULL};
    json_doc_t doc;
    int errs = 0;
    fr->n = 0;
    fr->source[0] = 0;
    fr->cell_off = fr->cell_end = 0;
    if (json_parse(&doc, buf, 0, len, file, d))
        return -1;
    errs += json_check_keys(&doc, 0, keys, NULL, d);
    int v = json_find(&doc, 0, "format", NULL);
    char s[sizeof fr->source];
    if (v >= 0) {
        if (json_get_str(&doc, v, "format", s, sizeof s, d))
            errs++;
        else if (strcmp(s, "cadolp-frames/1") != 0)
            errs += json_error(&doc, d, v, "format: expected \"cadolp-frames/1\", got \"%s\"",
                                  s) < 0;
    }
    double unit = 1.0;
    v = json_find(&doc, 0, "units", NULL);
    if (v < 0) {
        errs += json_error(&doc, d, 0, "missing \"units\" (one of mm, cm, m, in)") < 0;
    } else if (json_get_str(&doc, v, "units", s, sizeof s, d)) {
        errs++;
    } else if ((unit = unit_scale(s)) == 0.0) {
        errs += json_error(&doc, d, v, "units: unknown unit \"%s\" (one of mm, cm, m, in)",
                              s) < 0;
        unit = 1.0;
    }
    fr->unit = unit;
    v = json_find(&doc, 0, "source", NULL);
    if (v >= 0 && json_get_str(&doc, v, "source", fr->source, sizeof fr->source, d))
        errs++;
    v = json_find(&doc, 0, "cell", NULL);
    if (v >= 0) {
        if (json_type(&doc, v) != JSON_OBJECT) {
            errs += json_error(&doc, d, v, "cell: expected an object, got %s",
                                  json_typename(&doc, v)) < 0;
        } else {
            fr->cell_off = json_start(&doc, v);
            fr->cell_end = json_end(&doc, v);
        }
    }
    v = json_find(&doc, 0, "frames", NULL);
    if (v < 0) {
        errs += json_error(&doc, d, 0, "missing \"frames\"") < 0;
    } else if (json_type(&doc, v) != JSON_ARRAY) {
        errs += json_error(&doc, d, v, "frames: expected an array, got %s",
                              json_typename(&doc, v)) < 0;
    } else {
        int n = json_size(&doc, v);
        for (int k = 0, e = v + 1; k < n; k++, e = json_next(&doc, e)) {
            if (fr->n >= fr->cap) {
                errs += json_error(&doc, d, e, "too many frames (%d in the export, at most %d)",
                                      n, fr->cap) < 0;
                break;
            }
            if (load_frame(fr, &doc, e, k, unit, d))
                errs++;
        }
    }
    json_free(&doc);
    return errs ? -1 : 0;
}
