#!/usr/bin/env bash
# Installs what groove needs to build, test and run on Debian 12, from Debian's archive only.
# Idempotent: installs only the packages that are missing and says which; prints nothing else
# when everything is there. Run as root (the Makefile uses sudo when it is not).
set -euo pipefail

packages=(
  # toolchain
  cmake g++ make ccache pkg-config iproute2
  # fuzzing (tests/fuzz): clang 14 and its libFuzzer + sanitizer runtimes
  clang libclang-rt-14-dev
  # middleware: Fast DDS, its IDL generator (Java) and CLI tools
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless
  # algorithms
  libeigen3-dev liburdfdom-dev libsundials-dev libyaml-cpp-dev
  # tests and benchmarks; MuJoCo is only an independent dynamics oracle in tests
  libgtest-dev libgmock-dev libbenchmark-dev libmujoco-dev libqhull-dev
  # Node.js runs the independent MCAP reader (@mcap/core, from the npm registry) in one test
  nodejs
  python3-matplotlib  # groove-report draws its plots with it (apps/groove-report/plots.py)
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$package")
done

# Debian ships npm apart from nodejs; some nodejs builds bundle it.
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing ${missing[*]}; run as root (sudo $0)" >&2
  exit 1
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
