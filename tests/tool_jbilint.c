/* tool_jbilint.c - an independent checker of the JBI rules of doc/jbi-format.md
 * (NX100 profile), written from the spec and sharing no code with the
 * generator or the emulator: it uses libc only.
 *
 *     tool_jbilint [--paper] [--pmax N] FILE...
 *
 * Prints "FILE:LINE:COL: error: ..." for every problem found and exits 1
 * when there was any (2 on a usage error), 0 when every file is clean.
 * --paper accepts the paper's 2-decimal MOVL speeds (Fig. 8: V=169.00).
 *
 * Rules (doc/jbi-format.md):
 *  - CRLF on every line including the last; ASCII only; no blank lines;
 *    no leading spaces;
 *  - /JOB, //NAME, //POS, ///NPOS, position block, //INST, ///DATE,
 *    [///COMM], ///ATTR, ///GROUPn, NOP ... END, nothing after END;
 *  - job name <= 8 of A-Z 0-9 _ -, not starting with a digit; comments,
 *    ///COMM and MSG text <= 32; labels <= 8, unique, every jump target
 *    defined;
 *  - //POS: X/Y/Z 3 decimals, angles 2 decimals in (-180, 180], ///RCONF
 *    8 fields of 0/1 before Cartesian data, ///NPOS counts = data lines;
 *  - VJ= 2 decimals in 0.01..100.00, V= 1 decimal, T= 2 decimals in
 *    0.01..655.35, PL 0..8, ACC/DEC 20..100;
 *  - P references with 4 digits, defined in //POS, inside P0000..P0127;
 *  - only the doc/jbi-format.md instruction subset.
 */
#include <ctype.h>    /* isdigit, isupper */
#include <stdarg.h>   /* va_list */
#include <stdio.h>    /* fprintf, fopen */
#include <stdlib.h>   /* malloc, strtod, strtol */
#include <string.h>   /* strcmp, strncmp, memcpy */

#define NAME_MAX_CH   8     /* //NAME length (NX100) */
#define COMM_MAX_CH   32    /* ' comments, ///COMM, MSG text */
#define LABEL_MAX_CH  8     /* characters after '*' */
#define RCONF_FIELDS  8     /* l,m,n,o,p,q + two reserved */
#define TOOL_MAX      23    /* ///TOOL, ///USER */
#define IO_MAX        1024  /* IN#/OT# numbers */
#define VAR_MAX       99    /* B/I/D000..099 */
#define MAX_LABELS    4096  /* JBI_MAX_LINES is 4000 */
#define MAX_JUMPS     8192
#define MAX_TOKENS    24
#define LINE_CAP      1024  /* longer lines are checked on their first bytes */

#define SHOW(n) ((n) > 60 ? 60 : (n))   /* quoted text in messages */

typedef struct { const char *s; int col; int len; } tok_t;

typedef struct {
    char name[LABEL_MAX_CH + 8];
    int line, col;
} label_t;

/* Everything one file's check needs: no file-scope state. */
typedef struct {
    const char *file;
    int paper;                      /* --paper */
    int pmax;                       /* highest P number allowed */
    int nerr;
    /* position section */
    int npos[6], npos_line, npos_seen;
    int ndata[6];                   /* C, BC, EC, P, BP, EX lines */
    int postype, rectan, pulse, rconf;   /* modal state: seen */
    unsigned char pdef[10000];      /* P numbers defined in //POS */
    unsigned char cdef[100000];     /* C numbers defined */
    /* instruction section */
    label_t labels[MAX_LABELS];
    int nlabels;
    label_t jumps[MAX_JUMPS];       /* targets, checked at the end */
    int njumps;
    int moves;                      /* motion instructions seen */
    int group_seen;
} lint_t;

enum { K_C, K_BC, K_EC, K_P, K_BP, K_EX };
static const char *const kind_name[6] = { "C", "BC", "EC", "P", "BP", "EX" };

