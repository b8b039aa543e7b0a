/* test_verify.c - the verifier: a generated job run on the emulator
 * in-process (emu_verify_run) and its first alarm explained at the export
 * frame with a hint (emu_verify_explain), on a cell built here (robot at
 * the origin, press 800 mm in front turned 90 deg, its own part, stack,
 * pallet, IO map as given): clean, then one perturbed pose per alarm. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "cell.h"
#include "emu_verify.h"
#include "frames.h"
#include "gen.h"
#include "jbi.h"
#include "vmath.h"

/* Every layout value given (cell_defaults supplies only the signal map,
 * gripper times, press dynamics and process speeds). The gripper is on
 * OT#(7) and vacuum_ok on IN#(9), not the defaults. */
static const char cell_json[] =
    "{\"robot\": {\"base\": [0, 0, 0, 0, 0, 0], \"tool\": [0, 0, 200, 0, 0, 0],"
    "   \"home\": [0, 0, 0, 0, -90, 0]},"
    " \"press\": {\"frame\": [800, 0, 0, 0, 0, 90],"
    "   \"ladder\": {\"pbh\": 400, \"dbl\": 200, \"nl\": 3, \"lwa\": -80, \"uwa\": 80},"
    "   \"stations\": [{\"name\": \"T1\", \"x\": [-300, 300]}], \"die_v\": 16},"
    " \"io\": {\"gripper\": \"OT#(7)\", \"vacuum_ok\": \"IN#(9)\"},"
    " \"gripper\": {\"reach\": 5},"
    " \"part\": {\"thickness\": 2, \"blank\": [400, 200], \"batch\": 1,"
    "   \"bends\": [{\"pos\": 300, \"angle\": 170}]},"
    " \"stack\": {\"pose\": [500, -400, -20, 0, 0, 0], \"count\": 10},"
    " \"regrasp\": {\"pose\": [0, -600, 100, 0, 0, 0]},"
    " \"pallet\": {\"pose\": [300, 500, 80, 0, 0, 0], \"rows\": 1, \"cols\": 1, \"layers\": 1,"
    "   \"pitch\": [0, 0, 0]},"
    " \"process\": {\"job\": \"VERIFY\"},"
    " \"obstacles\": []}";

typedef struct {
    frame_t f[16];
    frames_t fr;
} fx_t;

/* Add frame raw at pose p (A, mm/deg), "defined" at line n + 2, col 5. */
static void fx_add(fx_t *x, const char *raw, double px, double py, double pz, double rx,
                   double ry, double rz)
{
    frame_t *f = &x->f[x->fr.n];
    double p[6] = { px, py, pz, rx, ry, rz };
    snprintf(f->raw, sizeof f->raw, "%s", raw);
    size_t i = 0;
    for (; raw[i] && raw[i] != ':' && i + 1 < sizeof f->name; i++)
        f->name[i] = (char)(raw[i] >= 'A' && raw[i] <= 'Z' ? raw[i] + 32 : raw[i]);
    f->name[i] = '\0';
    f->xf = vm_xf_from_pose(p);
    f->line = x->fr.n + 2;
    f->col = 5;
    x->fr.n++;
}

/* The good export: pick, one bend (A, B), place. dz moves one frame up. */
static void frames(fx_t *x, const char *moved, double dx, double dy, double dz)
{
    static const struct { const char *n; double p[3]; } f[4] = {
        { "step_1", { 500, -400, 0 } }, { "step_2A", { 700, 0, 602 } },
        { "step_2B", { 690, 0, 611 } }, { "step_3", { 300, 500, 91.7 } },
    };
    memset(x, 0, sizeof *x);
    x->fr.f = x->f;
    x->fr.cap = 16;
    x->fr.unit = 1.0;
    for (int i = 0; i < 4; i++) {
        int m = moved && !strcmp(moved, f[i].n);
        fx_add(x, f[i].n, f[i].p[0] + (m ? dx : 0), f[i].p[1] + (m ? dy : 0),
               f[i].p[2] + (m ? dz : 0), 180, 0, 0);
    }
}

static cell_t cell;
static char job[1 << 20];
static gen_map_t map;

/* The cell of cell_json; 0 ok. */
static int load_cell(void)
{
    diag_t d;
    diag_init(&d);
    cell_defaults(&cell);
    if (cell_load_json(&cell, cell_json, 0, sizeof cell_json - 1, "cell.json", &d) != 0 ||
        cell_check(&cell, "cell.json", &d) != 0) {
        diag_print(&d, stderr);
        return -1;
    }
    return 0;
}

/* Generate, replace the text from by to in the job when from is given (a
 * job edited by hand; same length), and verify: the EMU_VERIFY_* result,
 * the messages in d. */
