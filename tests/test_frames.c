/* test_frames.c - the CAD frame export: JSON and CSV loaders, names,
 * rotation checks, format detection, file reading, error messages. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "frames.h"
#include "test.h"

#define FX "tests/fixtures/frames/"

/* Under ASan a failed allocation must return NULL (not abort), and big
 * ones fail, so that the out-of-memory paths can be exercised. */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "allocator_may_return_null=1:max_allocation_size_mb=256";
}

static frame_t store[64];

/* Load a fixture with the given capacity and preset unit. */
static int load(const char *path, frames_t *fr, int cap, double unit, frames_format_t fmt,
                diag_t *d)
{
    size_t len;
    memset(fr, 0, sizeof *fr);
    fr->f = store;
    fr->cap = cap;
    fr->unit = unit;
    diag_init(d);
    char *buf = frames_read_file(path, &len, d);
    if (!buf)
        return -2;
    int rc = frames_load(fr, buf, len, fmt, path, d);
    free(buf);
    return rc;
}

/* All diagnostics, one per line. */
static void joined(const diag_t *d, char *out, size_t cap)
{
    size_t o = 0;
    out[0] = 0;
    for (int i = 0; i < d->n && o < cap; i++)
        o += (size_t)snprintf(out + o, cap - o, "%s\n", d->msg[i]);
}

/* The diagnostics must equal path.expect exactly. */
static int matches_expect(const char *path, const diag_t *d)
{
    char p[300], got[DIAG_MAX * DIAG_MSG_LEN];
    size_t len;
    diag_t d2;
    diag_init(&d2);
    snprintf(p, sizeof p, "%.250s.expect", path);
    char *want = frames_read_file(p, &len, &d2);
    if (!want)
        return 0;
    joined(d, got, sizeof got);
    int ok = strcmp(want, got) == 0;
    if (!ok)
        fprintf(stderr, "%s: expected:\n%sgot:\n%s", path, want, got);
    free(want);
    return ok;
}

static int t_json_mm(void)
{
    frames_t fr;
    diag_t d;
    CHECK(load(FX "cell_v3_mm.json", &fr, 64, 0, FRAMES_AUTO, &d) == 0);
    CHECK(d.n == 0);
    CHECK(fr.n == 11);
    CHECK(fr.unit == 1.0);
    CHECK(strcmp(fr.source, "cell_v3.iam") == 0);
    CHECK(fr.cell_off == 0 && fr.cell_end == 0);
    const frame_t *f = frames_find(&fr, "STEP_2A:7");
    CHECK(f != NULL);
    CHECK(strcmp(f->name, "step_2a") == 0);
    CHECK(strcmp(f->raw, "Step_2A:1") == 0);
    CHECK(f->line == 12 && f->col == 5);
    CHECK_NEAR(f->xf.p.x, -160.0, 1e-12);
    CHECK_NEAR(f->xf.p.z, 1002.0, 1e-12);
    /* Rz(90)*Ry(-30)*Rx(180): first row (0, cos30, ...) */
    CHECK_NEAR(f->xf.r.m[0][1], 1.0, 1e-12);
    f = frames_find(&fr, "step_3b");
    CHECK(f && strcmp(f->raw, "step_3B:1") == 0);
    CHECK_NEAR(f->xf.p.y, 42.125, 1e-12);
    CHECK(frames_find(&fr, "step_9") == NULL);
    CHECK(frames_find(&fr, "") == NULL);
    return 0;
}

/* The same frames as mm JSON (12 numbers), cm JSON (16 numbers, work
 * points), matrix CSV (BOM, CRLF, quotes, comments, shuffled columns) and
 * angle CSV give the same transforms. */
