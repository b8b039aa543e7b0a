#!/bin/sh
# t_samples.sh BUILD - the samples against their golden jobs, and the
# independent JBI lint (tests/tool_jbilint.c) against hand-broken jobs and
# a real corpus file.
#
# 1. The lint: a clean job that uses every instruction of the doc/jbi-format.md
#    subset passes; each rule is then broken once, on its own, and the
#    lint must report exactly that line:column and message.
# 2. The corpus: RoboDK's PROGRAM.JBI (converted to CRLF) fails with the
#    errors its non-NX100 features give.
# 3. The samples: cadolp on each sample's frames.json and on its
#    frames.csv + cell.json gives the golden job byte for byte; every job
#    passes the lint; two runs are identical; SOURCE_DATE_EPOCH gives the
#    same ///DATE as --date; the golden jobs run on nx100emu without an
#    alarm (when it is built); the sample files are mksamples.py's output.
. "$(dirname "$0")/lib.sh"

LINT=$B/tests/tool_jbilint
GEN=$B/cadolp
DATE="2026/12/12 10:30"

# ---------------------------------------------------------------- the lint

# The clean job, CRLF. Line numbers matter to the cases below.
base() {
    printf '%s\r\n' \
        '/JOB' \
        '//NAME LINTOK' \
        '//POS' \
        '///NPOS 0,0,0,3,0,0' \
        '///TOOL 1' \
        '///POSTYPE ROBOT' \
        '///RECTAN' \
        '///RCONF 1,0,0,0,0,0,0,0' \
        'P0000=785.000,0.000,430.000,180.00,0.00,0.00' \
        'P0001=700.000,-100.000,-198.000,180.00,0.00,-90.00' \
        '///RCONF 1,0,0,0,1,0,0,0' \
        'P0127=0.000,0.000,0.000,0.00,0.00,-179.99' \
        '//INST' \
        '///DATE 2026/12/12 10:30' \
        '///COMM LINT SELF TEST' \
        '///ATTR SC,RW' \
        '///GROUP1 RB1' \
        'NOP' \
        "'***** STEP 1 *******" \
        'MOVJ P0000 VJ=25.00' \
        'MOVL P0001 V=100.0 PL=0' \
        'MOVC P0001 V=100.0 PL=3 ACC=50 DEC=50' \
        'DOUT OT#(1) ON' \
        'PULSE OT#(6) T=0.30' \
        '*WT001' \
        'WAIT IN#(2)=ON T=10.00' \
        'JUMP *AL001 IF IN#(2)=OFF' \
        'TIMER T=0.50' \
        'SET I000 0' \
        'INC I000' \
        'DEC I000' \
        'ADD P0001 P0127' \
        'SUB P0001 P0127' \
        'SET P0001 P0000' \
        'JUMP *WT001 IF I000<2' \
        'CALL JOB:SUBJOB' \
        'SFTON P0127' \
        'SFTOF' \
        'JUMP *DONE' \
        '*AL001' \
        'MSG "STEP 1: NO VACUUM_OK IN#(2)"' \
        'PAUSE' \
        'RET' \
        '*DONE' \
        'END'
}

J=$T/job.jbi
base > "$T/base.jbi"

# repl N TEXT: line N replaced (CRLF kept); ins N TEXT: TEXT before line N;
# del N: line N removed.
repl() { awk -v n="$1" -v t="$2" 'NR == n { printf "%s\r\n", t; next } { print }' "$T/base.jbi" > "$J"; }
ins()  { awk -v n="$1" -v t="$2" 'NR == n { printf "%s\r\n", t } { print }' "$T/base.jbi" > "$J"; }
del()  { awk -v n="$1" 'NR != n' "$T/base.jbi" > "$J"; }

# lint_case NAME EXPECTED [LINT-OPTION]: the lint on $J must exit 1 and
# print EXPECTED ("L:C: error: ...", after the file name) as one line.
lint_case() {
    out=$("$LINT" $3 "$J"); rc=$?
    if [ "$rc" -eq 1 ] && printf '%s\n' "$out" | grep -Fxq "$J:$2"; then
        t_pass=$((t_pass + 1))
    else
        t_fail=$((t_fail + 1))
        echo "FAILED: lint $1: want '$2' (exit 1), got exit $rc:" >&2
        printf '%s\n' "$out" | head -5 >&2
    fi
}

