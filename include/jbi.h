/* jbi.h - facts about the Motoman JBI job format shared by the generator
 * and the emulator: the controller profile table and canonical numbers.
 *
 * Profile limits follow doc/jbi-format.md. Only the NX100
 * profile is complete; DX100 is the later, wider format.
 */
#ifndef CADOLP_JBI_H
#define CADOLP_JBI_H

#include <stddef.h>   /* size_t */

typedef struct {
    const char *name;      /* "NX100" */
    int name_max;          /* //NAME length */
    int comment_max;       /* ' comments and ///COMM */
    int label_max;         /* characters after '*' */
    int rconf_fields;      /* ///RCONF width */
    int angle_decimals;    /* Rx,Ry,Rz in //POS */
    int pos_p_digits;      /* P digits in //POS lines (P0010=) */
    int ref_p_digits;      /* P digits in instructions (P0010) */
    int p_min, p_max;      /* P variable range */
    int tool_max;          /* ///TOOL range 0..tool_max */
    int io_max;            /* IN#/OT# range 1..io_max */
} jbi_profile_t;

/* The profile called name ("NX100", "DX100"; case-insensitive), or NULL. */
const jbi_profile_t *jbi_profile(const char *name);

/* 1 when s is a valid job name for the profile (A-Z 0-9 _ -, not starting
 * with a digit, at most name_max characters). */
int jbi_name_ok(const jbi_profile_t *p, const char *s);

/* Canonical number text: fixed decimals, "-0.00" written as "0.00". */
void jbi_fmt(char *out, size_t cap, double v, int decimals);

#endif
