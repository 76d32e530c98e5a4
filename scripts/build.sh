#!/usr/bin/env bash
# Installs the Debian 12 packages hairsketch builds with (when any is missing), then configures and
# builds it into build/ (or the folder given as $1, with extra CMake arguments after it). With
# HAIRSKETCH_BUILD_TARGET set, only that target and what it needs are built (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools spirv-tools
  libglm-dev nlohmann-json3-dev libcli11-dev libstb-dev libgtest-dev libusb-1.0-0-dev libglfw3-dev libimgui-dev xvfb
  ffmpeg) # ffmpeg: the demo's and play --video's MP4s

source scripts/packages.sh
install_packages "${packages[@]}"

build_dir="${1:-build}"
shift || true
cmake -S . -B "$build_dir" -G Ninja "$@"
cmake --build "$build_dir" ${HAIRSKETCH_BUILD_TARGET:+--target "$HAIRSKETCH_BUILD_TARGET"}