out=$("$LINT" "$T/base.jbi"); rc=$?
t_check "lint accepts the clean job" "$([ "$rc" -eq 0 ] && [ -z "$out" ]; echo $?)"

# --- file level
awk '{ sub(/\r$/, ""); print }' "$T/base.jbi" > "$J"
lint_case lf-everywhere "1:5: error: line ends in LF without CR"
awk 'NR == 20 { sub(/\r$/, "") } { print }' "$T/base.jbi" > "$J"
lint_case lf-one-line "20:20: error: line ends in LF without CR"
head -c -2 "$T/base.jbi" > "$J"
lint_case no-final-crlf "45:4: error: last line does not end in CRLF"
head -c -1 "$T/base.jbi" > "$J"
lint_case final-cr-only "45:4: error: line ends in CR without LF"
repl 19 "'STEP 1 $(printf '\303\251')"
lint_case non-ascii "19:9: error: non-ASCII byte 0xC3"
repl 19 "'STEP$(printf '\t')1"
lint_case control-char "19:6: error: control character 0x09"
ins 20 ""
lint_case blank-line "20:1: error: blank line"
repl 20 " MOVJ P0000 VJ=25.00"
lint_case leading-space "20:1: error: line starts with a space"
: > "$J"
lint_case empty-file "1:1: error: empty file"

# --- structure
repl 1 "/JOBS"
lint_case no-job "1:1: error: expected /JOB, found '/JOBS'"
repl 2 "//NAM LINTOK"
lint_case no-name "2:1: error: expected //NAME <name>, found '//NAM LINTOK'"
repl 3 "///POS"
lint_case no-pos "3:1: error: expected //POS, found '///POS'"
repl 4 "///NPOS 0,0,0,3,0"
lint_case npos-fields "4:9: error: ///NPOS has 5 fields, expected 6"
repl 4 "///NPOS 0,0,0,4,0,0"
lint_case npos-count "4:1: error: ///NPOS says 4 P positions, //POS has 3"
del 6
lint_case no-postype "8:1: error: position data before ///POSTYPE and ///RECTAN or ///PULSE"
del 8
lint_case no-rconf "8:1: error: Cartesian data before ///RCONF"
repl 6 "///POSTYPE WORLD"
lint_case bad-postype "6:12: error: unknown ///POSTYPE 'WORLD'"
repl 5 "///TOOL 24"
lint_case tool-range "5:9: error: ///TOOL needs a number 0..23"
repl 13 "//INSTR"
lint_case no-inst "13:1: error: unexpected header line '//INSTR' in //POS"
repl 14 "///DATE 2026/13/12 10:30"
lint_case bad-date "14:9: error: ///DATE must be YYYY/MM/DD HH:MM, found '2026/13/12 10:30'"
del 14
lint_case no-date "14:1: error: expected ///DATE after //INST, found '///COMM LINT SELF TEST'"
repl 16 "///ATTR SC,RW,XX"
lint_case bad-attr "16:15: error: unknown ///ATTR attribute 'XX'"
del 17
lint_case no-group "44:1: error: motion instructions without ///GROUP1"
repl 17 "///GROUP1 RB1,ST1"
lint_case bad-group "17:11: error: control group must be RB1 for one HP6, found 'RB1,ST1'"
del 18
lint_case no-nop "18:1: error: expected NOP before the first instruction, found ''***** STEP 1 *******'"
del 45
lint_case no-end "44:1: error: file ends before END"
{ cat "$T/base.jbi"; printf 'NOP\r\n'; } > "$J"
lint_case after-end "46:1: error: text after END"
repl 30 "NOP"
lint_case second-nop "30:1: error: NOP is allowed only as the first instruction"
repl 30 "///COMM LATE"
lint_case header-in-body "30:1: error: header line '///COMM LATE' inside the instructions"

