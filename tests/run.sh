#!/bin/sh
# Run the whole suite for each build directory given (default: build):
# every build/tests/test_* program and every tests/t_*.sh script (which
# gets the build directory as $1). Each prints "N passed, N failed"; the
# sums close the run. Exit 1 when anything failed or a program crashed.
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 3
[ $# -eq 0 ] && set -- build
pass=0; fail=0
for b in "$@"; do
    ran=0; want=0
    for c in tests/test_*.c tests/t_*.sh; do [ -f "$c" ] && want=$((want + 1)); done
    # every tests/test_*.c has its program (a missing one fails, never skipped)
    for c in tests/test_*.c; do
        [ -f "$c" ] || continue
        n=$(basename "$c" .c)
        if [ ! -x "$b/tests/$n" ]; then
            echo "FAILED: $b: $b/tests/$n is missing (build it: make -j2 all)"
            fail=$((fail + 1))
        fi
    done
    for t in "$b"/tests/test_* tests/t_*.sh; do
        [ -f "$t" ] || continue
        case "$t" in *.d|*.o) continue ;; esac
        case "$t" in
            *.sh) out=$(sh "$t" "$b" 2>&1); rc=$? ;;
            *) [ -f "tests/$(basename "$t").c" ] || continue
               [ -x "$t" ] || continue; out=$("$t" 2>&1); rc=$? ;;
        esac
        ran=$((ran + 1))
        line=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
        if [ -z "$line" ]; then
            printf '%s\n' "$out"
            echo "FAILED: $b: $t ended without a result line (exit $rc)"
            fail=$((fail + 1)); continue
        fi
        p=${line%% passed*}; f=${line#*passed, }; f=${f%% failed*}
        if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi
        [ "$f" -ne 0 ] && printf '%s\n' "$out"
        echo "$b: $t: $line"
        pass=$((pass + p)); fail=$((fail + f))
    done
    if [ "$ran" -ne "$want" ]; then
        echo "FAILED: $b: ran $ran test programs and scripts, expected $want"
        fail=$((fail + 1))
    fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
