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
for f in "$FK" "$IK"; do
    [ -f "$f" ] || echo "FAILED: $f is missing (the shared HP6 vectors: ../shared/kinematics)" >&2
done
grep -v '^#' "$FK" | sed 1d | awk -F, 'NR % 10 == 1' > "$T/fk_rows"
nfk=$(wc -l < "$T/fk_rows")
t_check "fk: 20 rows read from $FK (read $nfk)" "$([ "$nfk" -eq 20 ]; echo $?)"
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
nik=$(awk -F, '$18 == 0 && $1 % 9 == 0 { print $1 }' "$T/ik_rows" | wc -l)
t_check "ik: 12 poses read from $IK (read $nik)" "$([ "$nik" -eq 12 ]; echo $?)"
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

# unreachable: exit 1, nothing on stdout, one line on stderr saying why
"$B/cadolp" --ik 3000,0,0,0,0,0 > "$T/out" 2> "$T/err"; rc=$?
[ "$rc" -eq 1 ] && [ ! -s "$T/out" ] \
    && [ "$(cat "$T/err")" = "cadolp: --ik 3000,0,0,0,0,0: no solution within the joint limits (out of reach)" ]
t_check "ik out of reach: exit 1 and the reason on stderr" $?
# in reach but only with U past its limit (the flange tool-down over the L axis)
"$B/cadolp" --ik 100,0,0,180,0,0 > "$T/out" 2> "$T/err"; rc=$?
[ "$rc" -eq 1 ] && [ ! -s "$T/out" ] \
    && [ "$(cat "$T/err")" = "cadolp: --ik 100,0,0,180,0,0: no solution within the joint limits (joint U would be at -110.0 deg, limits -85.0..150.0)" ]
t_check "ik past a limit: exit 1 and the joint on stderr" $?

# --cell: the cell's tool and robot.base. A cell file of our own with the
# base as numbers (500, -200, 100, rz 180) and a 150 mm tool: at home the
# TCP is (785, 0, 480) in ROBOT, (-285, -200, 580) in A.
python3 - "$(dirname "$0")/../samples/minimal/cell.json" "$T/cell.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["robot"]["base"] = [500, -200, 100, 0, 0, 180]
c["robot"]["tool"] = [0, 0, 150, 0, 0, 0]
json.dump(c, open(sys.argv[2], "w"), indent=1)
PY
out=$("$B/cadolp" --fk 0,0,0,0,-90,0 --cell "$T/cell.json"); rc=$?
printf '%s\n' "$out" | awk -v rc=$rc '{ n++; bad = rc != 0 || $1 != "-285.000000" || $2 != "-200.000000" || $3 != "580.000000" || $7 != "1,0,0,0,0,0" }
    END { exit (bad || n != 1) }'
t_check "fk --cell: TCP of robot.tool in A through robot.base" $?
pose=$(printf '%s\n' "$out" | awk '{ printf "%s,%s,%s,%s,%s,%s", $1, $2, $3, $4, $5, $6 }')
first=$("$B/cadolp" --ik "$pose" --cell "$T/cell.json" | head -1)
[ "$first" = "0.000000 0.000000 0.000000 0.000000 -90.000000 0.000000 1,0,0,0,0,0" ]
t_check "ik --cell: the A pose of home gives home first" $?
"$B/cadolp" --ik 9000,0,0,0,0,0 --cell "$T/cell.json" > "$T/out" 2> "$T/err"; rc=$?
[ "$rc" -eq 1 ] && [ ! -s "$T/out" ] && grep -q 'no solution within the joint limits (out of reach)$' "$T/err"
t_check "ik --cell out of reach: exit 1 with the reason" $?
# robot.base naming an export frame: needs the export (exit 2 without it);
# with the export the frame robot_base (0, 1150, 1200, rz -90) is used
MIN=$(dirname "$0")/../samples/minimal
"$B/cadolp" --fk 0,0,0,0,-90,0 --cell "$MIN/cell.json" > "$T/out" 2> "$T/err"; rc=$?
[ "$rc" -eq 2 ] && [ ! -s "$T/out" ] && grep -q 'robot.base names the export frame "robot_base"' "$T/err"
t_check "fk --cell with a frame-named base and no export: exit 2" $?
out=$("$B/cadolp" --fk 0,0,0,0,-90,0 --cell "$MIN/cell.json" "$MIN/frames.json")
[ "${out%% 180.000000*}" = "0.000000 365.000000 1630.000000" ]
t_check "fk with the export: robot.base from its frame" $?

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