static int verify_edited(const fx_t *x, diag_t *d, const char *from, const char *to)
{
    gen_opts_t o;
    size_t len;
    memset(&o, 0, sizeof o);
    o.file = "t.json";
    o.prof = jbi_profile("NX100");
    o.map = &map;
    snprintf(o.date, sizeof o.date, "2026/12/12 10:30");
    diag_init(d);
    if (gen_job(&cell, &x->fr, &o, job, sizeof job, &len, d) != 0) {
        diag_print(d, stderr);
        return -1;
    }
    if (from) {
        char *at = strstr(job, from);
        CHECK(at != NULL && strlen(from) == strlen(to));
        memcpy(at, to, strlen(to));
    }
    emu_verify_opts_t vo;
    emu_verify_opts_default(&vo);
    vo.collisions = EMU_VERIFY_COLL_OFF;        /* the cell has no press bodies to speak of */
    emu_verify_t v;
    int r = emu_verify_run(&v, &cell, "VERIFY.JBI", job, len, &vo, d);
    emu_verify_src_t src = { "t.json", map.pvar, JBI_MAX_POS, map.step, GEN_MAX_STEPS + 1 };
    if (r == EMU_VERIFY_ALARM)
        CHECK(emu_verify_explain(&v, &src, d) == -1);
    else
        CHECK(emu_verify_explain(&v, &src, d) == 0);
    emu_verify_free(&v);
    return r;
}

static int verify(const fx_t *x, diag_t *d)
{
    return verify_edited(x, d, NULL, NULL);
}

/* d holds exactly error, hint and the alarm note (of code) in that order. */
static int three(const diag_t *d, const char *err, const char *hint, const char *code)
{
    char note[128];
    if (d->n != 3)
        diag_print(d, stderr);
    CHECK(d->n == 3);
    if (strcmp(d->msg[0], err) || strcmp(d->msg[1], hint))
        diag_print(d, stderr);
    CHECK(strcmp(d->msg[0], err) == 0);
    CHECK(strcmp(d->msg[1], hint) == 0);
    snprintf(note, sizeof note, "note: nx100emu alarm %s at VERIFY.JBI:", code);
    CHECK(strstr(d->msg[2], note) != NULL);
    CHECK(d->nerr == 1);
    return 0;
}

/* The good export runs to END; the job's gripper is OT#(7). */
static int test_clean(void)
{
    fx_t x;
    diag_t d;
    frames(&x, NULL, 0, 0, 0);
    CHECK(verify(&x, &d) == EMU_VERIFY_OK);
    CHECK(d.n == 0);
    CHECK(strstr(job, "\r\nDOUT OT#(7) ON\r\n") != NULL);
    /* the vacuum WAIT: 1.5 x gripper.grip_time 0.3 s + 1 s (press model) */
    CHECK(strstr(job, "\r\nWAIT IN#(9)=ON T=1.45\r\n") != NULL);
    /* the map names the frames of the P variables: P0001 is the pick */
    CHECK(map.pvar[1] && !strcmp(map.pvar[1]->raw, "step_1"));
    CHECK(map.step[2] && !strcmp(map.step[2]->raw, "step_2A"));
    CHECK(map.step[3] && !strcmp(map.step[3]->raw, "step_3"));
    return 0;
}

/* step_1 30 mm above the top sheet: the grip finds nothing. */
static int test_grip_no_part(void)
{
    fx_t x;
    diag_t d;
    frames(&x, "step_1", 0, 0, 30);
    CHECK(verify(&x, &d) == EMU_VERIFY_ALARM);
    return three(&d,
        "t.json:2:5: error: step_1: gripper on: no part within 5.0 mm of the TCP (part 1 on "
        "the stack, 30.0 mm away, tool z 0.0 deg off the face normal)",
        "t.json:2:5: note: hint: the TCP is 30.0 mm from the upper face of part 1 (on the "
        "stack, gripper.reach 5.0 mm): move step_1 30.0 mm down", "A_GRIP_NO_PART");
}

/* step_2A 20 mm high: the press closes on nothing. */
static int test_not_on_die(void)
{
    fx_t x;
    diag_t d;
    frames(&x, "step_2A", 0, 0, 20);
    CHECK(verify(&x, &d) == EMU_VERIFY_ALARM);
    return three(&d,
        "t.json:3:5: error: step_2A: beam down requested with no part lying on the die: part 1 "
        "in the gripper has no flat face on the die across the die line (bend 1's line 20.0 mm "
        "off)",
        "t.json:3:5: note: hint: bend 1's line is over the die line and 20.0 mm above the die "
        "top: move step_2A 20.0 mm down", "A_PRESS_NO_PART");
}

/* step_2A 3 mm toward the robot: the sheet lies on the die, its bend
 * line does not lie on the die line. */
