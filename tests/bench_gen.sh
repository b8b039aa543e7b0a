#!/bin/sh
# bench_gen.sh BUILD - generator figures, as "bench: NAME VALUE UNIT" lines.
#
#   cadolp_verify_ms       median wall time of cadolp on samples/paper, the
#                          job verified on the emulator (the default; 21 runs)
#   cadolp_noverify_ms     the same with --no-verify, runs interleaved with
#                          the verified ones (the difference is the check)
#   import_frames_per_s    frames per second on a synthetic export: the
#                          minimal sample with N decoration frames (ignored
#                          by the generator) spliced in, N = 100000;
#                          median of 5 runs
B=${1:-build}
GEN=$B/cadolp
[ -x "$GEN" ] || { echo "bench_gen: no $GEN" >&2; exit 1; }
W=$(mktemp -d "${TMPDIR:-/tmp}/cadolp-bench.XXXXXX") || exit 1
trap 'rm -rf "$W"' EXIT

# now_ns: wall clock in ns (GNU date).
now_ns() { date +%s%N; }

# median: the middle value of the numbers on stdin.
median() { sort -n | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# run_ms ARGS...: one run of cadolp, its wall time in ms on stdout.
run_ms() {
    t0=$(now_ns)
    "$GEN" --date "2026/12/12 10:30" "$@" > /dev/null 2>&1 || return 1
    t1=$(now_ns)
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", (b - a) / 1e6 }'
}

# --- the paper sample, verified and not, interleaved
i=0
: > "$W/sample"
: > "$W/nover"
while [ $i -lt 21 ]; do
    run_ms samples/paper/frames.json >> "$W/sample" || { echo "bench_gen: cadolp failed on samples/paper" >&2; exit 1; }
    run_ms --no-verify samples/paper/frames.json >> "$W/nover" || { echo "bench_gen: cadolp --no-verify failed on samples/paper" >&2; exit 1; }
    i=$((i + 1))
done
echo "bench: cadolp_verify_ms $(median < "$W/sample") ms"
echo "bench: cadolp_noverify_ms $(median < "$W/nover") ms"

# --- import throughput
# synth N FILE: the minimal sample with N extra frames after "frames": [
synth() {
    awk -v n="$1" '
        { print }
        /"frames": \[/ && !done {
            for (k = 0; k < n; k++)
                printf "    {\"name\": \"bolt_%d:1\", \"matrix\": [1, 0, 0, %d.5, 0, 1, 0, %d.25, 0, 0, 1, 12.125]},\n", k, k % 1000, k % 777
            done = 1
        }' samples/minimal/frames.json > "$2"
}
N=100000
synth $N "$W/big.json"
if ! "$GEN" --date "2026/12/12 10:30" "$W/big.json" > /dev/null 2> "$W/err"; then
    echo "bench_gen: cadolp refuses $N frames: $(head -n 1 "$W/err")" >&2
    exit 1
fi
total=$((N + $(grep -c '^    {"name"' samples/minimal/frames.json)))
i=0
: > "$W/imp"
while [ $i -lt 5 ]; do
    run_ms "$W/big.json" >> "$W/imp" || { echo "bench_gen: cadolp failed on the synthetic export" >&2; exit 1; }
    i=$((i + 1))
done
ms=$(median < "$W/imp")
echo "bench: import_frames_per_s $(awk -v n="$total" -v ms="$ms" 'BEGIN { printf "%.0f", n / (ms / 1000) }') frames/s"
