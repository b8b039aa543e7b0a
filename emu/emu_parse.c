/* emu_parse.c - loading JBI jobs like an NX100 controller: every check
 * before anything runs (doc/emulator.md "Load", doc/jbi-format.md).
 *
 * The whole job is read; every problem is reported as
 * "file:line:col: error: ..." (capped at EMU_MAX_ERRORS per job), and a
 * job with any error is not run. This file turns one job's text into an
 * emu_job_t (emu_parse_one); emu/emu_load.c reads the files, finds the
 * jobs reached by CALL/JUMP JOB:/PSTART and loads them with the same checks.
 */
#include "emu_job.h"

#include <ctype.h>    /* toupper */
#include <math.h>     /* isfinite */
#include <stdarg.h>   /* va_list */
#include <stdio.h>    /* vsnprintf */
#include <stdlib.h>   /* malloc, calloc, free, strtod */
#include <string.h>   /* memcpy, strlen, strcmp */

#include "emu_parse_int.h" /* emu_parse_one, emu_parse_job_free */

/* Distinct unsupported names reported per job: a welding job repeats the
 * same few instructions a hundred times, and one message per name is
 * what the user needs to decide whether the job can be emulated at all. */
#define MAX_SEEN 32

/* ==== parser context ==== */

/* Where the parser is in the file (doc/jbi-format.md, the canonical skeleton):
 * /JOB, //NAME [///FOLDERNAME], //POS (NPOS, modal lines, data lines),
 * [//ARGINFO ...], //INST (DATE, COMM, ATTR, FRAME, GROUPn, LVARS), then
 * the instructions from NOP to END. Lines out of this order are reported
 * and the parser carries on in the phase the line implies. */
enum { PH_START, PH_JOB, PH_NAME, PH_POS, PH_ARGINFO, PH_HEAD, PH_INST };
/* The six kinds of data lines, in ///NPOS order (doc/jbi-format.md). */
enum { K_C = 0, K_BC, K_EC, K_P, K_BP, K_EX };

/* The state of loading one job. The modal //POS state (POSTYPE, PULSE or
 * RECTAN, RCONF, TOOL) applies to every data line until changed, as the
 * DX100 manual says ("during and after this pseudo instruction"). */
typedef struct {
    emu_job_t *job;
    const jbi_profile_t *prof;
    const char *file;
    diag_t *d;
    int nerr0;                  /* d->nerr when this job started */
    char seen[MAX_SEEN][24];    /* unsupported names already reported */
    int nseen;
    int phase;
    int have_job, have_name, have_pos, have_npos, have_inst, have_date, have_attr;
    int attr_rj;
    int npos[6], npos_line, count[6];
    int postype;                /* emu_postype_t, -1 none */
    int postype_ok;             /* 0 when the POSTYPE is refused */
    int mode;                   /* -1 none, 0 ///PULSE, 1 ///RECTAN */
    int rconf_set;
    robot_conf_t conf;
    int tool;
    int user;                   /* ///USER n in force */
    int unknown_head;           /* an unknown header line was reported */
    int loc_pending;            /* the next check_index is of a local variable */
    const char *ls;             /* the instruction line being parsed */
    int llen;
    int blocks;                 /* structured-block instructions seen */
    int last_line;              /* last line number seen */
    int end_line;               /* line of the first END, 0 none */
    int after_end;              /* "text after END" reported */
    int too_long;               /* "more than JBI_MAX_LINES" reported */
    size_t cap_insn;
} pctx_t;

