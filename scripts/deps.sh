#!/bin/sh
# Install the Debian packages cadolp needs, only those that are missing.
# Idempotent and quiet when everything is already there. libjs-three
# (three.js r111) is inlined into nx100emu --html pages at build time;
# chromium (headless) runs the replay page in the tests.
set -eu
PKGS="build-essential pkg-config liblcm-dev liblcm-bin libglib2.0-dev libode-dev libjsmn-dev librsvg2-bin python3 freecad libjs-three chromium python3-venv iproute2 util-linux python3-numpy"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
pylcm() {
    # The Python lcm package (not in Debian) for the LCM tests: PyPI lcm
    # 1.5.3 in .venv at the top of the tree. Its wheel brings its own
    # lcm-gen and lcm-logger into .venv/bin: the build calls /usr/bin/lcm-gen.
    top=$(cd "$(dirname "$0")/.." && pwd)
    "$top/.venv/bin/python" -c 'import lcm' 2>/dev/null && return 0
    echo "deps: installing the Python lcm package (PyPI lcm==1.5.3) in $top/.venv" >&2
    python3 -m venv "$top/.venv" && "$top/.venv/bin/pip" install -q lcm==1.5.3
}
if [ -z "$missing" ]; then
    pylcm
    exit
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "deps: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
pylcm
