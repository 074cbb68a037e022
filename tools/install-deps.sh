#!/usr/bin/env bash
# Installs every Debian package the project builds, tests and runs with. Idempotent: a fast
# no-op when everything is present. Run as root (or with sudo) on Debian 12. Prints a short
# summary; apt's full output goes to $ORCHARD_DEPS_LOG (default /tmp/orchard-install-deps.log).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev libpcl-dev libmrpt-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev
  libgpiod-dev gpiod libgeographiclib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  can-utils libyaml-cpp-dev libspdlog-dev libcli11-dev nlohmann-json3-dev
  libpcap-dev libsystemd-dev libpng-dev zlib1g-dev
  default-jdk-headless stress-ng systemd
  libnanoflann-dev
  libzstd-dev liblz4-dev libcairo2-dev fonts-dejavu-core libnlopt-cxx-dev
  libwebsocketpp-dev libboost-dev python3 python3-venv
  libsodium-dev
)
log=${ORCHARD_DEPS_LOG:-/tmp/orchard-install-deps.log}

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root (missing: ${missing[*]})" >&2; exit 1; }
  SUDO=sudo
fi
start=$(date +%s)
echo "install-deps: installing ${#missing[@]} packages (full apt output: $log)"
export DEBIAN_FRONTEND=noninteractive
: > "$log"
show_tail() { echo "install-deps: last lines of $log:" >&2; tail -n 15 "$log" >&2; }
if ! $SUDO apt-get update >> "$log" 2>&1; then
  echo "install-deps: apt-get update failed; check the package sources and the network" >&2
  show_tail
  exit 1
fi
if ! $SUDO apt-get install -y --no-install-recommends "${missing[@]}" >> "$log" 2>&1; then
  echo "install-deps: apt-get install failed for: ${missing[*]}" >&2
  show_tail
  exit 1
fi
installed=$(grep -c "^Setting up " "$log" || true)
echo "install-deps: done in $(( $(date +%s) - start )) s (${#missing[@]} requested, $installed packages set up with their dependencies)"
