/* fileio.h - the one way both programs read an input file whole. */
#ifndef CADOLP_FILEIO_H
#define CADOLP_FILEIO_H

#include <stddef.h>   /* size_t */

/* Read the whole file at path ("-" = standard input) into a new
 * NUL-terminated heap buffer; the caller free()s it. *len gets the length
 * without the NUL. On failure NULL, with *err set to the errno value:
 * ENOMEM when memory ran out, EFBIG when the file exceeds max bytes
 * (max 0: no limit), otherwise what fopen/fread reported. */
char *fileio_read(const char *path, size_t max, size_t *len, int *err);

#endif
