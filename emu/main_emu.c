/* main_emu.c - nx100emu: load a JBI job like the NX100 would, run it in
 * virtual time against the cell model, report (DESIGN 7, doc/emulator.md).
 *
 *   nx100emu [--cell FILE] [options] job.jbi
 *
 * Exit: 0 the job reached END without alarm, 1 alarm, 2 rejected job or
 * bad input, 3 internal error (memory, writing a result file).
 */
#include <errno.h>    /* errno, ENOMEM */
#include <stdio.h>    /* FILE, fprintf */
#include <stdlib.h>   /* strtod, malloc */
#include <string.h>   /* strcmp, strrchr */

#include "cell.h"         /* cell_t */
#include "diag.h"         /* diag_t */
#include "emu_cell.h"     /* emu_cell_t */
#include "emu_coll.h"     /* emu_coll_create, emu_coll_install */
#include "emu_job.h"      /* emu_job_load_buf, emu_vm_* */
#include "emu_report.h"   /* emu_report_* */
#include "emu_run.h"      /* emu_run */
#include "fileio.h"       /* fileio_read */
#include "frames.h"       /* cell_load_file */
#include "jbi.h"          /* jbi_profile */

static const char usage[] =
    "usage: nx100emu [options] job.jbi\n"
    "  --cell FILE         cell file or frames export with an embedded cell\n"
    "  --profile NAME      controller profile (NX100, DX100)\n"
    "  --period MS         interpolation period in ms (4)\n"
    "  --start S,L,U,R,B,T start joints in degrees (default robot.home)\n"
    "  --max-time S        virtual-time limit in s (3600)\n"
    "  --resume-after S    continue S virtual seconds after a PAUSE\n"
    "  --wait-continue     a WAIT T= that expires goes on with the next line\n"
    "                      (controller behaviour) instead of alarm A_WAIT_TIMEOUT\n"
    "  --no-skip           tick every period even while only waiting\n"
    "  --no-collisions     do not check collisions (on by default)\n"
    "  --all-collisions    record every contact and run on (--json lists them);\n"
    "                      the first one is the alarm\n"
    "  --json              print one JSON object instead of the report\n"
    "  --trace FILE.csv    one row per tick: time, line, joints, TCP, IO\n"
    "  --svg FILE.svg      path simulation and IO timeline\n"
    "  -q                  no report (exit status only)\n";

/* Parse a number; 0 ok. */
static int num(const char *s, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end || errno)
        return -1;
    *out = v;
    return 0;
}

/* Parse "a,b,c,d,e,f". */
static int six(const char *s, double v[6])
{
    char *end;
    for (int i = 0; i < 6; i++) {
        errno = 0;
        v[i] = strtod(s, &end);
        if (end == s || errno)
            return -1;
        if (i < 5) {
            if (*end != ',')
                return -1;
            s = end + 1;
        } else if (*end) {
            return -1;
        }
    }
    return 0;
}

/* Print the messages of a rejected input and return exit status 2. */
static int rejected(const diag_t *d, int json, const emu_report_info_t *info)
{
    diag_print(d, stderr);
    if (json)
        emu_report_json_rejected(stdout, d, info);
    return 2;
}

