/* gen_steps.c - the generator's front stages: the step grammar over the
 * export's step_* frames (doc/steps.md), the ladder (doc/steps.md#ladder), the frame
 * correlation T_R_tcp (doc/conventions.md), the -v list of ignored frames and the
 * ///DATE text. */
#include "gen.h"

#include <ctype.h>    /* tolower, isdigit */
#include <stdio.h>    /* fprintf */
#include <string.h>   /* strncmp, memset */
#include <time.h>     /* gmtime_r */

/* ==== step grammar ==== */

/* Roles one step number can carry. */
enum { R_PLAIN = 0, R_A, R_B, R_F, R_R, R_G, R_N };
static const char role_letter[R_N] = { 0, 'A', 'B', 'F', 'R', 'G' };

/* Case-insensitive prefix test. */
static int has_prefix(const char *s, const char *p)
{
    for (; *p; s++, p++)
        if (tolower((unsigned char)*s) != *p)
            return 0;
    return 1;
}

/* Error at a frame's input location. */
#define FERR(d, file, f, ...) diag_error((d), (file), (f)->line, (f)->col, __VA_ARGS__)

/* Any frame of slot row r, for naming a step in messages. */
static const frame_t *any_role(const frame_t *const r[R_N])
{
    for (int k = 0; k < R_N; k++)
        if (r[k])
            return r[k];
    return NULL;
}

/* grammar -> step_<n>[A|B|F|R|G] for n = 1..N, one role per number; step_1
 * and step_N unlettered; A/B and R/G pairs count once. */
