/* json_son.c - JSON documents (strict jsmn) and the JSON frame export
 * (doc/export.md).
 *
 * This is the only file that includes jsmn. Strict jsmn still accepts a
 * few things JSON does not ([1 2], [1,], {"a" "b"}, tru, 01, nan), so
 * after tokenising, check_value() walks the token tree once and checks
 * the separators between tokens, the literals and the number grammar.
 * Everything else reads the checked tree through the frames_j* accessors.
 */
#define JSMN_STATIC
#define JSMN_STRICT
#define JSMN_PARENT_LINKS
#include <jsmn.h>

#include "json.h"

#include <errno.h>    /* errno, ERANGE */
#include <math.h>     /* isfinite, fabs */
#include <stdarg.h>   /* va_list */
#include <stdio.h>    /* snprintf */
#include <stdlib.h>   /* malloc, free, strtod */
#include <string.h>   /* memchr, memcmp, strlen */

#define JDEPTH_MAX 64          /* nesting limit: our schemas need 5 */
#define JNUM_MAX 400           /* longest number text accepted */
#define JLEN_MAX (1u << 30)    /* jsmn counts in int */

/* ==== tokenising and syntax ==== */

/* Shorthand for token i. */
static const jsmntok_t *tk(const json_doc_t *doc, int i)
{
    return &((const jsmntok_t *)doc->tok)[i];
}

/* Location of byte offset off (relative to buf). A UTF-8 BOM is not a
 * column (as in the CSV reader). */
static void loc_at(const char *buf, size_t off, int *line, int *col)
{
    diag_loc_from_offset(buf, off, line, col);
    if (*line == 1 && off >= 3 && memcmp(buf, "\xEF\xBB\xBF", 3) == 0)
        *col -= 3;
}

