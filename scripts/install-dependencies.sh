#!/usr/bin/env bash
# Installs the Debian 12 packages shclip's build and tests need. Idempotent: when every package is
# already installed it changes nothing and does not touch the network.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config python3 python3-matplotlib
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev
  glslang-tools
  # spirv-opt for SHCLIP_GPU_OPTIMISE_SPIRV (host/gpu_compute) and the Vulkan compile measurements of
  # glsl/README.md; glslang-tools depends on it already, named here because the build calls it
  spirv-tools
  # host/: glTF scenes, host math, image files
  libtinygltf-dev libglm-dev libopenimageio-dev
  # OpenImageIO's CMake package names its command-line tools (iconvert, ...) as imported targets and
  # stops configure when they are missing; the -dev package does not depend on them
  openimageio-tools
  # the OpenGL (EGL) and Vulkan backends: headers, loaders, and the software drivers llvmpipe and
  # lavapipe that run them on a machine without a GPU
  libegl-dev libgl-dev libgl1-mesa-dri libvulkan-dev mesa-vulkan-drivers
  # shclip-demo (host/demo): the GLFW window, the Dear ImGui panel (a static library with its GLFW,
  # OpenGL 3 and Vulkan backends; --backend vulkan presents through lavapipe's X11 surface on
  # Xvfb, from mesa-vulkan-drivers above), libOpenGL for the window context's GL calls; xvfb and
  # xauth give its screenshot tests a virtual X display (xvfb-run); xdotool sends real key presses
  # in its keyboard test
  libglfw3-dev libimgui-dev libopengl-dev xvfb xauth xdotool
  # the fuzz targets (libFuzzer)
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-dependencies: installing ${missing[*]}"
sudo_prefix=""
if [ "$(id -u)" -ne 0 ]; then sudo_prefix="sudo"; fi
$sudo_prefix apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo_prefix apt-get install -y -qq --no-install-recommends "${missing[@]}"