int gen_steps_collect(const frames_t *fr, gen_step_t *steps, int cap, int *n,
                      const char *file, diag_t *d)
{
    static const frame_t *const none[R_N] = { 0 };
    const frame_t *slot[GEN_MAX_STEPS + 1][R_N];
    int nmax = 0, bad = 0, any = 0;
    *n = 0;
    for (int i = 0; i <= GEN_MAX_STEPS; i++)
        memcpy(slot[i], none, sizeof none);

    for (int i = 0; i < fr->n; i++) {
        const frame_t *f = &fr->f[i];
        if (!has_prefix(f->name, "step_"))
            continue;                                   /* not a step frame */
        any = 1;
        const char *s = f->name + 5;
        long num = 0;
        int nd = 0;
        while (isdigit((unsigned char)s[nd]) && nd < 6)
            num = num * 10 + (s[nd++] - '0');
        if (nd == 0 || isdigit((unsigned char)s[nd])) {
            bad |= FERR(d, file, f, "%s: expected step_<n> with an optional letter A, B, F, R or G",
                        f->raw);                        /* [no step number] */
            continue;
        }
        if (num < 1 || num > GEN_MAX_STEPS) {
            bad |= FERR(d, file, f, "%s: step numbers run from 1 to %d", f->raw,
                        GEN_MAX_STEPS);                 /* [number out of range] */
            continue;
        }
        const char *suf = s + nd;
        int role = -1;
        if (suf[0] == '\0')
            role = R_PLAIN;
        else if (suf[1] == '\0')
            for (int k = 1; k < R_N; k++)
                if (tolower((unsigned char)suf[0]) == tolower((unsigned char)role_letter[k]))
                    role = k;
        if (role < 0) {
            bad |= FERR(d, file, f, "%s: unknown step letter \"%s\" (use A, B, F, R or G)",
                        f->raw, suf);                   /* [unknown letter] */
            continue;
        }
        const frame_t **sl = &slot[num][role];
        if (*sl) {
            bad |= FERR(d, file, f, "%s: duplicate step, already defined by %s at line %d",
                        f->raw, (*sl)->raw, (*sl)->line);   /* [duplicate frame] */
            continue;
        }
        *sl = f;
        if (num > nmax)
            nmax = (int)num;
    }
    if (!any)
        return diag_error(d, file, 0, 0, "no step_* frames in the export");   /* [nothing to do] */
    if (bad)
        return -1;
    if (nmax < 2) {
        const frame_t *f = any_role(slot[1]);
        return FERR(d, file, f, "%s: a job needs at least step_1 (pick) and step_2 (place)",
                    f->raw);                            /* [N < 2] */
    }

    for (int k = 1; k <= nmax; k++) {
        const frame_t *const *r = slot[k];
        const frame_t *f = any_role(r);
        if (!f) {
            /* gap: name the neighbours */
            const frame_t *lo = NULL, *hi = NULL;
            for (int j = k - 1; j >= 1 && !lo; j--)
                lo = any_role(slot[j]);
            for (int j = k + 1; j <= nmax && !hi; j++)
                hi = any_role(slot[j]);
            if (k == 1)
                bad |= diag_error(d, file, 0, 0, "no step_1 (the pick from the stack)");
            else
                bad |= FERR(d, file, hi, "no step %d between %s and %s (steps are numbered 1..%d without gaps)",
                            k, lo ? lo->raw : "?", hi ? hi->raw : "?", nmax);   /* [gap] */
            continue;
        }
        if (r[R_B] && !r[R_A])
            bad |= FERR(d, file, r[R_B], "%s: B without step_%dA", r[R_B]->raw, k);   /* [B w/o A] */
        if (r[R_G] && !r[R_R])
            bad |= FERR(d, file, r[R_G], "%s: G without step_%dR", r[R_G]->raw, k);   /* [G w/o R] */
        if (r[R_R] && !r[R_G])
            bad |= FERR(d, file, r[R_R], "%s: R without step_%dG", r[R_R]->raw, k);   /* [R w/o G] */
        /* one role per number: plain, A(+B), F, R(+G) */
        const frame_t *roles[4] = { r[R_PLAIN], r[R_A] ? r[R_A] : r[R_B], r[R_F],
                                    r[R_R] ? r[R_R] : r[R_G] };
        const frame_t *first = NULL;
        for (int j = 0; j < 4; j++) {
            if (!roles[j])
                continue;
            if (first)
                bad |= FERR(d, file, roles[j], "%s and %s: step %d defined twice", first->raw,
                            roles[j]->raw, k);          /* [two roles] */
            else
                first = roles[j];
        }
        if (k == 1 && !r[R_PLAIN])
            bad |= FERR(d, file, f, "%s: step 1 must be the pick step_1 (no letter)", f->raw);
        else if (k == nmax && !r[R_PLAIN])
            bad |= FERR(d, file, f, "%s: the last step must be the place step_%d (no letter)",
                        f->raw, k);                     /* [lettered last step] */
        else if (k != 1 && k != nmax && r[R_PLAIN])
            bad |= FERR(d, file, r[R_PLAIN],
                        "%s: only step_1 (pick) and the last step (place) have no letter",
                        r[R_PLAIN]->raw);               /* [plain in the middle] */
    }
    if (bad)
        return -1;
    if (nmax > cap)
        return diag_error(d, file, 0, 0, "too many steps (%d, at most %d)", nmax, cap);

    for (int k = 1; k <= nmax; k++) {
        const frame_t *const *r = slot[k];
        gen_step_t *st = &steps[k - 1];
        st->n = k;
        st->f2 = NULL;
        if (k == 1) {
            st->kind = GEN_PICK; st->f1 = r[R_PLAIN];
        } else if (k == nmax) {
            st->kind = GEN_PLACE; st->f1 = r[R_PLAIN];
        } else if (r[R_A]) {
            st->kind = GEN_BEND; st->f1 = r[R_A]; st->f2 = r[R_B];
        } else if (r[R_F]) {
            st->kind = GEN_FREE; st->f1 = r[R_F];
        } else {
            st->kind = GEN_REGRASP; st->f1 = r[R_R]; st->f2 = r[R_G];
        }
    }
    *n = nmax;
    return 0;
}

