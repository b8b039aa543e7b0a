#!/bin/sh
# t_fuzz_replay.sh BUILD - the parsers' fuzz targets replayed (with
# truncations and seeded byte flips, see fuzz_replay.c) over real inputs:
# the samples, the fixtures and the JBI corpus. Run in the sanitizer build
# too, this is the suite's hostile-input check of every parser.
. "$(dirname "$0")/lib.sh"
run() {   # run NAME TARGET FILES...
    n=$1; t=$2; shift 2
    if "$B/tests/$t" "$@" > "$T/out" 2>&1; then t_check "$n" 0; else cat "$T/out" >&2; t_check "$n" 1; fi
}
run "frames parser" replay_frames samples/*/frames.json samples/*/frames.csv \
    tests/fixtures/frames/*.json tests/fixtures/frames/*.csv tests/fixtures/bad/*.json
run "cell parser" replay_cell samples/*/cell.json tests/fixtures/cell/*.json
run "JBI loader" replay_jbi tests/expected/*.jbi "$SHARED"/jbi-corpus/*.JBI \
    "$SHARED"/jbi-corpus/modified/*.JBI tests/fixtures/jbi/bad/*.jbi
t_end
