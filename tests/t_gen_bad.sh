#!/bin/sh
# t_gen_bad.sh BUILD - the bad-input catalogue of cadolp.
#
# Every tests/fixtures/bad/NAME.json or NAME.csv is a real input with one
# mistake; NAME.<ext>.expect holds the exact first diagnostic line and
# NAME.args (optional) extra arguments, one per line. For each case cadolp
# must exit 2, write nothing to stdout, print that line first on stderr,
# and with -o FILE leave no file (nor a temporary one) behind.
# movl_singularity.args gives --no-collisions: the case is the singular
# MOVL path, which also runs the gripper down through the stack table.
. "$(dirname "$0")/lib.sh"

GEN=$B/cadolp
D=tests/fixtures/bad
n=0
for f in "$D"/*.json "$D"/*.csv; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    name=${f##*/}
    base=${f%.*}
    set --
    if [ -f "$base.args" ]; then
        while IFS= read -r a; do set -- "$@" "$a"; done < "$base.args"
    fi
    if [ ! -f "$f.expect" ]; then
        t_check "$name: has an .expect file" 1
        continue
    fi
    "$GEN" --date "2026/12/12 10:30" "$@" "$f" > "$T/out" 2> "$T/err"; rc=$?
    first=$(head -n 1 "$T/err")
    want=$(cat "$f.expect")
    if [ "$rc" -eq 2 ] && [ ! -s "$T/out" ] && [ "$first" = "$want" ]; then
        t_pass=$((t_pass + 1))
    else
        t_fail=$((t_fail + 1))
        echo "FAILED: $name: want exit 2, no output and" >&2
        echo "  $want" >&2
        echo "got exit $rc, $(wc -c < "$T/out") bytes out and" >&2
        echo "  $first" >&2
    fi
    mkdir -p "$T/o"
    "$GEN" --date "2026/12/12 10:30" "$@" -o "$T/o/job.jbi" "$f" > /dev/null 2>&1; rc=$?
    left=$(ls -A "$T/o")
    t_check "$name: -o leaves nothing behind (exit $rc)" "$([ "$rc" -eq 2 ] && [ -z "$left" ]; echo $?)"
    rm -rf "$T/o"
done
# the catalogue must stay a catalogue
t_check "at least 30 bad-input cases ($n)" "$([ "$n" -ge 30 ]; echo $?)"

t_end
