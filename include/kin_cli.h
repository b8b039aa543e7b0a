/* kin_cli.h - `cadolp --fk` and `cadolp --ik` (doc/kinematics.md#command-line). */
#ifndef CADOLP_KIN_CLI_H
#define CADOLP_KIN_CLI_H

#include <stdio.h>    /* FILE */
#include "cell.h"     /* cell_t */

/* The frames (both functions): without cell_frames, poses are the flange
 * (or the TCP of tool) in the ROBOT frame. With cell_frames (`--cell`),
 * poses are the TCP in the assembly frame A: TCP = robot.base * flange *
 * tool, the tool being the given one or else robot.tool; robot.base must
 * be numbers (a frame name is an error: it needs the export). */

/* joints "S,L,U,R,B,T"; tool "x,y,z,rx,ry,rz" or NULL.
 * Prints "x y z rx ry rz l,m,n,o,p,q" to out. Returns the exit code
 * (0 ok, 2 bad argument with a message on err). */
int kin_cli_fk(const cell_t *c, const char *joints, const char *tool, int cell_frames,
               FILE *out, FILE *err);

/* pose "x,y,z,rx,ry,rz"; prints one line per solution inside the limits,
 * "S L U R B T l,m,n,o,p,q", nearest to the cell's home first. Returns 0,
 * 1 when there is none (nothing on out, one line on err: "cadolp: --ik
 * POSE: no solution within the joint limits (WHY)", WHY being "out of
 * reach" or the joint past its limit), 2 on a bad argument. */
int kin_cli_ik(const cell_t *c, const char *pose, const char *tool, int cell_frames,
               FILE *out, FILE *err);

#endif