# --- names, comments, labels
repl 2 "//NAME TOOLONGNM"
lint_case name-long "2:8: error: job name 'TOOLONGNM' is longer than 8 characters"
repl 2 "//NAME 1JOB"
lint_case name-digit "2:8: error: job name '1JOB' starts with a digit"
repl 2 "//NAME LintOk"
lint_case name-chars "2:8: error: job name 'LintOk' has a character outside A-Z 0-9 _ -"
repl 36 "CALL JOB:SUB.JOB"
lint_case call-name "36:6: error: job name 'SUB.JOB' has a character outside A-Z 0-9 _ -"
repl 19 "'123456789012345678901234567890123"
lint_case comment-long "19:1: error: comment is 33 characters, more than 32"
repl 15 "///COMM 123456789012345678901234567890123"
lint_case comm-long "15:9: error: ///COMM is 33 characters, more than 32"
repl 41 'MSG "123456789012345678901234567890123"'
lint_case msg-long "41:5: error: MSG text is 33 characters, more than 32"
repl 25 "*WT0000001"
lint_case label-long "25:1: error: label 'WT0000001' must be 1..8 of A-Z 0-9 _ -"
repl 44 "*AL001"
lint_case label-twice "44:1: error: label '*AL001' already defined at line 40"
repl 39 "JUMP *NOWHERE"
lint_case jump-undefined "39:6: error: jump to undefined label '*NOWHERE'"

# --- position data
repl 9 "P0000=785.00,0.000,430.000,180.00,0.00,0.00"
lint_case xyz-decimals "9:7: error: X/Y/Z needs 3 decimals, found '785.00'"
repl 9 "P0000=785.000,0.000,430.000,180.000,0.00,0.00"
lint_case angle-decimals "9:29: error: an angle needs 2 decimals, found '180.000'"
repl 9 "P0000=785.000,0.000,430.000,-180.00,0.00,0.00"
lint_case angle-range "9:29: error: angle -180.00 outside (-180, 180]"
repl 9 "P0000=785.000,0.000,430.000,180.00,0.00"
lint_case pos-values "9:1: error: P line has 5 values, expected 6"
repl 8 "///RCONF 1,0,0,0,0,0"
lint_case rconf-fields "8:10: error: ///RCONF has 6 fields, expected 8"
repl 8 "///RCONF 1,2,0,0,0,0,0,0"
lint_case rconf-flag "8:12: error: ///RCONF field 2 must be 0 or 1"
repl 12 "P0128=0.000,0.000,0.000,0.00,0.00,0.00"
lint_case pos-range "12:1: error: 'P0128' is outside P0000..P0127"
repl 12 "P00127=0.000,0.000,0.000,0.00,0.00,0.00"
lint_case pos-digits "12:1: error: P variable 'P00127' must have 4 digits"
repl 12 "P0001=0.000,0.000,0.000,0.00,0.00,0.00"
lint_case pos-twice "12:1: error: 'P0001' defined twice"

