#!/usr/bin/env bash
# ReDyn set-up: installs what the build and the tests need on Debian 12 and, when no Kokkos
# with the OpenMP backend is available, builds Kokkos 3.4.01 (Serial + OpenMP) from Debian's
# own trilinos source package into a prefix outside the source tree.
#
# Idempotent: every step checks first and says what it does. Safe to rerun.
#   REDYN_DEPS_DIR  where third-party builds go (default: ~/.cache/redyn-deps)
#   Kokkos_ROOT     a user's Kokkos install (e.g. 4.x with CUDA); when set, nothing is built
set -euo pipefail

say() { printf '[setup] %s\n' "$*"; }

deps_dir=${REDYN_DEPS_DIR:-$HOME/.cache/redyn-deps}
kokkos_version=3.4.01
trilinos_version=13.2.0-4
kokkos_prefix=$deps_dir/kokkos-$kokkos_version

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libhdf5-dev hdf5-tools libcgns-dev cgns-convert
  catch2 libyaml-cpp-dev libcli11-dev libfmt-dev libbenchmark-dev nlohmann-json3-dev
  python3-matplotlib python3-h5py python3-numpy python3-pyflakes
  clang clang-format clang-tidy libclang-rt-14-dev
)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing Debian packages: ${missing[*]}"
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  say "Debian packages: all ${#packages[@]} present"
fi

if [ -n "${Kokkos_ROOT:-}" ]; then
  say "Kokkos_ROOT=$Kokkos_ROOT given: using that Kokkos, building none"
  exit 0
fi

if [ -f "$kokkos_prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ] &&
   grep -q 'OPENMP' "$kokkos_prefix/include/KokkosCore_config.h" 2>/dev/null; then
  say "Kokkos $kokkos_version (Serial+OpenMP) present in $kokkos_prefix"
  exit 0
fi

say "building Kokkos $kokkos_version (Serial+OpenMP) from Debian's trilinos $trilinos_version source"
work=$deps_dir/work
mkdir -p "$work"
cd "$work"
if [ ! -d kokkos-src ] && [ ! -f trilinos_13.2.0.orig.tar.gz ]; then
  # A deb-src list built from the archive URIs this machine is already configured with.
  src_list=$work/src.list
  : >"$src_list"
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    case "$f" in
      *.sources)
        awk '/^URIs:/{print $2}' "$f" | grep -v security | while read -r uri; do
          echo "deb-src [trusted=yes] $uri bookworm main" >>"$src_list"
        done ;;
      *)
        awk '$1=="deb"{for(i=2;i<=NF;i++) if($i ~ /^[a-z]+:\/\//){print $i; break}}' "$f" |
          grep -v security | while read -r uri; do
          echo "deb-src [trusted=yes] $uri bookworm main" >>"$src_list"
        done ;;
    esac
  done
  sort -u -o "$src_list" "$src_list"
  [ -s "$src_list" ] || { say "error: no Debian archive URI found in /etc/apt"; exit 1; }
  mkdir -p "$work/lists/partial"
  apt_opts=(-o "Dir::Etc::SourceList=$src_list" -o Dir::Etc::SourceParts=/dev/null
            -o "Dir::State::Lists=$work/lists")
  say "fetching the trilinos source package (about 166 MB)"
  as_root apt-get "${apt_opts[@]}" update -qq 2>/dev/null
  as_root apt-get "${apt_opts[@]}" source -qq --download-only "trilinos=$trilinos_version" >/dev/null 2>&1
fi
if [ ! -d kokkos-src ]; then
  say "extracting packages/kokkos"
  tar xzf trilinos_13.2.0.orig.tar.gz --wildcards '*/packages/kokkos/*'
  mv Trilinos*/packages/kokkos kokkos-src
  rm -rf Trilinos* trilinos_13.2.0.orig.tar.gz
fi
cmake -S kokkos-src -B kokkos-build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON -DCMAKE_CXX_STANDARD=20 \
  -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DCMAKE_INSTALL_PREFIX="$kokkos_prefix" >/dev/null
cmake --build kokkos-build -j"$(nproc)" >/dev/null
cmake --install kokkos-build >/dev/null
rm -rf kokkos-build
say "Kokkos installed in $kokkos_prefix"
