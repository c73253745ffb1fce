#!/usr/bin/env bash
# Installs the Debian packages aclight needs to build, test and demo; only those missing.
# Idempotent and quiet when nothing is missing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkgconf git
  clang libclang-rt-14-dev           # fuzz preset (libFuzzer) and sanitizer runtimes
  libgtest-dev libgmock-dev libbenchmark-dev
  libhwy-dev                         # SIMD with dynamic dispatch
  nlohmann-json3-dev libcli11-dev zlib1g-dev
  libpng-dev libcairo2-dev fonts-dejavu-core
  libjpeg62-turbo-dev libsquish-dev  # CUSTOM_RAW_JPEG textures; libsquish: an independent DXT decoder for the tests
  libegl-dev libgl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri  # headless EGL on llvmpipe
  glslang-tools spirv-tools          # glslangValidator checks every shader; spirv-val the SPIR-V
  glslang-dev libspirv-cross-c-shared-dev  # `aclight shaders --spirv/--hlsl/--msl` (glslang, SPIRV-Cross)
  mono-mcs mono-runtime              # the C# binding test (tests/csharp): mcs and mono
  python3                            # the module-graph check and the terrain reference (ctest)
  libcpp-httplib-dev chromium        # `aclight view` (header-only HTTP server) and its browser test
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