/* Report one problem: "file:line:col: error: ..." (line 0: "file: error:"). */
static void err(lint_t *L, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static void err(lint_t *L, int line, int col, const char *fmt, ...)
{
    va_list ap;
    if (line > 0)
        fprintf(stdout, "%s:%d:%d: error: ", L->file, line, col);
    else
        fprintf(stdout, "%s: error: ", L->file);
    va_start(ap, fmt);
    vfprintf(stdout, fmt, ap);
    va_end(ap);
    fputc('\n', stdout);
    L->nerr++;
}

/* ==== small lexical helpers ==== */

/* Split s (len bytes, starting at column col0) at spaces. */
static int split(const char *s, int len, int col0, tok_t *t, int max)
{
    int n = 0, i = 0;
    while (i < len) {
        while (i < len && s[i] == ' ')
            i++;
        if (i >= len)
            break;
        int st = i;
        while (i < len && s[i] != ' ')
            i++;
        if (n < max) {
            t[n].s = s + st;
            t[n].col = col0 + st;
            t[n].len = i - st;
            n++;
        }
    }
    return n;
}

/* Token equals the word w. */
static int teq(const tok_t *t, const char *w)
{
    return (int)strlen(w) == t->len && strncmp(t->s, w, (size_t)t->len) == 0;
}

/* Token starts with prefix p. */
static int tpre(const tok_t *t, const char *p)
{
    size_t n = strlen(p);
    return (size_t)t->len >= n && strncmp(t->s, p, n) == 0;
}

/* Copy a token (or any span) to a NUL-terminated buffer. */
static void tcopy(char *out, size_t cap, const char *s, int len)
{
    size_t n = (size_t)len < cap - 1 ? (size_t)len : cap - 1;
    memcpy(out, s, n);
    out[n] = '\0';
}

/* s[0..len) is -?digits.digits with exactly dec decimals (dec 0: an
 * integer without a point). */
static int fixed_ok(const char *s, int len, int dec)
{
    int i = 0, d = 0;
    if (i < len && s[i] == '-')
        i++;
    int st = i;
    while (i < len && isdigit((unsigned char)s[i]))
        i++;
    if (i == st)
        return 0;
    if (dec == 0)
        return i == len;
    if (i >= len || s[i] != '.')
        return 0;
    i++;
    while (i < len && isdigit((unsigned char)s[i])) {
        i++;
        d++;
    }
    return i == len && d == dec;
}

/* The number in s[0..len) (already format-checked). */
static double num(const char *s, int len)
{
    char b[64];
    tcopy(b, sizeof b, s, len);
    return strtod(b, NULL);
}

/* Parse digits s[0..len) into *v; returns the digit count or 0. */
static int digits(const char *s, int len, long *v)
{
    int i = 0;
    long x = 0;
    while (i < len && isdigit((unsigned char)s[i])) {
        if (x < 1000000)
            x = x * 10 + (s[i] - '0');
        i++;
    }
    *v = x;
    return i == len ? i : 0;
}

/* ==== operands ==== */

/* P reference in an instruction: P + 4 digits, in range, defined. */
static int check_pref(lint_t *L, int line, const tok_t *t)
{
    long v;
    int nd = digits(t->s + 1, t->len - 1, &v);
    if (t->len < 2 || t->s[0] != 'P' || nd == 0) {
        err(L, line, t->col, "expected a P variable, found '%.*s'", SHOW(t->len), t->s);
        return -1;
    }
    if (nd != 4) {
        err(L, line, t->col, "P reference '%.*s' must have 4 digits (P%04ld)", SHOW(t->len), t->s, v);
        return -1;
    }
    if (v > L->pmax) {
        err(L, line, t->col, "'%.*s' is outside P0000..P%04d", SHOW(t->len), t->s, L->pmax);
        return -1;
    }
    if (!L->pdef[v]) {
        err(L, line, t->col, "'%.*s' is not defined in //POS", SHOW(t->len), t->s);
        return -1;
    }
    return 0;
}

/* C reference: C + 5 digits, defined in //POS. */
static int check_cref(lint_t *L, int line, const tok_t *t)
{
    long v;
    int nd = digits(t->s + 1, t->len - 1, &v);
    if (nd != 5) {
        err(L, line, t->col, "C reference '%.*s' must have 5 digits", SHOW(t->len), t->s);
        return -1;
    }
    if (!L->cdef[v]) {
        err(L, line, t->col, "'%.*s' is not defined in //POS", SHOW(t->len), t->s);
        return -1;
    }
    return 0;
}

/* B/I/D variable: letter + 3 digits, 000..099. Returns the letter or 0. */
static int check_var(lint_t *L, int line, const tok_t *t, int quiet)
{
    long v;
    if (t->len < 2 || !strchr("BID", t->s[0]) || !digits(t->s + 1, t->len - 1, &v)) {
        if (!quiet)
            err(L, line, t->col, "expected a B, I or D variable, found '%.*s'", SHOW(t->len), t->s);
        return 0;
    }
    if (t->len != 4) {
        err(L, line, t->col, "variable '%.*s' must have 3 digits", SHOW(t->len), t->s);
        return 0;
    }
    if (v > VAR_MAX) {
        err(L, line, t->col, "variable '%.*s' is outside %c000..%c%03d", SHOW(t->len), t->s,
            t->s[0], t->s[0], VAR_MAX);
        return 0;
    }
    return t->s[0];
}

/* IN#(n) / OT#(n) with n in 1..IO_MAX; the rest after ')' goes to *rest. */
static int check_io(lint_t *L, int line, const char *s, int len, int col, int want_out,
                    int *used)
{
    const char *pre = want_out == 1 ? "OT#(" : want_out == 0 ? "IN#(" : NULL;
    int ok = 0;
    if (pre) {
        ok = len >= 4 && strncmp(s, pre, 4) == 0;
    } else {
        ok = len >= 4 && (strncmp(s, "IN#(", 4) == 0 || strncmp(s, "OT#(", 4) == 0);
    }
    if (!ok) {
        err(L, line, col, "expected %s(n), found '%.*s'", pre ? (want_out ? "OT#" : "IN#") : "IN#/OT#",
            len, s);
        return -1;
    }
    int i = 4;
    long v = 0;
    int st = i;
    while (i < len && isdigit((unsigned char)s[i])) {
        if (v < 100000)
            v = v * 10 + (s[i] - '0');
        i++;
    }
    if (i == st || i >= len || s[i] != ')') {
        err(L, line, col, "malformed signal '%.*s'", len, s);
        return -1;
    }
    if (v < 1 || v > IO_MAX) {
        err(L, line, col, "signal number %ld outside 1..%d", v, IO_MAX);
        return -1;
    }
    *used = i + 1;
    return 0;
}

/* "=ON" / "=OFF" (or " ON"/" OFF" as a token): returns 0 ok. */
static int onoff(const char *s, int len)
{
    return (len == 2 && strncmp(s, "ON", 2) == 0) || (len == 3 && strncmp(s, "OFF", 3) == 0) ? 0 : -1;
}

/* cond -> IN#(n)=ON|OFF | OT#(n)=ON|OFF | var op (var | int) */
static void check_cond(lint_t *L, int line, const tok_t *t)
{
    int used = 0;
    if (tpre(t, "IN#(") || tpre(t, "OT#(")) {
        if (check_io(L, line, t->s, t->len, t->col, -1, &used) < 0)
            return;
        if (used >= t->len || t->s[used] != '=' || onoff(t->s + used + 1, t->len - used - 1) < 0)
            err(L, line, t->col, "condition '%.*s' must be =ON or =OFF", SHOW(t->len), t->s);
        return;
    }
    /* var op value */
    int i = 0;
    while (i < t->len && !strchr("=<>", t->s[i]))
        i++;
    if (i == t->len) {
        err(L, line, t->col, "malformed condition '%.*s'", SHOW(t->len), t->s);
        return;
    }
    tok_t v = { t->s, t->col, i };
    if (!check_var(L, line, &v, 0))
        return;
    int j = i;
    while (j < t->len && strchr("=<>", t->s[j]))
        j++;
    char op[4];
    tcopy(op, sizeof op, t->s + i, j - i);
    if (strcmp(op, "=") && strcmp(op, "<>") && strcmp(op, "<") && strcmp(op, ">")
        && strcmp(op, "<=") && strcmp(op, ">=")) {
        err(L, line, t->col + i, "unknown comparison '%s'", op);
        return;
    }
    tok_t r = { t->s + j, t->col + j, t->len - j };
    if (r.len == 0 || (!fixed_ok(r.s, r.len, 0) && !check_var(L, line, &r, 1)))
        err(L, line, r.col, "expected a number or a variable after '%s'", op);
}

/* "IF cond" at t[i], or nothing. */
static void check_if(lint_t *L, int line, const tok_t *t, int n, int i, const char *ins)
{
    if (i >= n)
        return;
    if (!teq(&t[i], "IF")) {
        err(L, line, t[i].col, "unexpected '%.*s' after %s", SHOW(t[i].len), t[i].s, ins);
        return;
    }
    if (i + 1 >= n) {
        err(L, line, t[i].col, "IF without a condition");
        return;
    }
    check_cond(L, line, &t[i + 1]);
    if (i + 2 < n)
        err(L, line, t[i + 2].col, "unexpected '%.*s' after the condition", t[i + 2].len, t[i + 2].s);
}

/* T=<2 decimals in 0.01..655.35> */
static void check_t(lint_t *L, int line, const tok_t *t)
{
    const char *v = t->s + 2;
    int n = t->len - 2;
    if (!fixed_ok(v, n, 2)) {
        err(L, line, t->col, "T= needs 2 decimals, found '%.*s'", SHOW(t->len), t->s);
        return;
    }
    double x = num(v, n);
    if (x < 0.01 - 1e-9 || x > 655.35 + 1e-9)
        err(L, line, t->col, "T=%.*s outside 0.01..655.35", n, v);
}

/* Integer tag NAME=n in lo..hi. */
static void check_int_tag(lint_t *L, int line, const tok_t *t, int skip, long lo, long hi)
{
    const char *v = t->s + skip;
    int n = t->len - skip;
    long x;
    if (n <= 0 || !digits(v, n, &x)) {
        err(L, line, t->col, "'%.*s' needs an integer", SHOW(t->len), t->s);
        return;
    }
    if (x < lo || x > hi)
        err(L, line, t->col, "'%.*s' outside %ld..%ld", SHOW(t->len), t->s, lo, hi);
}

/* ==== instructions ==== */

/* move -> MOVJ pos VJ=f [PL=n] [ACC=n] [DEC=n] | MOVL/MOVC pos V=f [...] */
static void check_move(lint_t *L, int line, const tok_t *t, int n)
{
    int j = teq(&t[0], "MOVJ");
    L->moves++;
    if (n < 2) {
        err(L, line, t[0].col, "%.*s needs a position", SHOW(t[0].len), t[0].s);
        return;
    }
    if (t[1].s[0] == 'P')
        check_pref(L, line, &t[1]);
    else if (t[1].s[0] == 'C')
        check_cref(L, line, &t[1]);
    else
        err(L, line, t[1].col, "expected a position (Pnnnn), found '%.*s'", SHOW(t[1].len), t[1].s);
    int speed = 0, pl = 0, acc = 0, dec = 0;
    for (int i = 2; i < n; i++) {
        const tok_t *a = &t[i];
        if (j && tpre(a, "VJ=")) {
            if (!fixed_ok(a->s + 3, a->len - 3, 2)) {
                err(L, line, a->col, "VJ= needs 2 decimals, found '%.*s'", SHOW(a->len), a->s);
            } else {
                double x = num(a->s + 3, a->len - 3);
                if (x < 0.01 - 1e-9 || x > 100.0 + 1e-9)
                    err(L, line, a->col, "VJ=%.*s outside 0.01..100.00", a->len - 3, a->s + 3);
            }
            speed++;
        } else if (!j && tpre(a, "V=")) {
            int ok1 = fixed_ok(a->s + 2, a->len - 2, 1);
            int ok2 = L->paper && fixed_ok(a->s + 2, a->len - 2, 2);
            if (!ok1 && !ok2) {
                err(L, line, a->col, "V= needs 1 decimal, found '%.*s'", SHOW(a->len), a->s);
            } else {
                double x = num(a->s + 2, a->len - 2);
                if (x < 0.1 - 1e-9 || x > 9999.9 + 1e-9)
                    err(L, line, a->col, "V=%.*s outside 0.1..9999.9", a->len - 2, a->s + 2);
            }
            speed++;
        } else if (tpre(a, "PL=")) {
            check_int_tag(L, line, a, 3, 0, 8);
            pl++;
        } else if (tpre(a, "ACC=")) {
            check_int_tag(L, line, a, 4, 20, 100);
            acc++;
        } else if (tpre(a, "DEC=")) {
            check_int_tag(L, line, a, 4, 20, 100);
            dec++;
        } else {
            err(L, line, a->col, "unknown tag '%.*s' for %.*s", SHOW(a->len), a->s, SHOW(t[0].len), t[0].s);
        }
    }
    if (speed != 1)
        err(L, line, t[0].col, "%.*s needs exactly one %s", SHOW(t[0].len), t[0].s, j ? "VJ=" : "V=");
    if (pl > 1 || acc > 1 || dec > 1)
        err(L, line, t[0].col, "repeated tag in %.*s", SHOW(t[0].len), t[0].s);
}

/* Record a label definition or a jump target (beyond cap: not checked). */
static void add_label(label_t *tab, int *n, int cap, const char *s, int len, int line, int col)
{
    if (*n >= cap)
        return;
    tcopy(tab[*n].name, sizeof tab[*n].name, s, len);
    tab[*n].line = line;
    tab[*n].col = col;
    (*n)++;
}

/* label -> '*' name (1..8 of A-Z 0-9 _ -) */
static int label_ok(const char *s, int len)
{
    if (len < 1 || len > LABEL_MAX_CH)
        return 0;
    for (int i = 0; i < len; i++)
        if (!(isupper((unsigned char)s[i]) || isdigit((unsigned char)s[i]) || s[i] == '_' || s[i] == '-'))
            return 0;
    return 1;
}

/* A job name: 1..8 of A-Z 0-9 _ -, not starting with a digit. */
static const char *name_problem(const char *s, int len)
{
    if (len == 0)
        return "is empty";
    if (len > NAME_MAX_CH)
        return "is longer than 8 characters";
    if (isdigit((unsigned char)s[0]))
        return "starts with a digit";
    for (int i = 0; i < len; i++)
        if (!(isupper((unsigned char)s[i]) || isdigit((unsigned char)s[i]) || s[i] == '_' || s[i] == '-'))
            return "has a character outside A-Z 0-9 _ -";
    return NULL;
}

/* One instruction line of the body (after NOP). */
static void check_insn(lint_t *L, int line, const char *s, int len, int col0)
{
    if (s[0] == '\'') {                               /* comment */
        if (len - 1 > COMM_MAX_CH)
            err(L, line, col0, "comment is %d characters, more than %d", len - 1, COMM_MAX_CH);
        return;
    }
    if (s[0] == '*') {                                /* label */
        int n = 1;
        while (n < len && s[n] != ' ')
            n++;
        if (n != len)
            err(L, line, col0 + n, "text after the label");
        if (!label_ok(s + 1, n - 1)) {
            err(L, line, col0, "label '%.*s' must be 1..%d of A-Z 0-9 _ -", n - 1, s + 1, LABEL_MAX_CH);
            return;
        }
        for (int i = 0; i < L->nlabels; i++)
            if ((int)strlen(L->labels[i].name) == n - 1 && !strncmp(L->labels[i].name, s + 1, (size_t)(n - 1))) {
                err(L, line, col0, "label '*%.*s' already defined at line %d", n - 1, s + 1,
                    L->labels[i].line);
                return;
            }
        add_label(L->labels, &L->nlabels, MAX_LABELS, s + 1, n - 1, line, col0);
        return;
    }
    if (s[0] == '/') {
        err(L, line, col0, "header line '%.*s' inside the instructions", SHOW(len), s);
        return;
    }
    if (!strncmp(s, "MSG ", 4)) {                     /* MSG "text" */
        const char *q = s + 4;
        int ql = len - 4;
        if (ql < 2 || q[0] != '"' || q[ql - 1] != '"' || memchr(q + 1, '"', (size_t)(ql - 2))) {
            err(L, line, col0 + 4, "MSG needs one quoted text");
            return;
        }
        if (ql - 2 > COMM_MAX_CH)
            err(L, line, col0 + 4, "MSG text is %d characters, more than %d", ql - 2, COMM_MAX_CH);
        return;
    }
    tok_t t[MAX_TOKENS];
    int n = split(s, len, col0, t, MAX_TOKENS);
    if (n == 0)
        return;
    const tok_t *op = &t[0];
    if (teq(op, "NOP")) {
        err(L, line, op->col, "NOP is allowed only as the first instruction");
    } else if (teq(op, "END")) {
        /* handled by the caller */
    } else if (teq(op, "MOVJ") || teq(op, "MOVL") || teq(op, "MOVC")) {
        check_move(L, line, t, n);
    } else if (teq(op, "DOUT")) {                     /* DOUT OT#(n) ON|OFF */
        int used;
        if (n != 3) {
            err(L, line, op->col, "DOUT needs OT#(n) ON|OFF");
            return;
        }
        if (check_io(L, line, t[1].s, t[1].len, t[1].col, 1, &used) == 0 && used != t[1].len)
            err(L, line, t[1].col, "malformed signal '%.*s'", SHOW(t[1].len), t[1].s);
        if (onoff(t[2].s, t[2].len) < 0)
            err(L, line, t[2].col, "DOUT value must be ON or OFF, found '%.*s'", SHOW(t[2].len), t[2].s);
    } else if (teq(op, "PULSE")) {                    /* PULSE OT#(n) [T=t] */
        int used;
        if (n < 2 || n > 3) {
            err(L, line, op->col, "PULSE needs OT#(n) [T=t]");
            return;
        }
        if (check_io(L, line, t[1].s, t[1].len, t[1].col, 1, &used) == 0 && used != t[1].len)
            err(L, line, t[1].col, "malformed signal '%.*s'", SHOW(t[1].len), t[1].s);
        if (n == 3) {
            if (tpre(&t[2], "T="))
                check_t(L, line, &t[2]);
            else
                err(L, line, t[2].col, "unknown tag '%.*s' for PULSE", SHOW(t[2].len), t[2].s);
        }
    } else if (teq(op, "WAIT")) {                     /* WAIT IN#(n)=ON|OFF [T=t] */
        if (n < 2 || n > 3) {
            err(L, line, op->col, "WAIT needs a condition [T=t]");
            return;
        }
        if (!tpre(&t[1], "IN#(") && !tpre(&t[1], "OT#("))
            err(L, line, t[1].col, "WAIT needs IN#(n)=ON|OFF, found '%.*s'", SHOW(t[1].len), t[1].s);
        else
            check_cond(L, line, &t[1]);
        if (n == 3) {
            if (tpre(&t[2], "T="))
                check_t(L, line, &t[2]);
            else
                err(L, line, t[2].col, "unknown tag '%.*s' for WAIT", SHOW(t[2].len), t[2].s);
        }
    } else if (teq(op, "TIMER")) {                    /* TIMER T=t */
        if (n != 2 || !tpre(&t[1], "T=")) {
            err(L, line, op->col, "TIMER needs T=t");
            return;
        }
        check_t(L, line, &t[1]);
    } else if (teq(op, "JUMP") || teq(op, "CALL")) {  /* JUMP *L [IF c] | JUMP/CALL JOB:N [IF c] */
        if (n < 2) {
            err(L, line, op->col, "%.*s needs a target", SHOW(op->len), op->s);
            return;
        }
        if (teq(op, "JUMP") && t[1].s[0] == '*') {
            if (!label_ok(t[1].s + 1, t[1].len - 1))
                err(L, line, t[1].col, "label '%.*s' must be 1..%d of A-Z 0-9 _ -", t[1].len - 1,
                    t[1].s + 1, LABEL_MAX_CH);
            else
                add_label(L->jumps, &L->njumps, MAX_JUMPS, t[1].s + 1, t[1].len - 1, line, t[1].col);
        } else if (tpre(&t[1], "JOB:")) {
            const char *why = name_problem(t[1].s + 4, t[1].len - 4);
            if (why)
                err(L, line, t[1].col, "job name '%.*s' %s", t[1].len - 4, t[1].s + 4, why);
        } else {
            err(L, line, t[1].col, "%.*s target must be %sJOB:<name>, found '%.*s'", SHOW(op->len), op->s,
                teq(op, "JUMP") ? "*<label> or " : "", SHOW(t[1].len), t[1].s);
        }
        check_if(L, line, t, n, 2, "the target");
    } else if (teq(op, "RET") || teq(op, "PAUSE")) {  /* RET [IF c] */
        check_if(L, line, t, n, 1, op->len == 3 ? "RET" : "PAUSE");
    } else if (teq(op, "SET") || teq(op, "ADD") || teq(op, "SUB")) {
        if (n != 3) {
            err(L, line, op->col, "%.*s needs two operands", SHOW(op->len), op->s);
            return;
        }
        if (t[1].s[0] == 'P') {                       /* position arithmetic */
            check_pref(L, line, &t[1]);
            if (t[2].s[0] == 'P')
                check_pref(L, line, &t[2]);
            else
                err(L, line, t[2].col, "%.*s on a P variable needs a P operand, found '%.*s'",
                    SHOW(op->len), op->s, SHOW(t[2].len), t[2].s);
        } else {
            int k = check_var(L, line, &t[1], 0);
            if (k && !fixed_ok(t[2].s, t[2].len, 0)) {
                int k2 = check_var(L, line, &t[2], 1);
                if (!k2)
                    err(L, line, t[2].col, "expected a number or a %c variable, found '%.*s'", k,
                        SHOW(t[2].len), t[2].s);
            }
        }
    } else if (teq(op, "INC") || teq(op, "DEC")) {
        if (n != 2) {
            err(L, line, op->col, "%.*s needs one variable", SHOW(op->len), op->s);
            return;
        }
        check_var(L, line, &t[1], 0);
    } else if (teq(op, "SFTON")) {                    /* SFTON Pnnnn [BF|RF|TF|UF#(n)] */
        if (n < 2 || n > 3) {
            err(L, line, op->col, "SFTON needs a P variable [frame]");
            return;
        }
        check_pref(L, line, &t[1]);
        if (n == 3 && !teq(&t[2], "BF") && !teq(&t[2], "RF") && !teq(&t[2], "TF") && !tpre(&t[2], "UF#("))
            err(L, line, t[2].col, "unknown frame '%.*s' for SFTON", SHOW(t[2].len), t[2].s);
    } else if (teq(op, "SFTOF")) {
        if (n != 1)
            err(L, line, t[1].col, "SFTOF takes no operand");
    } else {
        err(L, line, op->col, "unknown instruction '%.*s'", SHOW(op->len), op->s);
    }
}

/* ==== position section ==== */

/* A data line: <kind><digits>=v,v,... */
static void check_data(lint_t *L, int line, const char *s, int len, int col0)
{
    int k;
    int pre;
    if (len >= 2 && !strncmp(s, "BC", 2)) { k = K_BC; pre = 2; }
    else if (len >= 2 && !strncmp(s, "EC", 2)) { k = K_EC; pre = 2; }
    else if (len >= 2 && !strncmp(s, "BP", 2)) { k = K_BP; pre = 2; }
    else if (len >= 2 && !strncmp(s, "EX", 2)) { k = K_EX; pre = 2; }
    else if (s[0] == 'C') { k = K_C; pre = 1; }
    else if (s[0] == 'P') { k = K_P; pre = 1; }
    else {
        err(L, line, col0, "unexpected line '%.*s' in //POS", SHOW(len), s);
        return;
    }
    const char *eq = memchr(s, '=', (size_t)len);
    long v;
    int nd = eq ? digits(s + pre, (int)(eq - s) - pre, &v) : 0;
    if (!eq || nd == 0) {
        err(L, line, col0, "malformed position line '%.*s'", SHOW(len), s);
        return;
    }
    L->ndata[k]++;
    if (k == K_P) {
        if (nd != 4)
            err(L, line, col0, "P variable '%.*s' must have 4 digits", (int)(eq - s), s);
        else if (v > L->pmax)
            err(L, line, col0, "'%.*s' is outside P0000..P%04d", (int)(eq - s), s, L->pmax);
        else if (L->pdef[v])
            err(L, line, col0, "'%.*s' defined twice", (int)(eq - s), s);
        else
            L->pdef[v] = 1;
    } else if (k == K_C && nd == 5) {
        if (L->cdef[v])
            err(L, line, col0, "'%.*s' defined twice", (int)(eq - s), s);
        L->cdef[v] = 1;
    }
    if (k == K_C || k == K_P) {
        if (!L->postype || (!L->rectan && !L->pulse)) {
            err(L, line, col0, "position data before ///POSTYPE and ///RECTAN or ///PULSE");
            return;
        }
        if (L->rectan && !L->rconf) {
            err(L, line, col0, "Cartesian data before ///RCONF");
            return;
        }
    }
    /* values */
    const char *p = eq + 1;
    const char *end = s + len;
    int nv = 0;
    while (p <= end) {
        const char *c = memchr(p, ',', (size_t)(end - p));
        const char *e = c ? c : end;
        int vl = (int)(e - p), vc = col0 + (int)(p - s);
        if ((k == K_C || k == K_P) && L->rectan) {
            int dec = nv < 3 ? 3 : 2;
            if (nv >= 6) {
                /* counted below */
            } else if (!fixed_ok(p, vl, dec)) {
                err(L, line, vc, "%s needs %d decimals, found '%.*s'",
                    nv < 3 ? "X/Y/Z" : "an angle", dec, vl, p);
            } else if (nv >= 3) {
                double a = num(p, vl);
                if (a <= -180.0 || a > 180.0)
                    err(L, line, vc, "angle %.*s outside (-180, 180]", vl, p);
            }
        } else if (!fixed_ok(p, vl, 0)) {
            err(L, line, vc, "pulse value needs an integer, found '%.*s'", vl, p);
        }
        nv++;
        if (!c)
            break;
        p = c + 1;
    }
    if ((k == K_C || k == K_P) && nv != 6)
        err(L, line, col0, "%s line has %d values, expected 6", kind_name[k], nv);
}

/* ///RCONF l,m,n,o,p,q,0,0 */
static void check_rconf(lint_t *L, int line, const char *s, int len, int col0)
{
    int nf = 0, i = 0;
    while (i <= len) {
        int st = i;
        while (i < len && s[i] != ',')
            i++;
        if (i - st != 1 || (s[st] != '0' && s[st] != '1'))
            err(L, line, col0 + st, "///RCONF field %d must be 0 or 1", nf + 1);
        nf++;
        i++;
    }
    if (nf != RCONF_FIELDS)
        err(L, line, col0, "///RCONF has %d fields, expected %d", nf, RCONF_FIELDS);
    L->rconf = 1;
}

/* ///NPOS c,bc,ec,p,bp,ex */
static void check_npos(lint_t *L, int line, const char *s, int len, int col0)
{
    int nf = 0, i = 0;
    L->npos_seen = 1;
    L->npos_line = line;
    while (i <= len && nf < 7) {
        int st = i;
        while (i < len && s[i] != ',')
            i++;
        long v;
        if (i == st || !digits(s + st, i - st, &v))
            err(L, line, col0 + st, "///NPOS field %d must be a count", nf + 1);
        else if (nf < 6)
            L->npos[nf] = (int)v;
        nf++;
        i++;
    }
    if (nf != 6)
        err(L, line, col0, "///NPOS has %d fields, expected 6", nf);
}

/* Small-integer modal line (///TOOL n, ///USER n). */
static void check_small(lint_t *L, int line, const char *what, const char *s, int len, int col0)
{
    long v;
    if (len == 0 || !digits(s, len, &v) || v > TOOL_MAX)
        err(L, line, col0, "%s needs a number 0..%d", what, TOOL_MAX);
}

/* ==== the file ==== */

enum { S_JOB, S_NAME, S_POS, S_NPOS, S_POSDATA, S_DATE, S_HDR, S_BODY, S_AFTER };

/* ///DATE YYYY/MM/DD HH:MM */
static void check_date(lint_t *L, int line, const char *s, int len, int col0)
{
    static const char pat[] = "dddd/dd/dd dd:dd";
    int ok = len == (int)sizeof pat - 1;
    for (int i = 0; ok && i < len; i++)
        ok = pat[i] == 'd' ? isdigit((unsigned char)s[i]) != 0 : s[i] == pat[i];
    if (ok) {
        int mo = (s[5] - '0') * 10 + (s[6] - '0'), d = (s[8] - '0') * 10 + (s[9] - '0');
        int h = (s[11] - '0') * 10 + (s[12] - '0'), mi = (s[14] - '0') * 10 + (s[15] - '0');
        ok = mo >= 1 && mo <= 12 && d >= 1 && d <= 31 && h <= 23 && mi <= 59;
    }
    if (!ok)
        err(L, line, col0, "///DATE must be YYYY/MM/DD HH:MM, found '%.*s'", SHOW(len), s);
}

/* ///ATTR a,b,... from JD DD SC RO WO RW RJ */
static void check_attr(lint_t *L, int line, const char *s, int len, int col0)
{
    static const char *const ok[] = { "JD", "DD", "SC", "RO", "WO", "RW", "RJ" };
    int i = 0;
    while (i <= len) {
        int st = i, good = 0;
        while (i < len && s[i] != ',')
            i++;
        for (size_t k = 0; k < sizeof ok / sizeof ok[0]; k++)
            if (i - st == 2 && !strncmp(s + st, ok[k], 2))
                good = 1;
        if (!good)
            err(L, line, col0 + st, "unknown ///ATTR attribute '%.*s'", i - st, s + st);
        i++;
    }
}

/* Check one line's content in the current state; returns the new state. */
static int check_line(lint_t *L, int st, int line, const char *s, int len, int col0)
{
#define IS(w) (len == (int)strlen(w) && !strncmp(s, w, strlen(w)))
#define PRE(w) (len >= (int)strlen(w) && !strncmp(s, w, strlen(w)))
    switch (st) {
    case S_JOB:
        if (!IS("/JOB"))
            err(L, line, col0, "expected /JOB, found '%.*s'", SHOW(len), s);
        return S_NAME;
    case S_NAME:
        if (!PRE("//NAME ")) {
            err(L, line, col0, "expected //NAME <name>, found '%.*s'", SHOW(len), s);
        } else {
            const char *why = name_problem(s + 7, len - 7);
            if (why)
                err(L, line, col0 + 7, "job name '%.*s' %s", len - 7, s + 7, why);
        }
        return S_POS;
    case S_POS:
        if (!IS("//POS"))
            err(L, line, col0, "expected //POS, found '%.*s'", SHOW(len), s);
        return S_NPOS;
    case S_NPOS:
        if (!PRE("///NPOS ")) {
            err(L, line, col0, "expected ///NPOS, found '%.*s'", SHOW(len), s);
            return S_POSDATA;
        }
        check_npos(L, line, s + 8, len - 8, col0 + 8);
        return S_POSDATA;
    case S_POSDATA:
        if (IS("//INST"))
            return S_DATE;
        if (PRE("///TOOL ")) {
            check_small(L, line, "///TOOL", s + 8, len - 8, col0 + 8);
        } else if (PRE("///USER ")) {
            check_small(L, line, "///USER", s + 8, len - 8, col0 + 8);
        } else if (PRE("///POSTYPE ")) {
            static const char *const ty[] = { "PULSE", "BASE", "ROBOT", "TOOL", "USER", "MTOOL" };
            int good = 0;
            for (size_t k = 0; k < sizeof ty / sizeof ty[0]; k++)
                if (len - 11 == (int)strlen(ty[k]) && !strncmp(s + 11, ty[k], strlen(ty[k])))
                    good = 1;
            if (!good)
                err(L, line, col0 + 11, "unknown ///POSTYPE '%.*s'", len - 11, s + 11);
            L->postype = 1;
        } else if (IS("///RECTAN")) {
            L->rectan = 1;
            L->pulse = 0;
        } else if (IS("///PULSE")) {
            L->pulse = 1;
            L->rectan = 0;
        } else if (PRE("///RCONF ")) {
            check_rconf(L, line, s + 9, len - 9, col0 + 9);
        } else if (s[0] == '/') {
            err(L, line, col0, "unexpected header line '%.*s' in //POS", SHOW(len), s);
        } else {
            check_data(L, line, s, len, col0);
        }
        return S_POSDATA;
    case S_DATE:
        if (!PRE("///DATE ")) {
            err(L, line, col0, "expected ///DATE after //INST, found '%.*s'", SHOW(len), s);
            return check_line(L, S_HDR, line, s, len, col0);
        }
        check_date(L, line, s + 8, len - 8, col0 + 8);
        return S_HDR;
    case S_HDR:
        if (PRE("///COMM ") || IS("///COMM")) {
            if (len - 8 > COMM_MAX_CH)
                err(L, line, col0 + 8, "///COMM is %d characters, more than %d", len - 8, COMM_MAX_CH);
            return S_HDR;
        }
        if (PRE("///ATTR ")) {
            check_attr(L, line, s + 8, len - 8, col0 + 8);
            return S_HDR;
        }
        if (PRE("///GROUP")) {
            int k = 8;
            if (k >= len || s[k] < '1' || s[k] > '4' || k + 1 >= len || s[k + 1] != ' ')
                err(L, line, col0, "malformed ///GROUPn line");
            else if (strncmp(s + k + 2, "RB1", 3) || len != k + 5)
                err(L, line, col0 + k + 2, "control group must be RB1 for one HP6, found '%.*s'",
                    len - k - 2, s + k + 2);
            L->group_seen = 1;
            return S_HDR;
        }
        if (IS("NOP"))
            return S_BODY;
        if (s[0] == '/')
            err(L, line, col0, "unexpected header line '%.*s'", SHOW(len), s);
        else
            err(L, line, col0, "expected NOP before the first instruction, found '%.*s'", SHOW(len), s);
        return S_HDR;
    case S_BODY:
        if (IS("END"))
            return S_AFTER;
        check_insn(L, line, s, len, col0);
        return S_BODY;
    default:
        err(L, line, col0, "text after END");
        return S_AFTER;
    }
#undef IS
#undef PRE
}

/* Check the whole buffer. */
static void lint_buf(lint_t *L, const unsigned char *b, size_t n)
{
    int st = S_JOB, line = 0;
    size_t i = 0;
    char tmp[LINE_CAP];
    if (n == 0) {
        err(L, 1, 1, "empty file");
        return;
    }
    while (i < n) {
        size_t s = i;
        while (i < n && b[i] != '\n' && b[i] != '\r')
            i++;
        size_t e = i;                   /* content is b[s..e) */
        line++;
        if (i >= n) {
            err(L, line, (int)(e - s) + 1, "last line does not end in CRLF");
        } else if (b[i] == '\r' && i + 1 < n && b[i + 1] == '\n') {
            i += 2;
        } else if (b[i] == '\r') {
            err(L, line, (int)(e - s) + 1, "line ends in CR without LF");
            i += 1;
        } else {
            err(L, line, (int)(e - s) + 1, "line ends in LF without CR");
            i += 1;
        }
        int len = (int)(e - s);
        for (int k = 0; k < len; k++) {             /* the first bad byte only */
            unsigned char c = b[s + (size_t)k];
            if (c >= 0x80) {
                err(L, line, k + 1, "non-ASCII byte 0x%02X", c);
                break;
            }
            if (c < 0x20 || c == 0x7f) {
                err(L, line, k + 1, "control character 0x%02X", c);
                break;
            }
        }
        if (len == 0) {
            err(L, line, 1, "blank line");
            continue;
        }
        if (b[s] == ' ' || b[s] == '\t')
            err(L, line, 1, "line starts with a space");
        /* the content, leading blanks skipped, for the structural checks */
        int off = 0;
        while (off < len && (b[s + (size_t)off] == ' ' || b[s + (size_t)off] == '\t'))
            off++;
        int cl = len - off < LINE_CAP - 1 ? len - off : LINE_CAP - 1;
        if (cl == 0)
            continue;
        memcpy(tmp, b + s + off, (size_t)cl);
        tmp[cl] = '\0';
        st = check_line(L, st, line, tmp, cl, off + 1);
    }
    /* end of file */
    if (st != S_AFTER) {
        static const char *const want[] = { "/JOB", "//NAME", "//POS", "///NPOS", "//INST",
                                            "///DATE", "NOP", "END", "" };
        err(L, line, 1, "file ends before %s", want[st]);
    }
    if (L->npos_seen)
        for (int k = 0; k < 6; k++)
            if (L->npos[k] != L->ndata[k])
                err(L, L->npos_line, 1, "///NPOS says %d %s position%s, //POS has %d", L->npos[k],
                    kind_name[k], L->npos[k] == 1 ? "" : "s", L->ndata[k]);
    if (L->moves > 0 && !L->group_seen)
        err(L, line, 1, "motion instructions without ///GROUP1");
    for (int j = 0; j < L->njumps; j++) {
        int found = 0;
        for (int k = 0; k < L->nlabels && !found; k++)
            found = !strcmp(L->jumps[j].name, L->labels[k].name);
        if (!found)
            err(L, L->jumps[j].line, L->jumps[j].col, "jump to undefined label '*%s'", L->jumps[j].name);
    }
}

/* Read a whole file; NULL on failure. */
static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 65536, len = 0;
    unsigned char *b = malloc(cap);
    while (b) {
        size_t r = fread(b + len, 1, cap - len, f);
        len += r;
        if (len < cap)
            break;
        unsigned char *nb = realloc(b, cap * 2);
        if (!nb) {
            free(b);
            b = NULL;
            break;
        }
        b = nb;
        cap *= 2;
    }
    fclose(f);
    *n = len;
    return b;
}