static int t_same_transforms(void)
{
    static frame_t ref[64];
    static const char *const files[] = {FX "cell_v3_cm.json", FX "cell_v3_matrix.csv",
                                        FX "cell_v3_rpy.csv"};
    frames_t fr;
    diag_t d;
    CHECK(load(FX "cell_v3_mm.json", &fr, 64, 0, FRAMES_AUTO, &d) == 0);
    int n = fr.n;
    memcpy(ref, store, sizeof ref);
    for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
        CHECK(load(files[k], &fr, 64, 0, FRAMES_AUTO, &d) == 0);
        CHECK(d.n == 0);
        CHECK(fr.n == n);
        for (int i = 0; i < n; i++) {
            CHECK(strcmp(store[i].name, ref[i].name) == 0);
            CHECK(strcmp(store[i].raw, ref[i].raw) == 0);
            CHECK_NEAR(store[i].xf.p.x, ref[i].xf.p.x, 1e-9);
            CHECK_NEAR(store[i].xf.p.y, ref[i].xf.p.y, 1e-9);
            CHECK_NEAR(store[i].xf.p.z, ref[i].xf.p.z, 1e-9);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    CHECK_NEAR(store[i].xf.r.m[a][b], ref[i].xf.r.m[a][b], 1e-9);
        }
    }
    return 0;
}

/* cm (Inventor's internal unit) scales by 10, m by 1000, in by 25.4; the
 * work point replaces the matrix translation; a CSV takes a preset unit. */
static int t_units_workpoint(void)
{
    frames_t fr;
    diag_t d;
    CHECK(load(FX "cell_v3_cm.json", &fr, 64, 0, FRAMES_AUTO, &d) == 0);
    CHECK(fr.unit == 10.0);
    const frame_t *f = frames_find(&fr, "step_2b");
    CHECK(f);
    /* the matrix translation is 5 cm off the work point in x */
    CHECK_NEAR(f->xf.p.x, -160.0, 1e-9);
    CHECK_NEAR(f->xf.p.y, 70.5, 1e-9);
    CHECK_NEAR(f->xf.p.z, 1212.25, 1e-9);
    f = frames_find(&fr, "robot_base");
    CHECK(f && fabs(f->xf.p.y - 850.0) < 1e-9);   /* no work point: the matrix */
    CHECK(load(FX "with_cell.json", &fr, 64, 0, FRAMES_AUTO, &d) == 0);
    CHECK(fr.unit == 1000.0);
    f = frames_find(&fr, "step_1");
    CHECK(f && fabs(f->xf.p.z - 302.0) < 1e-9);
    CHECK(fr.cell_off > 0 && fr.cell_end > fr.cell_off);
    CHECK(load(FX "units_in.json", &fr, 64, 0, FRAMES_AUTO, &d) == 0);
    CHECK(fr.unit == 25.4);
    CHECK_NEAR(fr.f[0].xf.p.x, 254.0, 1e-9);
    CHECK_NEAR(fr.f[0].xf.p.z, -12.7, 1e-9);
    /* JSON's "units" wins over a preset unit; CSV takes the preset */
    CHECK(load(FX "cell_v3_mm.json", &fr, 64, 25.4, FRAMES_AUTO, &d) == 0);
    CHECK(fr.unit == 1.0);
    CHECK(load(FX "cell_v3_rpy.csv", &fr, 64, 10.0, FRAMES_AUTO, &d) == 0);
    CHECK(fr.unit == 10.0);
    f = frames_find(&fr, "step_2b");
    CHECK(f && fabs(f->xf.p.z - 12122.5) < 1e-9);
    CHECK(load(FX "cell_v3_rpy.csv", &fr, 64, 0, FRAMES_AUTO, &d) == 0);
    CHECK(fr.unit == 1.0);
    return 0;
}

/* CSV details: BOM, CRLF, comment and blank lines, quoted fields with
 * commas and doubled quotes; frame locations. */
