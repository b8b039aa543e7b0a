/* fileio.c - reading an input file into one heap buffer (STYLE 2.5). */
#include "fileio.h"

#include <errno.h>      /* errno, ENOMEM, EFBIG, EIO */
#include <stdio.h>      /* FILE, fopen, fread, fgetc */
#include <stdlib.h>     /* malloc, realloc, free */
#include <string.h>     /* strcmp */
#include <sys/stat.h>   /* fstat: size the buffer once for a regular file */

/* Read all of f; see fileio_read. */
static char *read_stream(FILE *f, size_t max, size_t *len, int *err)
{
    struct stat st;
    size_t cap = 1 << 16, n = 0;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode)) {
        if ((unsigned long long)st.st_size >= (unsigned long long)((size_t)-1 / 2) ||
            (max && (size_t)st.st_size > max)) {
            *err = EFBIG;       // [larger than allowed]
            return NULL;
        }
        cap = (size_t)st.st_size + 1;
    }
    char *buf = malloc(cap);
    if (!buf) {
        *err = ENOMEM;          // [alloc failed]
        return NULL;
    }
    for (;;) {
        if (n + 1 >= cap) {     /* full: grow only when more data comes */
            int ch = fgetc(f);
            if (ch == EOF)
                break;
            size_t nc = cap * 2;
            char *nb = (nc > cap && (!max || n < max)) ? realloc(buf, nc) : NULL;
            if (!nb) {
                free(buf);
                *err = (max && n >= max) ? EFBIG : ENOMEM;
                return NULL;
            }
            buf = nb;
            cap = nc;
            buf[n++] = (char)ch;
            continue;
        }
        size_t k = fread(buf + n, 1, cap - 1 - n, f);
        n += k;
        if (k == 0)
            break;
    }
    if (ferror(f) || (max && n > max)) {
        *err = ferror(f) ? (errno ? errno : EIO) : EFBIG;
        free(buf);
        return NULL;
    }
    buf[n] = 0;
    *len = n;
    return buf;
}

/* Open path (or take stdin for "-") and read it whole. */
char *fileio_read(const char *path, size_t max, size_t *len, int *err)
{
    *err = 0;
    if (strcmp(path, "-") == 0)
        return read_stream(stdin, max, len, err);
    FILE *f = fopen(path, "rb");
    if (!f) {
        *err = errno;
        return NULL;
    }
    char *buf = read_stream(f, max, len, err);
    fclose(f);
    return buf;
}