/* Parse the options, load cell and job, run, report; exit 0/1/2/3. */
int main(int argc, char **argv)
{
    const char *cell_path = NULL, *job_path = NULL, *trace_path = NULL, *svg_path = NULL;
    const char *prof_name = "NX100";
    int json = 0, quiet = 0, wait_continue = 0, coll_on = 1, coll_all = 0;
    emu_cell_opts_t co;
    emu_run_opts_t ro;
    emu_cell_opts_default(&co);
    emu_run_opts_default(&ro);

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        double x;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(a, "--json")) {
            json = 1;
        } else if (!strcmp(a, "-q")) {
            quiet = 1;
        } else if (!strcmp(a, "--wait-continue")) {
            wait_continue = 1;
        } else if (!strcmp(a, "--no-skip")) {
            ro.skip_idle = 0;
        } else if (!strcmp(a, "--no-collisions")) {
            coll_on = 0;
        } else if (!strcmp(a, "--all-collisions")) {
            coll_all = 1;
        } else if (a[0] == '-' && a[1] && !v) {
            fprintf(stderr, "nx100emu: error: %s needs a value\n%s", a, usage);
            return 2;
        } else if (!strcmp(a, "--cell")) {
            cell_path = argv[++i];
        } else if (!strcmp(a, "--profile")) {
            prof_name = argv[++i];
        } else if (!strcmp(a, "--trace")) {
            trace_path = argv[++i];
        } else if (!strcmp(a, "--svg")) {
            svg_path = argv[++i];
        } else if (!strcmp(a, "--period")) {
            if (num(v, &x) != 0 || !(x >= 0.1 && x <= 100.0)) {
                fprintf(stderr, "nx100emu: error: --period: expected ms in 0.1..100, got '%s'\n", v);
                return 2;
            }
            co.period = x / 1000.0;
            i++;
        } else if (!strcmp(a, "--max-time")) {
            if (num(v, &x) != 0 || !(x > 0.0 && x <= 1e7)) {
                fprintf(stderr, "nx100emu: error: --max-time: expected seconds in (0, 1e7], got '%s'\n", v);
                return 2;
            }
            ro.max_time = x;
            i++;
        } else if (!strcmp(a, "--resume-after")) {
            if (num(v, &x) != 0 || !(x >= 0.0 && x <= 1e7)) {
                fprintf(stderr, "nx100emu: error: --resume-after: expected seconds in [0, 1e7], got '%s'\n", v);
                return 2;
            }
            ro.resume_after = x;
            i++;
        } else if (!strcmp(a, "--start")) {
            if (six(v, co.start) != 0) {
                fprintf(stderr, "nx100emu: error: --start: expected S,L,U,R,B,T in degrees, got '%s'\n", v);
                return 2;
            }
            co.has_start = 1;
            i++;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "nx100emu: error: unknown option %s\n%s", a, usage);
            return 2;
        } else if (!job_path) {
            job_path = a;
        } else {
            fprintf(stderr, "nx100emu: error: more than one job given (%s)\n", a);
            return 2;
        }
    }
    if (!job_path) {
        fputs(usage, stderr);
        return 2;
    }
    const jbi_profile_t *prof = jbi_profile(prof_name);
    if (!prof) {
        fprintf(stderr, "nx100emu: error: unknown profile '%s' (NX100, DX100)\n", prof_name);
        return 2;
    }

    if (coll_all && !coll_on) {
        fprintf(stderr, "nx100emu: error: --all-collisions and --no-collisions exclude each other\n");
        return 2;
    }
    emu_report_info_t info = { job_path, NULL, cell_path, NULL, 0, NULL, -1 };
    diag_t *d = malloc(sizeof *d);
    cell_t *cell = malloc(sizeof *cell);
    if (!d || !cell) {
        fprintf(stderr, "nx100emu: error: out of memory\n");
        free(d);
        free(cell);
        return 3;
    }
    diag_init(d);
    int rc = 3;
    char *src = NULL;
    emu_prog_t *prog = NULL;
    emu_cell_t *c = NULL;
    emu_vm_t *vm = NULL;
    emu_coll_t *coll = NULL;
    FILE *trace = NULL;

    if (cell_load_file(cell, cell_path, d) != 0) {
        rc = rejected(d, json, &info);
        goto out;
    }
    size_t len = 0;
    int err;
    src = fileio_read(job_path, 0, &len, &err);
    if (!src) {
        if (err == ENOMEM) {
            fprintf(stderr, "%s: error: out of memory\n", job_path);
            rc = 3;
        } else {
            diag_error(d, job_path, 0, 0, "cannot read: %s", strerror(err));
            rc = rejected(d, json, &info);
        }
        goto out;
    }
    info.src = src;
    info.srclen = len;
    char dir[1024];
    const char *slash = strrchr(job_path, '/');
    if (slash && (size_t)(slash - job_path) < sizeof dir) {
        memcpy(dir, job_path, (size_t)(slash - job_path));
        dir[slash - job_path] = 0;
    } else {
        snprintf(dir, sizeof dir, ".");
    }
    int lr = emu_job_load_buf(&prog, job_path, src, len, dir, prof, d);
    if (lr == -2) {
        diag_print(d, stderr);
        rc = 3;
        goto out;
    }
    if (lr != 0) {
        rc = rejected(d, json, &info);
        goto out;
    }
    info.job_name = prog->jobs[0]->name;

    int oom;
    c = emu_cell_create(cell, &co, d, &oom);
    if (!c) {
        if (oom) {
            diag_print(d, stderr);
            rc = 3;
        } else {
            rc = rejected(d, json, &info);
        }
        goto out;
    }
    if (coll_on) {
        emu_coll_opts_t po;
        emu_coll_opts_default(&po);
        po.all = coll_all;
        coll = emu_coll_create(cell, &po, d);
        if (!coll) {
            diag_print(d, stderr);
            rc = 3;
            goto out;
        }
        emu_coll_install(coll, c);
    }
    if (trace_path) {
        trace = fopen(trace_path, "w");
        if (!trace) {
            fprintf(stderr, "%s: error: cannot write: %s\n", trace_path, strerror(errno));
            rc = 3;
            goto out;
        }
        emu_trace_header(trace, c);
        emu_trace_row(trace, c);
        c->trace = emu_trace_row;
        c->trace_ctx = trace;
    }
    vm = malloc(sizeof *vm);
    if (!vm) {
        fprintf(stderr, "nx100emu: error: out of memory\n");
        rc = 3;
        goto out;
    }
    emu_vm_opts_t vo;
    emu_vm_opts_default(&vo);
    if (wait_continue)
        vo.wait_mode = EMU_WAIT_TIMEOUT_CONTINUE;
    emu_vm_init(vm, prog, &vo);

    rc = emu_run(c, vm, &ro);
    if (coll) {
        if (emu_coll_finish(coll, c) > 0 && c->alarmed)
            rc = 1;                             /* --all-collisions: the run went on */
        info.contacts = emu_coll_contact(coll, 0);
        info.ncontacts = emu_coll_ncontacts(coll);
    }

    if (json)
        emu_report_json(stdout, c, &info);
    else if (!quiet)
        emu_report_text(stdout, c, &info);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "nx100emu: error: cannot write the report: %s\n", strerror(errno));
        rc = 3;
    }
    if (c->nalarms > 0) {       /* the alarm line on stderr, diag style */
        const emu_alarm_t *a = &c->alarms[0];
        fprintf(stderr, "%s:%d:1: alarm[%s]: %s at t=%.3fs\n", a->file ? a->file : job_path,
                a->line, a->code, a->msg, a->t);
    }
    if (trace && fclose(trace) != 0) {
        trace = NULL;
        fprintf(stderr, "%s: error: write failed\n", trace_path);
        rc = 3;
        goto out;
    }
    trace = NULL;
    if (svg_path) {
        FILE *f = fopen(svg_path, "w");
        int bad = !f || emu_report_svg(f, c, &info) != 0;
        if (f && fclose(f) != 0)
            bad = 1;
        if (bad) {
            fprintf(stderr, "%s: error: cannot write the SVG\n", svg_path);
            rc = 3;
        }
    }
out:
    if (trace)
        fclose(trace);
    free(vm);
    emu_coll_destroy(coll);
    emu_cell_destroy(c);
    emu_job_free(prog);
    free(src);
    free(cell);
    free(d);
    return rc;
}
