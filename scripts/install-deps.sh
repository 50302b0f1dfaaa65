#!/usr/bin/env bash
# Install the Debian packages drumdem builds and runs with, only those that
# are missing. Safe to run repeatedly; quiet when nothing is missing.
# ffmpeg: movies (`drumdem render --movie`), and the test that makes one.
# python3-numpy, -h5py and -matplotlib: the Python reader and the plots and
# report of `drumdem analyze`; chromium: the test that opens the report.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgtest-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev
  libhdf5-dev libcairo2-dev
  python3 python3-numpy python3-h5py python3-matplotlib chromium ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "drumdem: installing missing Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "drumdem: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