static int test_bend_line(void)
{
    fx_t x;
    diag_t d;
    frames(&x, "step_2A", -3, 0, 0);
    CHECK(verify(&x, &d) == EMU_VERIFY_ALARM);
    return three(&d,
        "t.json:3:5: error: step_2A: bend 1 line is 3.00 mm and 0.00 deg off the die line at "
        "forming start (tolerance 0.50 mm, 0.50 deg)",
        "t.json:3:5: note: hint: bend 1's line is 3.0 mm off the die line toward the robot "
        "(press y) and at the die top: move step_2A by (3.0, 0.0, 0.0) mm",
        "A_BEND_LINE");
}

/* step_3 25 mm above the pallet: the part is let go in the air. */
static int test_release_midair(void)
{
    fx_t x;
    diag_t d;
    frames(&x, "step_3", 0, 0, 25);
    CHECK(verify(&x, &d) == EMU_VERIFY_ALARM);
    return three(&d,
        "t.json:5:5: error: step_3: part 1 released in mid-air: lowest point (410.0, 400.0, "
        "105.0) rests on no support (nearest: pallet, 25.0 mm away: 0.0 mm beside it, 25.0 mm "
        "above it)",
        "t.json:5:5: note: hint: the nearest support is the pallet: the part's lowest point is "
        "25.0 mm above it; move step_3 25.0 mm down", "A_RELEASE_MIDAIR");
}

/* A job edited by hand to a handshake timeout shorter than the vacuum
 * build-up: the WAIT names vacuum_ok on the cell's own input number.
 * (cadolp itself refuses a process.wait_timeout shorter than the press
 * model's durations.) */
static int test_wait_timeout(void)
{
    fx_t x;
    diag_t d;
    frames(&x, NULL, 0, 0, 0);
    CHECK(verify_edited(&x, &d, "WAIT IN#(9)=ON T=1.45", "WAIT IN#(9)=ON T=0.10") == EMU_VERIFY_ALARM);
    return three(&d, "t.json:2:5: error: step_1: WAIT IN#(9)=ON timed out after 0.10 s",
        "t.json:2:5: note: hint: IN#(9) is vacuum_ok: the gripper has no vacuum (gripper ON, "
        "gripper.grip_time 0.30 s, the WAIT's T=0.10 s)", "A_WAIT_TIMEOUT");
}

/* The stack 500 mm lower, right under the shoulder: the straight line
 * down to the pick turns the forearm through the tool axis (B = 0). */
static int test_singularity(void)
{
    fx_t x;
    diag_t d;
    frames(&x, "step_1", 0, 0, -500);
    double keep = cell.stack.v[2];
    cell.stack.v[2] = -520;
    int r = verify(&x, &d);
    cell.stack.v[2] = keep;
    CHECK(r == EMU_VERIFY_ALARM);
    return three(&d,
        "t.json:2:5: error: step_1: MOVL path crosses a wrist singularity: flip flag (l) "
        "changes 1 -> 0 at (500.0, -400.0, -469.1)",
        "t.json:2:5: note: hint: the line to step_1 passes the wrist singularity (B = 0, tool "
        "along the forearm), B 0.0 deg at the last good point: move or tilt step_1 or the pose "
        "before it, or reach it with a joint move", "A_SINGULARITY");
}

/* The same line with joint B kept below -1 deg (robot.limits): the
 * pick is reached with the wrist flipped, the line down to it would carry
 * B past 0. */
static int test_joint_limit(void)
{
    fx_t x;
    diag_t d;
    frames(&x, "step_1", 0, 0, -500);
    double keep = cell.stack.v[2], hi = cell.model.lim_hi[4];
    cell.stack.v[2] = -520;
    cell.model.lim_hi[4] = -1.0;
    int r = verify(&x, &d);
    cell.stack.v[2] = keep;
    cell.model.lim_hi[4] = hi;
    CHECK(r == EMU_VERIFY_ALARM);
    return three(&d,
        "t.json:2:5: error: step_1: MOVL path needs joint B at -0.97 deg, past its limit "
        "(-135.00..-1.00), at (500.0, -400.0, -458.7)",
        "t.json:2:5: note: hint: joint B needs -0.97 deg, 0.03 past its limit -1.00 (limits "
        "-135.00..-1.00): change step_1, tilt the tool the other way against the forearm",
        "A_JOINT_LIMIT");
}

int main(void)
{
    if (load_cell() != 0)
        return 1;
    RUN(test_clean);
    RUN(test_grip_no_part);
    RUN(test_not_on_die);
    RUN(test_bend_line);
    RUN(test_release_midair);
    RUN(test_wait_timeout);
    RUN(test_singularity);
    RUN(test_joint_limit);
    return TEST_END();
}
