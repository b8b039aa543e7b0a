/* gen_write.c - the bounded JBI line writer: every line of a job passes
 * here, so the file-level rules of doc/jbi-format.md hold by construction (CRLF on
 * every line, ASCII only, no blank lines, no leading spaces, at most
 * JBI_LINE_MAX bytes). Overflow is an error, never a truncation. */
#include "gen.h"

#include <stdarg.h>   /* va_list */
#include <stdio.h>    /* vsnprintf */
#include <string.h>   /* memcpy */

/* Start writing into buf[0..cap); buf NULL counts lines only. */
void gen_w_init(gen_w_t *w, char *buf, size_t cap)
{
    memset(w, 0, sizeof *w);
    w->buf = buf;
    w->cap = buf ? cap : 0;
    if (buf && cap)
        buf[0] = '\0';
}

/* Latch the first problem with its description. */
static int fail(gen_w_t *w, int code, const char *why, const char *line)
{
    if (!w->err) {
        w->err = code;
        snprintf(w->why, sizeof w->why, "%s: \"%.48s\"", why, line);
    }
    return -1;
}

/* line -> printable ASCII, no leading blank, 1..JBI_LINE_MAX bytes; + CRLF */
int gen_w_line(gen_w_t *w, const char *fmt, ...)
{
    char line[JBI_LINE_MAX + 1];
    va_list ap;
    if (w->err)
        return -1;
    va_start(ap, fmt);
    int k = vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    if (k < 0)
        return fail(w, 2, "cannot format a job line", "");
    if ((size_t)k > JBI_LINE_MAX)
        return fail(w, 1, "job line longer than the line limit", line);   /* [line overflow] */
    if (k == 0)
        return fail(w, 2, "blank job line", line);                        /* [no blank lines] */
    if (line[0] == ' ' || line[0] == '\t')
        return fail(w, 2, "job line starts with a space", line);          /* [no leading space] */
    for (int i = 0; i < k; i++) {
        unsigned char ch = (unsigned char)line[i];
        if (ch < 0x20 || ch > 0x7e)
            return fail(w, 2, "non-ASCII or control character in a job line", line);
    }
    if (w->buf) {
        if (w->len + (size_t)k + 3 > w->cap)
            return fail(w, 1, "job text larger than the output buffer", line);   /* [buffer overflow] */
        memcpy(w->buf + w->len, line, (size_t)k);
        w->len += (size_t)k;
        w->buf[w->len++] = '\r';
        w->buf[w->len++] = '\n';
        w->buf[w->len] = '\0';
    } else {
        w->len += (size_t)k + 2;
    }
    w->nlines++;
    return 0;
}
