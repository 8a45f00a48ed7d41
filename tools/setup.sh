#!/usr/bin/env bash
# Installs every Debian package NeuroLoop uses, then configures and builds Release.
# Idempotent: packages already present are skipped by apt-get, the build is incremental.
#   tools/setup.sh            install + build into build/
#   tools/setup.sh --deps     install only
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libode-dev libopencv-dev liburdfdom-dev libassimp-dev libosmesa6-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libmuparser-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev
  ffmpeg
  python3-brian python3-numpy python3-matplotlib python3-yaml
  python3-dev pybind11-dev python3-pytest python3-pandas python3-setuptools python3-wheel python3-pip python3-venv
  libcpp-httplib-dev libjpeg62-turbo-dev chromium chromium-driver python3-selenium python3-pil sox espeak-ng
  libhdf5-dev python3-h5py libsdformat-dev
  openmpi-bin libopenmpi-dev
  python3-pynn python3-scipy neuron-dev
  cyclonedds-dev cyclonedds-tools
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--deps" ] && exit 0

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"

# `import neuroloop` wherever Python runs: the package folder on the path of Python 3's
# user site-packages (as `pip install -e` would; `pip install .` copies it instead)
site=$(/usr/bin/python3 -m site --user-site)
# and `import pyNN.neuroloop` (the PyNN backend): the .pth's import line registers its finder.
# Every Python 3.11 on the machine reads this site folder, and the clone may move or go: the
# import is skipped then, so no interpreter starts with a traceback.
mkdir -p "$site" && printf '%s\nimport sys; exec("try: import pynn_path\\nexcept ImportError: pass")\n' "$PWD/python" > "$site/neuroloop.pth"
