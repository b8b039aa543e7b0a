#!/usr/bin/env python3
"""mutate.py - the mutation score of the plain suite (make mutate).

Each mutant of tests/mutants.txt is one small, realistic bug: an exact
text in one source file and its replacement. The mutants are applied one
at a time to a scratch copy of the tree (never to the working tree), which
is built and tested with `make -j2 test-plain`. A mutant is killed when
the suite fails; it is killed *by its test* when a "FAILED:" line of the
run contains the text the list names for it (a test aimed at that bug,
not only a golden compare). Prints, in the bench line form:

    bench: mutation_score N %            killed by their own test / all
    bench: mutation_survivor NAME 1      the suite passed with the mutant
    bench: mutation_unaimed NAME 1       killed, but not by its own test
    bench: mutation_time_s T s

--quick runs the aimed test program first and the whole suite only when
it does not fail (same verdicts, a few times faster). --only NAME runs
the named mutants. Exit 0 when every mutant is killed by its own test,
1 otherwise, 2 for a bad list or a suite that fails without a mutant.

tests/mutants.txt: one mutant a line, five fields separated by TABs:
NAME, FILE, FIND (exact text, once in FILE), REPLACE, and AIMED as
PROGRAM: TEXT (PROGRAM a test binary test_* or a tests/t_*.sh script,
TEXT a part of the FAILED line of the test aimed at the bug). In FIND and
REPLACE, \\t stands for a TAB and \\n for a line break. Lines starting with # and blank lines are
skipped.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TIMEOUT = 900          # s for one suite run: a mutant that hangs is killed


def die(msg):
    print("mutate: error: " + msg, file=sys.stderr)
    sys.exit(2)


def read_list(path):
    muts = []
    with open(path, encoding="ascii") as f:
        for no, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            fl = line.split("\t")
            if len(fl) != 5:
                die("%s:%d: %d fields, expected 5 (NAME FILE FIND REPLACE AIMED, TAB-separated)"
                    % (path, no, len(fl)))
            name, fn, find, repl, aimed = fl
            prog, sep, text = aimed.partition(": ")
            if not sep or not text or not (prog.startswith("test_") or prog.endswith(".sh")):
                die("%s:%d: AIMED must be 'PROGRAM: TEXT', found '%s'" % (path, no, aimed))
            find = find.replace("\\t", "\t").replace("\\n", "\n")
            repl = repl.replace("\\t", "\t").replace("\\n", "\n")
            if find == repl:
                die("%s:%d: %s: FIND and REPLACE are the same" % (path, no, name))
            muts.append({"name": name, "file": fn, "find": find, "repl": repl,
                         "prog": prog, "text": text, "line": no})
    names = [m["name"] for m in muts]
    for n in names:
        if names.count(n) > 1:
            die("%s: mutant %s listed twice" % (path, n))
    if not muts:
        die("%s: no mutants" % path)
    return muts


def copy_tree(dst):
    """The tracked and untracked (not ignored) files, and build/ when there
    (make rebuilds only what a mutant touches)."""
    out = subprocess.run(["git", "-C", TOP, "ls-files", "-co", "--exclude-standard", "-z"],
                         capture_output=True, check=True).stdout.decode()
    n = 0
    for rel in out.split("\0"):
        if not rel or not os.path.isfile(os.path.join(TOP, rel)):
            continue
        os.makedirs(os.path.join(dst, os.path.dirname(rel)), exist_ok=True)
        shutil.copy2(os.path.join(TOP, rel), os.path.join(dst, rel))
        n += 1
    if os.path.isdir(os.path.join(TOP, "build")):
        shutil.copytree(os.path.join(TOP, "build"), os.path.join(dst, "build"),
                        ignore=shutil.ignore_patterns("san", "fuzz", "demo", "lint"),
                        symlinks=True)
    if os.path.isdir(os.path.join(TOP, ".venv")):  # the Python lcm package (scripts/deps.sh)
        os.symlink(os.path.join(TOP, ".venv"), os.path.join(dst, ".venv"))
    return n


def run(cmd, cwd, env):
    try:
        p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=TIMEOUT)
        return p.returncode, p.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        txt = (e.stdout or b"").decode(errors="replace")
        return -1, txt + "\nFAILED: timeout after %d s\n" % TIMEOUT


def failed_lines(out):
    return [l for l in out.splitlines() if "FAILED" in l or "check failed" in l]


def aimed_program(m, scratch, env):
    if m["prog"].endswith(".sh"):
        cmd = ["sh", os.path.join("tests", m["prog"]), "build"]
    else:
        cmd = [os.path.join("build", "tests", m["prog"])]
    return run(cmd, scratch, env)


def main():
    args = sys.argv[1:]
    quick = "--quick" in args
    only = []
    lst = os.path.join(TOP, "tests", "mutants.txt")
    i = 0
    while i < len(args):
        if args[i] == "--only" and i + 1 < len(args):
            only.append(args[i + 1]); i += 1
        elif args[i] == "--list" and i + 1 < len(args):
            lst = args[i + 1]; i += 1
        elif args[i] != "--quick":
            die("usage: mutate.py [--quick] [--list FILE] [--only NAME]...")
        i += 1
    muts = read_list(lst)
    if only:
        unknown = [n for n in only if n not in [m["name"] for m in muts]]
        if unknown:
            die("no mutant named %s in %s" % (", ".join(unknown), lst))
        muts = [m for m in muts if m["name"] in only]

    t0 = time.monotonic()
    env = dict(os.environ)
    env.setdefault("SHARED", os.path.join(os.path.dirname(TOP), "shared"))
    env.pop("MAKEFLAGS", None)
    env.pop("MFLAGS", None)
    env.pop("MAKELEVEL", None)
    # the tests read ../shared beside the tree: the copy gets the same
    base = tempfile.mkdtemp(prefix="cadolp-mutate.")
    scratch = os.path.join(base, "cadolp")
    os.makedirs(scratch)
    if os.path.isdir(env["SHARED"]):
        os.symlink(os.path.abspath(env["SHARED"]), os.path.join(base, "shared"))
    try:
        nfiles = copy_tree(scratch)
        # every FIND is in its file exactly once, before anything is built
        for m in muts:
            path = os.path.join(scratch, m["file"])
            if not os.path.isfile(path):
                die("mutants.txt:%d: %s: no file %s" % (m["line"], m["name"], m["file"]))
            k = open(path, encoding="utf-8").read().count(m["find"])
            if k != 1:
                die("mutants.txt:%d: %s: the text is %d times in %s, expected once: %r"
                    % (m["line"], m["name"], k, m["file"], m["find"]))
        print("mutate: %d mutants, scratch copy of %d files in %s" % (len(muts), nfiles, scratch),
              flush=True)
        rc, out = run(["make", "-j2", "test-plain"], scratch, env)
        if rc != 0:
            print(out[-3000:])
            die("the plain suite fails without a mutant: fix that first")
        print("mutate: the unchanged tree passes (%.0f s)" % (time.monotonic() - t0), flush=True)

        aimed = []
        survivors = []
        unaimed = []
        for m in muts:
            t1 = time.monotonic()
            path = os.path.join(scratch, m["file"])
            orig = open(path, encoding="utf-8").read()
            with open(path, "w", encoding="utf-8") as f:
                f.write(orig.replace(m["find"], m["repl"], 1))
            try:
                verdict = None
                if quick:
                    rc, out = run(["make", "-j2", "all"], scratch, env)
                    if rc != 0:
                        verdict = "build"
                    else:
                        rc, out = aimed_program(m, scratch, env)
                        if any(m["text"] in l for l in failed_lines(out)):
                            verdict = "aimed"
                if verdict is None:
                    rc, out = run(["make", "-j2", "test-plain"], scratch, env)
                    fl = failed_lines(out)
                    if rc == 0:
                        verdict = "survived"
                    elif any(m["text"] in l for l in fl):
                        verdict = "aimed"
                    elif "passed, " not in out:
                        verdict = "build"
                    else:
                        verdict = "unaimed"
            finally:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(orig)
            dt = time.monotonic() - t1
            if verdict == "aimed":
                aimed.append(m["name"])
                print("mutate: %-24s killed by '%s' (%.0f s)" % (m["name"], m["text"], dt), flush=True)
            elif verdict == "survived":
                survivors.append(m["name"])
                print("mutate: %-24s SURVIVED (%.0f s)" % (m["name"], dt), flush=True)
            elif verdict == "build":
                unaimed.append(m["name"])
                print("mutate: %-24s does not build: not a useful mutant" % m["name"], flush=True)
            else:
                unaimed.append(m["name"])
                print("mutate: %-24s killed, but not by '%s' (%.0f s):" % (m["name"], m["text"], dt),
                      flush=True)
                for l in failed_lines(out)[:6]:
                    print("mutate:     " + l, flush=True)
        n = len(muts)
        print("bench: mutation_score %d %%" % (100 * len(aimed) // n))
        for s in survivors:
            print("bench: mutation_survivor %s 1" % s)
        for s in unaimed:
            print("bench: mutation_unaimed %s 1" % s)
        print("bench: mutation_time_s %.0f s" % (time.monotonic() - t0))
        return 0 if len(aimed) == n else 1
    finally:
        shutil.rmtree(base, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
