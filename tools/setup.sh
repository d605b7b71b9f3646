#!/usr/bin/env bash
# Installs the Debian packages listed in tools/debian-packages.txt and, for this Debian release,
# tools/debian-packages-<major>.txt (only those missing),
# then builds the package out of source in build/. Idempotent; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { echo "[setup] $*"; }

if [ ! -f /etc/debian_version ]; then
  echo "[setup] this set-up supports Debian 11 (bullseye), 12 (bookworm) and 13 (trixie) only" >&2
  exit 1
fi
log "Debian $(cat /etc/debian_version)"

sudo_cmd=()
[ "$(id -u)" = 0 ] || sudo_cmd=(sudo)

release=$(cut -d. -f1 /etc/debian_version)
lists=(tools/debian-packages.txt)
[ -f "tools/debian-packages-$release.txt" ] && lists+=("tools/debian-packages-$release.txt")
mapfile -t wanted < <(grep -hEv '^\s*(#|$)' "${lists[@]}")
missing=()
for pkg in "${wanted[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$pkg")
done

if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  unavailable=()
  for pkg in "${missing[@]}"; do
    candidate=$(apt-cache policy "$pkg" 2>/dev/null | awk '/Candidate:/ {print $2}')
    if [ -z "$candidate" ] || [ "$candidate" = "(none)" ]; then unavailable+=("$pkg"); fi
  done
  if [ ${#unavailable[@]} -gt 0 ]; then
    echo "[setup] these Debian packages cannot be installed from the configured sources: ${unavailable[*]}" >&2
    echo "[setup] enable the 'main' component of Debian $(cut -d. -f1 /etc/debian_version) in /etc/apt/sources.list and retry" >&2
    exit 1
  fi
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  log "Debian packages installed"
else
  log "all ${#wanted[@]} Debian packages already installed"
fi

# roslaunch (and so rostest) resolves "localhost"; every Debian install maps it in /etc/hosts,
# but minimal roots and some containers have no /etc/hosts at all.
if ! getent hosts localhost >/dev/null 2>&1; then
  log "'localhost' does not resolve: adding the standard '127.0.0.1 localhost' line to /etc/hosts"
  echo "127.0.0.1 localhost" | "${sudo_cmd[@]}" tee -a /etc/hosts >/dev/null
fi

log "building in build/ (Release, /usr/bin/python3)"
mkdir -p build
if ! cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -DPython_EXECUTABLE=/usr/bin/python3 >build/cmake.log 2>&1; then
  tail -n 40 build/cmake.log >&2; echo "[setup] cmake failed: see build/cmake.log" >&2; exit 1
fi
if ! make -C build -j"$(nproc)" >build/make.log 2>&1; then
  grep -E 'error|Error' build/make.log | head -n 40 >&2; echo "[setup] build failed: see build/make.log" >&2; exit 1
fi
grep -E 'warning:' build/make.log | head -n 20 || true
log "built: 'source build/devel/setup.bash' puts aabb_body_filter on ROS_PACKAGE_PATH"
