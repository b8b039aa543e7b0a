#!/bin/sh
# Install the Debian packages cadolp needs, only those that are missing.
# Idempotent and quiet when everything is already there.
set -eu
PKGS="build-essential pkg-config liblcm-dev liblcm-bin libglib2.0-dev libode-dev libjsmn-dev librsvg2-bin python3 python3-numpy"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "deps: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
