#!/bin/sh
# t_verify.sh BUILD - cadolp runs every job on the emulator before writing
# it (doc/generator.md "Verification").
#
# The samples and tests/fixtures/verify/good.json (a cell of its own, see
# mkverify.py there) verify clean: exit 0, the job on stdout, the summary
# line on stderr. Every other NAME.json there raises one alarm kind; cadolp
# must exit 2, write nothing to stdout, print the two lines of
# NAME.json.expect (error at the frame, hint) first on stderr, then the
# alarm note, and with -o FILE leave no file behind. --no-verify writes the
# job and says so.
. "$(dirname "$0")/lib.sh"

GEN=$B/cadolp
D=tests/fixtures/verify
DATE="2026/12/12 10:30"

# clean: the samples and the fixture cell
for f in samples/paper/frames.json samples/minimal/frames.json samples/minimal/frames.csv "$D/good.json"; do
    set --
    case $f in *.csv) set -- --cell samples/minimal/cell.json;; esac
    "$GEN" --date "$DATE" "$@" "$f" > "$T/out" 2> "$T/err"; rc=$?
    t_check "$f: verifies clean (exit $rc: $(head -n 1 "$T/err"))" "$([ "$rc" -eq 0 ] && [ -s "$T/out" ]; echo $?)"
    ok "$f: summary says verified" grep -q '^cadolp: [A-Z]*\.JBI: verified on the emulator: END after [0-9.]* s, [0-9]* parts*$' "$T/err"
    t_check "$f: nothing else on stderr" "$([ "$(wc -l < "$T/err")" -eq 1 ]; echo $?)"
done

# one alarm kind per case
ncase=0
for f in "$D"/*.json; do
    name=${f##*/}
    [ "$name" = good.json ] && continue
    ncase=$((ncase + 1))
    if [ ! -f "$f.expect" ]; then
        t_check "$name: has an .expect file" 1
        continue
    fi
    "$GEN" --date "$DATE" "$f" > "$T/out" 2> "$T/err"; rc=$?
    got=$(head -n 2 "$T/err")
    want=$(cat "$f.expect")
    if [ "$rc" -eq 2 ] && [ ! -s "$T/out" ] && [ "$got" = "$want" ]; then
        t_pass=$((t_pass + 1))
    else
        t_fail=$((t_fail + 1))
        echo "FAILED: $name: want exit 2, no output and" >&2
        echo "$want" >&2
        echo "got exit $rc, $(wc -c < "$T/out") bytes out and" >&2
        echo "$got" >&2
    fi
    ok "$name: the alarm note follows" sed -n 3p "$T/err" | grep -q ': note: nx100emu alarm A_[A-Z_]* at VERIFY.JBI:[0-9]* (.*t=[0-9.]* s$'
    t_check "$name: no summary line" "$([ "$(wc -l < "$T/err")" -eq 3 ]; echo $?)"
    mkdir -p "$T/o"
    printf 'keep\n' > "$T/o/old.jbi"
    "$GEN" --date "$DATE" -o "$T/o/job.jbi" "$f" > "$T/out" 2>/dev/null; rc=$?
    t_check "$name: -o writes nothing (exit $rc)" "$([ "$rc" -eq 2 ] && [ ! -s "$T/out" ] && [ "$(ls -A "$T/o")" = old.jbi ]; echo $?)"
    "$GEN" --date "$DATE" -o "$T/o/old.jbi" "$f" 2>/dev/null
    ok "$name: -o keeps the file it would replace" grep -qx keep "$T/o/old.jbi"
    rm -rf "$T/o"
    # --no-verify: the job is written all the same, and stderr says so
    "$GEN" --date "$DATE" --no-verify "$f" > "$T/nv" 2> "$T/nverr"; rc=$?
    t_check "$name: --no-verify writes the job (exit $rc)" "$([ "$rc" -eq 0 ] && tail -c 5 "$T/nv" | grep -q END; echo $?)"
    ok "$name: --no-verify says so" grep -qx 'cadolp: VERIFY.JBI: not verified (--no-verify)' "$T/nverr"
done
t_check "every alarm kind has a case ($ncase)" "$([ "$ncase" -ge 7 ]; echo $?)"
for code in A_GRIP_NO_PART A_PRESS_NO_PART A_BEND_LINE A_RELEASE_MIDAIR A_WAIT_TIMEOUT A_SINGULARITY A_JOINT_LIMIT; do
    hit=0
    for f in "$D"/*.json; do
        [ "${f##*/}" = good.json ] && continue
        "$GEN" --date "$DATE" "$f" 2>&1 >/dev/null | grep -q "alarm $code at" && hit=1
    done
    t_check "a case raises $code" "$([ $hit -eq 1 ]; echo $?)"
done

# --no-verify on a good export: the same job as with verification
"$GEN" --date "$DATE" "$D/good.json" > "$T/v.jbi" 2>/dev/null
"$GEN" --date "$DATE" --no-verify -o "$T/nv.jbi" "$D/good.json" 2> "$T/e"
ok "--no-verify -o writes the same job" cmp -s "$T/v.jbi" "$T/nv.jbi"
ok "--no-verify -o names the file in the summary" grep -qx "cadolp: $T/nv.jbi: not verified (--no-verify)" "$T/e"
"$GEN" --date "$DATE" -o "$T/v2.jbi" "$D/good.json" 2> "$T/e"
ok "-o names the file in the summary" grep -q "^cadolp: $T/v2.jbi: verified on the emulator: " "$T/e"
ok "the verified job loads in nx100emu and runs to END" "$B/nx100emu" -q --cell "$D/good.json" "$T/v.jbi"

t_end