int main(int argc, char **argv)
{
    int paper = 0, pmax = 127, files = 0, bad = 0;
    for (int a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--paper")) {
            paper = 1;
        } else if (!strcmp(argv[a], "--pmax") && a + 1 < argc) {
            pmax = atoi(argv[++a]);
            if (pmax < 0 || pmax > 9999) {
                fprintf(stderr, "tool_jbilint: --pmax needs 0..9999\n");
                return 2;
            }
        } else if (argv[a][0] == '-' && argv[a][1]) {
            fprintf(stderr, "usage: tool_jbilint [--paper] [--pmax N] FILE...\n");
            return 2;
        }
    }
    for (int a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--paper"))
            continue;
        if (!strcmp(argv[a], "--pmax")) {
            a++;
            continue;
        }
        lint_t *L = calloc(1, sizeof *L);
        if (!L) {
            fprintf(stderr, "tool_jbilint: out of memory\n");
            return 2;
        }
        L->file = argv[a];
        L->paper = paper;
        L->pmax = pmax;
        size_t n = 0;
        unsigned char *b = slurp(argv[a], &n);
        if (!b) {
            err(L, 0, 0, "cannot read the file");
        } else {
            lint_buf(L, b, n);
            free(b);
        }
        bad |= L->nerr > 0;
        free(L);
        files++;
    }
    if (files == 0) {
        fprintf(stderr, "usage: tool_jbilint [--paper] [--pmax N] FILE...\n");
        return 2;
    }
    return bad;
}
