/* json.h - JSON documents: strict jsmn plus the syntax checks jsmn leaves
 * loose, and typed accessors that report "file:line:col: error:". json.c
 * is the only file that includes jsmn; the frame export and the cell file
 * read JSON through this interface.
 */
#ifndef CADOLP_JSON_H
#define CADOLP_JSON_H

#include <stddef.h>   /* size_t */
#include "diag.h"     /* diag_t, diag_cursor_t */

/* json_parse tokenises buf[off..end) with strict jsmn and checks the
 * syntax jsmn leaves loose (separators, literals, number grammar, depth);
 * the document must be one object (a UTF-8 BOM at off is skipped).
 * Token 0 is the root. Token offsets and all locations count from the
 * start of buf. */
typedef enum { JSON_OBJECT = 1, JSON_ARRAY, JSON_STRING, JSON_PRIM } json_type_t;

typedef struct {
    const char *buf;           /* the whole input (not owned) */
    const char *file;
    void *tok;                 /* token array (owned, json_free) */
    int ntok;
    diag_cursor_t *cur;        /* location cursor over buf (owned) */
} json_doc_t;

int json_parse(json_doc_t *doc, const char *buf, size_t off, size_t end,
                const char *file, diag_t *d);
void json_free(json_doc_t *doc);
json_type_t json_type(const json_doc_t *doc, int i);
int json_size(const json_doc_t *doc, int i);   /* members or elements */
int json_next(const json_doc_t *doc, int i);   /* token after i's subtree */
int json_child(const json_doc_t *doc, int i, int k);   /* k-th element/value, or -1 */
size_t json_start(const json_doc_t *doc, int i);   /* offsets in buf, quotes and */
size_t json_end(const json_doc_t *doc, int i);     /* brackets included */
void json_loc(const json_doc_t *doc, int i, int *line, int *col);
/* "an object", "an array", "a string", "a number", "a boolean", "null" */
const char *json_typename(const json_doc_t *doc, int i);
/* Decoded string value into out (cap bytes). 0, -1 not a string, -2 too
 * long, -3 contains \u0000. *len gets the decoded length (may be NULL). */
int json_str(const json_doc_t *doc, int i, char *out, size_t cap, size_t *len);
/* The following report their own errors as "<what>: ..." at token i. */
int json_get_str(const json_doc_t *doc, int i, const char *what, char *out,
                    size_t cap, diag_t *d);
int json_get_num(const json_doc_t *doc, int i, const char *what, double *v, diag_t *d);
int json_get_int(const json_doc_t *doc, int i, const char *what, int *v, diag_t *d);
int json_get_bool(const json_doc_t *doc, int i, const char *what, int *v, diag_t *d);
/* An array of exactly n numbers. */
int json_get_nums(const json_doc_t *doc, int i, const char *what, double *v, int n,
                     diag_t *d);
/* Error "fmt..." at token i (file:line:col). Returns -1. */
int json_error(const json_doc_t *doc, diag_t *d, int i, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* Member value of object obj whose key is key, or -1. keytok gets the key
 * token (may be NULL). */
int json_find(const json_doc_t *doc, int obj, const char *key, int *keytok);
/* Report unknown and duplicate keys of object obj: known is a NULL-ended
 * list; what prefixes the messages ("frame 'x'", "press"). Returns the
 * number of errors. */
int json_check_keys(const json_doc_t *doc, int obj, const char *const *known,
                       const char *what, diag_t *d);

#endif