/* Record an error unless the job's cap is reached (then only count it). */
static void err(pctx_t *c, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void err(pctx_t *c, int line, int col, const char *fmt, ...)
{
    if (c->d->nerr - c->nerr0 >= EMU_MAX_ERRORS) {
        c->d->nerr++;
        c->d->dropped++;
        return;                                     /* [cap reached] */
    }
    char buf[DIAG_MSG_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    diag_error(c->d, c->file, line, col, "%s", buf);
}

/* Report an unsupported construct once per job and name: what (e.g.
 * "instruction") and the name as written. */
static void unsup(pctx_t *c, int line, int col, const char *what, const char *name, int len)
{
    char key[24];
    if (len > (int)sizeof key - 1)
        len = (int)sizeof key - 1;
    memcpy(key, name, (size_t)len);
    key[len] = '\0';
    for (int i = 0; i < c->nseen; i++)
        if (strcmp(c->seen[i], key) == 0)
            return;                                 /* [already reported] */
    if (c->nseen < MAX_SEEN)
        memcpy(c->seen[c->nseen++], key, sizeof key);
    if (len == 0)
        err(c, line, col, "unsupported %s", what);
    else
        err(c, line, col, "unsupported %s '%s'", what, key);
}

/* A construct the loader accepts but whose effect is not modelled: a
 * warning once per job and key (the report lists it), never an error. */
static void notmod(pctx_t *c, int line, int col, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static void notmod(pctx_t *c, int line, int col, const char *key, const char *fmt, ...)
{
    char k[24];
    snprintf(k, sizeof k, "~%s", key);
    for (int i = 0; i < c->nseen; i++)
        if (strcmp(c->seen[i], k) == 0)
            return;                                 /* [already listed] */
    if (c->nseen < MAX_SEEN)
        memcpy(c->seen[c->nseen++], k, sizeof k);
    char buf[DIAG_MSG_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    diag_warn(c->d, c->file, line, col, "not modelled: %s", buf);
}

/* Append len bytes of s plus NUL to the job's string pool; its offset. */
static int pool_add(emu_job_t *j, const char *s, int len)
{
    if (len < 0)
        len = 0;
    if (j->npool + (size_t)len + 1 > j->cappool)
        return 0;                                   /* [pool sized from the file: cannot happen] */
    int off = (int)j->npool;
    memcpy(j->pool + j->npool, s, (size_t)len);
    j->pool[j->npool + (size_t)len] = '\0';
    j->npool += (size_t)len + 1;
    return off;
}

/* ==== numbers ==== */

/* Numbers are checked by hand before strtod so that "inf", "nan", hex
 * floats and exponents, which strtod takes and no controller writes, are
 * refused as the malformed numbers they are. */
/* Parse a decimal number (digits, one '.', leading sign) exactly. */
static int parse_num(const char *s, int len, double *v)
{
    char buf[64];
    if (len <= 0 || len >= (int)sizeof buf)
        return -1;
    int digits = 0, dots = 0;
    for (int i = 0; i < len; i++) {
        char ch = s[i];
        if (ch >= '0' && ch <= '9')
            digits++;
        else if (ch == '.')
            dots++;
        else if (!((ch == '-' || ch == '+') && i == 0))
            return -1;                              /* [not a plain decimal] */
    }
    if (digits == 0 || dots > 1)
        return -1;
    memcpy(buf, s, (size_t)len);
    buf[len] = '\0';
    char *end;
    double x = strtod(buf, &end);
    if (*end != '\0' || !isfinite(x))
        return -1;
    *v = x;
    return 0;
}

/* Parse an integer (optional sign, digits only). */
static int parse_int(const char *s, int len, long *v)
{
    double x;
    for (int i = 0; i < len; i++)
        if (s[i] == '.')
            return -1;                              /* [fraction] */
    if (parse_num(s, len, &x) != 0 || x > 2147483647.0 || x < -2147483648.0)
        return -1;
    *v = (long)x;
    return 0;
}

/* Number of leading ASCII letters of s. */
static int alpha_len(const char *s, int len)
{
    int i = 0;
    while (i < len && ((s[i] >= 'A' && s[i] <= 'Z') || (s[i] >= 'a' && s[i] <= 'z')))
        i++;
    return i;
}

/* 1 when s[0..len) are all decimal digits (and len > 0). */
static int all_digits(const char *s, int len)
{
    if (len <= 0)
        return 0;
    for (int i = 0; i < len; i++)
        if (s[i] < '0' || s[i] > '9')
            return 0;
    return 1;
}

/* ==== operands ==== */

/* Global variable letters in emu_vtype_t order (doc/jbi-format.md). Kept as
 * character arrays: a table of pointers would be writable data for
 * check-globals. */
static const char vletters[EMU_V_COUNT][2] = { "B", "I", "D", "R", "S", "P" };

/* Variable type of a prefix ("B" ... "P"), or -1. */
static int vtype_of(const char *s, int len)
{
    for (int i = 0; i < EMU_V_COUNT; i++)
        if (len == 1 && s[0] == vletters[i][0])
            return i;
    return -1;
}

/* 1 for the prefixes of local, expanded and external variables. */
static int is_other_var(const char *s, int len)
{
    static const char other[][4] = { "LB", "LI", "LD", "LR", "LS", "LP", "LPX", "PX",
                                         "BP", "EX", "LBP", "LEX", "EC", "BC" };
    for (size_t i = 0; i < sizeof other / sizeof other[0]; i++)
        if ((int)strlen(other[i]) == len && memcmp(other[i], s, (size_t)len) == 0)
            return 1;
    return 0;
}

/* Variable prefix s[0..len): B I D R S P (and PX, the expanded form of
 * P: only the robot part is modelled) are global, LB LI LD LR LS LP LPX
 * local (doc/jbi-format.md#variables). Returns 1 with *vt and *loc, 0 otherwise. */
static int var_kind(const char *s, int len, int *vt, int *loc)
{
    *loc = 0;
    if (len == 2 && s[0] == 'P' && s[1] == 'X') {
        *vt = EMU_V_P;
        return 1;
    }
    if (len >= 2 && s[0] == 'L') {
        if (len == 3 && s[1] == 'P' && s[2] == 'X') {
            *vt = EMU_V_P;
            *loc = 1;
            return 1;
        }
        *vt = vtype_of(s + 1, len - 1);
        *loc = 1;
        return *vt >= 0;
    }
    *vt = vtype_of(s, len);
    return *vt >= 0;
}

/* A local variable needs the expanded language level and a ///LVARS count
 * that covers its index. */
static int check_local(pctx_t *c, int line, int col, int vt, long ix, const emu_tok_t *t)
{
    if (!c->prof->expanded) {
        err(c, line, col, "local variable '%.*s' needs the expanded language level (DX100 and "
            "later, not %s)", t->len, t->s, c->prof->name);
        return -1;
    }
    if (ix < 0 || ix >= c->job->lvars[vt]) {
        err(c, line, col, "%.*s is outside the ///LVARS count (%d L%s variables)", t->len, t->s,
            c->job->lvars[vt], vletters[vt]);
        return -1;
    }
    return 0;
}

/* Check a direct variable index against the profile. */
static int check_index(pctx_t *c, int line, int col, int vt, long ix, const emu_tok_t *t)
{
    if (c->loc_pending) {
        c->loc_pending = 0;
        return check_local(c, line, col, vt, ix, t);
    }
    if (vt == EMU_V_P) {
        if (ix < c->prof->p_min || ix > c->prof->p_max || ix >= EMU_NPVAR) {
            err(c, line, col, "%.*s is outside P%03d..P%03d (%s)", t->len, t->s,
                c->prof->p_min, c->prof->p_max, c->prof->name);
            return -1;
        }
    } else if (ix < 0 || ix >= EMU_NVAR) {
        err(c, line, col, "%.*s is outside %s000..%s%03d", t->len, t->s, vletters[vt],
            vletters[vt], EMU_NVAR - 1);
        return -1;
    }
    return 0;
}

/* Each instruction parser says which operand kinds it accepts, so that a
 * misplaced operand is reported where it is (DOUT IN#(1) ON, SET 5 B000)
 * instead of failing later at run time. */
/* Flags of the operand kinds an instruction takes. */
enum { A_NUM = 1, A_STR = 2, A_VAR = 4, A_IO = 8, A_ONOFF = 16, A_POS = 32 };

/* operand -> number | "string" | ON | OFF | B000 .. P0000 | X[var] | C00000
 *          | IN#(n) | OT#(n) | IN#(Bnnn) ; consumes tokens from *ip.
 * Returns 0, or -1 after reporting (the caller gives up on the line). */
static int operand(pctx_t *c, int line, const emu_tok_t *t, int n, int *ip, int allowed,
                   emu_arg_t *a)
{
    memset(a, 0, sizeof *a);
    int i = *ip;
    if (i >= n) {
        int col = n > 0 ? t[n - 1].col + t[n - 1].len : 1;
        err(c, line, col, "missing operand");
        return -1;
    }
    const emu_tok_t *k = &t[i];
    /* "string": an S constant, at most EMU_STR_LEN characters */
    if (k->kind == EMU_TOK_STR) {
        if (!(allowed & A_STR)) {
            err(c, line, k->col, "a string is not allowed here");
            return -1;
        }
        if (k->len > EMU_STR_LEN) {
            err(c, line, k->col, "string has %d characters (S variables hold %d)", k->len,
                EMU_STR_LEN);
            return -1;
        }
        a->kind = EMU_ARG_STR;
        a->index = pool_add(c->job, k->s, k->len);
        *ip = i + 1;
        return 0;
    }
    if (k->kind != EMU_TOK_WORD) {
        err(c, line, k->col, "unexpected '%.*s'", k->len, k->s);
        return -1;
    }
    /* a plain decimal number */
    double v;
    if (parse_num(k->s, k->len, &v) == 0) {
        if (!(allowed & A_NUM)) {
            err(c, line, k->col, "a number is not allowed here");
            return -1;
        }
        a->kind = EMU_ARG_NUM;
        a->num = v;
        *ip = i + 1;
        return 0;
    }
    /* ON / OFF: the value of a signal in DOUT, WAIT and IF */
    if (emu_lex_is(k, "ON") || emu_lex_is(k, "OFF")) {
        if (!(allowed & A_ONOFF)) {
            err(c, line, k->col, "ON/OFF is not allowed here");
            return -1;
        }
        a->kind = EMU_ARG_ONOFF;
        a->num = emu_lex_is(k, "ON");
        *ip = i + 1;
        return 0;
    }
    /* signals: IN#(n), OT#(n), others refused by name */
    const char *hash = memchr(k->s, '#', (size_t)k->len);
    if (hash) {
        int plen = (int)(hash - k->s) + 1;
        int io = -1;
        if (plen == k->len && plen == 3 && memcmp(k->s, "IN#", 3) == 0)
            io = EMU_IO_IN;
        else if (plen == k->len && plen == 3 && memcmp(k->s, "OT#", 3) == 0)
            io = EMU_IO_OT;
        else if (c->prof->expanded && plen == k->len && plen == 3 && memcmp(k->s, "IG#", 3) == 0)
            io = EMU_IO_IG;
        else if (c->prof->expanded && plen == k->len && plen == 3 && memcmp(k->s, "OG#", 3) == 0)
            io = EMU_IO_OG;
        else if (c->prof->expanded && plen == k->len && plen == 4 && memcmp(k->s, "SIN#", 4) == 0)
            io = EMU_IO_SIN;
        else if (c->prof->expanded && plen == k->len && plen == 5 &&
                 memcmp(k->s, "SOUT#", 5) == 0)
            io = EMU_IO_SOUT;
        if (io == EMU_IO_SIN || io == EMU_IO_SOUT)
            notmod(c, line, k->col, "system-io", "system signals (%.*s): they read OFF", k->len,
                   k->s);
        if (io < 0) {
            unsup(c, line, k->col, "signal", k->s, plen);
            return -1;
        }
        if (!(allowed & A_IO)) {
            err(c, line, k->col, "%.*s is not allowed here", k->len, k->s);
            return -1;
        }
        if (i + 3 >= n || t[i + 1].kind != EMU_TOK_PUNCT || t[i + 1].s[0] != '(' ||
            t[i + 2].kind != EMU_TOK_WORD || t[i + 3].kind != EMU_TOK_PUNCT ||
            t[i + 3].s[0] != ')') {
            err(c, line, k->col, "expected %.*s(n)", k->len, k->s);
            return -1;
        }
        /* the number inside the parentheses: a constant in the profile's
         * range, or a B/I/D variable holding it (IN#(B004), doc/jbi-format.md) */
        const emu_tok_t *num = &t[i + 2];
        long ix;
        a->kind = EMU_ARG_IO;
        a->vtype = (unsigned char)io;
        if (parse_int(num->s, num->len, &ix) == 0) {
            int max = io == EMU_IO_IG || io == EMU_IO_OG ? c->prof->io_max / 8 : c->prof->io_max;
            if (ix < 1 || ix > max) {
                err(c, line, num->col, "%.*s(%ld) is outside 1..%d (%s)", k->len, k->s, ix,
                    max, c->prof->name);
                return -1;
            }
            a->index = (int)ix;
        } else {
            int al = alpha_len(num->s, num->len);
            int vt, vloc = 0;
            if (!var_kind(num->s, al, &vt, &vloc))
                vt = -1;
            if (vt != EMU_V_B && vt != EMU_V_I && vt != EMU_V_D) {
                if (al > 0 && is_other_var(num->s, al))
                    unsup(c, line, num->col, "variable", num->s, num->len);
                else
                    err(c, line, num->col, "expected a signal number or B/I/D variable, "
                        "found '%.*s'", num->len, num->s);
                return -1;
            }
            c->loc_pending = vloc;
            if (!all_digits(num->s + al, num->len - al) ||
                parse_int(num->s + al, num->len - al, &ix) ||
                check_index(c, line, num->col, vt, ix, num))
                return c->loc_pending = 0, -1;
            a->ixtype = (unsigned char)(1 + vt);
            a->ixloc = (unsigned char)vloc;
            a->index = (int)ix;
        }
        *ip = i + 4;
        return 0;
    }
    /* everything else is letters + digits: C00000, B000 ... P0010, or a
     * letter prefix the subset does not have (LB000, PX001, EC00000) */
    int al = alpha_len(k->s, k->len);
    if (al == k->len && i + 3 < n && t[i + 1].kind == EMU_TOK_PUNCT && t[i + 1].s[0] == '[') {
        /* array form X[var]: the element index is held in a variable */
        int vt, aloc = 0;
        if (!var_kind(k->s, al, &vt, &aloc)) {
            unsup(c, line, k->col, "variable", k->s, k->len);
            return -1;
        }
        if (aloc && !c->prof->expanded) {
            err(c, line, k->col, "local variable '%.*s[...]' needs the expanded language level "
                "(DX100 and later, not %s)", k->len, k->s, c->prof->name);
            return -1;
        }
        const emu_tok_t *ixt = &t[i + 2];
        int xl = ixt->kind == EMU_TOK_WORD ? alpha_len(ixt->s, ixt->len) : 0;
        int xt, xloc = 0;
        if (!var_kind(ixt->s, xl, &xt, &xloc))
            xt = -1;
        long ix;
        if (xt != EMU_V_B && xt != EMU_V_I && xt != EMU_V_D) {
            if (xl > 0 && is_other_var(ixt->s, xl))
                unsup(c, line, ixt->col, "variable", ixt->s, ixt->len);
            else
                err(c, line, ixt->col, "array index must be a B, I or D variable");
            return -1;
        }
        c->loc_pending = xloc;
        if (!all_digits(ixt->s + xl, ixt->len - xl) ||
            parse_int(ixt->s + xl, ixt->len - xl, &ix) ||
            check_index(c, line, ixt->col, xt, ix, ixt))
            return c->loc_pending = 0, -1;
        if (t[i + 3].kind != EMU_TOK_PUNCT || t[i + 3].s[0] != ']') {
            err(c, line, t[i + 3].col, "expected ']'");
            return -1;
        }
        if (!(allowed & (vt == EMU_V_P ? A_VAR | A_POS : A_VAR))) {
            err(c, line, k->col, "a variable is not allowed here");
            return -1;
        }
        a->kind = EMU_ARG_VAR;
        a->vtype = (unsigned char)vt;
        a->loc = (unsigned char)aloc;
        a->ixtype = (unsigned char)(1 + xt);
        a->ixloc = (unsigned char)xloc;
        a->index = (int)ix;
        *ip = i + 4;
        return 0;
    }
    if (al == 0 || al == k->len || !all_digits(k->s + al, k->len - al)) {
        err(c, line, k->col, "unknown operand '%.*s'", k->len, k->s);
        return -1;
    }
    /* C points: 5 digits in exports, 3 in legacy files (doc/jbi-format.md) */
    int nd = k->len - al;
    long ix;
    parse_int(k->s + al, nd, &ix);
    if (al == 1 && k->s[0] == 'C') {
        if (nd != 5 && nd != 3) {
            err(c, line, k->col, "position '%.*s' needs 5 digits (C00000)", k->len, k->s);
            return -1;
        }
        if (!(allowed & A_POS)) {
            err(c, line, k->col, "a position is not allowed here");
            return -1;
        }
        if (ix >= EMU_MAX_CPOS) {
            err(c, line, k->col, "%.*s is outside C00000..C%05d", k->len, k->s, EMU_MAX_CPOS - 1);
            return -1;
        }
        a->kind = EMU_ARG_POS;
        a->index = (int)ix;
        *ip = i + 1;
        return 0;
    }
    /* global variables: 3 digits (B000), P with 3 to 5 (doc/jbi-format.md: the
     * digit count follows the number of P variables of the controller) */
    int vt, vloc = 0;
    if (!var_kind(k->s, al, &vt, &vloc)) {
        if (is_other_var(k->s, al))
            unsup(c, line, k->col, "variable", k->s, k->len);
        else
            err(c, line, k->col, "unknown operand '%.*s'", k->len, k->s);
        return -1;
    }
    if (vt == EMU_V_P ? (nd < 3 || nd > 5) : (nd < 3 || nd > 4)) {
        err(c, line, k->col, "variable '%.*s' needs %s digits", k->len, k->s,
            vt == EMU_V_P ? "3 to 5" : "3");
        return -1;
    }
    if (!(allowed & (vt == EMU_V_P ? A_VAR | A_POS : A_VAR))) {
        err(c, line, k->col, "%.*s is not allowed here", k->len, k->s);
        return -1;
    }
    c->loc_pending = vloc;
    if (check_index(c, line, k->col, vt, ix, k))
        return -1;
    a->kind = EMU_ARG_VAR;
    a->vtype = (unsigned char)vt;
    a->loc = (unsigned char)vloc;
    a->index = (int)ix;
    *ip = i + 1;
    return 0;
}

/* The NX100 subset has only the simple IF of JUMP/CALL/RET/PAUSE: one
 * comparison, no AND/OR. IFEXPRESS and friends (YRC1000) are refused by
 * name. Types must agree at load time: a signal compares with ON/OFF, a
 * string with a string, numbers with numbers; P variables do not compare. */
/* cond -> IF operand cmp operand ; for JUMP, CALL, RET, PAUSE. */
static int expr_compile(pctx_t *c, int line, const char *s, int len, int col,
                        emu_insn_t *in, const char *what);

/* The rest of the current line from token k on (for expressions). */
static int rest_len(const pctx_t *c, const emu_tok_t *k)
{
    return (int)(c->ls + c->llen - k->s);
}

static int condition(pctx_t *c, int line, const emu_tok_t *t, int n, int *ip, emu_insn_t *in)
{
    emu_cond_t *cd = &in->cond;
    int i = *ip;
    cd->cmp = EMU_CMP_NONE;
    if (i >= n)
        return 0;
    if (emu_lex_is(&t[i], "IFEXPRESS")) {
        /* IFEXPRESS expr (YRC1000 exports): the expression runs to the line end */
        if (!c->prof->expanded) {
            err(c, line, t[i].col, "IFEXPRESS needs the expanded language level (DX100 and "
                "later, not %s)", c->prof->name);
            return -1;
        }
        if (i + 1 >= n) {
            err(c, line, t[i].col, "IFEXPRESS needs an expression");
            return -1;
        }
        if (expr_compile(c, line, t[i + 1].s, rest_len(c, &t[i + 1]), t[i + 1].col, in,
                         "IFEXPRESS"))
            return -1;
        *ip = n;
        return 0;
    }
    if (!emu_lex_is(&t[i], "IF")) {
        if (t[i].kind == EMU_TOK_WORD && t[i].len > 2 && memcmp(t[i].s, "IF", 2) == 0)
            unsup(c, line, t[i].col, "condition", t[i].s, t[i].len);   /* IFEXPRESS */
        else
            err(c, line, t[i].col, "unexpected '%.*s'", t[i].len, t[i].s);
        return -1;
    }
    i++;
    if (operand(c, line, t, n, &i, A_VAR | A_IO, &cd->lhs))
        return -1;
    if (cd->lhs.vtype == EMU_V_P && cd->lhs.kind == EMU_ARG_VAR) {
        err(c, line, t[*ip + 1].col, "a P variable cannot be compared");
        return -1;
    }
    if (i >= n || t[i].kind != EMU_TOK_CMP) {
        err(c, line, i < n ? t[i].col : t[n - 1].col + t[n - 1].len,
            "expected a comparison (=, <>, <, >, <=, >=)");
        return -1;
    }
    cd->cmp = t[i].cmp;
    int opcol = t[i].col;
    i++;
    int lbit = cd->lhs.kind == EMU_ARG_IO && cd->lhs.vtype != EMU_IO_IG &&
               cd->lhs.vtype != EMU_IO_OG;
    int rhs_ok = lbit ? A_ONOFF : A_NUM | A_VAR | A_STR;
    if (operand(c, line, t, n, &i, rhs_ok, &cd->rhs))
        return -1;
    if (lbit && cd->cmp != EMU_CMP_EQ && cd->cmp != EMU_CMP_NE) {
        err(c, line, opcol, "a signal compares only with = or <>");
        return -1;
    }
    int lhs_s = cd->lhs.kind == EMU_ARG_VAR && cd->lhs.vtype == EMU_V_S;
    int rhs_s = cd->rhs.kind == EMU_ARG_STR ||
                (cd->rhs.kind == EMU_ARG_VAR && cd->rhs.vtype == EMU_V_S);
    if (cd->rhs.kind == EMU_ARG_VAR && cd->rhs.vtype == EMU_V_P) {
        err(c, line, opcol, "a P variable cannot be compared");
        return -1;
    }
    if (cd->lhs.kind == EMU_ARG_VAR && lhs_s != rhs_s) {
        err(c, line, opcol, "a string compares only with a string");
        return -1;
    }
    if (lhs_s && cd->cmp != EMU_CMP_EQ && cd->cmp != EMU_CMP_NE) {
        err(c, line, opcol, "a string compares only with = or <>");
        return -1;
    }
    *ip = i;
    return 0;
}

/* ==== expressions ==== */

/* EXPRESS (SET I055  EXPRESS I051 * 100), IFTHENEXP/ELSEIFEXP/WHILEEXP
 * (IG#(75)<>LB000 ANDEXP LB000=1), the ANDIF/ORIF chains of IFTHEN
 * (LD000>LD004 ORIF LD000<LD005) and IFEXPRESS on JUMP/CALL/RET/PAUSE/
 * PULSE share one grammar, compiled to postfix nodes in the job:
 *   or   -> and { (OREXP|ORIF) and }
 *   and  -> cmp { (ANDEXP|ANDIF) cmp }
 *   cmp  -> sum [ (= <> < > <= >=) sum ]
 *   sum  -> prod { (+|-) prod }
 *   prod -> unary { (*|/) unary }
 *   unary-> - unary | ( or ) | operand
 * AND binds tighter than OR, as in the exports' use of them; the manuals'
 * own precedence is not published. A comparison is 1 or 0. */

#define XTOK_MAX 96

/* Split an expression into tokens; + - * / are operators, a '-' where an
 * operand is expected and before a digit is a sign. Returns the count or
 * -1 with *bad set (1-based within s). */
static int xlex(const char *s, int len, emu_tok_t *t, int max, int *bad)
{
    int n = 0, i = 0;
    while (i < len) {
        char ch = s[i];
        if (ch == ' ' || ch == '\t') {
            i++;
            continue;
        }
        if (ch == '/' && i + 1 < len && s[i + 1] == '/' && i > 0 && s[i - 1] == ' ')
            break;                                  /* inline comment */
        if (n >= max) {
            *bad = i + 1;
            return -1;
        }
        emu_tok_t *k = &t[n];
        k->col = i + 1;
        k->cmp = EMU_CMP_NONE;
        int after_operand = n > 0 && (t[n - 1].kind == EMU_TOK_WORD ||
                                      (t[n - 1].kind == EMU_TOK_PUNCT &&
                                       (t[n - 1].s[0] == ')' || t[n - 1].s[0] == ']')));
        int wordc = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '#' || ch == '$' || ch == '.';
        if (wordc || (ch == '-' && !after_operand && i + 1 < len && s[i + 1] >= '0' && s[i + 1] <= '9')) {
            int j = i + 1;
            while (j < len && ((s[j] >= 'A' && s[j] <= 'Z') || (s[j] >= 'a' && s[j] <= 'z') ||
                               (s[j] >= '0' && s[j] <= '9') || s[j] == '_' || s[j] == '#' ||
                               s[j] == '$' || s[j] == '.'))
                j++;
            k->kind = EMU_TOK_WORD;
            k->s = s + i;
            k->len = j - i;
            i = j;
        } else if (ch == '=' || ch == '<' || ch == '>') {
            k->kind = EMU_TOK_CMP;
            k->s = s + i;
            k->len = 1;
            if (ch == '=')
                k->cmp = EMU_CMP_EQ;
            else if (ch == '<' && i + 1 < len && s[i + 1] == '>')
                k->cmp = EMU_CMP_NE, k->len = 2;
            else if (ch == '<' && i + 1 < len && s[i + 1] == '=')
                k->cmp = EMU_CMP_LE, k->len = 2;
            else if (ch == '>' && i + 1 < len && s[i + 1] == '=')
                k->cmp = EMU_CMP_GE, k->len = 2;
            else
                k->cmp = ch == '<' ? EMU_CMP_LT : EMU_CMP_GT;
            i += k->len;
        } else if (strchr("()[]+-*/", ch) && ch) {
            k->kind = EMU_TOK_PUNCT;
            k->s = s + i;
            k->len = 1;
            i++;
        } else if (ch == '"') {
            *bad = i + 1;
            return -2;                              /* [a string] */
        } else {
            *bad = i + 1;
            return -1;
        }
        n++;
    }
    return n;
}

typedef struct {
    pctx_t *c;
    int line;
    const emu_tok_t *t;
    int n, i;
    int depth, maxdepth;    /* evaluation stack */
    int bad;                /* an error was reported */
} xparse_t;

/* Append a node to the job's expression table. */
static int xemit(xparse_t *x, int op, int cmp, const emu_arg_t *a)
{
    emu_job_t *j = x->c->job;
    if (j->nxn >= j->capxn) {
        int cap = j->capxn ? j->capxn * 2 : 64;
        emu_xnode_t *nx = realloc(j->xn, (size_t)cap * sizeof *nx);
        if (!nx) {
            err(x->c, x->line, 1, "out of memory");
            x->bad = 1;
            return -1;
        }
        j->xn = nx;
        j->capxn = cap;
    }
    emu_xnode_t *e = &j->xn[j->nxn++];
    memset(e, 0, sizeof *e);
    e->op = (unsigned char)op;
    e->cmp = (unsigned char)cmp;
    if (a)
        e->a = *a;
    if (op == EMU_X_ARG) {
        if (++x->depth > x->maxdepth)
            x->maxdepth = x->depth;
    } else if (op != EMU_X_NEG) {
        x->depth--;
    }
    return 0;
}

static int xor_(xparse_t *x);

/* 1 when t[i] is the punctuation character ch. */
static int xpunct(const xparse_t *x, char ch)
{
    return x->i < x->n && x->t[x->i].kind == EMU_TOK_PUNCT && x->t[x->i].s[0] == ch;
}

/* unary -> - unary | ( or ) | operand */
static int xunary(xparse_t *x)
{
    if (x->i >= x->n) {
        int col = x->n ? x->t[x->n - 1].col + x->t[x->n - 1].len : 1;
        err(x->c, x->line, col, "expression ends where an operand is expected");
        return x->bad = 1, -1;
    }
    if (xpunct(x, '-')) {
        x->i++;
        if (xunary(x))
            return -1;
        return xemit(x, EMU_X_NEG, 0, NULL);
    }
    if (xpunct(x, '(')) {
        int col = x->t[x->i].col;
        x->i++;
        if (xor_(x))
            return -1;
        if (!xpunct(x, ')')) {
            err(x->c, x->line, col, "'(' without ')' in the expression");
            return x->bad = 1, -1;
        }
        x->i++;
        return 0;
    }
    emu_arg_t a;
    int col = x->t[x->i].col;
    if (operand(x->c, x->line, x->t, x->n, &x->i, A_NUM | A_VAR | A_IO | A_ONOFF, &a))
        return x->bad = 1, -1;
    if (a.kind == EMU_ARG_VAR && (a.vtype == EMU_V_P || a.vtype == EMU_V_S)) {
        err(x->c, x->line, col, "%s variable in an expression (numbers only)",
            a.vtype == EMU_V_P ? "a P" : "an S");
        return x->bad = 1, -1;
    }
    return xemit(x, EMU_X_ARG, 0, &a);
}

/* prod -> unary { (*|/) unary } */
static int xprod(xparse_t *x)
{
    if (xunary(x))
        return -1;
    while (xpunct(x, '*') || xpunct(x, '/')) {
        int op = x->t[x->i].s[0] == '*' ? EMU_X_MUL : EMU_X_DIV;
        x->i++;
        if (xunary(x) || xemit(x, op, 0, NULL))
            return -1;
    }
    return 0;
}

/* sum -> prod { (+|-) prod } */
static int xsum(xparse_t *x)
{
    if (xprod(x))
        return -1;
    while (xpunct(x, '+') || xpunct(x, '-')) {
        int op = x->t[x->i].s[0] == '+' ? EMU_X_ADD : EMU_X_SUB;
        x->i++;
        if (xprod(x) || xemit(x, op, 0, NULL))
            return -1;
    }
    return 0;
}

/* cmp -> sum [ cmp sum ] */
static int xcmp(xparse_t *x)
{
    if (xsum(x))
        return -1;
    if (x->i < x->n && x->t[x->i].kind == EMU_TOK_CMP) {
        int cmp = x->t[x->i].cmp;
        x->i++;
        if (xsum(x) || xemit(x, EMU_X_CMP, cmp, NULL))
            return -1;
    }
    return 0;
}

/* 1 when t[i] is one of the two connective words. */
static int xword(const xparse_t *x, const char *a, const char *b)
{
    return x->i < x->n && x->t[x->i].kind == EMU_TOK_WORD &&
           (emu_lex_is(&x->t[x->i], a) || emu_lex_is(&x->t[x->i], b));
}

/* and -> cmp { (ANDEXP|ANDIF) cmp } */
static int xand(xparse_t *x)
{
    if (xcmp(x))
        return -1;
    while (xword(x, "ANDEXP", "ANDIF")) {
        x->i++;
        if (xcmp(x) || xemit(x, EMU_X_AND, 0, NULL))
            return -1;
    }
    return 0;
}

/* or -> and { (OREXP|ORIF) and } */
static int xor_(xparse_t *x)
{
    if (xand(x))
        return -1;
    while (xword(x, "OREXP", "ORIF")) {
        x->i++;
        if (xand(x) || xemit(x, EMU_X_OR, 0, NULL))
            return -1;
    }
    return 0;
}

/* Compile the expression in s[0..len) (column col of the line) into
 * in->x / in->nx. what names the construct in messages. */
static int expr_compile(pctx_t *c, int line, const char *s, int len, int col,
                        emu_insn_t *in, const char *what)
{
    emu_tok_t t[XTOK_MAX];
    int bad = 0;
    int n = xlex(s, len, t, XTOK_MAX, &bad);
    if (n == -2) {
        err(c, line, col + bad - 1, "a string in %s (numbers only)", what);
        return -1;
    }
    if (n < 0) {
        err(c, line, col + bad - 1, "cannot read %s here", what);
        return -1;
    }
    for (int k = 0; k < n; k++)
        t[k].col += col - 1;
    if (n == 0) {
        err(c, line, col, "%s needs an expression", what);
        return -1;
    }
    xparse_t x = { c, line, t, n, 0, 0, 0, 0 };
    in->x = c->job->nxn;
    if (xor_(&x))
        return -1;
    if (x.i < n) {
        err(c, line, t[x.i].col, "unexpected '%.*s' in %s", t[x.i].len, t[x.i].s, what);
        return -1;
    }
    if (x.maxdepth > EMU_XSTACK) {
        err(c, line, col, "%s is nested deeper than %d", what, EMU_XSTACK);
        return -1;
    }
    in->nx = c->job->nxn - in->x;
    return 0;
}

/* tag -> NAME=value ; returns 1 with name/value, 0 when t[i] is not a tag. */
static int tag_at(const emu_tok_t *t, int n, int i)
{
    return i + 2 < n && t[i].kind == EMU_TOK_WORD && t[i + 1].kind == EMU_TOK_CMP &&
           t[i + 1].cmp == EMU_CMP_EQ && t[i + 2].kind == EMU_TOK_WORD;
}

/* Tag ranges are doc/jbi-format.md#instructions: VJ 0.01-100,
 * PL 0-8, ACC/DEC 20-100, T 0.01-655.35. A tag given by a variable
 * (T=LI005) names the variable as unsupported. */
/* Read the value of tag t[i] (NAME=value) within [lo, hi] with the given
 * number format in messages. */
static int tag_value(pctx_t *c, int line, const emu_tok_t *t, int i, double lo, double hi,
                     int integer, double *out)
{
    const emu_tok_t *v = &t[i + 2];
    double x;
    long li;
    if (integer ? parse_int(v->s, v->len, &li) : parse_num(v->s, v->len, &x)) {
        int al = alpha_len(v->s, v->len);
        if (al > 0 && (is_other_var(v->s, al) || vtype_of(v->s, al) >= 0))
            unsup(c, line, v->col, "variable", v->s, v->len);    /* T=LI005 */
        else
            err(c, line, v->col, "%.*s= needs a%s number, found '%.*s'", t[i].len, t[i].s,
                integer ? "n integer" : "", v->len, v->s);
        return -1;
    }
    if (integer)
        x = (double)li;
    if (!(x >= lo - 1e-9 && x <= hi + 1e-9)) {
        if (integer)
            err(c, line, v->col, "%.*s=%.*s is outside %.0f..%.0f", t[i].len, t[i].s, v->len,
                v->s, lo, hi);
        else
            err(c, line, v->col, "%.*s=%.*s is outside %.2f..%.2f", t[i].len, t[i].s, v->len,
                v->s, lo, hi);
        return -1;
    }
    *out = x;
    return 0;
}

/* ==== instructions ==== */

/* The instruction subset of doc/jbi-format.md plus MUL and DIV; every other
 * mnemonic is "unsupported instruction". Comments and labels are not in
 * the table: they are recognised by their first character. */
typedef struct { char name[12]; int op; } opname_t;
static const opname_t opnames[] = {
    { "NOP", EMU_OP_NOP }, { "END", EMU_OP_END }, { "MOVJ", EMU_OP_MOVJ },
    { "MOVL", EMU_OP_MOVL }, { "MOVC", EMU_OP_MOVC }, { "DOUT", EMU_OP_DOUT },
    { "PULSE", EMU_OP_PULSE }, { "WAIT", EMU_OP_WAIT }, { "TIMER", EMU_OP_TIMER },
    { "JUMP", EMU_OP_JUMP }, { "CALL", EMU_OP_CALL }, { "RET", EMU_OP_RET },
    { "PAUSE", EMU_OP_PAUSE }, { "MSG", EMU_OP_MSG }, { "SET", EMU_OP_SET },
    { "ADD", EMU_OP_ADD }, { "SUB", EMU_OP_SUB }, { "MUL", EMU_OP_MUL },
    { "DIV", EMU_OP_DIV }, { "INC", EMU_OP_INC }, { "DEC", EMU_OP_DEC },
    { "SFTON", EMU_OP_SFTON }, { "SFTOF", EMU_OP_SFTOF },
    { "IFTHEN", EMU_OP_IFTHEN }, { "IFTHENEXP", EMU_OP_IFTHEN }, { "ELSEIF", EMU_OP_ELSEIF },
    { "ELSEIFEXP", EMU_OP_ELSEIF }, { "ELSE", EMU_OP_ELSE }, { "ENDIF", EMU_OP_ENDIF },
    { "WHILEEXP", EMU_OP_WHILE }, { "ENDWHILE", EMU_OP_ENDWHILE }, { "FOR", EMU_OP_FOR },
    { "NEXT", EMU_OP_NEXT }, { "SETE", EMU_OP_SETE }, { "GETE", EMU_OP_GETE },
    { "SETREG", EMU_OP_SETREG }, { "GETREG", EMU_OP_GETREG }, { "SETUALM", EMU_OP_SETUALM },
    { "TSYNC", EMU_OP_NOTMOD }, { "SKILLSND", EMU_OP_NOTMOD }, { "SPEED", EMU_OP_SPEED },
    { "GETARG", EMU_OP_GETARG }, { "IMOV", EMU_OP_IMOV },
    { "PSTART", EMU_OP_CALL }, { "PWAIT", EMU_OP_NOTMOD }, { "GETS", EMU_OP_GETS },
    { "CNVRT", EMU_OP_CNVRT }, { "GETTOOL", EMU_OP_GETTOOL }, { "SETTOOL", EMU_OP_SETTOOL },
    { "MSHIFT", EMU_OP_MSHIFT }, { "DIN", EMU_OP_DIN }, { "AOUT", EMU_OP_NOTMOD },
    { "SMOVJ", EMU_OP_MOVJ }, { "SMOVL", EMU_OP_MOVL }, { "SMOVC", EMU_OP_MOVC },
    /* application instructions: loaded, not modelled (arc welding, weaving,
     * arc tracking, cutting, tool on/off) */
    { "ARCON", EMU_OP_NOTMOD }, { "ARCOF", EMU_OP_NOTMOD }, { "ARCSET", EMU_OP_NOTMOD },
    { "WVON", EMU_OP_NOTMOD }, { "WVOF", EMU_OP_NOTMOD }, { "COMARCON", EMU_OP_NOTMOD },
    { "COMARCOF", EMU_OP_NOTMOD }, { "FORMCUT", EMU_OP_NOTMOD }, { "TOOLON", EMU_OP_NOTMOD },
    { "TOOLOF", EMU_OP_NOTMOD }, { "MRESET", EMU_OP_NOTMOD },
};

const char *emu_job_op_name(int op)
{
    switch (op) {
    case EMU_OP_COMMENT: return "'";
    case EMU_OP_LABEL: return "*";
    default: break;
    }
    for (size_t i = 0; i < sizeof opnames / sizeof opnames[0]; i++)
        if (opnames[i].op == op)
            return opnames[i].name;
    return "?";
}

/* What remains after a complete instruction tells which feature the job
 * uses: "+MOVJ" is a coordinated move of a second group, "EC00000" or
 * "BP001" a station or base axis, a bare word (NWAIT, UNTIL) a move tag;
 * each is named so the user sees why the job is outside the subset. */
/* Report tokens left over after a complete instruction. */
static int trailing(pctx_t *c, int line, const emu_tok_t *t, int n, int i)
{
    if (i >= n)
        return 0;
    int al = t[i].kind == EMU_TOK_WORD ? alpha_len(t[i].s, t[i].len) : 0;
    if (t[i].kind == EMU_TOK_WORD && t[i].s[0] == '+')
        unsup(c, line, t[i].col, "coordinated motion", t[i].s, t[i].len);
    else if (al > 0 && al < t[i].len && all_digits(t[i].s + al, t[i].len - al))
        unsup(c, line, t[i].col, "operand", t[i].s, t[i].len);     /* EC00000, BP001 */
    else if (al > 0) {
        /* T=1.00 T=2.00: the second is a repeat, not an unknown tag */
        for (int k = 0; k < i; k++)
            if (t[k].kind == EMU_TOK_WORD && t[k].len == t[i].len &&
                memcmp(t[k].s, t[i].s, (size_t)t[i].len) == 0) {
                err(c, line, t[i].col, "tag '%.*s' given twice", t[i].len, t[i].s);
                return -1;
            }
        unsup(c, line, t[i].col, "tag", t[i].s, t[i].len);
    } else {
        err(c, line, t[i].col, "unexpected '%.*s'", t[i].len, t[i].s);
    }
    return -1;
}

/* move -> MOVJ pos VJ=f [PL=n] [ACC=n] [DEC=n]
 *       | MOVL pos (V=f | VR=f) [PL=n] [ACC=n] [DEC=n]
 *       | MOVC pos V=f [PL=n] [ACC=n] [DEC=n] [FPT] */
static int parse_move(pctx_t *c, int line, const emu_tok_t *t, int n, emu_insn_t *in)
{
    int i = 1;
    if (t[0].s[0] == 'S') {
        /* SMOVL: the robot's move synchronised with a station's (twin
         * synchronous control) */
        if (!c->prof->expanded) {
            unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
            return -1;
        }
        notmod(c, line, t[0].col, "SMOV", "%.*s (synchronisation with a station); it runs as "
               "%.*s", t[0].len, t[0].s, t[0].len - 1, t[0].s + 1);
    }
    if (operand(c, line, t, n, &i, A_POS, &in->a[0]))
        return -1;
    int have_speed = 0;
    /* base and station axes of the same group: BC/EC points, BP/EX variables */
    while (i < n && t[i].kind == EMU_TOK_WORD && !tag_at(t, n, i)) {
        int al = alpha_len(t[i].s, t[i].len);
        int aux = al == 2 && all_digits(t[i].s + 2, t[i].len - 2) &&
                  (memcmp(t[i].s, "EC", 2) == 0 || memcmp(t[i].s, "BC", 2) == 0 ||
                   memcmp(t[i].s, "EX", 2) == 0 || memcmp(t[i].s, "BP", 2) == 0);
        if (!aux || !c->prof->expanded)
            break;                                  /* [NX100: refused as before] */
        notmod(c, line, t[i].col, "aux-axes", "base and station axes (%.*s); the line is timed "
               "by the robot's move alone", t[i].len, t[i].s);
        i++;
    }
    while (i < n) {
        double v;
        if (t[i].kind == EMU_TOK_WORD && t[i].s[0] == '+' && t[i].len > 1 && c->prof->expanded) {
            /* +MOVJ ...: the next group's part of a coordinated move */
            notmod(c, line, t[i].col, "coordinated", "'%.*s' (the second group's part of a "
                   "coordinated move); the line runs the first group's move", t[i].len, t[i].s);
            break;
        }
        if (tag_at(t, n, i)) {
            const emu_tok_t *k = &t[i];
            if (emu_lex_is(k, "VJ") && in->op == EMU_OP_MOVJ) {
                if (tag_value(c, line, t, i, 0.01, 100.0, 0, &in->speed))
                    return -1;
                have_speed = 1;
            } else if (emu_lex_is(k, "V") && in->op != EMU_OP_MOVJ) {
                if (tag_value(c, line, t, i, 0.1, 1500.0, 0, &in->speed))
                    return -1;
                have_speed = 1;
            } else if (emu_lex_is(k, "VR") && in->op != EMU_OP_MOVJ) {
                if (tag_value(c, line, t, i, 0.1, 180.0, 0, &in->speed))
                    return -1;
                in->speed_vr = 1;
                have_speed = 1;
            } else if (emu_lex_is(k, "PL")) {
                if (tag_value(c, line, t, i, 0, 8, 1, &v))
                    return -1;
                in->pl = (int)v;
            } else if (emu_lex_is(k, "ACC")) {
                if (tag_value(c, line, t, i, 20, 100, 1, &v))
                    return -1;
                in->acc = (int)v;
            } else if (emu_lex_is(k, "DEC")) {
                if (tag_value(c, line, t, i, 20, 100, 1, &v))
                    return -1;
                in->dec = (int)v;
            } else if (emu_lex_is(k, "VJ") || emu_lex_is(k, "V") || emu_lex_is(k, "VR")) {
                err(c, line, k->col, "%s takes %s, not %.*s=", emu_job_op_name(in->op),
                    in->op == EMU_OP_MOVJ ? "VJ=" : "V= or VR=", k->len, k->s);
                return -1;
            } else {
                return trailing(c, line, t, n, i);
            }
            i += 3;
        } else if (in->op == EMU_OP_MOVC && emu_lex_is(&t[i], "FPT")) {
            in->fpt = 1;
            i++;
        } else {
            return trailing(c, line, t, n, i);
        }
    }
    if (!have_speed && c->prof->expanded) {
        in->speed = -1.0;                           /* [the last SPEED applies] */
        return 0;
    }
    if (!have_speed) {
        err(c, line, t[0].col, "%s needs a speed (%s)", emu_job_op_name(in->op),
            in->op == EMU_OP_MOVJ ? "VJ=" : "V=");
        return -1;
    }
    return 0;
}

/* T= is the WAIT timeout, the PULSE length or the TIMER time; the same
 * range applies to all three (doc/jbi-format.md TIMER). */
/* Optional T= tag at t[*ip] within 0.01..655.35. */
static int opt_time(pctx_t *c, int line, const emu_tok_t *t, int n, int *ip, emu_insn_t *in)
{
    if (*ip < n && tag_at(t, n, *ip) && emu_lex_is(&t[*ip], "T")) {
        if (tag_value(c, line, t, *ip, 0.01, c->prof->timer_max, 0, &in->t))
            return -1;
        /* the controller stores 2 decimals (3 on FS100 and YRC1000micro) */
        const emu_tok_t *v = &t[*ip + 2];
        const char *dot = memchr(v->s, '.', (size_t)v->len);
        int dec = dot ? v->len - (int)(dot - v->s) - 1 : 0;
        if (dec > c->prof->timer_decimals) {
            err(c, line, v->col, "T=%.*s has %d decimals (%s stores %d)", v->len, v->s, dec,
                c->prof->name, c->prof->timer_decimals);
            return -1;
        }
        *ip += 3;
    }
    return 0;
}

/* Type class of an arithmetic operand: 0 number, 1 string, 2 position. */
static int aclass(const emu_arg_t *a)
{
    if (a->kind == EMU_ARG_STR || (a->kind == EMU_ARG_VAR && a->vtype == EMU_V_S))
        return 1;
    if (a->kind == EMU_ARG_VAR && a->vtype == EMU_V_P)
        return 2;
    return 0;
}

/* Type rules of the arithmetic (doc/jbi-format.md): the destination decides.
 * Numbers take numbers (B/I/D/R or a constant), S takes only SET with a
 * string, P takes SET/ADD/SUB of a P (element-wise) and MUL/DIV by a
 * number. Constants are range-checked for their destination here; values
 * computed at run time are checked by the VM (alarm A_RANGE). */
/* arith -> SET dst src | ADD dst src | SUB | MUL | DIV | INC dst | DEC dst */
static int parse_arith(pctx_t *c, int line, const emu_tok_t *t, int n, emu_insn_t *in)
{
    int i = 1;
    if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
        return -1;
    int dc = aclass(&in->a[0]);
    int dcol = t[1].col;
    if (in->op == EMU_OP_INC || in->op == EMU_OP_DEC) {
        if (in->a[0].vtype > EMU_V_D) {
            err(c, line, dcol, "%s works on B, I and D variables", emu_job_op_name(in->op));
            return -1;
        }
        return trailing(c, line, t, n, i);
    }
    int scol = i < n ? t[i].col : dcol;
    if (in->op == EMU_OP_SET && i < n && emu_lex_is(&t[i], "EXPRESS")) {
        /* set -> SET dst EXPRESS expr (YRC1000 exports; the expanded level) */
        if (!c->prof->expanded) {
            err(c, line, t[i].col, "EXPRESS arithmetic in SET needs the expanded language level "
                "(DX100 and later, not %s)", c->prof->name);
            return -1;
        }
        if (dc != 0) {
            err(c, line, dcol, "SET ... EXPRESS needs a B, I, D or R destination");
            return -1;
        }
        if (i + 1 >= n) {
            err(c, line, t[i].col, "EXPRESS needs an expression");
            return -1;
        }
        in->op = EMU_OP_SETX;
        return expr_compile(c, line, t[i + 1].s, rest_len(c, &t[i + 1]), t[i + 1].col, in,
                            "EXPRESS");
    }
    if (operand(c, line, t, n, &i, A_NUM | A_STR | A_VAR, &in->a[1]))
        return -1;
    int sc = aclass(&in->a[1]);
    const char *op = emu_job_op_name(in->op);
    if (dc == 1 && (in->op != EMU_OP_SET || sc != 1)) {
        err(c, line, scol, "an S variable takes only SET with a string");
        return -1;
    }
    if (dc == 0 && sc != 0) {
        err(c, line, scol, "%s of a number needs a number", op);
        return -1;
    }
    if (dc == 2 && (in->op == EMU_OP_SET || in->op == EMU_OP_ADD || in->op == EMU_OP_SUB) &&
        sc != 2) {
        err(c, line, scol, "%s of a P variable needs a P variable", op);
        return -1;
    }
    if (dc == 2 && (in->op == EMU_OP_MUL || in->op == EMU_OP_DIV) && sc != 0) {
        err(c, line, scol, "%s of a P variable needs a number", op);
        return -1;
    }
    if (in->op == EMU_OP_DIV && in->a[1].kind == EMU_ARG_NUM && in->a[1].num == 0.0) {
        err(c, line, scol, "division by zero");
        return -1;
    }
    if (in->op == EMU_OP_SET && in->a[1].kind == EMU_ARG_NUM && in->a[0].ixtype == 0) {
        double v = in->a[1].num;
        static const double lo[] = { 0, -32768, -2147483648.0 };
        static const double hi[] = { 255, 32767, 2147483647.0 };
        int vt = in->a[0].vtype;
        if (vt <= EMU_V_D && (v < lo[vt] || v > hi[vt] || v != (double)(long long)v)) {
            err(c, line, scol, "%.*s does not fit a %s variable", t[i - 1].len, t[i - 1].s,
                vletters[vt]);
            return -1;
        }
    }
    return trailing(c, line, t, n, i);
}

/* "TL#(n)" or "UF#(n)" at t[*ip] with n in 0..max; the number or -1. */
static int frame_no(pctx_t *c, int line, const emu_tok_t *t, int n, int *ip, const char *kw,
                    int max)
{
    int i = *ip;
    long r;
    if (!(i + 3 < n && emu_lex_is(&t[i], kw) && t[i + 1].s[0] == '(' &&
          parse_int(t[i + 2].s, t[i + 2].len, &r) == 0 && t[i + 3].s[0] == ')' && r >= 0 &&
          r <= max)) {
        err(c, line, i < n ? t[i].col : t[n - 1].col, "expected %s(n) with n 0..%d", kw, max);
        return -1;
    }
    *ip = i + 4;
    return (int)r;
}

/* The position-data instructions (HANDLING-TOOL-CALIBRATION, RoboDK):
 *   gets    -> GETS Pn $PX000 | $PX001      the robot now: pulses / base frame
 *   cnvrt   -> CNVRT dst src BF|RF|UF#(n) [TL#(n)]
 *   gettool -> GETTOOL Pn TL#(n) ; settool -> SETTOOL TL#(n) Pn
 *   mshift  -> MSHIFT dst BF|RF|TF p1 p2 */
static int parse_posdata(pctx_t *c, int line, const emu_tok_t *t, int n, emu_insn_t *in)
{
    int i = 1, op = in->op;
    in->target2 = -1;
    if (op == EMU_OP_SETTOOL) {
        int r = frame_no(c, line, t, n, &i, "TL#", c->prof->tool_max);
        if (r < 0)
            return -1;
        in->elem = r;
    }
    int pcol = i < n ? t[i].col : t[0].col;
    if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
        return -1;
    if (in->a[0].vtype != EMU_V_P) {
        err(c, line, pcol, "%s needs a P variable", emu_job_op_name(op));
        return -1;
    }
    if (op == EMU_OP_GETS) {
        if (i < n && (emu_lex_is(&t[i], "$PX000") || emu_lex_is(&t[i], "$PX001"))) {
            in->elem = emu_lex_is(&t[i], "$PX001");
            return trailing(c, line, t, n, i + 1);
        }
        err(c, line, i < n ? t[i].col : t[0].col, "system variable '%.*s' is not modelled "
            "(GETS reads $PX000, the pulses now, and $PX001, the base-frame position now)",
            i < n ? t[i].len : 0, i < n ? t[i].s : "");
        return -1;
    }
    if (op == EMU_OP_GETTOOL) {
        int r = frame_no(c, line, t, n, &i, "TL#", c->prof->tool_max);
        if (r < 0)
            return -1;
        in->elem = r;
        return trailing(c, line, t, n, i);
    }
    if (op == EMU_OP_SETTOOL)
        return trailing(c, line, t, n, i);
    if (op == EMU_OP_MSHIFT) {
        /* MSHIFT dst BF|RF|TF p1 p2: the shift amount from p1 to p2 */
        if (i < n && (emu_lex_is(&t[i], "BF") || emu_lex_is(&t[i], "RF")))
            in->elem = 0;
        else if (i < n && emu_lex_is(&t[i], "TF"))
            in->elem = 1;
        else {
            err(c, line, i < n ? t[i].col : t[0].col, "MSHIFT computes in BF, RF or TF (user "
                "frames are not modelled here)");
            return -1;
        }
        i++;
        for (int k = 1; k <= 2; k++) {
            int col = i < n ? t[i].col : t[0].col;
            emu_arg_t *a = k == 1 ? &in->a[1] : &in->cond.lhs;
            if (operand(c, line, t, n, &i, A_VAR, a))
                return -1;
            if (a->vtype != EMU_V_P) {
                err(c, line, col, "MSHIFT needs P variables");
                return -1;
            }
        }
        return trailing(c, line, t, n, i);
    }
    /* CNVRT dst src frame [TL#(n)] */
    int scol = i < n ? t[i].col : t[0].col;
    if (operand(c, line, t, n, &i, A_VAR, &in->a[1]))
        return -1;
    if (in->a[1].vtype != EMU_V_P) {
        err(c, line, scol, "CNVRT needs a P variable");
        return -1;
    }
    if (i < n && (emu_lex_is(&t[i], "BF") || emu_lex_is(&t[i], "RF"))) {
        in->elem = emu_lex_is(&t[i], "BF") ? EMU_POS_BASE : EMU_POS_ROBOT;
        i++;
    } else if (i < n && emu_lex_is(&t[i], "UF#")) {
        int r = frame_no(c, line, t, n, &i, "UF#", CELL_MAX_UFRAMES);
        if (r < 1) {
            if (r == 0)
                err(c, line, t[i - 2].col, "UF#(0): user frames are 1..%d", CELL_MAX_UFRAMES);
            return -1;
        }
        in->elem = EMU_POS_USER;
        in->cond.lhs.index = r;
    } else {
        err(c, line, i < n ? t[i].col : t[0].col, "CNVRT converts to BF, RF or UF#(n) (the tool "
            "frame is not modelled)");
        return -1;
    }
    if (i < n && emu_lex_is(&t[i], "TL#")) {
        int r = frame_no(c, line, t, n, &i, "TL#", c->prof->tool_max);
        if (r < 0)
            return -1;
        in->target2 = r;
    }
    return trailing(c, line, t, n, i);
}

/* insn -> MNEMONIC operands [tags] [IF cond] [//comment]
 * The line is tokenized once; the mnemonic selects the parser. On any
 * error the instruction is not stored (the job is refused anyway) and the
 * caller goes on with the next line so that every problem is found. */
/* One instruction line (not a comment or label) into in. */
static int parse_insn(pctx_t *c, const emu_lex_line_t *ln, const char *s, int len, int col0,
                      emu_insn_t *in)
{
    emu_tok_t t[EMU_MAX_TOKS];
    int bad;
    int line = ln->line;
    int n = emu_lex_tokens(s, len, t, EMU_MAX_TOKS, &bad);
    if (n < 0) {
        /* the lexer stops at an open string, a character no token takes,
         * or the token limit (the character there is then a word's) */
        const char *sc = s + bad - 1;
        int word = (*sc >= 'A' && *sc <= 'Z') || (*sc >= 'a' && *sc <= 'z') ||
                   (*sc >= '0' && *sc <= '9') || strchr("_#$.+-()[],*:'/=<>", *sc);
        if (bad >= 1 && bad <= len && *sc == '"')
            err(c, line, col0 + bad, "string not closed (a '\"' without its pair)");
        else if (bad >= 1 && bad <= len && !word && (unsigned char)*sc > ' ')
            err(c, line, col0 + bad, "character '%c' is not part of an INFORM instruction", *sc);
        else
            err(c, line, col0 + bad, "more than %d words on the line", EMU_MAX_TOKS);
        return -1;
    }
    for (int k = 0; k < n; k++)
        t[k].col += col0;
    if (n == 0) {
        err(c, line, col0 + 1, "empty instruction");
        return -1;
    }
    if (t[0].kind != EMU_TOK_WORD) {
        err(c, line, t[0].col, "expected an instruction, found '%.*s'", t[0].len, t[0].s);
        return -1;
    }
    int op = -1;
    for (size_t k = 0; k < sizeof opnames / sizeof opnames[0]; k++)
        if (emu_lex_is(&t[0], opnames[k].name))
            op = opnames[k].op;
    if (op < 0) {
        unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
        return -1;
    }
    in->op = (unsigned char)op;
    int i = 1;
    c->ls = ln->s;
    c->llen = ln->len;
    if (op >= EMU_OP_IFTHEN && op <= EMU_OP_SETX && !c->prof->expanded) {
        err(c, line, t[0].col, "%.*s needs the expanded language level (DX100 and later, not %s)",
            t[0].len, t[0].s, c->prof->name);
        return -1;
    }
    switch (op) {
    /* structured blocks: the tests compile to expressions; the block
     * structure is matched in finish_job */
    case EMU_OP_IFTHEN:
    case EMU_OP_ELSEIF:
    case EMU_OP_WHILE:
        c->blocks++;
        if (i >= n) {
            err(c, line, t[0].col, "%.*s needs a condition", t[0].len, t[0].s);
            return -1;
        }
        {
            char what[16];
            snprintf(what, sizeof what, "%.*s", t[0].len > 12 ? 12 : t[0].len, t[0].s);
            return expr_compile(c, line, t[1].s, rest_len(c, &t[1]), t[1].col, in, what);
        }
    case EMU_OP_ELSE:
    case EMU_OP_ENDIF:
    case EMU_OP_ENDWHILE:
        c->blocks++;
        return trailing(c, line, t, n, i);
    case EMU_OP_FOR:
        /* for -> FOR var (START=|=) a TO b [STEP=s] ; the loop variable is a
         * B/I/D variable; NEXT var adds the step and loops while var <= b
         * (var >= b for a negative step) */
        c->blocks++;
        if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
            return -1;
        if (in->a[0].vtype > EMU_V_D) {
            err(c, line, t[1].col, "FOR counts with a B, I or D variable");
            return -1;
        }
        if (i < n && emu_lex_is(&t[i], "START"))
            i++;
        if (!(i < n && t[i].kind == EMU_TOK_CMP && t[i].cmp == EMU_CMP_EQ)) {
            err(c, line, i < n ? t[i].col : t[n - 1].col, "FOR needs START= (FOR I000 START=1 "
                "TO 10)");
            return -1;
        }
        i++;
        if (operand(c, line, t, n, &i, A_NUM | A_VAR, &in->a[1]))
            return -1;
        if (!(i < n && emu_lex_is(&t[i], "TO"))) {
            err(c, line, i < n ? t[i].col : t[n - 1].col, "FOR needs TO");
            return -1;
        }
        i++;
        if (operand(c, line, t, n, &i, A_NUM | A_VAR, &in->cond.lhs))
            return -1;
        in->cond.rhs.kind = EMU_ARG_NUM;
        in->cond.rhs.num = 1;
        if (i + 2 < n && emu_lex_is(&t[i], "STEP") && t[i + 1].kind == EMU_TOK_CMP) {
            i += 2;
            if (operand(c, line, t, n, &i, A_NUM | A_VAR, &in->cond.rhs))
                return -1;
            if (in->cond.rhs.kind == EMU_ARG_NUM && in->cond.rhs.num == 0) {
                err(c, line, t[i - 1].col, "FOR STEP=0 never ends");
                return -1;
            }
        }
        for (int k = 1; k < 2; k++)
            if (in->a[k].kind == EMU_ARG_VAR && in->a[k].vtype > EMU_V_R) {
                err(c, line, t[1].col, "FOR bounds are numbers");
                return -1;
            }
        return trailing(c, line, t, n, i);
    case EMU_OP_NEXT:
        c->blocks++;
        if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_SETE:
    case EMU_OP_GETE: {
        /* sete -> SETE Pn (e) value ; gete -> GETE dst Pn (e). Element e is
         * 1..6 (X,Y,Z,Rx,Ry,Rz or axes); integer units um and 0.0001 deg
         * (doc/emulator-jobs.md#running). The NX100's units are not known. */
        if (!c->prof->expanded) {
            err(c, line, t[0].col, "%s: the element units of the %s are not known (DX100 and "
                "later: um and 0.0001 deg)", op == EMU_OP_SETE ? "SETE" : "GETE", c->prof->name);
            return -1;
        }
        int pa = op == EMU_OP_SETE ? 0 : 1;
        if (op == EMU_OP_GETE) {
            if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
                return -1;
            if (in->a[0].vtype > EMU_V_R) {
                err(c, line, t[1].col, "GETE needs a number variable");
                return -1;
            }
        }
        int pcol = i < n ? t[i].col : t[0].col;
        if (operand(c, line, t, n, &i, A_VAR, &in->a[pa]))
            return -1;
        if (in->a[pa].vtype != EMU_V_P) {
            err(c, line, pcol, "%s needs a P variable", op == EMU_OP_SETE ? "SETE" : "GETE");
            return -1;
        }
        long e;
        if (!(i + 2 < n && t[i].kind == EMU_TOK_PUNCT && t[i].s[0] == '(' &&
              parse_int(t[i + 1].s, t[i + 1].len, &e) == 0 && t[i + 2].kind == EMU_TOK_PUNCT &&
              t[i + 2].s[0] == ')') || e < 1 || e > 6) {
            err(c, line, i < n ? t[i].col : pcol, "expected the element (1) .. (6)");
            return -1;
        }
        in->elem = (int)e;
        i += 3;
        if (op == EMU_OP_SETE) {
            if (operand(c, line, t, n, &i, A_NUM | A_VAR, &in->a[1]))
                return -1;
            if (in->a[1].kind == EMU_ARG_VAR && in->a[1].vtype > EMU_V_R) {
                err(c, line, t[i - 1].col, "SETE takes a number");
                return -1;
            }
        }
        return trailing(c, line, t, n, i);
    }
    case EMU_OP_SETREG:
    case EMU_OP_GETREG: {
        /* setreg -> SETREG MREG#(n) value ; getreg -> GETREG var MREG#(n) */
        int ra = op == EMU_OP_SETREG ? 0 : 1;
        if (op == EMU_OP_GETREG) {
            if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
                return -1;
            if (in->a[0].vtype > EMU_V_D) {
                err(c, line, t[1].col, "GETREG needs a B, I or D variable");
                return -1;
            }
        }
        long r;
        if (!(i + 3 < n && emu_lex_is(&t[i], "MREG#") && t[i + 1].s[0] == '(' &&
              parse_int(t[i + 2].s, t[i + 2].len, &r) == 0 && t[i + 3].s[0] == ')') ||
            r < 0 || r >= EMU_NREG) {
            err(c, line, i < n ? t[i].col : t[0].col, "expected MREG#(n) with n 0..%d",
                EMU_NREG - 1);
            return -1;
        }
        in->a[ra].kind = EMU_ARG_NUM;
        in->a[ra].index = (int)r;
        i += 4;
        if (op == EMU_OP_SETREG) {
            if (operand(c, line, t, n, &i, A_NUM | A_VAR, &in->a[1]))
                return -1;
            if (in->a[1].kind == EMU_ARG_VAR && in->a[1].vtype > EMU_V_D) {
                err(c, line, t[i - 1].col, "SETREG takes an integer");
                return -1;
            }
        }
        return trailing(c, line, t, n, i);
    }
    case EMU_OP_SETUALM:
        /* setualm -> SETUALM code "text"|Sn subcode : a user alarm stops the
         * job like any alarm (A_USER with the code and text) */
        if (operand(c, line, t, n, &i, A_NUM, &in->a[0]))
            return -1;
        if (i < n && t[i].kind == EMU_TOK_STR) {
            in->text = pool_add(c->job, t[i].s, t[i].len);
            i++;
        } else if (operand(c, line, t, n, &i, A_VAR, &in->a[1])) {
            return -1;
        }
        if (i < n && operand(c, line, t, n, &i, A_NUM | A_VAR, &in->cond.lhs))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_IMOV: {
        /* imov -> IMOV Pn (V=f|VR=f) [PL=n] [ACC=n] [DEC=n] [BF|RF|TF] [SRCH ...]:
         * a straight line by the offset held in Pn, in the base/robot frame
         * or the tool frame (HANDLING-TOOL-CALIBRATION, TEST1) */
        if (!c->prof->expanded) {
            unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
            return -1;
        }
        if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
            return -1;
        if (in->a[0].vtype != EMU_V_P) {
            err(c, line, t[1].col, "IMOV needs a P variable (the offset)");
            return -1;
        }
        int have = 0;
        while (i < n) {
            double v;
            if (tag_at(t, n, i) && (emu_lex_is(&t[i], "V") || emu_lex_is(&t[i], "VR"))) {
                int vr = emu_lex_is(&t[i], "VR");
                if (tag_value(c, line, t, i, 0.1, vr ? 180.0 : 1500.0, 0, &in->speed))
                    return -1;
                in->speed_vr = vr;
                have = 1;
                i += 3;
            } else if (tag_at(t, n, i) && (emu_lex_is(&t[i], "PL") || emu_lex_is(&t[i], "ACC") ||
                                           emu_lex_is(&t[i], "DEC"))) {
                int pl = emu_lex_is(&t[i], "PL");
                if (tag_value(c, line, t, i, pl ? 0 : 20, pl ? 8 : 100, 1, &v))
                    return -1;
                if (pl)
                    in->pl = (int)v;
                else if (emu_lex_is(&t[i], "ACC"))
                    in->acc = (int)v;
                else
                    in->dec = (int)v;
                i += 3;
            } else if (emu_lex_is(&t[i], "BF") || emu_lex_is(&t[i], "RF")) {
                in->elem = 0;
                i++;
            } else if (emu_lex_is(&t[i], "TF")) {
                in->elem = 1;
                i++;
            } else if (emu_lex_is(&t[i], "UF#")) {
                err(c, line, t[i].col, "IMOV in a user frame: user frames are not modelled");
                return -1;
            } else if (emu_lex_is(&t[i], "SRCH")) {
                notmod(c, line, t[i].col, "SRCH", "SRCH (a search that stops the move on an "
                       "input); the move runs to its end");
                i = n;
            } else {
                return trailing(c, line, t, n, i);
            }
        }
        if (!have) {
            in->speed = -1.0;                       /* [the last SPEED applies] */
        }
        return 0;
    }
    case EMU_OP_GETS:
    case EMU_OP_CNVRT:
    case EMU_OP_GETTOOL:
    case EMU_OP_SETTOOL:
    case EMU_OP_MSHIFT:
        if (!c->prof->expanded) {
            unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
            return -1;
        }
        return parse_posdata(c, line, t, n, in);
    case EMU_OP_DIN:
        /* din -> DIN var IN#(n)|IG#(n)|OT#(n)|OG#(n) (DX100 and later) */
        if (!c->prof->expanded) {
            unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
            return -1;
        }
        if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
            return -1;
        if (in->a[0].vtype > EMU_V_D) {
            err(c, line, t[1].col, "DIN needs a B, I or D variable");
            return -1;
        }
        if (operand(c, line, t, n, &i, A_IO, &in->a[1]))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_GETARG: {
        /* getarg -> GETARG dst (IARG|BARG|DARG|RARG)#(n): argument n of the
         * CALL that started this job (STEUERN, a DX100 macro job) */
        if (!c->prof->expanded) {
            unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
            return -1;
        }
        if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
            return -1;
        if (in->a[0].vtype > EMU_V_R) {
            err(c, line, t[1].col, "GETARG needs a B, I, D or R variable");
            return -1;
        }
        long r;
        int okk = i + 3 < n && t[i].kind == EMU_TOK_WORD && t[i].len == 5 &&
                  memcmp(t[i].s + 1, "ARG#", 4) == 0 && strchr("IBDR", t[i].s[0]) &&
                  t[i + 1].s[0] == '(' && parse_int(t[i + 2].s, t[i + 2].len, &r) == 0 &&
                  t[i + 3].s[0] == ')' && r >= 1 && r <= EMU_NARGS;
        if (!okk) {
            err(c, line, i < n ? t[i].col : t[0].col, "expected IARG#(n), BARG#(n), DARG#(n) or "
                "RARG#(n) with n 1..%d", EMU_NARGS);
            return -1;
        }
        in->elem = (int)r;
        i += 4;
        return trailing(c, line, t, n, i);
    }
    case EMU_OP_SPEED: {
        /* speed -> SPEED [VJ=f] [V=f] [VR=f]: the speeds of later moves
         * that give none (DX100 and later) */
        if (!c->prof->expanded) {
            unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
            return -1;
        }
        double v;
        int any = 0;
        while (i < n && tag_at(t, n, i)) {
            if (emu_lex_is(&t[i], "VJ")) {
                if (tag_value(c, line, t, i, 0.01, 100.0, 0, &v))
                    return -1;
                in->a[0].num = v;
            } else if (emu_lex_is(&t[i], "V")) {
                if (tag_value(c, line, t, i, 0.1, 1500.0, 0, &v))
                    return -1;
                in->a[1].num = v;
            } else if (emu_lex_is(&t[i], "VR")) {
                if (tag_value(c, line, t, i, 0.1, 180.0, 0, &v))
                    return -1;
                in->cond.lhs.num = v;
            } else {
                break;
            }
            any = 1;
            i += 3;
        }
        if (!any) {
            err(c, line, t[0].col, "SPEED needs VJ=, V= or VR=");
            return -1;
        }
        return trailing(c, line, t, n, i);
    }
    case EMU_OP_NOTMOD:
        if (!c->prof->expanded) {
            unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);   /* [NX100 strict] */
            return -1;
        }
        if (emu_lex_is(&t[0], "TSYNC"))
            notmod(c, line, t[0].col, "TSYNC", "TSYNC (synchronisation of independent tasks); "
                   "it runs as a no-op");
        else if (emu_lex_is(&t[0], "PWAIT"))
            ;                                       /* [PSTART already ran the task] */
        else if (emu_lex_is(&t[0], "AOUT"))
            notmod(c, line, t[0].col, "AOUT", "AOUT (analog outputs); it runs as a no-op");
        else if (emu_lex_is(&t[0], "SKILLSND"))
            notmod(c, line, t[0].col, "SKILLSND", "SKILLSND (a message to a MotoPlus "
                   "application); it runs as a no-op");
        else {
            char key[16];
            snprintf(key, sizeof key, "%.*s", t[0].len > 12 ? 12 : t[0].len, t[0].s);
            notmod(c, line, t[0].col, key, "%s (an application instruction: welding, weaving, "
                   "tracking, cutting or a tool); it runs as a no-op, in no time", key);
        }
        return 0;
    /* no operands */
    case EMU_OP_NOP:
    case EMU_OP_END:
    case EMU_OP_SFTOF:
        return trailing(c, line, t, n, i);
    case EMU_OP_MOVJ:
    case EMU_OP_MOVL:
    case EMU_OP_MOVC:
        return parse_move(c, line, t, n, in);
    case EMU_OP_DOUT:
        /* dout -> DOUT OT#(n) ON|OFF */
        if (operand(c, line, t, n, &i, A_IO, &in->a[0]))
            return -1;
        if (in->a[0].vtype == EMU_IO_OG) {
            /* DOUT OG#(n) value: the 8 outputs of the group at once */
            int vcol = i < n ? t[i].col : t[0].col;
            if (operand(c, line, t, n, &i, A_NUM | A_VAR, &in->a[1]))
                return -1;
            if ((in->a[1].kind == EMU_ARG_NUM && (in->a[1].num < 0 || in->a[1].num > 255 ||
                                                   in->a[1].num != (int)in->a[1].num)) ||
                (in->a[1].kind == EMU_ARG_VAR && in->a[1].vtype > EMU_V_D)) {
                err(c, line, vcol, "DOUT OG#(n) takes 0..255 or a B/I/D variable");
                return -1;
            }
            return trailing(c, line, t, n, i);
        }
        if (in->a[0].vtype != EMU_IO_OT) {
            err(c, line, t[1].col, "DOUT drives OT#(n) or OG#(n) only");
            return -1;
        }
        if (operand(c, line, t, n, &i, A_ONOFF, &in->a[1]))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_PULSE:
        /* pulse -> PULSE OT#(n) [T=f] */
        if (operand(c, line, t, n, &i, A_IO, &in->a[0]))
            return -1;
        if (in->a[0].vtype != EMU_IO_OT) {
            err(c, line, t[1].col, "PULSE drives OT#(n) only");
            return -1;
        }
        if (opt_time(c, line, t, n, &i, in))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_WAIT:
        /* wait -> WAIT (IN#(n) | OT#(n)) = ON|OFF [T=f] */
        if (i < n && tag_at(t, n, i) && emu_lex_is(&t[i], "T")) {
            unsup(c, line, t[i].col, "form", "WAIT T=", 7);
            return -1;
        }
        if (operand(c, line, t, n, &i, c->prof->expanded ? A_IO | A_VAR : A_IO, &in->cond.lhs))
            return -1;
        {
            /* a single signal waits for ON/OFF; a group or a variable
             * (DX100 and later, STEUERN: WAIT IG#(75)=LB000) for a number */
            const emu_arg_t *l = &in->cond.lhs;
            int bit = l->kind == EMU_ARG_IO && l->vtype != EMU_IO_IG && l->vtype != EMU_IO_OG;
            if (l->kind == EMU_ARG_VAR && l->vtype > EMU_V_R) {
                err(c, line, t[1].col, "WAIT compares a number variable");
                return -1;
            }
            if (i >= n || t[i].kind != EMU_TOK_CMP || (bit && t[i].cmp != EMU_CMP_EQ)) {
                err(c, line, i < n ? t[i].col : t[n - 1].col + t[n - 1].len,
                    bit ? "WAIT needs =ON or =OFF" : "WAIT needs a comparison");
                return -1;
            }
            in->cond.cmp = t[i].cmp;
            i++;
            if (operand(c, line, t, n, &i, bit ? A_ONOFF : A_NUM | A_VAR, &in->cond.rhs))
                return -1;
            if (!bit && in->cond.rhs.kind == EMU_ARG_VAR && in->cond.rhs.vtype > EMU_V_R) {
                err(c, line, t[i - 1].col, "WAIT compares with a number");
                return -1;
            }
        }
        if (opt_time(c, line, t, n, &i, in))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_TIMER:
        /* timer -> TIMER T=f */
        if (!(i < n && tag_at(t, n, i) && emu_lex_is(&t[i], "T"))) {
            err(c, line, t[0].col, "TIMER needs T=");
            return -1;
        }
        if (c->prof->expanded && alpha_len(t[i + 2].s, t[i + 2].len) > 0) {
            /* TIMER T=LI005 (tshikina TEST1): the time in a variable, s */
            int j = i + 2;
            if (operand(c, line, t, n, &j, A_VAR, &in->a[1]))
                return -1;
            if (in->a[1].vtype > EMU_V_R) {
                err(c, line, t[i + 2].col, "TIMER T= takes a number variable");
                return -1;
            }
            return trailing(c, line, t, n, j);
        }
        if (opt_time(c, line, t, n, &i, in))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_JUMP:
        /* jump -> JUMP *label [IF cond] */
        if (i + 1 < n && t[i].kind == EMU_TOK_PUNCT && t[i].s[0] == '*' &&
            t[i + 1].kind == EMU_TOK_WORD && t[i + 1].col == t[i].col + 1) {
            in->text = pool_add(c->job, t[i + 1].s, t[i + 1].len);
            in->a[0].index = t[i + 1].col;          /* column for the label error */
            i += 2;
        } else if (i < n && (emu_lex_is(&t[i], "JOB") || emu_lex_is(&t[i], "LABEL")) &&
                   !c->prof->expanded) {
            unsup(c, line, t[i].col, "form", emu_lex_is(&t[i], "JOB") ? "JUMP JOB:" :
                  "JUMP LABEL:", emu_lex_is(&t[i], "JOB") ? 9 : 11);
            return -1;
        } else if (i + 2 < n && emu_lex_is(&t[i], "LABEL") && t[i + 1].s[0] == ':') {
            /* JUMP LABEL: LB000 (HANDLING-TOOL-CALIBRATION): the label whose
             * name is the variable's value (*1, *2, ...) */
            in->op = EMU_OP_JUMPLBL;
            i += 2;
            int vcol = t[i].col;
            if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
                return -1;
            if (in->a[0].vtype > EMU_V_D) {
                err(c, line, vcol, "JUMP LABEL: takes a B, I or D variable");
                return -1;
            }
        } else if (i + 2 < n && emu_lex_is(&t[i], "JOB") && t[i + 1].s[0] == ':' &&
                   t[i + 2].kind == EMU_TOK_WORD) {
            /* JUMP JOB:name (MASTER): the job goes on in name, no return */
            char nm[64];
            const emu_tok_t *k = &t[i + 2];
            int l = k->len < (int)sizeof nm - 1 ? k->len : (int)sizeof nm - 1;
            memcpy(nm, k->s, (size_t)l);
            nm[l] = '\0';
            if (!jbi_name_ok(c->prof, nm)) {
                err(c, line, k->col, "job name '%s' is not valid for %s", nm, c->prof->name);
                return -1;
            }
            in->op = EMU_OP_JUMPJOB;
            in->text = pool_add(c->job, k->s, k->len);
            in->a[0].index = k->col;
            i += 3;
        } else {
            err(c, line, i < n ? t[i].col : t[0].col, "JUMP needs *label");
            return -1;
        }
        if (condition(c, line, t, n, &i, in))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_CALL:
        /* pstart -> PSTART JOB:name SUBn [IF cond] (independent control,
         * DX200 PSTART-SAMPLE): run as a CALL, before the job goes on */
        if (t[0].s[0] == 'P') {
            if (!c->prof->expanded) {
                unsup(c, line, t[0].col, "instruction", t[0].s, t[0].len);
                return -1;
            }
            notmod(c, line, t[0].col, "PSTART", "PSTART (independent control): the sub task "
                   "runs to its end as a CALL before the job goes on, not beside it; the cycle "
                   "time is an upper bound");
        }
        /* call -> CALL JOB:name [IF cond] */
        if (!(i + 2 < n && emu_lex_is(&t[i], "JOB") && t[i + 1].kind == EMU_TOK_PUNCT &&
              t[i + 1].s[0] == ':' && t[i + 2].kind == EMU_TOK_WORD)) {
            err(c, line, i < n ? t[i].col : t[0].col, "CALL needs JOB:name");
            return -1;
        }
        {
            char nm[64];
            const emu_tok_t *k = &t[i + 2];
            int l = k->len < (int)sizeof nm - 1 ? k->len : (int)sizeof nm - 1;
            memcpy(nm, k->s, (size_t)l);
            nm[l] = '\0';
            if (!jbi_name_ok(c->prof, nm)) {
                err(c, line, k->col, "job name '%s' is not valid for %s (up to %d of A-Z 0-9 _ -%s)",
                    nm, c->prof->name, c->prof->name_max,
                    c->prof->name_digit ? "" : ", not starting with a digit");
                return -1;
            }
            in->text = pool_add(c->job, k->s, k->len);
            in->a[0].index = k->col;
        }
        i += 3;
        if (i < n && t[i].kind == EMU_TOK_PUNCT && t[i].s[0] == '(') {
            /* CALL JOB:NAME (1, 5, B003): DX200 and later; numbers only */
            if (!c->prof->arginfo) {
                err(c, line, t[i].col, "CALL arguments are DX200 and later, not %s",
                    c->prof->name);
                return -1;
            }
            i++;
            xparse_t x = { c, line, t, n, i, 0, 0, 0 };
            in->argx = c->job->nxn;
            for (;;) {
                emu_arg_t a;
                int acol = i < n ? t[i].col : t[n - 1].col;
                if (operand(c, line, t, n, &i, A_NUM | A_VAR, &a))
                    return -1;
                if (a.kind == EMU_ARG_VAR && a.vtype > EMU_V_R) {
                    err(c, line, acol, "CALL arguments are numbers here (S and P arguments are "
                        "not modelled)");
                    return -1;
                }
                if (in->nargs >= EMU_NARGS) {
                    err(c, line, acol, "more than %d CALL arguments", EMU_NARGS);
                    return -1;
                }
                if (xemit(&x, EMU_X_ARG, 0, &a))
                    return -1;
                in->nargs++;
                if (i < n && t[i].kind == EMU_TOK_PUNCT && t[i].s[0] == ',') {
                    i++;
                    continue;
                }
                if (i < n && t[i].kind == EMU_TOK_PUNCT && t[i].s[0] == ')') {
                    i++;
                    break;
                }
                err(c, line, i < n ? t[i].col : acol, "expected ',' or ')' in the CALL arguments");
                return -1;
            }
        }
        if (t[0].s[0] == 'P' && i < n && t[i].kind == EMU_TOK_WORD && t[i].len == 4 &&
            memcmp(t[i].s, "SUB", 3) == 0 && t[i].s[3] >= '1' && t[i].s[3] <= '7')
            i++;                                    /* [the task: SUB1 .. SUB7] */
        if (condition(c, line, t, n, &i, in))
            return -1;
        return trailing(c, line, t, n, i);
    /* ret -> RET [IF cond] ; pause -> PAUSE [IF cond] */
    case EMU_OP_RET:
    case EMU_OP_PAUSE:
        if (condition(c, line, t, n, &i, in))
            return -1;
        return trailing(c, line, t, n, i);
    case EMU_OP_MSG:
        /* msg -> MSG "text" | MSG Sn (DX100 and later) */
        if (i < n && t[i].kind == EMU_TOK_WORD && c->prof->expanded) {
            if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
                return -1;
            if (in->a[0].vtype != EMU_V_S) {
                err(c, line, t[1].col, "MSG shows a string or an S variable");
                return -1;
            }
            return trailing(c, line, t, n, i);
        }
        if (i >= n || t[i].kind != EMU_TOK_STR) {
            err(c, line, i < n ? t[i].col : t[0].col, "MSG needs \"text\"");
            return -1;
        }
        if (t[i].len > c->prof->comment_max) {
            err(c, line, t[i].col, "message has %d characters (%s allows %d)", t[i].len,
                c->prof->name, c->prof->comment_max);
            return -1;
        }
        in->text = pool_add(c->job, t[i].s, t[i].len);
        return trailing(c, line, t, n, i + 1);
    case EMU_OP_SFTON:
        /* sfton -> SFTON Pn [RF|BF] */
        if (operand(c, line, t, n, &i, A_VAR, &in->a[0]))
            return -1;
        if (in->a[0].vtype != EMU_V_P) {
            err(c, line, t[1].col, "SFTON needs a P variable");
            return -1;
        }
        if (i < n && (emu_lex_is(&t[i], "RF") || emu_lex_is(&t[i], "BF")))
            i++;
        else if (i < n && t[i].kind == EMU_TOK_WORD) {
            unsup(c, line, t[i].col, "shift frame", t[i].s, t[i].len);
            return -1;
        }
        return trailing(c, line, t, n, i);
    /* SET ADD SUB MUL DIV INC DEC */
    default:
        return parse_arith(c, line, t, n, in);
    }
}

/* ==== header ==== */

/* Compare the start of the line with a header keyword followed by a space
 * or the end of the line. */
static int head_is(const char *s, int len, const char *kw)
{
    int n = (int)strlen(kw);
    return len >= n && memcmp(s, kw, (size_t)n) == 0 && (len == n || s[n] == ' ');
}

/* Split "a,b,c" (after the keyword) into integer fields; count or -1. */
static int int_fields(const char *s, int len, long *out, int max)
{
    int n = 0, i = 0;
    while (i <= len) {
        int j = i;
        while (j < len && s[j] != ',')
            j++;
        if (n >= max || parse_int(s + i, j - i, &out[n]) != 0)
            return -1;
        n++;
        i = j + 1;
    }
    return n;
}

/* The argument of a header keyword line ("///TOOL 3" -> "3"). */
static const char *head_arg(const char *s, int len, const char *kw, int *alen)
{
    int n = (int)strlen(kw);
    if (len <= n + 1) {
        *alen = 0;
        return s + len;
    }
    *alen = len - n - 1;
    return s + n + 1;
}

/* ///DATE YYYY/MM/DD HH:MM */
static int date_ok(const char *s, int len)
{
    static const char pat[] = "dddd/dd/dd dd:dd";
    if (len != (int)sizeof pat - 1)
        return 0;
    for (int i = 0; i < len; i++)
        if (pat[i] == 'd' ? !(s[i] >= '0' && s[i] <= '9') : s[i] != pat[i])
            return 0;
    int mo = (s[5] - '0') * 10 + s[6] - '0', dd = (s[8] - '0') * 10 + s[9] - '0';
    int hh = (s[11] - '0') * 10 + s[12] - '0', mi = (s[14] - '0') * 10 + s[15] - '0';
    return mo >= 1 && mo <= 12 && dd >= 1 && dd <= 31 && hh <= 23 && mi <= 59;
}

/* pos -> ///NPOS c,bc,ec,p,bp,ex
 *      | ///TOOL n | ///USER n | ///POSTYPE type | ///PULSE | ///RECTAN
 *      | ///RCONF l,m,n,o,p,q[,...]
 *      | (C|BC|EC|P|BP|EX)nnnnn=v,v,...
 * Only C and P lines are kept: base and station axes (BC, EC, BP, EX)
 * are counted for ///NPOS and syntax-checked, and a move that uses them
 * is refused as coordinated motion. */
/* One line of //POS: a modal pseudo-instruction or a data line. */
static void pos_line(pctx_t *c, const emu_lex_line_t *ln)
{
    const char *s = ln->s;
    int len = ln->len, line = ln->line, alen;
    const char *arg;
    long f[32];
    if (head_is(s, len, "///NPOS")) {
        arg = head_arg(s, len, "///NPOS", &alen);
        int k = int_fields(arg, alen, f, 32);
        if (c->have_npos)
            err(c, line, 1, "second ///NPOS");
        if (k != 6) {
            err(c, line, 9, "///NPOS needs 6 counts C,BC,EC,P,BP,EX");
            c->have_npos = 1;
            c->npos_line = 0;
            return;
        }
        for (int i = 0; i < 6; i++)
            c->npos[i] = (int)f[i];
        c->have_npos = 1;
        c->npos_line = line;
        return;
    }
    if (!c->have_npos && s[0] == '/')
        err(c, line, 1, "///NPOS must come first in //POS");
    if (head_is(s, len, "///TOOL") || head_is(s, len, "///USER")) {
        int tool = s[3] == 'T';
        arg = head_arg(s, len, tool ? "///TOOL" : "///USER", &alen);
        int max = tool ? c->prof->tool_max : c->prof->user_max;
        if (int_fields(arg, alen, f, 2) != 1 || f[0] < 0 || f[0] > max) {
            err(c, line, 9, "%s needs a number 0..%d (%s)", tool ? "///TOOL" : "///USER", max,
                c->prof->name);
            return;
        }
        if (tool)
            c->tool = (int)f[0];
        else
            c->user = (int)f[0];
        return;
    }
    if (head_is(s, len, "///POSTYPE")) {
        static const struct { char n[6]; int t; } pt[] = {
            { "PULSE", EMU_POS_PULSE }, { "ROBOT", EMU_POS_ROBOT }, { "BASE", EMU_POS_BASE },
            { "USER", EMU_POS_USER }, { "TOOL", EMU_POS_TOOL }, { "MTOOL", -2 },
            { "ANGLE", -3 } };
        arg = head_arg(s, len, "///POSTYPE", &alen);
        c->postype = -1;
        for (size_t i = 0; i < sizeof pt / sizeof pt[0]; i++)
            if ((int)strlen(pt[i].n) == alen && memcmp(pt[i].n, arg, (size_t)alen) == 0)
                c->postype = pt[i].t;
        if (c->postype == -1) {
            err(c, line, 12, "unknown ///POSTYPE '%.*s' (PULSE, BASE, ROBOT, TOOL, USER, MTOOL)",
                alen, arg);
            c->postype = EMU_POS_ROBOT;
            c->postype_ok = 0;
            return;
        }
        c->postype_ok = 1;
        if (c->postype == -3) {
            /* station data in degrees (///POSTYPE ANGLE, ///ANGLE): EC/EX lines */
            if (!c->prof->expanded) {
                err(c, line, 12, "///POSTYPE ANGLE (station axes in degrees) is DX100 and later, "
                    "not %s", c->prof->name);
                c->postype_ok = 0;
            }
            return;
        }
        /* USER positions run through the cell's user frames, TOOL ones
         * are offsets (IMOV, arithmetic): DX100 and later */
        if (c->prof->expanded && (c->postype == EMU_POS_USER || c->postype == EMU_POS_TOOL))
            return;
        if (c->postype == EMU_POS_USER || c->postype == EMU_POS_TOOL || c->postype == -2) {
            err(c, line, 12, "///POSTYPE %.*s is not modelled by nx100emu (PULSE, ROBOT or "
                "BASE only)", alen, arg);
            c->postype = EMU_POS_ROBOT;
            c->postype_ok = 0;
        }
        return;
    }
    if (head_is(s, len, "///ANGLE")) {
        if (c->postype != -3)
            err(c, line, 1, "///ANGLE needs ///POSTYPE ANGLE");
        c->mode = 2;
        return;
    }
    if (c->postype == -3 && (head_is(s, len, "///PULSE") || head_is(s, len, "///RECTAN"))) {
        err(c, line, 1, "%s does not match ///POSTYPE ANGLE (///ANGLE)", s[3] == 'R' ?
            "///RECTAN" : "///PULSE");
        c->mode = s[3] == 'R';
        return;
    }
    if (head_is(s, len, "///PULSE") || head_is(s, len, "///RECTAN")) {
        int rect = s[3] == 'R';
        if (len != (rect ? 9 : 8))
            err(c, line, rect ? 10 : 9, "unexpected text after %s",
                rect ? "///RECTAN" : "///PULSE");
        if (c->postype == -1)
            err(c, line, 1, "%s before ///POSTYPE", rect ? "///RECTAN" : "///PULSE");
        else if (c->postype_ok && (c->postype == EMU_POS_PULSE) == rect)
            err(c, line, 1, "%s does not match ///POSTYPE %s", rect ? "///RECTAN" : "///PULSE",
                c->postype == EMU_POS_PULSE ? "PULSE" : "(Cartesian)");
        c->mode = rect;
        return;
    }
    if (head_is(s, len, "///RCONF")) {
        arg = head_arg(s, len, "///RCONF", &alen);
        int k = int_fields(arg, alen, f, 32);
        int okw = k == 6 || k == 8 || k == c->prof->rconf_fields;
        if (k < 0) {
            err(c, line, 10, "///RCONF needs comma-separated 0/1 fields");
            return;
        }
        c->rconf_set = 1;                           /* [no follow-up errors] */
        if (!okw) {
            err(c, line, 10, "///RCONF has %d fields (%s takes 6 or %d)", k, c->prof->name,
                c->prof->rconf_fields);
            return;
        }
        for (int i = 0; i < k; i++)
            if (f[i] != 0 && f[i] != 1) {
                err(c, line, 10, "///RCONF field %d is %ld; fields are 0 or 1", i + 1, f[i]);
                return;
            }
        for (int i = 0; i < 6; i++)
            c->conf.f[i] = (int)f[i];
        c->rconf_set = 1;
        return;
    }
    if (s[0] == '/') {
        if (!c->unknown_head)
            err(c, line, 1, "unknown line '%.*s' in //POS (further unknown header lines of this "
                "job are not listed)", len > 40 ? 40 : len, s);
        c->unknown_head = 1;
        return;
    }
    /* data -> (C|BC|EC|P|BP|EX)digits=v,v,... */
    int al = alpha_len(s, len);
    const char *eq = memchr(s, '=', (size_t)len);
    static const char kinds[6][3] = { "C", "BC", "EC", "P", "BP", "EX" };
    int kind = -1;
    for (int i = 0; i < 6; i++)
        if ((int)strlen(kinds[i]) == al && memcmp(kinds[i], s, (size_t)al) == 0)
            kind = i;
    int nd = eq ? (int)(eq - s) - al : 0;
    if (kind < 0 || !eq || !all_digits(s + al, nd)) {
        err(c, line, 1, "expected a position line such as C00000=... or P0010=...");
        return;
    }
    c->count[kind]++;
    int total = 0;
    for (int i = 0; i < 6; i++)
        total += c->count[i];
    if (total == JBI_MAX_POS + 1)
        err(c, line, 1, "more than %d position lines", JBI_MAX_POS);
    if ((kind == K_P && nd != 4 && nd != 5) || (kind != K_P && nd != 5)) {
        err(c, line, 1, "%s needs %s digits", kinds[kind], kind == K_P ? "4 or 5" : "5");
        return;
    }
    long ix;
    parse_int(s + al, nd, &ix);
    const char *vals = eq + 1;
    int vlen = len - (int)(vals - s);
    double v[8];
    int nv = 0, i = 0, bad = 0;
    while (i <= vlen) {
        int j = i;
        while (j < vlen && vals[j] != ',')
            j++;
        if (nv >= 8 || parse_num(vals + i, j - i, &v[nv]) != 0) {
            bad = 1;
            break;
        }
        nv++;
        i = j + 1;
    }
    int vcol = (int)(vals - s) + 1;
    if (bad) {
        err(c, line, vcol, "position values must be comma-separated numbers");
        return;
    }
    if (c->mode < 0) {
        err(c, line, 1, "position before ///POSTYPE and ///PULSE or ///RECTAN");
        return;
    }
    if (kind != K_C && kind != K_P) {
        if (nv < 1 || nv > 8)
            err(c, line, vcol, "%s needs 1 to 8 values", kinds[kind]);
        return;                                     /* [counted, not used] */
    }
    if (c->mode == 2) {
        err(c, line, 1, "%s positions are robot data, not ///ANGLE (station axes only)",
            kinds[kind]);
        return;
    }
    if (nv != 6) {
        err(c, line, vcol, "%s needs 6 values (%s), found %d", kinds[kind],
            c->mode ? "X,Y,Z,Rx,Ry,Rz" : "S,L,U,R,B,T pulses", nv);
        return;
    }
    if (c->mode == 0)
        for (int k = 0; k < 6; k++)
            if (v[k] != (double)(long)v[k]) {
                err(c, line, vcol, "pulse values must be integers");
                return;
            }
    if (c->postype_ok && (c->postype == EMU_POS_PULSE) == (c->mode == 1)) {
        err(c, line, 1, "position data does not match ///POSTYPE (%s)",
            c->mode ? "///RECTAN under POSTYPE PULSE" : "///PULSE under a Cartesian POSTYPE");
        return;
    }
    if (c->mode == 1 && !c->rconf_set) {
        err(c, line, 1, "Cartesian position before ///RCONF");
        return;
    }
    emu_pos_t *p;
    if (kind == K_C) {
        if (ix >= EMU_MAX_CPOS) {
            err(c, line, 1, "C%05ld is outside C00000..C%05d", ix, EMU_MAX_CPOS - 1);
            return;
        }
        p = &c->job->cpos[ix];
    } else {
        if (ix < c->prof->p_min || ix > c->prof->p_max || ix >= EMU_NPVAR) {
            err(c, line, 1, "P%0*ld is outside P%03d..P%03d (%s)", nd, ix, c->prof->p_min,
                c->prof->p_max, c->prof->name);
            return;
        }
        p = &c->job->ppos[ix];
    }
    if (p->defined) {
        err(c, line, 1, "%s%0*ld is defined twice (first on line %d)", kinds[kind], nd, ix,
            p->line);
        return;
    }
    p->defined = 1;
    p->line = line;
    p->t.type = c->mode ? (emu_postype_t)c->postype : EMU_POS_PULSE;
    p->t.rectan = c->mode;
    for (int k = 0; k < 6; k++)
        p->t.v[k] = v[k];
    p->t.conf = c->conf;
    p->t.tool = c->tool;
    p->t.user = c->user;
}

/* doc/jbi-format.md: "The counts equal the number of data lines of each kind
 * that follow". The controller's reaction to a mismatch is not documented;
 * an emulator that must not run a corrupt job refuses it. */
/* Compare ///NPOS with the data lines (at //INST). */
static void check_npos(pctx_t *c)
{
    static const char kinds[6][3] = { "C", "BC", "EC", "P", "BP", "EX" };
    if (!c->npos_line)
        return;
    for (int i = 0; i < 6; i++)
        if (c->npos[i] != c->count[i])
            err(c, c->npos_line, 9, "///NPOS gives %d %s positions, //POS has %d", c->npos[i],
                kinds[i], c->count[i]);
}

/* head -> ///DATE YYYY/MM/DD HH:MM | ///COMM text | ///ATTR a,b,...
 *       | ////FRAME BASE|ROBOT|USER n | ///GROUPn g,g | ///LVARS 8 counts
 * ///LVARS is accepted (the header alone changes nothing); the local
 * variables it declares are refused where an instruction uses them. */
/* One header line of //INST (///DATE ... ///LVARS). */
static void inst_head(pctx_t *c, const emu_lex_line_t *ln)
{
    const char *s = ln->s, *arg;
    int len = ln->len, line = ln->line, alen;
    long f[16];
    if (head_is(s, len, "///DATE")) {
        arg = head_arg(s, len, "///DATE", &alen);
        if (!date_ok(arg, alen))
            err(c, line, 9, "///DATE needs YYYY/MM/DD HH:MM");
        c->have_date = 1;
    } else if (head_is(s, len, "///COMM")) {
        arg = head_arg(s, len, "///COMM", &alen);
        if (alen > c->prof->comment_max)
            err(c, line, 9 + c->prof->comment_max, "///COMM has %d characters (%s allows %d)",
                alen, c->prof->name, c->prof->comment_max);
    } else if (head_is(s, len, "///ATTR")) {
        static const char attrs[][3] = { "JD", "DD", "SC", "RO", "WO", "RW", "RJ", "CJ", "MC",
                                         "SY" };
        arg = head_arg(s, len, "///ATTR", &alen);
        int i = 0;
        c->have_attr = 1;
        if (alen == 0)
            err(c, line, 8, "///ATTR needs attributes (SC,RW)");
        while (i < alen) {
            int j = i, found = 0;
            while (j < alen && arg[j] != ',')
                j++;
            for (size_t k = 0; k < sizeof attrs / sizeof attrs[0]; k++)
                if (j - i == 2 && memcmp(attrs[k], arg + i, 2) == 0)
                    found = 1;
            if (!found) {
                err(c, line, 9 + i, "unknown job attribute '%.*s'", j - i, arg + i);
                break;
            }
            if (j - i == 2 && memcmp(arg + i, "RJ", 2) == 0)
                c->attr_rj = 1;
            i = j + 1;
        }
    } else if (head_is(s, len, "////FRAME")) {
        arg = head_arg(s, len, "////FRAME", &alen);
        if (!c->attr_rj)
            err(c, line, 1, "////FRAME belongs to relative jobs (///ATTR ...,RJ)");
        if (alen >= 4 && memcmp(arg, "USER", 4) == 0 && !c->prof->expanded)
            err(c, line, 11, "////FRAME USER is not modelled by nx100emu (BASE or ROBOT only)");
        else if (alen >= 4 && memcmp(arg, "USER", 4) == 0)
            ;                                       /* [positions carry their own ///USER] */
        else if (!(alen == 4 && memcmp(arg, "BASE", 4) == 0) &&
                 !(alen == 5 && memcmp(arg, "ROBOT", 5) == 0))
            err(c, line, 11, "////FRAME needs BASE, ROBOT or USER n");
    } else if (len >= 8 && memcmp(s, "///GROUP", 8) == 0) {
        if (len < 11 || s[8] < '1' || s[8] > '4' || s[9] != ' ') {
            err(c, line, 9, "expected ///GROUPn with n 1..4");
            return;
        }
        int i = 10;
        while (i <= len) {
            int j = i;
            while (j < len && s[j] != ',')
                j++;
            int okg = j - i == 3 && ((s[i] == 'R' && s[i + 1] == 'B') ||
                                     (s[i] == 'B' && s[i + 1] == 'S') ||
                                     (s[i] == 'S' && s[i + 1] == 'T')) &&
                      s[i + 2] >= '1' && s[i + 2] <= '9';
            if (!okg) {
                err(c, line, i + 1, "unknown control group '%.*s' (RBn, BSn, STn)", j - i, s + i);
                break;
            }
            i = j + 1;
        }
    } else if (head_is(s, len, "///LVARS")) {
        arg = head_arg(s, len, "///LVARS", &alen);
        int k = int_fields(arg, alen, f, 16);
        int neg = 0;
        for (int i = 0; i < k; i++)
            neg |= f[i] < 0;
        if (k != 8 || neg) {
            err(c, line, 10, "///LVARS needs 8 counts B,I,D,R,S,P,BP,EX");
            return;
        }
        if (!c->prof->expanded) {
            err(c, line, 1, "///LVARS (local variables) needs the expanded language level "
                "(DX100 and later, not %s)", c->prof->name);
            return;
        }
        for (int i = 0; i < 6; i++) {
            if (f[i] > EMU_NLVAR) {
                err(c, line, 10, "///LVARS gives %ld L%s variables; the emulator holds %d",
                    f[i], vletters[i], EMU_NLVAR);
                return;
            }
            c->job->lvars[i] = (int)f[i];
        }
    } else {
        if (!c->unknown_head)
            err(c, line, 1, "unknown header line '%.*s' (further unknown header lines of this "
                "job are not listed)", len > 40 ? 40 : len, s);
        c->unknown_head = 1;
    }
}

/* ==== one job ==== */

/* Next free instruction slot, or NULL (reported) when the job is too long. */
static emu_insn_t *new_insn(pctx_t *c, int line)
{
    emu_job_t *j = c->job;
    if ((size_t)j->ninsn >= c->cap_insn || j->ninsn >= JBI_MAX_LINES) {
        if (!c->too_long)
            err(c, line, 1, "more than %d instruction lines", JBI_MAX_LINES);
        c->too_long = 1;
        return NULL;
    }
    emu_insn_t *in = &j->insn[j->ninsn];
    memset(in, 0, sizeof *in);
    in->line = line;
    in->pl = in->acc = in->dec = -1;
    in->t = -1.0;
    in->target = -1;
    return in;
}

/* line -> 'comment | *label | insn
 * Comments become instructions too: the VM hands them to the cell, which
 * splits the report on the step banners ('***** STEP n *******). */
/* An instruction-section line: comment, label or instruction. */
static void inst_line(pctx_t *c, const emu_lex_line_t *ln)
{
    const char *s = ln->s;
    int len = ln->len, col0 = 0;
    /* Exports indent only inside IFTHEN/FOR/WHILE blocks (doc/jbi-format.md), which
     * the subset does not have: one message per job, then the line is
     * parsed without its indentation so that its own problems show too. */
    if (len > 0 && (s[0] == ' ' || s[0] == '\t')) {
        /* the expanded level indents block bodies with TAB + space */
        if (!c->prof->expanded)
            unsup(c, ln->line, 1, "indentation (lines inside IFTHEN blocks)", "", 0);
        while (col0 < len && (s[col0] == ' ' || s[col0] == '\t'))
            col0++;
    }
    if (col0 >= len) {
        if (len > 0)
            err(c, ln->line, 1, "line holds only whitespace");
        return;
    }
    emu_insn_t *in = new_insn(c, ln->line);
    if (!in) {
        if (len - col0 == 3 && memcmp(s + col0, "END", 3) == 0 && !c->end_line)
            c->end_line = ln->line;                 /* [no slot, but END is there] */
        return;
    }
    emu_job_t *j = c->job;
    if (c->end_line && !c->after_end) {
        err(c, ln->line, col0 + 1, "text after END (END on line %d must be the last line)",
            c->end_line);
        c->after_end = 1;
    }
    const char *b = s + col0;
    int blen = len - col0;
    if (b[0] == '\'') {
        /* comment -> ' text (at most comment_max characters) */
        if (blen - 1 > c->prof->comment_max)
            err(c, ln->line, col0 + 2 + c->prof->comment_max,
                "comment has %d characters (%s allows %d)", blen - 1, c->prof->name,
                c->prof->comment_max);
        in->op = EMU_OP_COMMENT;
        in->text = pool_add(j, b + 1, blen - 1);
        j->ninsn++;
        return;
    }
    if (b[0] == '*') {
        /* label -> *name (at most label_max characters, unique) */
        int nl = blen - 1;
        int okc = nl > 0;
        for (int i = 1; i < blen; i++)
            if (!(b[i] > ' ' && b[i] < 0x7f))
                okc = 0;
        if (!okc) {
            err(c, ln->line, col0 + 1, "label must be '*' and 1 to %d characters without spaces",
                c->prof->label_max);
            return;
        }
        if (nl > c->prof->label_max)                /* [still defined: no follow-up errors] */
            err(c, ln->line, col0 + 2, "label '*%.*s' has %d characters (%s allows %d)", nl, b + 1,
                nl, c->prof->name, c->prof->label_max);
        for (int k = 0; k < j->ninsn; k++)
            if (j->insn[k].op == EMU_OP_LABEL && strcmp(j->pool + j->insn[k].text, "") != 0 &&
                (int)strlen(j->pool + j->insn[k].text) == nl &&
                memcmp(j->pool + j->insn[k].text, b + 1, (size_t)nl) == 0) {
                err(c, ln->line, col0 + 1, "label '*%.*s' is defined twice (first on line %d)",
                    nl, b + 1, j->insn[k].line);
                return;
            }
        in->op = EMU_OP_LABEL;
        in->text = pool_add(j, b + 1, nl);
        j->ninsn++;
        return;
    }
    if (parse_insn(c, ln, b, blen, col0, in) == 0) {
        if (in->op == EMU_OP_END && !c->end_line)
            c->end_line = ln->line;
        j->ninsn++;
    } else if (in->op >= EMU_OP_IFTHEN && in->op <= EMU_OP_ENDWHILE) {
        j->ninsn++;     /* [refused, but kept for block matching: no follow-up errors] */
    }
}

/* NOP first and END last are what ERROR 3200 is about (doc/jbi-format.md); labels
 * are resolved only here because a JUMP may go forward. MOVC groups: a
 * circular arc needs three points (doc/jbi-format.md), so a run of consecutive
 * MOVC lines is 1 + 2k points: the first is reached linearly, then each
 * (mid, end) pair is one arc; FPT closes a run early. */
/* Structured blocks nest: IFTHEN [ELSEIF...] [ELSE] ENDIF, WHILEEXP
 * ENDWHILE, FOR NEXT. Each test's target is the next branch (or the end);
 * every branch of an IF chain also knows its ENDIF (target2), where a
 * branch that ran to its end continues. */
/* Link the structured blocks of the job; unbalanced blocks are errors. */
static void match_blocks(pctx_t *c)
{
    emu_job_t *j = c->job;
    enum { DEPTH = 64 };
    int open[DEPTH], last[DEPTH], sp = 0;
    for (int k = 0; k < j->ninsn; k++) {
        emu_insn_t *in = &j->insn[k];
        int op = in->op;
        if (op == EMU_OP_IFTHEN || op == EMU_OP_WHILE || op == EMU_OP_FOR) {
            if (sp >= DEPTH) {
                err(c, in->line, 1, "blocks nested deeper than %d", DEPTH);
                return;
            }
            open[sp] = k;
            last[sp] = k;
            sp++;
            continue;
        }
        if (op != EMU_OP_ELSEIF && op != EMU_OP_ELSE && op != EMU_OP_ENDIF &&
            op != EMU_OP_ENDWHILE && op != EMU_OP_NEXT)
            continue;
        int want = op == EMU_OP_ENDWHILE ? EMU_OP_WHILE : op == EMU_OP_NEXT ? EMU_OP_FOR
                   : EMU_OP_IFTHEN;
        static const char opener[][10] = { "IFTHEN", "WHILEEXP", "FOR" };
        int wi = want == EMU_OP_IFTHEN ? 0 : want == EMU_OP_WHILE ? 1 : 2;
        if (sp == 0 || j->insn[open[sp - 1]].op != want) {
            if (sp == 0)
                err(c, in->line, 1, "%s without %s", emu_job_op_name(op), opener[wi]);
            else
                err(c, in->line, 1, "%s inside the %s of line %d (close that block first)",
                    emu_job_op_name(op), emu_job_op_name(j->insn[open[sp - 1]].op),
                    j->insn[open[sp - 1]].line);
            continue;
        }
        emu_insn_t *o = &j->insn[open[sp - 1]];
        if (op == EMU_OP_ELSEIF || op == EMU_OP_ELSE) {
            if (j->insn[last[sp - 1]].op == EMU_OP_ELSE) {
                err(c, in->line, 1, "%s after the ELSE of line %d", emu_job_op_name(op),
                    j->insn[last[sp - 1]].line);
                continue;
            }
            j->insn[last[sp - 1]].target = k;
            last[sp - 1] = k;
            continue;
        }
        if (op == EMU_OP_ENDIF) {
            j->insn[last[sp - 1]].target = k;
            for (int m = open[sp - 1]; m >= 0 && m < k; m = j->insn[m].target)
                j->insn[m].target2 = k;
        } else if (op == EMU_OP_ENDWHILE) {
            o->target = k;
            in->target = open[sp - 1];
        } else {
            const emu_arg_t *a = &o->a[0], *b = &in->a[0];
            if (a->vtype != b->vtype || a->loc != b->loc || a->index != b->index ||
                a->ixtype != b->ixtype) {
                err(c, in->line, 6, "NEXT names another variable than the FOR of line %d",
                    o->line);
                continue;
            }
            o->target2 = k;
            in->target = open[sp - 1];
        }
        sp--;
    }
    while (sp > 0) {
        const emu_insn_t *o = &j->insn[open[--sp]];
        err(c, o->line, 1, "%s has no %s", emu_job_op_name(o->op),
            o->op == EMU_OP_IFTHEN ? "ENDIF" : o->op == EMU_OP_WHILE ? "ENDWHILE" : "NEXT");
    }
}

/* Checks that need the whole job: NOP/END, labels, positions, MOVC groups. */
static void finish_job(pctx_t *c)
{
    emu_job_t *j = c->job;
    if (!c->have_job || !c->have_name || !c->have_pos || !c->have_npos || !c->have_inst) {
        const char *what = !c->have_job ? "/JOB" : !c->have_name ? "//NAME" :
                           !c->have_pos ? "//POS" : !c->have_npos ? "///NPOS" : "//INST";
        err(c, c->last_line > 0 ? c->last_line : 1, 0, "missing %s", what);
        if (!c->have_inst)
            return;
    }
    if (!c->have_date)
        err(c, c->last_line, 1, "missing ///DATE");
    if (!c->have_attr)
        err(c, c->last_line, 1, "missing ///ATTR");
    if (j->ninsn == 0 || j->insn[0].op != EMU_OP_NOP)
        err(c, j->ninsn ? j->insn[0].line : c->last_line, j->ninsn ? 1 : 0,
            "the first instruction must be NOP (ERROR 3200: NOP or END instruction not found)");
    if (!c->end_line)
        err(c, c->last_line, 1, "the job must end with END (ERROR 3200: NOP or END "
            "instruction not found)");
    if (c->blocks)
        match_blocks(c);
    for (int k = 0; k < j->ninsn; k++) {
        emu_insn_t *in = &j->insn[k];
        if (in->op == EMU_OP_JUMP) {
            const char *name = j->pool + in->text;
            for (int m = 0; m < j->ninsn; m++)
                if (j->insn[m].op == EMU_OP_LABEL && strcmp(j->pool + j->insn[m].text, name) == 0)
                    in->target = m;
            if (in->target < 0)
                err(c, in->line, in->a[0].index, "label '*%s' is not defined", name);
        }
        if (in->op >= EMU_OP_MOVJ && in->op <= EMU_OP_MOVC && in->a[0].kind == EMU_ARG_POS &&
            !j->cpos[in->a[0].index].defined)
            err(c, in->line, 6, "C%05d is not defined in //POS", in->a[0].index);
        if (in->op == EMU_OP_MOVC) {
            /* group: MOVCs in a row, closed by FPT or by a non-MOVC line */
            int k0 = k;
            while (k + 1 < j->ninsn && j->insn[k + 1].op == EMU_OP_MOVC && !j->insn[k].fpt)
                k++;
            int np = k - k0 + 1;
            if (np < 3 || np % 2 == 0) {
                err(c, j->insn[k0].line, 1, "MOVC arc has %d point%s; an arc needs three "
                    "consecutive MOVC points (or 5, 7, ...; close it with FPT)", np,
                    np == 1 ? "" : "s");
            }
            for (int m = k0; m <= k; m++)
                j->insn[m].movc = m == k0 ? 1 : ((m - k0) % 2 ? 2 : 3);
        }
    }
}

/* name -> //NAME <job name> ; the profile's length and characters. */
static void name_line(pctx_t *c, const emu_lex_line_t *ln)
{
    const char *s = ln->s;
    int n = ln->len;
    emu_job_t *j = c->job;
    if (c->phase != PH_JOB)
        err(c, ln->line, 1, "//NAME must follow /JOB");
    int alen;
    const char *arg = head_arg(s, n, "//NAME", &alen);
    int l = alen < (int)sizeof j->name - 1 ? alen : (int)sizeof j->name - 1;
    memcpy(j->name, arg, (size_t)l);
    j->name[l] = '\0';
    if (!jbi_name_ok(c->prof, j->name) || alen != l) {
        int ok_chars = 1;
        for (int i = 0; i < alen; i++)
            if (!((arg[i] >= 'A' && arg[i] <= 'Z') || (arg[i] >= '0' && arg[i] <= '9') ||
                  arg[i] == '_' || arg[i] == '-'))
                ok_chars = 0;
        if (alen == 0)
            err(c, ln->line, 7, "//NAME needs a job name");
        else if (alen > c->prof->name_max)
            err(c, ln->line, 8, "job name '%.*s' has %d characters (%s allows %d)",
                alen > 40 ? 40 : alen, arg, alen, c->prof->name, c->prof->name_max);
        else if (!ok_chars)
            err(c, ln->line, 8, "job name '%.*s' may contain only A-Z 0-9 _ -", alen, arg);
        else
            err(c, ln->line, 8, "job name '%.*s' must not start with a digit", alen, arg);
    }
    c->have_name = 1;
    c->phase = PH_NAME;
}

/* Parse buf as one job into j. */
static void parse_job(pctx_t *c, const char *buf, size_t len)
{
    emu_lex_t lx;
    emu_lex_line_t ln;
    emu_lex_init(&lx, buf, len);
    c->postype = -1;
    c->mode = -1;
    c->postype_ok = 1;
    while (emu_lex_next(&lx, &ln, c->file, c->d)) {
        const char *s = ln.s;
        int n = ln.len;
        c->last_line = ln.line;
        /* the tshikina grammar marks empty lines invalid and no export
         * has one (doc/jbi-format.md) */
        if (n == 0) {
            err(c, ln.line, 1, "blank line");
            continue;
        }
        if (c->phase == PH_INST && s[0] != '/') {
            inst_line(c, &ln);
            continue;
        }
        if (head_is(s, n, "/JOB")) {
            if (c->have_job || ln.line != 1)
                err(c, ln.line, 1, "/JOB must be the first line and appear once");
            c->have_job = 1;
            c->phase = PH_JOB;
            if (n != 4)
                err(c, ln.line, 5, "unexpected text after /JOB");
        } else if (!c->have_job && ln.line == 1) {
            err(c, 1, 1, "the first line must be /JOB");
            c->have_job = 1;
            c->phase = PH_JOB;
            if (head_is(s, n, "//NAME"))
                name_line(c, &ln);
        } else if (head_is(s, n, "//NAME")) {
            name_line(c, &ln);
        } else if (head_is(s, n, "///FOLDERNAME")) {
            if (!c->prof->folder)
                err(c, ln.line, 1, "///FOLDERNAME is DX100 and later, not %s", c->prof->name);
            if (c->phase != PH_NAME)
                err(c, ln.line, 1, "///FOLDERNAME must follow //NAME");
        } else if (head_is(s, n, "//POS")) {
            if (c->phase != PH_NAME)
                err(c, ln.line, 1, "//POS must follow //NAME");
            if (n != 5)
                err(c, ln.line, 6, "unexpected text after //POS");
            c->have_pos = 1;
            c->phase = PH_POS;
        } else if (head_is(s, n, "//ARGINFO")) {
            /* the argument types and names of the job (DX200 and later):
             * documentation for the pendant, nothing to check against */
            if (!c->prof->arginfo)
                err(c, ln.line, 1, "//ARGINFO is DX200 and later, not %s", c->prof->name);
            c->phase = PH_ARGINFO;
        } else if (head_is(s, n, "//INST")) {
            if (c->phase != PH_POS && c->phase != PH_ARGINFO)
                err(c, ln.line, 1, "//INST must follow //POS");
            if (n != 6)
                err(c, ln.line, 7, "unexpected text after //INST");
            check_npos(c);
            c->have_inst = 1;
            c->phase = PH_HEAD;
        /* //ARGINFO free text (argument names) runs until //INST */
        } else if (c->phase == PH_ARGINFO) {
            continue;                               /* [argument lines, refused above] */
        } else if (c->phase == PH_POS) {
            pos_line(c, &ln);
        } else if (c->phase == PH_HEAD && s[0] == '/') {
            inst_head(c, &ln);
        } else if (c->phase == PH_HEAD) {
            c->phase = PH_INST;
            inst_line(c, &ln);
        } else if (c->phase == PH_INST) {
            err(c, ln.line, 1, "header line after the first instruction");
        } else {
            err(c, ln.line, 1, "unexpected line before //POS: '%.*s'", n > 40 ? 40 : n, s);
        }
    }
    /* a job cut before //INST still gets its counts compared */
    if (c->phase == PH_POS && !c->have_inst)
        check_npos(c);
    finish_job(c);
}

/* ==== one job from its text ==== */

/* Free one job (emu_parse_int.h). */
void emu_parse_job_free(emu_job_t *j)
{
    if (!j)
        return;
    free(j->cpos);
    free(j->insn);
    free(j->pool);
    free(j->xn);
    free(j);
}

/* The instruction table is sized from the number of line ends (every
 * instruction is one line), capped at JBI_MAX_LINES + 1 so that the
 * overflow line itself can be reported; the string pool holds at most
 * the text of every line plus a NUL per string, which len + lines bounds. */
/* Parse one job from buf into a new emu_job_t; NULL on memory. */
emu_job_t *emu_parse_one(const char *file, const char *buf, size_t len,
                         const jbi_profile_t *prof, diag_t *d)
{
    emu_job_t *j = calloc(1, sizeof *j);
    if (!j)
        return NULL;
    size_t nl = 1;
    for (size_t i = 0; i < len; i++)
        nl += buf[i] == '\n' || buf[i] == '\r';
    size_t cap = nl < JBI_MAX_LINES + 1 ? nl : JBI_MAX_LINES + 1;
    j->cpos = calloc(EMU_MAX_CPOS, sizeof *j->cpos);
    j->insn = calloc(cap, sizeof *j->insn);
    j->cappool = len + nl + 16;
    j->pool = malloc(j->cappool);
    if (!j->cpos || !j->insn || !j->pool) {
        emu_parse_job_free(j);
        return NULL;
    }
    j->pool[0] = '\0';
    j->npool = 1;                                   /* offset 0 is "" */
    snprintf(j->file, sizeof j->file, "%s", file);
    pctx_t *c = calloc(1, sizeof *c);
    if (!c) {
        emu_parse_job_free(j);
        return NULL;
    }
    c->job = j;
    c->prof = prof;
    c->file = j->file;
    c->d = d;
    c->nerr0 = d->nerr;
    c->cap_insn = cap;
    parse_job(c, buf, len);
    free(c);
    return j;
}

