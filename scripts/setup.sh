#!/usr/bin/env bash
# Installs the Debian 12 packages seaload builds with. Idempotent: packages already
# present are skipped, and nothing is fetched when all are there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libnlopt-cxx-dev libtomlplusplus-dev libcli11-dev
  libfmt-dev libspdlog-dev nlohmann-json3-dev libssl-dev
  libplplot-dev plplot-driver-cairo libpng-dev fonts-dejavu-core
  libnetcdf-dev libnetcdf-c++4-dev libopenblas-openmp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-xarray python3-netcdf4
  calculix-ccx
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done" >&2