# --- instructions and tags
repl 20 "MOVJ P0000 VJ=25.0"
lint_case vj-decimals "20:12: error: VJ= needs 2 decimals, found 'VJ=25.0'"
repl 20 "MOVJ P0000 VJ=100.01"
lint_case vj-range "20:12: error: VJ=100.01 outside 0.01..100.00"
repl 20 "MOVJ P0000 VJ=0.00"
lint_case vj-zero "20:12: error: VJ=0.00 outside 0.01..100.00"
repl 21 "MOVL P0001 V=100.00 PL=0"
lint_case v-decimals "21:12: error: V= needs 1 decimal, found 'V=100.00'"
out=$("$LINT" --paper "$J"); rc=$?
t_check "lint --paper accepts V=100.00" "$([ "$rc" -eq 0 ] && [ -z "$out" ]; echo $?)"
repl 21 "MOVL P0001 PL=0"
lint_case v-missing "21:1: error: MOVL needs exactly one V="
repl 21 "MOVL P0001 V=100.0 VR=5.0"
lint_case unknown-tag "21:20: error: unknown tag 'VR=5.0' for MOVL"
repl 22 "MOVC P0001 V=100.0 PL=9"
lint_case pl-range "22:20: error: 'PL=9' outside 0..8"
repl 22 "MOVC P0001 V=100.0 ACC=10"
lint_case acc-range "22:20: error: 'ACC=10' outside 20..100"
repl 28 "TIMER T=0.500"
lint_case t-decimals "28:7: error: T= needs 2 decimals, found 'T=0.500'"
repl 28 "TIMER T=655.36"
lint_case t-range "28:7: error: T=655.36 outside 0.01..655.35"
repl 26 "WAIT IN#(2)=ON T=0.00"
lint_case t-zero "26:16: error: T=0.00 outside 0.01..655.35"
repl 24 "PULSE OT#(6) T=0.3"
lint_case pulse-t "24:14: error: T= needs 2 decimals, found 'T=0.3'"
repl 20 "MOVJ P000 VJ=25.00"
lint_case pref-digits "20:6: error: P reference 'P000' must have 4 digits (P0000)"
repl 20 "MOVJ P0050 VJ=25.00"
lint_case pref-undefined "20:6: error: 'P0050' is not defined in //POS"
repl 32 "ADD P0001 P0200"
lint_case pref-range "32:11: error: 'P0200' is outside P0000..P0127"
repl 23 "DOUT OT#(1) 1"
lint_case dout-value "23:13: error: DOUT value must be ON or OFF, found '1'"
repl 23 "DOUT IN#(1) ON"
lint_case dout-input "23:6: error: expected OT#(n), found 'IN#(1)'"
repl 26 "WAIT IN#(0)=ON T=10.00"
lint_case io-range "26:6: error: signal number 0 outside 1..1024"
repl 27 "JUMP *AL001 IF IN#(2)=MAYBE"
lint_case cond-value "27:16: error: condition 'IN#(2)=MAYBE' must be =ON or =OFF"
repl 35 "JUMP *WT001 IF I000=<2"
lint_case cond-op "35:20: error: unknown comparison '=<'"
repl 29 "SET R000 0"
lint_case var-type "29:5: error: expected a B, I or D variable, found 'R000'"
repl 29 "SET I100 0"
lint_case var-range "29:5: error: variable 'I100' is outside I000..I099"
repl 32 "SETE P0001 (1) 0"
lint_case unknown-insn "32:1: error: unknown instruction 'SETE'"
repl 32 "IFTHEN I000=1"
lint_case structured-if "32:1: error: unknown instruction 'IFTHEN'"

# --- a real file with non-NX100 features (RoboDK, relative job, DX-era names)
PROG=$SHARED/jbi-corpus/RoboDK__Industrial-Robots-VSCode__PROGRAM.JBI
if [ -f "$PROG" ]; then
    out=$("$LINT" "$PROG"); rc=$?
    t_check "corpus PROGRAM.JBI as stored (LF) is refused for its line ends" \
        "$([ "$rc" -eq 1 ] && printf '%s\n' "$out" | grep -Fxq "$PROG:1:5: error: line ends in LF without CR"; echo $?)"
    awk '{ sub(/\r$/, ""); printf "%s\r\n", $0 }' "$PROG" > "$T/PROGRAM.JBI"
    "$LINT" "$T/PROGRAM.JBI" | sed "s|^$T/||" > "$T/prog.out"
    cat > "$T/prog.want" <<'EOF'
PROGRAM.JBI:2:8: error: job name 'Program' has a character outside A-Z 0-9 _ -
PROGRAM.JBI:14:32: error: angle -180.00 outside (-180, 180]
PROGRAM.JBI:15:31: error: angle -180.00 outside (-180, 180]
PROGRAM.JBI:16:29: error: angle -180.00 outside (-180, 180]
PROGRAM.JBI:17:30: error: angle -180.00 outside (-180, 180]
PROGRAM.JBI:32:1: error: unknown instruction 'SETE'
PROGRAM.JBI:33:1: error: unknown instruction 'SETE'
PROGRAM.JBI:34:1: error: unknown instruction 'SETE'
PROGRAM.JBI:35:1: error: unknown instruction 'SETE'
PROGRAM.JBI:36:1: error: unknown instruction 'SETE'
PROGRAM.JBI:37:1: error: unknown instruction 'SETE'
PROGRAM.JBI:38:1: error: unknown instruction 'SETTOOL'
PROGRAM.JBI:50:6: error: job name 'Subprog' has a character outside A-Z 0-9 _ -
EOF
    ok "corpus PROGRAM.JBI (CRLF) gives exactly its non-NX100 errors" cmp -s "$T/prog.out" "$T/prog.want"
else
    t_check "corpus file $PROG present" 1
fi

