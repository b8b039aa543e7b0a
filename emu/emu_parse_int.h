/* emu_parse_int.h - between the loader's two halves: emu_parse.c turns
 * one job's text into an emu_job_t, emu_load.c reads the files and walks
 * the call tree (emu_job.h is the public side).
 */
#ifndef CADOLP_EMU_PARSE_INT_H
#define CADOLP_EMU_PARSE_INT_H

#include <stddef.h>   /* size_t */
#include "diag.h"     /* diag_t */
#include "emu_job.h"  /* emu_job_t */
#include "jbi.h"      /* jbi_profile_t */

/* Parse buf[0..len) as one job named file with the profile's checks;
 * every problem goes to d. A new job (free with emu_parse_job_free), or
 * NULL when memory runs out. */
emu_job_t *emu_parse_one(const char *file, const char *buf, size_t len,
                         const jbi_profile_t *prof, diag_t *d);

/* Free one job (NULL is fine). */
void emu_parse_job_free(emu_job_t *j);

#endif
