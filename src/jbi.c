/* jbi.c - the JBI controller profile table and canonical number text
 * (doc/jbi-format.md). */
#include "jbi.h"

#include <ctype.h>    /* toupper */
#include <stdio.h>    /* snprintf */
#include <string.h>   /* strlen */

/* ==== profile table ==== */

/* One row per controller generation. NX100: manual HW0481924 4.1 (8-char
 * names, 6+2 RCONF fields, 2-decimal angles in the 2012 sample, 4-digit P
 * as in the paper). DX100: 32-char names, 24-field RCONF, 4-decimal
 * angles, 5-digit P in //POS (the DX100 exports). */
static const jbi_profile_t profiles[] = {
    { "NX100", 8, 32, 8, 8, 2, 4, 4, 0, 127, 23, 1024 },
    { "DX100", 32, 32, 8, 24, 4, 5, 4, 0, 127, 63, 2048 },
};

/* Case-insensitive string equality. */
static int eq_nocase(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (toupper((unsigned char)*a) != toupper((unsigned char)*b))
            return 0;
    return *a == *b;
}

/* The profile row called name. */
const jbi_profile_t *jbi_profile(const char *name)
{
    if (!name)
        return NULL;
    for (size_t i = 0; i < sizeof profiles / sizeof profiles[0]; i++)
        if (eq_nocase(profiles[i].name, name))
            return &profiles[i];
    return NULL;
}

/* ==== names and numbers ==== */

/* name -> [A-Z_-][A-Z0-9_-]{0,name_max-1} (doc/jbi-format.md: avoid a leading digit). */
int jbi_name_ok(const jbi_profile_t *p, const char *s)
{
    size_t n = s ? strlen(s) : 0;
    if (!p || n == 0 || n > (size_t)p->name_max)
        return 0;                               /* [empty or too long] */
    if (s[0] >= '0' && s[0] <= '9')
        return 0;                               /* [leading digit] */
    for (size_t i = 0; i < n; i++) {
        char c = s[i];
        int ok = (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
        if (!ok)
            return 0;                           /* [bad character] */
    }
    return 1;
}

/* Fixed decimals, as the controller canonicalises numbers (doc/jbi-format.md). */
void jbi_fmt(char *out, size_t cap, double v, int decimals)
{
    if (!out || cap == 0)
        return;
    if (decimals < 0)
        decimals = 0;
    if (decimals > 9)
        decimals = 9;
    if (v != v)
        v = 0.0;                                /* NaN never reaches a job */
    int k = snprintf(out, cap, "%.*f", decimals, v);
    if (k < 0 || (size_t)k >= cap) {
        out[0] = '\0';                          /* [does not fit] */
        return;
    }
    /* "-0.00" (a tiny negative rounded to zero) is written "0.00". */
    if (out[0] == '-') {
        int zero = 1;
        for (const char *c = out + 1; *c; c++)
            if (*c != '0' && *c != '.')
                zero = 0;
        if (zero)
            memmove(out, out + 1, strlen(out));
    }
}