# ---------------------------------------------------------------- the samples

# gen_case NAME GOLDEN ARGS...: cadolp ARGS must exit 0 with the golden job,
# which passes the lint (with $LINTOPT).
LINTOPT=
gen_case() {
    gn=$1; g=$2; shift 2
    "$GEN" --date "$DATE" "$@" > "$T/$gn.jbi" 2> "$T/$gn.err"; rc=$?
    if [ "$rc" -ne 0 ]; then
        t_fail=$((t_fail + 1)); echo "FAILED: $gn: cadolp exit $rc" >&2; head -3 "$T/$gn.err" >&2
        return
    fi
    ok "$gn: same bytes as $g" cmp "$T/$gn.jbi" "$g"
    out=$("$LINT" $LINTOPT "$T/$gn.jbi"); rc=$?
    t_check "$gn: lint clean" "$([ "$rc" -eq 0 ] && [ -z "$out" ]; echo $?)"
    [ -n "$out" ] && printf '%s\n' "$out" | head -5 >&2
}

for s in paper minimal; do
    G=tests/expected/$s.jbi
    gen_case "$s-json" "$G" samples/$s/frames.json
    gen_case "$s-stdin" "$G" < samples/$s/frames.json
    gen_case "$s-csv" "$G" --cell samples/$s/cell.json samples/$s/frames.csv
    gen_case "$s-json-cell" "$G" --cell samples/$s/cell.json samples/$s/frames.json
    "$GEN" --date "$DATE" samples/$s/frames.json > "$T/$s-again.jbi" 2>/dev/null
    ok "$s: two runs identical" cmp "$T/$s-json.jbi" "$T/$s-again.jbi"
done
# the paper's handshake writes the paper's 2-decimal MOVL speeds (Fig. 8)
LINTOPT=--paper
gen_case paper-handshake tests/expected/paper_handshake.jbi --handshake paper samples/paper/frames.json
gen_case paper-handshake-csv tests/expected/paper_handshake.jbi --handshake paper \
    --cell samples/paper/cell.json samples/paper/frames.csv
LINTOPT=

# SOURCE_DATE_EPOCH gives the same job as --date (2026-12-12 10:30 UTC).
SOURCE_DATE_EPOCH=1797071400 "$GEN" samples/minimal/frames.json > "$T/epoch.jbi" 2>/dev/null
ok "SOURCE_DATE_EPOCH gives the golden ///DATE" cmp "$T/epoch.jbi" tests/expected/minimal.jbi

# The samples are consistent with the cell model: the golden jobs run to
# the end on the emulator without an alarm (pick within reach, bend lines
# on the die line, grips on the formed flanges, parts on the supports, no
# collision: the checks are on by default).
EMU=$B/nx100emu
if [ ! -x "$EMU" ]; then
    echo "FAILED: $EMU is missing (build it: make -j2 all)" >&2
    t_check "nx100emu exists" 1
else
    for g in paper minimal paper_handshake; do
        s=${g%_handshake}
        "$EMU" -q --cell samples/$s/frames.json tests/expected/$g.jbi > "$T/emu.out" 2>&1; rc=$?
        t_check "$g runs on nx100emu without an alarm (exit $rc)" "$rc"
        [ "$rc" -ne 0 ] && head -3 "$T/emu.out" >&2
    done
fi

# The samples are what mksamples.py builds (nobody edited them by hand).
if ! command -v python3 >/dev/null 2>&1; then
    echo "FAILED: python3 is missing (install it: sh scripts/deps.sh)" >&2
    t_check "python3 exists" 1
else
    mkdir -p "$T/s"
    cp samples/mksamples.py "$T/s/"
    CADOLP_SHARED=$SHARED python3 "$T/s/mksamples.py" --check > "$T/s/check.out" 2>&1
    ok "mksamples.py --check: its FK/IK agrees with kinematics/vectors_fk.csv" \
        grep -q "FK/IK vs vectors_fk.csv: 200 rows" "$T/s/check.out"
    for f in paper/frames.json paper/frames.csv paper/cell.json \
             minimal/frames.json minimal/frames.csv minimal/cell.json; do
        ok "samples/$f is mksamples.py output" cmp "$T/s/$f" "samples/$f"
    done
fi

t_end
