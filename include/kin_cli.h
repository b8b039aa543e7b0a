/* kin_cli.h - `cadolp --fk` and `cadolp --ik` (DESIGN section 9). */
#ifndef CADOLP_KIN_CLI_H
#define CADOLP_KIN_CLI_H

#include <stdio.h>    /* FILE */
#include "cell.h"     /* cell_t */

/* joints "S,L,U,R,B,T"; tool "x,y,z,rx,ry,rz" or NULL for the flange.
 * Prints "x y z rx ry rz l,m,n,o,p,q" to out. Returns the exit code
 * (0 ok, 2 bad argument with a message on err). */
int kin_cli_fk(const cell_t *c, const char *joints, const char *tool, FILE *out, FILE *err);

/* pose "x,y,z,rx,ry,rz"; prints one line per solution inside the limits,
 * "S L U R B T l,m,n,o,p,q", nearest to the cell's home first. Returns 0,
 * 1 when unreachable (nothing printed), 2 on a bad argument. */
int kin_cli_ik(const cell_t *c, const char *pose, const char *tool, FILE *out, FILE *err);

#endif
