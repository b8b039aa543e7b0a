#!/bin/sh
# t_alarms.sh BUILD - one table of alarm codes (emu/emu_alarm.c): every
# code the sources raise is in it, once, and documented in doc/; every
# signal it names is in the IO map's table.
. "$(dirname "$0")/lib.sh"
codes=$(grep -ohE '"A_[A-Z_]+"' src/*.c emu/*.c | tr -d '"' | sort -u)
n=0
for c in $codes; do
    n=$((n + 1))
    t_check "$c: in the alarm table" "$([ "$(grep -c "{ \"$c\"," emu/emu_alarm.c)" -eq 1 ]; echo $?)"
    t_check "$c: documented in doc/" "$(grep -q "\`$c\`" doc/*.md; echo $?)"
done
t_check "the sources raise codes ($n)" "$([ "$n" -ge 30 ]; echo $?)"
for s in $(grep -oE '^    \{ "A_[A-Z_]+", "[a-z_]+"' emu/emu_alarm.c | sed 's/.*, "//; s/"$//' | sort -u); do
    t_check "signal $s: in the IO map" "$(grep -q "SIG(\"$s\"," src/cell.c; echo $?)"
done
t_end
