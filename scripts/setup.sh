#!/usr/bin/env bash
# Installs every Debian 12 package SVS needs to build, test and run its demo.
# Idempotent: packages already present are skipped; `apt-get update` runs once,
# and only when something is missing.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # graphics: EGL + GLES 3.2 through Mesa (llvmpipe headless), X11 window path, GBM + libdrm (KMS)
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libgbm-dev libdrm-dev libx11-dev
  # libraries
  libglm-dev libgeographiclib-dev libopenimageio-dev openimageio-tools
  libgeotiff-dev libtiff-dev libgpiod-dev gpiod libfreetype-dev fonts-b612
  libtomlplusplus-dev libcli11-dev libspdlog-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # X11 window tests: virtual X server, screenshot tool, synthetic key events
  xvfb x11-apps x11-utils xauth xdotool
  # kernel-in-qemu tests (SocketCAN, gpio-sim)
  qemu-system-x86 busybox-static kmod cpio xz-utils can-utils
  # terrain pyramid: deflate + CRC32 per tile
  zlib1g-dev
  # weather import (svs weather): GRIB through ecCodes, bzip2 for NEXRAD Level III
  libeccodes-dev libbz2-dev
  # datalink: pcap recorder, libFuzzer (clang-14), bc for the kernel-test timing;
  # tcpdump: the replay tests replay a real tcpdump capture (Ethernet link layer)
  libpcap-dev clang-14 libclang-rt-14-dev bc tcpdump
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
  echo "setup: installing ${#missing[@]} package(s): ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#PACKAGES[@]} packages present"
fi
