#!/bin/sh
# t_kin_cli.sh - `cadolp --fk` and `cadolp --ik` against rows of the shared
# HP6 vectors, plus exit codes and messages for unreachable and bad input.
. "$(dirname "$0")/lib.sh"
FK=$SHARED/kinematics/vectors_fk.csv
IK=$SHARED/kinematics/vectors_ik.csv

if [ ! -x "$B/cadolp" ]; then
    echo "FAILED: $B/cadolp is missing (build it first)" >&2
    t_check "cadolp exists" 1
    t_end
    exit 1
fi

# --fk on every 10th row: position within 2e-6 mm (6 printed decimals),
# angles equal modulo 360 within 2e-5 deg, flags equal.
grep -v '^#' "$FK" | sed 1d | awk -F, 'NR % 10 == 1' > "$T/fk_rows"
while IFS=, read -r id s l u r b t x y z r11 r12 r13 r21 r22 r23 r31 r32 r33 rx ry rz fl fm fn fo fp fq; do
    out=$("$B/cadolp" --fk "$s,$l,$u,$r,$b,$t"); rc=$?
    printf '%s\n' "$out" | awk -v want="$x $y $z $rx $ry $rz $fl,$fm,$fn,$fo,$fp,$fq" -v rc=$rc '
        function ad(a, b,  d) { d = a - b; d -= 360 * int(d / 360); if (d > 180) d -= 360; if (d < -180) d += 360; return d < 0 ? -d : d }
        { n++; split(want, w, " ");
          bad = rc != 0 || NF != 7
          for (i = 1; i <= 3; i++) { d = $i - w[i]; if (d < 0) d = -d; if (d > 2e-6) bad = 1 }
          for (i = 4; i <= 6; i++) if (ad($i, w[i]) > 2e-5) bad = 1
          if ($7 != w[7]) bad = 1
          if ($0 ~ /-0\.000000/) bad = 1 }
        END { exit (bad || n != 1) }'
    t_check "fk row $id" $?
done < "$T/fk_rows"

# --ik on every 9th pose: as many lines as the file has solutions, each of
# the file's solutions printed within 1e-3 deg (the pose is given with 6
# decimals) with its flags.
grep -v '^#' "$IK" | sed 1d > "$T/ik_rows"
for p in $(awk -F, '$18 == 0 && $1 % 9 == 0 { print $1 }' "$T/ik_rows"); do
    awk -F, -v p="$p" '$1 == p' "$T/ik_rows" > "$T/want"
    pose=$(awk -F, 'NR == 1 { printf "%s,%s,%s,%s,%s,%s", $2, $3, $4, $14, $15, $16 }' "$T/want")
    "$B/cadolp" --ik "$pose" > "$T/got"; rc=$?
    awk -v rc=$rc '
        FNR == NR { g[++ng] = $0; next }
        { split($0, f, ","); nw++
          flags = f[26] "," f[27] "," f[28] "," f[29] "," f[30] "," f[31]
          hit = 0
          for (k = 1; k <= ng; k++) {
              split(g[k], q, " "); ok = (q[7] == flags)
              for (j = 1; j <= 6; j++) { d = q[j] - f[19 + j]; if (d < 0) d = -d; if (d > 1e-3) ok = 0 }
              if (ok) hit = 1 }
          if (!hit) { print "missing solution " FNR > "/dev/stderr"; bad = 1 } }
        END { exit (bad || rc != 0 || ng != nw) }' "$T/got" "$T/want"
    t_check "ik pose $p" $?
done

# unreachable: exit 1, nothing printed
out=$("$B/cadolp" --ik 3000,0,0,0,0,0 2>/dev/null); rc=$?
[ "$rc" -eq 1 ] && [ -z "$out" ]; t_check "ik unreachable exits 1 silently" $?

# bad arguments: exit 2, nothing on stdout, a message on stderr
for arg in "--fk 1,2,3" "--fk 1,2,x,4,5,6" "--fk nan,0,0,0,0,0" "--ik 1,2,3,4,5,6,7" "--ik 785,0,630,180,0,inf"; do
    # shellcheck disable=SC2086
    "$B/cadolp" $arg > "$T/out" 2> "$T/err"; rc=$?
    [ "$rc" -eq 2 ] && [ ! -s "$T/out" ] && grep -q 'error' "$T/err"
    t_check "bad argument: $arg" $?
done

# a tool: 100 mm along the flange z, which points along +X at zero joints
out=$("$B/cadolp" --fk 0,0,0,0,0,0 --tool 0,0,100,0,0,0)
[ "$out" = "980.000000 0.000000 725.000000 0.000000 -90.000000 180.000000 0,0,0,0,0,0" ]
t_check "fk with tool" $?

t_end