/* Error at byte offset off of buf. */
static int err_at(const char *buf, size_t off, const char *file, diag_t *d, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static int err_at(const char *buf, size_t off, const char *file, diag_t *d, const char *fmt, ...)
{
    char m[DIAG_MSG_LEN];
    va_list ap;
    int line, col;
    if (d->n >= DIAG_MAX)           /* dropped anyway: skip the linear location scan */
        return diag_error(d, file, 0, 0, "%s", "");
    va_start(ap, fmt);
    vsnprintf(m, sizeof m, fmt, ap);
    va_end(ap);
    loc_at(buf, off, &line, &col);
    return diag_error(d, file, line, col, "%s", m);
}

/* JSON whitespace. */
static int is_ws(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* Describe byte c for a message: 'x' or byte 0xNN. */
static void describe(char c, char *out, size_t cap)
{
    unsigned char u = (unsigned char)c;
    if (u >= 32 && u < 127)
        snprintf(out, cap, "'%c'", c);
    else
        snprintf(out, cap, "byte 0x%02x", u);
}

/* Innermost container opened but not closed in js[0..n), as found by a
 * fresh parse of that prefix: sets *open to its offset (or -1), *type,
 * *toksuper_type (type of the token a new value would attach to, 0 for
 * none) and *root_done (a complete root value precedes n). */
static void prefix_state(const char *js, size_t n, long *open, int *type, int *supertype,
                         int *root_done)
{
    jsmn_parser p;
    *open = -1;
    *type = 0;
    *supertype = 0;
    *root_done = 0;
    jsmn_init(&p);
    int r = jsmn_parse(&p, js, n, NULL, 0);
    if (r <= 0)
        return;
    jsmntok_t *t = malloc((size_t)r * sizeof *t);
    if (!t)
        return;                     // [no context when memory is short]
    jsmn_init(&p);
    r = jsmn_parse(&p, js, n, t, (unsigned)r);
    if (r >= 0 || r == JSMN_ERROR_PART) {
        for (int i = (int)p.toknext - 1; i >= 0; i--)
            if ((t[i].type == JSMN_OBJECT || t[i].type == JSMN_ARRAY) && t[i].end == -1) {
                *open = t[i].start;
                *type = t[i].type;
                break;
            }
        if (p.toknext > 0 && t[0].end != -1 && *open < 0)
            *root_done = 1;
        if (p.toksuper >= 0)
            *supertype = t[p.toksuper].type;
    }
    free(t);
}

/* Report a jsmn failure (code r at offset pos of js[0..n)) with the most
 * helpful message; off is js's offset in buf. */
static int syntax_error(const char *buf, size_t off, size_t n, int r, size_t pos, int pass,
                        const char *file, diag_t *d)
{
    const char *js = buf + off;
    long open;
    int otype, stype, done, ol = 0, oc = 0;
    char what[24];
    if (pos > n)
        pos = n;
    prefix_state(js, pos, &open, &otype, &stype, &done);
    if (open >= 0)
        loc_at(buf, off + (size_t)open, &ol, &oc);
    char closer = otype == JSMN_OBJECT ? '}' : ']', opener = otype == JSMN_OBJECT ? '{' : '[';
    if (done && pos < n)
        return err_at(buf, off + pos, file, d, "trailing characters after the JSON document");
    if (r == JSMN_ERROR_PART || pos >= n) {
        if (pos < n && js[pos] == '"')
            return err_at(buf, off + pos, file, d, "unterminated string");
        size_t e = n;
        while (e > 0 && is_ws(js[e - 1]))
            e--;
        if (open >= 0)
            return err_at(buf, off + e, file, d,
                          "unexpected end of input: '%c' expected (to close '%c' at line %d)",
                          closer, opener, ol);
        return err_at(buf, off + e, file, d, "unexpected end of input");
    }
    char c = js[pos];
    if (c == '"') {                 /* a bad escape: find it */
        for (size_t i = pos + 1; i < n && js[i] != '"'; i++) {
            if (js[i] != '\\')
                continue;
            char e = i + 1 < n ? js[i + 1] : 0;
            if (e == 'u') {
                size_t k = 0;
                while (k < 4 && i + 2 + k < n && strchr("0123456789abcdefABCDEF", js[i + 2 + k])
                       && js[i + 2 + k])
                    k++;
                if (k < 4)
                    return err_at(buf, off + i, file, d, "invalid \\u escape in string");
                i += 5;
            } else if (e && strchr("\"\\/bfnrt", e)) {
                i++;
            } else {
                describe(e, what, sizeof what);
                return err_at(buf, off + i, file, d, "invalid escape '\\' followed by %s in string",
                              what);
            }
        }
        return err_at(buf, off + pos, file, d, "invalid string");
    }
    if (c == '}' || c == ']') {
        if (open >= 0 && ((c == '}') != (otype == JSMN_OBJECT)))
            return err_at(buf, off + pos, file, d, "'%c' expected (to close '%c' at line %d) near '%c'",
                          closer, opener, ol, c);
        return err_at(buf, off + pos, file, d, "unexpected '%c'", c);
    }
    if ((n - pos >= 3 && memcmp(js + pos, "NaN", 3) == 0)
        || (n - pos >= 8 && memcmp(js + pos, "Infinity", 8) == 0))
        return err_at(buf, off + pos, file, d, "NaN and Infinity are not JSON numbers");
    if (pass == 1 && strchr("-0123456789tfn", c) && c) {
        size_t i = pos;             /* a primitive holding a bad byte */
        while (i < n && (unsigned char)js[i] >= 32 && (unsigned char)js[i] < 127)
            i++;
        describe(i < n ? js[i] : 0, what, sizeof what);
        return err_at(buf, off + i, file, d, "unexpected %s in a value", what);
    }
    if (stype == JSMN_OBJECT)
        return err_at(buf, off + pos, file, d, "expected a string key");
    if (stype == JSMN_STRING)
        return err_at(buf, off + pos, file, d, "expected ',' or '}'");
    describe(c, what, sizeof what);
    return err_at(buf, off + pos, file, d, "unexpected %s", what);
}

/* Offsets of the text a token occupies (strings with their quotes). */
static size_t tstart(const jsmntok_t *t)
{
    return (size_t)(t->type == JSMN_STRING ? t->start - 1 : t->start);
}
static size_t tend(const jsmntok_t *t)
{
    return (size_t)(t->type == JSMN_STRING ? t->end + 1 : t->end);
}

enum { GAP_NONE, GAP_COMMA, GAP_COLON };

/* gap -> ws [sep ws]: check the text between two tokens. closer is the
 * bracket that may follow (for messages). */
static int check_gap(const json_doc_t *doc, size_t base, size_t from, size_t to, int want,
                     char closer, diag_t *d)
{
    const char *js = doc->buf + base;
    int seps = 0;
    for (size_t i = from; i < to; i++) {
        char c = js[i];
        if (is_ws(c))
            continue;
        if ((c == ',' && want == GAP_COMMA) || (c == ':' && want == GAP_COLON)) {
            if (seps++ == 0)
                continue;
        }
        return err_at(doc->buf, base + i, doc->file, d, "unexpected '%c'", c);
    }
    if (want != GAP_NONE && seps == 0) {
        if (want == GAP_COLON)
            return err_at(doc->buf, base + to, doc->file, d, "expected ':' after the key");
        return err_at(doc->buf, base + to, doc->file, d, "expected ',' or '%c'", closer);
    }
    return 0;
}

/* Is s[0..n) a JSON number (-?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?) */
static int is_number(const char *s, size_t n)
{
    size_t i = 0;
    if (i < n && s[i] == '-')
        i++;
    if (i >= n)
        return 0;
    if (s[i] == '0')
        i++;
    else if (s[i] >= '1' && s[i] <= '9')
        while (i < n && s[i] >= '0' && s[i] <= '9')
            i++;
    else
        return 0;
    if (i < n && s[i] == '.') {
        size_t k = ++i;
        while (i < n && s[i] >= '0' && s[i] <= '9')
            i++;
        if (i == k)
            return 0;
    }
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-'))
            i++;
        size_t k = i;
        while (i < n && s[i] >= '0' && s[i] <= '9')
            i++;
        if (i == k)
            return 0;
    }
    return i == n;
}

/* Is s[0..n) a spelling of NaN or infinity (nan, -Infinity, inf...)? */
static int is_nonfinite(const char *s, size_t n)
{
    static const char *const words[] = {"nan", "inf", "infinity"};
    if (n > 0 && (s[0] == '-' || s[0] == '+')) {
        s++;
        n--;
    }
    for (size_t w = 0; w < sizeof words / sizeof words[0]; w++) {
        size_t k = strlen(words[w]);
        if (n != k)
            continue;
        size_t i = 0;
        while (i < k && (s[i] | 0x20) == words[w][i])
            i++;
        if (i == k)
            return 1;
    }
    return 0;
}

/* value -> object | array | string | number | true | false | null.
 * Checks token i and its subtree; *next gets the token after it. */
static int check_value(const json_doc_t *doc, size_t base, int i, int depth, int *next,
                       diag_t *d)
{
    const jsmntok_t *t = tk(doc, i);
    const char *js = doc->buf + base;
    if (depth > JDEPTH_MAX)
        return err_at(doc->buf, base + tstart(t), doc->file, d,
                      "nesting deeper than %d levels", JDEPTH_MAX);
    if (t->type == JSMN_STRING || t->type == JSMN_PRIMITIVE) {
        if (t->size != 0) {         /* e.g. ["a": 1]: something hangs off a value */
            size_t k = tend(t);
            while (is_ws(js[k]))
                k++;
            return err_at(doc->buf, base + k, doc->file, d, "unexpected '%c'", js[k]);
        }
        if (t->type == JSMN_STRING) {
            for (int k = t->start; k < t->end; k++)
                if ((unsigned char)js[k] < 32)
                    return err_at(doc->buf, base + (size_t)k, doc->file, d,
                                  "control character in string");
        } else {
            const char *s = js + t->start;
            size_t n = (size_t)(t->end - t->start);
            if (!(n == 4 && memcmp(s, "true", 4) == 0) && !(n == 5 && memcmp(s, "false", 5) == 0)
                && !(n == 4 && memcmp(s, "null", 4) == 0) && !is_number(s, n)) {
                if (is_nonfinite(s, n))
                    return err_at(doc->buf, base + (size_t)t->start, doc->file, d,
                                  "NaN and Infinity are not JSON numbers");
                return err_at(doc->buf, base + (size_t)t->start, doc->file, d,
                              "invalid value '%.*s'", n > 40 ? 40 : (int)n, s);
            }
        }
        *next = i + 1;
        return 0;
    }
    int obj = t->type == JSMN_OBJECT;
    char closer = obj ? '}' : ']';
    size_t pos = (size_t)t->start + 1;
    int k = i + 1;
    for (int m = 0; m < t->size; m++) {
        const jsmntok_t *c = tk(doc, k);
        if (check_gap(doc, base, pos, tstart(c), m == 0 ? GAP_NONE : GAP_COMMA, closer, d))
            return -1;
        if (obj) {                  /* member -> string ':' value */
            if (c->type != JSMN_STRING)
                return err_at(doc->buf, base + tstart(c), doc->file, d, "expected a string key");
            for (int q = c->start; q < c->end; q++)
                if ((unsigned char)js[q] < 32)
                    return err_at(doc->buf, base + (size_t)q, doc->file, d,
                                  "control character in string");
            if (c->size == 0) {
                size_t q = tend(c);
                while (q < (size_t)t->end - 1 && is_ws(js[q]))
                    q++;
                if (js[q] == ':')
                    return err_at(doc->buf, base + q + 1, doc->file, d, "expected a value after ':'");
                return err_at(doc->buf, base + q, doc->file, d, "expected ':' after the key");
            }
            int v = k + 1;
            const jsmntok_t *vt = tk(doc, v);
            if (check_gap(doc, base, tend(c), tstart(vt), GAP_COLON, closer, d))
                return -1;
            int after;
            if (check_value(doc, base, v, depth + 1, &after, d))
                return -1;
            if (c->size > 1)        /* {"a":1 "b":2}: jsmn hangs "b" on "a" */
                return err_at(doc->buf, base + tstart(tk(doc, after)), doc->file, d,
                              "expected ',' or '}'");
            pos = tend(vt);
            k = after;
        } else {
            int after;
            if (check_value(doc, base, k, depth + 1, &after, d))
                return -1;
            pos = tend(c);
            k = after;
        }
    }
    if (check_gap(doc, base, pos, (size_t)t->end - 1, GAP_NONE, closer, d))
        return -1;
    *next = k;
    return 0;
}

/* Tokenise buf[off..end) and check it; see frames.h. */
int json_parse(json_doc_t *doc, const char *buf, size_t off, size_t end, const char *file,
                  diag_t *d)
{
    doc->buf = buf;
    doc->file = file;
    doc->tok = NULL;
    doc->ntok = 0;
    doc->cur = NULL;
    if (end < off || end - off >= JLEN_MAX)
        return diag_error(d, file, 0, 0, "input too large (at most %u bytes)", JLEN_MAX); // [jsmn int offsets]
    if (end - off >= 3 && memcmp(buf + off, "\xEF\xBB\xBF", 3) == 0)
        off += 3;                   /* UTF-8 BOM */
    size_t n = end - off;
    const char *js = buf + off;
    const char *nul = memchr(js, 0, n);
    if (nul)
        return err_at(buf, (size_t)(nul - buf), file, d, "NUL byte in input"); // [jsmn stops at NUL]
    size_t k = 0;
    while (k < n && is_ws(js[k]))
        k++;
    if (k == n)
        return diag_error(d, file, 0, 0, "empty input");
    /* Depth first: jsmn walks back through the open containers for every
     * token, so 100,000 nested '[' would take minutes before check_value()
     * could refuse them. Strings are skipped; unbalanced input is left to
     * jsmn's own errors. */
    int depth = 0, instr = 0;
    for (size_t q = 0; q < n; q++) {
        char ch = js[q];
        if (instr) {
            if (ch == '\\')
                q++;
            else if (ch == '"')
                instr = 0;
        } else if (ch == '"') {
            instr = 1;
        } else if (ch == '[' || ch == '{') {
            if (++depth > JDEPTH_MAX)
                return err_at(buf, off + q, file, d, "nesting deeper than %d levels", JDEPTH_MAX);
        } else if (ch == ']' || ch == '}') {
            depth--;
        }
    }
    jsmn_parser p;
    jsmn_init(&p);
    int r = jsmn_parse(&p, js, n, NULL, 0);
    if (r < 0)
        return syntax_error(buf, off, n, r, p.pos, 1, file, d);
    if (r == 0)                     /* only separators, e.g. "," */
        return err_at(buf, off + k, file, d, "expected a JSON object at the top level");
    jsmntok_t *t = malloc((size_t)r * sizeof *t);
    if (!t)
        return diag_error(d, file, 0, 0, "out of memory (%d JSON tokens)", r); // [alloc failed]
    diag_cursor_t *cur = malloc(sizeof *cur);
    if (!cur) {
        free(t);
        return diag_error(d, file, 0, 0, "out of memory (JSON cursor)"); // [alloc failed]
    }
    diag_cursor_init(cur, buf);
    jsmn_init(&p);
    int r2 = jsmn_parse(&p, js, n, t, (unsigned)r);
    if (r2 < 0) {
        free(t);
        free(cur);
        return syntax_error(buf, off, n, r2, p.pos, 2, file, d);
    }
    doc->cur = cur;
    doc->tok = t;
    doc->ntok = r2;
    /* Offsets in tokens are relative to js; make them relative to buf. */
    for (int i = 0; i < r2; i++) {
        t[i].start += (int)off;
        t[i].end += (int)off;
    }
    int next;
    if (check_value(doc, 0, 0, 1, &next, d)) {
        json_free(doc);
        return -1;
    }
    size_t rootend = tend(&t[0]);
    for (size_t q = rootend; q < end; q++)
        if (!is_ws(buf[q])) {
            json_free(doc);
            return err_at(buf, q, file, d, "trailing characters after the JSON document");
        }
    if (next != r2) {               /* unreachable after the scan above; kept as a guard */
        json_free(doc);
        return err_at(buf, rootend, file, d, "trailing characters after the JSON document");
    }
    if (t[0].type != JSMN_OBJECT) {
        int e = json_error(doc, d, 0, "expected a JSON object at the top level, got %s",
                              json_typename(doc, 0));
        json_free(doc);
        return e;
    }
    return 0;
}

/* Free the token array and the location cursor. */
void json_free(json_doc_t *doc)
{
    free(doc->tok);
    free(doc->cur);
    doc->tok = NULL;
    doc->cur = NULL;
    doc->ntok = 0;
}

/* ==== accessors ==== */

/* Type of token i. */
json_type_t json_type(const json_doc_t *doc, int i)
{
    switch (tk(doc, i)->type) {
    case JSMN_OBJECT: return JSON_OBJECT;
    case JSMN_ARRAY: return JSON_ARRAY;
    case JSMN_STRING: return JSON_STRING;
    default: return JSON_PRIM;
    }
}

/* Members of an object, elements of an array. */
int json_size(const json_doc_t *doc, int i)
{
    const jsmntok_t *t = tk(doc, i);
    return t->type == JSMN_OBJECT || t->type == JSMN_ARRAY ? t->size : 0;
}

/* Token after the subtree of i (iterative: sizes count direct children). */
int json_next(const json_doc_t *doc, int i)
{
    int pending = 1;
    while (pending > 0 && i < doc->ntok) {
        pending += tk(doc, i)->size - 1;
        i++;
    }
    return i;
}

/* k-th element of an array or k-th member value of an object. */
int json_child(const json_doc_t *doc, int i, int k)
{
    const jsmntok_t *t = tk(doc, i);
    if (k < 0 || k >= json_size(doc, i))
        return -1;
    int j = i + 1;
    for (int m = 0; m < k; m++)
        j = json_next(doc, j);
    return t->type == JSMN_OBJECT ? j + 1 : j;
}

/* Byte range of token i's text. */
size_t json_start(const json_doc_t *doc, int i)
{
    return tstart(tk(doc, i));
}
size_t json_end(const json_doc_t *doc, int i)
{
    return tend(tk(doc, i));
}

/* Line and column of token i. */
void json_loc(const json_doc_t *doc, int i, int *line, int *col)
{
    size_t off = tstart(tk(doc, i));
    diag_cursor_loc(doc->cur, off, line, col);    /* tokens come in order: one pass */
    if (*line == 1 && off >= 3 && memcmp(doc->buf, "\xEF\xBB\xBF", 3) == 0)
        *col -= 3;
}

/* Error at token i. */
int json_error(const json_doc_t *doc, diag_t *d, int i, const char *fmt, ...)
{
    char m[DIAG_MSG_LEN];
    va_list ap;
    int line, col;
    if (d->n >= DIAG_MAX)           /* dropped anyway: skip the linear location scan */
        return diag_error(d, doc->file, 0, 0, "%s", "");
    va_start(ap, fmt);
    vsnprintf(m, sizeof m, fmt, ap);
    va_end(ap);
    json_loc(doc, i, &line, &col);
    return diag_error(d, doc->file, line, col, "%s", m);
}

/* Type name for messages. */
const char *json_typename(const json_doc_t *doc, int i)
{
    const jsmntok_t *t = tk(doc, i);
    switch (t->type) {
    case JSMN_OBJECT: return "an object";
    case JSMN_ARRAY: return "an array";
    case JSMN_STRING: return "a string";
    default: break;
    }
    char c = doc->buf[t->start];
    return c == 't' || c == 'f' ? "a boolean" : c == 'n' ? "null" : "a number";
}

/* Value of hex digit c (checked by the syntax pass). */
static unsigned hexval(char c)
{
    return c <= '9' ? (unsigned)(c - '0') : c <= 'F' ? (unsigned)(c - 'A' + 10)
                                                    : (unsigned)(c - 'a' + 10);
}

/* Append code point u as UTF-8; -2 when it does not fit. */
static int put_utf8(char *out, size_t cap, size_t *o, unsigned long u)
{
    char b[4];
    size_t n;
    if (u < 0x80) {
        b[0] = (char)u;
        n = 1;
    } else if (u < 0x800) {
        b[0] = (char)(0xC0 | (u >> 6));
        b[1] = (char)(0x80 | (u & 0x3F));
        n = 2;
    } else if (u < 0x10000) {
        b[0] = (char)(0xE0 | (u >> 12));
        b[1] = (char)(0x80 | ((u >> 6) & 0x3F));
        b[2] = (char)(0x80 | (u & 0x3F));
        n = 3;
    } else {
        b[0] = (char)(0xF0 | (u >> 18));
        b[1] = (char)(0x80 | ((u >> 12) & 0x3F));
        b[2] = (char)(0x80 | ((u >> 6) & 0x3F));
        b[3] = (char)(0x80 | (u & 0x3F));
        n = 4;
    }
    if (*o + n >= cap)
        return -2;
    memcpy(out + *o, b, n);
    *o += n;
    return 0;
}

/* Decode the string token i (escapes resolved) into out. */
int json_str(const json_doc_t *doc, int i, char *out, size_t cap, size_t *len)
{
    const jsmntok_t *t = tk(doc, i);
    if (t->type != JSMN_STRING)
        return -1;
    const char *s = doc->buf;
    size_t o = 0;
    int rc = 0;
    if (cap == 0)
        return -2;
    out[0] = 0;                     /* a failed decode leaves an empty string */
    for (int k = t->start; k < t->end; k++) {
        unsigned long u = (unsigned char)s[k];
        if (s[k] == '\\') {
            char e = s[++k];
            switch (e) {
            case 'b': u = '\b'; break;
            case 'f': u = '\f'; break;
            case 'n': u = '\n'; break;
            case 'r': u = '\r'; break;
            case 't': u = '\t'; break;
            case 'u':
                u = hexval(s[k + 1]) << 12 | hexval(s[k + 2]) << 8 | hexval(s[k + 3]) << 4
                  | hexval(s[k + 4]);
                k += 4;
                if (u >= 0xD800 && u < 0xDC00 && k + 6 < t->end && s[k + 1] == '\\'
                    && s[k + 2] == 'u') {
                    unsigned long lo = hexval(s[k + 3]) << 12 | hexval(s[k + 4]) << 8
                                     | hexval(s[k + 5]) << 4 | hexval(s[k + 6]);
                    if (lo >= 0xDC00 && lo < 0xE000) {
                        u = 0x10000 + ((u - 0xD800) << 10) + (lo - 0xDC00);
                        k += 6;
                    }
                }
                if (u == 0)
                    rc = -3;        // [\u0000 would cut a C string]
                break;
            default: u = (unsigned char)e; break;   /* " \ / */
            }
            if (u >= 0x80) {
                if (put_utf8(out, cap, &o, u)) {
                    out[0] = 0;
                    return -2;
                }
                continue;
            }
        }
        if (o + 1 >= cap) {
            out[0] = 0;
            return -2;
        }
        out[o++] = (char)u;
    }
    out[o] = 0;
    if (len)
        *len = o;
    return rc;
}

/* String value with type and length checks. */
int json_get_str(const json_doc_t *doc, int i, const char *what, char *out, size_t cap,
                    diag_t *d)
{
    int r = json_str(doc, i, out, cap, NULL);
    if (r == -1)
        return json_error(doc, d, i, "%s: expected a string, got %s", what,
                             json_typename(doc, i));
    if (r == -2)
        return json_error(doc, d, i, "%s: string too long (at most %zu bytes)", what, cap - 1);
    if (r == -3)
        return json_error(doc, d, i, "%s: string contains \\u0000", what);
    return 0;
}

/* Number token i into *v without reporting: 0 ok, 1 not a number, 2 too
 * long, 3 out of range. Messages are built only on failure (a large export
 * has a million numbers). */
static int num_quiet(const json_doc_t *doc, int i, double *v)
{
    const jsmntok_t *t = tk(doc, i);
    if (t->type != JSMN_PRIMITIVE || strchr("tfn", doc->buf[t->start]))
        return 1;
    size_t n = (size_t)(t->end - t->start);
    char tmp[JNUM_MAX + 1];
    if (n > JNUM_MAX)
        return 2;
    memcpy(tmp, doc->buf + t->start, n);
    tmp[n] = 0;
    errno = 0;
    double x = strtod(tmp, NULL);
    if (!isfinite(x) || (errno == ERANGE && fabs(x) > 1.0))
        return 3;
    *v = x;
    return 0;
}

/* Number value: type, range (finite) checks. */
int json_get_num(const json_doc_t *doc, int i, const char *what, double *v, diag_t *d)
{
    int e = num_quiet(doc, i, v);
    if (e == 0)
        return 0;
    const jsmntok_t *t = tk(doc, i);
    if (e == 1)
        return json_error(doc, d, i, "%s: expected a number, got %s", what,
                             json_typename(doc, i));
    if (e == 2)
        return json_error(doc, d, i, "%s: number too long", what);
    return json_error(doc, d, i, "%s: number %.*s is out of range", what,
                         (int)(t->end - t->start), doc->buf + t->start);
}

/* Integer value (a number without fraction, within int). */
int json_get_int(const json_doc_t *doc, int i, const char *what, int *v, diag_t *d)
{
    double x;
    if (json_get_num(doc, i, what, &x, d))
        return -1;
    if (x < -2147483647.0 || x > 2147483647.0 || x != (double)(long long)x)
        return json_error(doc, d, i, "%s: expected an integer, got %.*s", what,
                             (int)(json_end(doc, i) - json_start(doc, i)),
                             doc->buf + json_start(doc, i));
    *v = (int)x;
    return 0;
}

/* true / false. */
int json_get_bool(const json_doc_t *doc, int i, const char *what, int *v, diag_t *d)
{
    const jsmntok_t *t = tk(doc, i);
    if (t->type != JSMN_PRIMITIVE || (doc->buf[t->start] != 't' && doc->buf[t->start] != 'f'))
        return json_error(doc, d, i, "%s: expected true or false, got %s", what,
                             json_typename(doc, i));
    *v = doc->buf[t->start] == 't';
    return 0;
}

/* An array of exactly n numbers; every bad element is reported. */
int json_get_nums(const json_doc_t *doc, int i, const char *what, double *v, int n,
                     diag_t *d)
{
    if (tk(doc, i)->type != JSMN_ARRAY)
        return json_error(doc, d, i, "%s: expected an array of %d numbers, got %s", what, n,
                             json_typename(doc, i));
    if (tk(doc, i)->size != n)
        return json_error(doc, d, i, "%s: expected %d numbers, got %d", what, n,
                             tk(doc, i)->size);
    int bad = 0;
    char w[DIAG_MSG_LEN / 2];
    for (int k = 0, j = i + 1; k < n; k++, j++) {   /* elements are scalars when valid */
        int nested = tk(doc, j)->type == JSMN_OBJECT || tk(doc, j)->type == JSMN_ARRAY;
        if (!nested && num_quiet(doc, j, &v[k]) == 0)
            continue;
        snprintf(w, sizeof w, "%s[%d]", what, k);
        if (nested) {
            bad = json_error(doc, d, j, "%s: expected a number, got %s", w,
                                json_typename(doc, j));
            j = json_next(doc, j) - 1;
            continue;
        }
        bad = json_get_num(doc, j, w, &v[k], d);
    }
    return bad;
}

/* Does key token kt spell s? */
static int key_is(const json_doc_t *doc, int kt, const char *s)
{
    char k[NAME_MAX_LEN * 2];
    if (json_str(doc, kt, k, sizeof k, NULL))
        return 0;
    return strcmp(k, s) == 0;
}

/* Member value of obj named key. */
int json_find(const json_doc_t *doc, int obj, const char *key, int *keytok)
{
    int n = json_size(doc, obj);
    if (tk(doc, obj)->type != JSMN_OBJECT)
        return -1;
    for (int m = 0, k = obj + 1; m < n; m++) {
        if (key_is(doc, k, key)) {
            if (keytok)
                *keytok = k;
            return k + 1;
        }
        k = json_next(doc, k);
    }
    return -1;
}

/* Unknown and duplicate keys of obj. */
int json_check_keys(const json_doc_t *doc, int obj, const char *const *known,
                       const char *what, diag_t *d)
{
    int errs = 0, n = json_size(doc, obj);
    char k[NAME_MAX_LEN * 2];
    for (int m = 0, kt = obj + 1; m < n && errs < DIAG_MAX; m++, kt = json_next(doc, kt)) {
        int r = json_str(doc, kt, k, sizeof k, NULL);
        int ok = 0;
        if (r == 0 && known) {
            for (int q = 0; known[q]; q++)
                if (strcmp(known[q], k) == 0)
                    ok = 1;
        } else if (r == 0) {
            ok = 1;
        }
        if (!ok) {
            int len = (int)(json_end(doc, kt) - json_start(doc, kt)) - 2;
            json_error(doc, d, kt, "%s%sunknown key '%.*s'", what ? what : "", what ? ": " : "",
                          len > 60 ? 60 : len, doc->buf + json_start(doc, kt) + 1);
            errs++;
            continue;
        }
        for (int q = 0, qt = obj + 1; q < m; q++, qt = json_next(doc, qt))
            if (key_is(doc, qt, k)) {
                json_error(doc, d, kt, "%s%sduplicate key '%s'", what ? what : "",
                              what ? ": " : "", k);
                errs++;
                break;
            }
    }
    return errs;
}