static int t_csv_details(void)
{
    frames_t fr;
    diag_t d;
    CHECK(load(FX "cell_v3_matrix.csv", &fr, 64, 0, FRAMES_AUTO, &d) == 0);
    CHECK(fr.f[0].line == 4 && fr.f[0].col == 1);         /* after BOM comment, header, blank */
    CHECK(strcmp(fr.f[1].raw, "press_brake") == 0);       /* was quoted */
    CHECK(fr.f[5].line == 11);                             /* after a comment and a blank line */
    CHECK(load(FX "bad_matrix.csv", &fr, 64, 0, FRAMES_AUTO, &d) == -1);
    CHECK(fr.n == 1);
    CHECK(strcmp(fr.f[0].raw, "step, with comma \"q\"") == 0);
    CHECK(frames_find(&fr, "STEP, WITH COMMA \"Q\"") == &fr.f[0]);
    CHECK(fr.f[0].line == 4 && fr.f[0].col == 1);
    return 0;
}

/* Every bad fixture gives exactly the messages of its .expect file. */
static int t_errors(void)
{
    static const char *const bad[] = {
        "bad_colon.json", "bad_comma.json", "bad_ctrl.json", "bad_dupkey.json", "bad_empty.json",
        "bad_escape.json", "bad_inf.json", "bad_mismatch.json", "bad_nan.json",
        "bad_nounits.json", "bad_number.json", "bad_range.json", "bad_rotation.json",
        "bad_trailing.json", "bad_trailing_comma.json", "bad_truncated.json", "bad_types.json",
        "bad_unquoted.json", "bad_toplevel.json", "bad_header.csv", "bad_header_mixed.csv",
        "bad_header_missing.csv", "bad_matrix.csv", "bad_noheader.csv", "bad_rows.csv",
        "bad_unterminated.json", "bad_deep.json", "bad_nul.json",
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char p[256];
        frames_t fr;
        diag_t d;
        snprintf(p, sizeof p, FX "%s", bad[i]);
        int rc = load(p, &fr, 64, 0, FRAMES_AUTO, &d);
        if (rc != -1)
            fprintf(stderr, "%s: rc %d\n", p, rc);
        CHECK(rc == -1);
        CHECK(d.nerr >= 1 && d.nerr == d.n);
        CHECK(matches_expect(p, &d));
    }
    return 0;
}

/* The brief's examples, in their exact form. */
static int t_message_forms(void)
{
    frames_t fr;
    diag_t d;
    CHECK(load(FX "bad_rotation.json", &fr, 64, 0, FRAMES_AUTO, &d) == -1);
    CHECK(strcmp(d.msg[0], FX "bad_rotation.json:7:5: error: frame 'step_2A:1': rotation is not "
                           "orthonormal (error 5.9e-02)") == 0);
    CHECK(load(FX "bad_truncated.json", &fr, 64, 0, FRAMES_AUTO, &d) == -1);
    CHECK(strstr(d.msg[0], "(to close '[' at line 4)") != NULL);
    /* a forced format: an array is no export */
    CHECK(load(FX "bad_toplevel.json", &fr, 64, 0, FRAMES_JSON, &d) == -1);
    CHECK(strcmp(d.msg[0], FX "bad_toplevel.json:1:1: error: expected a JSON object at the top "
                           "level, got an array") == 0);
    return 0;
}

/* Capacity: a frame beyond fr->cap is one error, in both formats. */
static int t_capacity(void)
{
    frames_t fr;
    diag_t d;
    CHECK(load(FX "cell_v3_mm.json", &fr, 3, 0, FRAMES_AUTO, &d) == -1);
    CHECK(fr.n == 3 && d.n == 1);
    CHECK(strcmp(d.msg[0], FX "cell_v3_mm.json:9:5: error: too many frames (11 in the export, "
                           "at most 3)") == 0);
    CHECK(load(FX "cell_v3_rpy.csv", &fr, 3, 0, FRAMES_AUTO, &d) == -1);
    CHECK(fr.n == 3 && d.n == 1);
    CHECK(strcmp(d.msg[0], FX "cell_v3_rpy.csv:5:1: error: too many frames (more than 3)") == 0);
    return 0;
}