/* ==== ladder ==== */

/* Algorithm 1 corrected (doc/steps.md#ladder): n from 0, the first match wins. */
int gen_ladder_map(const cell_t *c, double z, int *line, double *zmapped)
{
    for (int n = 0; n <= c->nl; n++) {
        double zn = z - n * c->dbl;
        if (zn > c->pbh + c->lwa && zn < c->pbh + c->uwa) {
            *line = n;
            *zmapped = zn;
            return 0;
        }
    }
    return -1;                                          /* [on no line] */
}

/* ==== frames ==== */

/* The paper's "frame correlations" (doc/conventions.md). */
xform_t gen_tcp_in_robot(const xform_t *a_r, const xform_t *a_tool)
{
    xform_t inv = vm_xf_inv(a_r);
    return vm_xf_mul(&inv, a_tool);
}

/* Case-insensitive equality of a frame name and a cell reference. */
static int same_name(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return 0;
    return *a == *b;
}

/* -v: the frames neither the steps nor the cell use (doc/export.md). */
int gen_list_ignored(const frames_t *fr, const cell_t *c, const char *file, FILE *f)
{
    const char *refs[5] = { c->base.frame, c->press_frame.frame, c->stack.frame,
                            c->regrasp.frame, c->pallet.frame };
    int count = 0;
    for (int i = 0; i < fr->n; i++) {
        const frame_t *fm = &fr->f[i];
        if (has_prefix(fm->name, "step_"))
            continue;
        int used = 0;
        for (int k = 0; k < 5; k++)
            if (refs[k][0] && same_name(fm->name, refs[k]))
                used = 1;
        if (used)
            continue;
        count++;
        if (f)
            fprintf(f, "%s:%d:%d: note: frame \"%s\" ignored (not a step and not used by the cell)\n",
                    file ? file : "<input>", fm->line, fm->col, fm->raw);
    }
    return count;
}

/* ==== ///DATE ==== */

/* Days in month m (1..12) of year y. */
static int mdays(int y, int m)
{
    static const int days[12] = { 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31 };
    if (m == 2 && ((y % 4 == 0 && y % 100 != 0) || y % 400 == 0))
        return 29;
    return days[m - 1];
}

/* Value of n decimal digits at s, or -1. */
static int digits(const char *s, int n)
{
    int v = 0;
    for (int i = 0; i < n; i++) {
        if (!isdigit((unsigned char)s[i]))
            return -1;
        v = v * 10 + (s[i] - '0');
    }
    return v;
}

/* date -> YYYY/MM/DD HH:MM, a real calendar date and time. */
int gen_date_parse(const char *s, char out[20])
{
    if (!s || strlen(s) != 16 || s[4] != '/' || s[7] != '/' || s[10] != ' ' || s[13] != ':')
        return -1;
    int y = digits(s, 4), mo = digits(s + 5, 2), da = digits(s + 8, 2);
    int h = digits(s + 11, 2), mi = digits(s + 14, 2);
    if (y < 0 || mo < 1 || mo > 12 || da < 1 || h < 0 || h > 23 || mi < 0 || mi > 59)
        return -1;
    if (da > mdays(y, mo))
        return -1;
    memcpy(out, s, 17);
    return 0;
}

/* SOURCE_DATE_EPOCH -> ///DATE text, UTC (reproducible builds). */
int gen_date_from_epoch(long long t, char out[20])
{
    if (t < 0 || t > 253402300799LL)                    /* up to 9999-12-31 */
        return -1;
    time_t tt = (time_t)t;
    struct tm tm;
    if (!gmtime_r(&tt, &tm))
        return -1;
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%04d/%02d/%02d %02d:%02d", tm.tm_year + 1900, tm.tm_mon + 1,
             tm.tm_mday, tm.tm_hour, tm.tm_min);
    memcpy(out, tmp, 17);
    out[16] = '\0';
    return 0;
}
