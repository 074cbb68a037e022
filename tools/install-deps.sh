#!/usr/bin/env bash
# Installs every Debian package the project builds, tests and runs with. Idempotent: a fast
# no-op when everything is present. Run as root (or with sudo) on Debian 12.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libpcl-dev libmrpt-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev
  libgpiod-dev gpiod libgeographiclib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  can-utils libyaml-cpp-dev libspdlog-dev libcli11-dev nlohmann-json3-dev
  libpcap-dev libsystemd-dev libpng-dev
  default-jdk-headless stress-ng systemd
  libnanoflann-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root (missing: ${missing[*]})" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get update -qq; then
  echo "install-deps: apt-get update failed; check the package sources" >&2
  exit 1
fi
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  echo "install-deps: apt-get install failed for: ${missing[*]}" >&2
  exit 1
fi
echo "install-deps: done"