/* Buffers need not be NUL-terminated: the loaders stop at len. */
static int t_unterminated_buffer(void)
{
    static const char js[] = "{\"units\":\"mm\",\"frames\":[]}XXXX";
    static const char csv[] = "name,x,y,z,rx,ry,rz\na,1,2,3,0,0,0\nb,1";
    frames_t fr = {store, 0, 64, 0, "", 0, 0};
    diag_t d;
    diag_init(&d);
    CHECK(frames_load(&fr, js, sizeof js - 5, FRAMES_AUTO, "m", &d) == 0);
    CHECK(frames_load(&fr, csv, 34, FRAMES_AUTO, "m", &d) == 0);
    CHECK(fr.n == 1 && fr.f[0].xf.p.z == 3.0);
    CHECK(frames_load(&fr, csv, 0, FRAMES_AUTO, "m", &d) == -1);
    CHECK(strcmp(d.msg[0], "m: error: empty input") == 0);
    /* a BOM before JSON: detected as JSON, and not counted as columns */
    static const char bom[] = "\xEF\xBB\xBF{\"units\":\"mm\",\"frames\":[{\"name\":\"a\","
                              "\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0]}], \"x\": 1}";
    diag_init(&d);
    CHECK(frames_load(&fr, bom, sizeof bom - 1, FRAMES_AUTO, "b", &d) == -1);
    CHECK(fr.n == 1 && fr.f[0].line == 1 && fr.f[0].col == 25);
    CHECK(strcmp(d.msg[0], "b:1:75: error: unknown key 'x'") == 0);
    return 0;
}

/* Names: suffix stripping, case, limits. */
static int t_names(void)
{
    char out[NAME_MAX_LEN];
    CHECK(frames_name_norm("Step_2A:1", 9, out) == 0 && strcmp(out, "step_2a") == 0);
    CHECK(frames_name_norm("step_1:12", 9, out) == 0 && strcmp(out, "step_1") == 0);
    CHECK(frames_name_norm("a:1:2", 5, out) == 0 && strcmp(out, "a:1") == 0);
    CHECK(frames_name_norm("x:", 2, out) == 0 && strcmp(out, "x:") == 0);
    CHECK(frames_name_norm("a:b", 3, out) == 0 && strcmp(out, "a:b") == 0);
    CHECK(frames_name_norm("step_10", 7, out) == 0 && strcmp(out, "step_10") == 0);
    CHECK(frames_name_norm(":1", 2, out) == -1);
    CHECK(frames_name_norm("", 0, out) == -1);
    CHECK(frames_name_norm("a\tb", 3, out) == -3);
    char longname[NAME_MAX_LEN + 1];
    memset(longname, 'a', sizeof longname);
    CHECK(frames_name_norm(longname, NAME_MAX_LEN - 1, out) == 0 && strlen(out) == NAME_MAX_LEN - 1);
    CHECK(frames_name_norm(longname, NAME_MAX_LEN, out) == -2);
    return 0;
}

/* Rotation classification. */
static int t_rotation(void)
{
    char m[120];
    mat3_t r = vm_rot_from_rpy_deg(10, 20, 30);
    CHECK(frames_rot_problem(&r, m, sizeof m) == 0);
    r.m[0][0] += 2e-6;
    CHECK(frames_rot_problem(&r, m, sizeof m) == 1);
    CHECK(strncmp(m, "rotation is not orthonormal (error ", 35) == 0);
    r = vm_rot_from_rpy_deg(10, 20, 30);
    r.m[0][0] += 5e-7;                                   /* inside 1e-6 */
    CHECK(frames_rot_problem(&r, m, sizeof m) == 0);
    r = vm_rot_from_rpy_deg(10, 20, 30);
    for (int i = 0; i < 3; i++)
        r.m[i][2] = -r.m[i][2];
    CHECK(frames_rot_problem(&r, m, sizeof m) == 1);
    CHECK(strcmp(m, "rotation is mirrored (left-handed, det -1)") == 0);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r.m[i][j] *= 2.54;
    CHECK(frames_rot_problem(&r, m, sizeof m) == 1);
    CHECK(strcmp(m, "rotation is scaled by 2.54 and mirrored (left-handed)") == 0);
    return 0;
}

