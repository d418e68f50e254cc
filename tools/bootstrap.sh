#!/usr/bin/env bash
# tools/bootstrap.sh: install every Debian 12 package UChile Legged needs to
# build, run and test, then the pinned Python packages of tools/requirements.txt
# (the learning tools). A fast no-op when they are all present (one dpkg query,
# one Python import check).
#
#   tools/bootstrap.sh            install what is missing (uses sudo when not root)
#   tools/bootstrap.sh --list     print the package list and exit
#   tools/bootstrap.sh --check    exit 1 (and name them) if any are missing
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format
  # libraries (each found by find_package or pkg-config)
  libeigen3-dev libode-dev libopencv-dev libosmesa6-dev libassimp-dev libyaml-cpp-dev
  liburdfdom-dev                # URDF robot descriptions (the simulator's models)
  liblcm-dev libglib2.0-dev     # LCM; its pkg-config file needs glib's
  liblcm-bin                    # lcm-gen, lcm-logger, lcm-logplayer
  libgtest-dev libbenchmark-dev
  # running and testing: netns runner (unshare, ip), integration tests (python3), pgrep
  util-linux iproute2 python3 procps
  # the colour trainer's interactive-mode test: a real X display (Xvfb), synthetic mouse
  # events against the window (xdotool), its screenshot (x11-apps: xwd)
  xvfb xdotool x11-apps
)

case "${1:-}" in
  --list) printf '%s\n' "${PACKAGES[@]}"; exit 0 ;;
  -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  ""|--check) ;;
  *) echo "bootstrap: unknown option '$1' (see --help)" >&2; exit 2 ;;
esac

# The pinned Python packages: present with the pinned versions, or installed with pip.
python_ok() {
  python3 - "$(dirname "$0")/requirements.txt" <<'PY' 2>/dev/null
import sys
from importlib.metadata import version
for line in open(sys.argv[1]):
    line = line.split("#")[0].strip()
    if line:
        name, pinned = line.split("==")
        if version(name) != pinned:
            sys.exit(1)
PY
}
python_packages() {
  python_ok && return 0
  if [ "${1:-}" = --check ]; then
    echo "bootstrap: missing or other versions of the Python packages in tools/requirements.txt" >&2
    return 1
  fi
  echo "bootstrap: pip install -r tools/requirements.txt" >&2
  python3 -m pip install -q -r "$(dirname "$0")/requirements.txt"
}

installed=$(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${PACKAGES[@]}" 2>/dev/null | awk '$2 == "installed" {print $1}' || true)
missing=()
for package in "${PACKAGES[@]}"; do
  grep -qx "$package" <<<"$installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  python_packages "${1:-}"
  exit $?
fi
if [ "${1:-}" = --check ]; then
  echo "bootstrap: missing packages: ${missing[*]}" >&2
  python_packages --check || true
  exit 1
fi

echo "bootstrap: installing ${missing[*]}" >&2
sudo=()
[ "$(id -u)" -eq 0 ] || sudo=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
python_packages