/* frames_read_file: missing file, standard input, NUL termination. */
static int t_read_file(void)
{
    diag_t d;
    size_t len;
    diag_init(&d);
    CHECK(frames_read_file(FX "no_such_file.json", &len, &d) == NULL);
    CHECK(strcmp(d.msg[0], FX "no_such_file.json: error: cannot open: No such file or directory")
          == 0);
    char *a = frames_read_file(FX "cell_v3_rpy.csv", &len, &d);
    CHECK(a && a[len] == 0 && strlen(a) == len && len > 100);
    FILE *saved = fdopen(dup(0), "r");
    CHECK(saved);
    CHECK(freopen(FX "cell_v3_rpy.csv", "r", stdin));
    size_t len2;
    char *b = frames_read_file("-", &len2, &d);
    CHECK(b && len2 == len && memcmp(a, b, len) == 0 && b[len2] == 0);
    dup2(fileno(saved), 0);
    fclose(saved);
    free(a);
    free(b);
    return 0;
}

/* Out of memory: a file too large to buffer, and a JSON document whose
 * token array cannot be allocated, fail with a message (in a child with
 * a small address-space limit; under ASan by max_allocation_size_mb). */
static int oom_child(void)
{
#ifndef __SANITIZE_ADDRESS__
    struct rlimit rl = {(rlim_t)256 << 20, (rlim_t)256 << 20};
    if (setrlimit(RLIMIT_AS, &rl))
        return 10;
#endif
    char path[] = "/tmp/cadolp-oom.XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0)
        return 11;
    int trunc = ftruncate(fd, (off_t)1 << 40);   /* sparse, 1 TiB */
    close(fd);
    diag_t d;
    size_t len;
    diag_init(&d);
    char *buf = trunc == 0 ? frames_read_file(path, &len, &d) : NULL;
    unlink(path);
    /* (a file system without sparse files skips this half) */
    if (trunc == 0 && (buf || d.n != 1 || !strstr(d.msg[0], ": error: out of memory (reading ")))
        return 12;
    /* 16M array elements need 16M tokens (320 MB) for 32 MB of text */
    size_t n = (size_t)1 << 24, k = 0;
    char *js = malloc(2 * n + 64);
    if (!js)
        return 13;
    k += (size_t)sprintf(js, "{\"units\":\"mm\",\"frames\":[],\"x\":[");
    for (size_t i = 0; i < n; i++) {
        js[k++] = '0';
        js[k++] = ',';
    }
    js[k - 1] = ']';
    js[k++] = '}';
    frames_t fr = {store, 0, 64, 0, "", 0, 0};
    diag_init(&d);
    int rc = frames_load(&fr, js, k, FRAMES_AUTO, "big.json", &d);
    free(js);
    if (rc != -1 || d.n != 1 || strcmp(d.msg[0], "big.json: error: out of memory (16777223 JSON tokens)"))
        { fprintf(stderr, "rc %d: %s\n", rc, d.n ? d.msg[0] : ""); return 14; }
    return 0;
}

static int t_out_of_memory(void)
{
    pid_t pid = fork();
    CHECK(pid >= 0);
    if (pid == 0)
        _exit(oom_child());
    int st = 0;
    CHECK(waitpid(pid, &st, 0) == pid);
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
        fprintf(stderr, "oom child: status %d\n", WIFEXITED(st) ? WEXITSTATUS(st) : -1);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    return 0;
}

int main(void)
{
    RUN(t_json_mm);
    RUN(t_same_transforms);
    RUN(t_units_workpoint);
    RUN(t_csv_details);
    RUN(t_errors);
    RUN(t_message_forms);
    RUN(t_capacity);
    RUN(t_unterminated_buffer);
    RUN(t_names);
    RUN(t_rotation);
    RUN(t_read_file);
    RUN(t_out_of_memory);
    return TEST_END();
}
