#!/usr/bin/env bash
# Builds LAMMPS's SPH package from Debian's `lammps` source package, OUTSIDE the repository, as
# the peer that bench/vs_peer.sh times sphlab against in the same run (docs/performance.md).
# Nothing of LAMMPS is ever committed: the deck bench/peers/couette.lmp is ours.
#
#   bench/peers/build_lammps.sh [PREFIX]     PREFIX defaults to $SPHLAB_PEERS or ~/peers
#
# Leaves PREFIX/lammps/lmp (and prints its path). Never part of CI or of any test: a bench run
# that finds no peer says so and times sphlab alone.
set -euo pipefail

prefix=${1:-${SPHLAB_PEERS:-$HOME/peers}}
mkdir -p "$prefix"
prefix=$(cd "$prefix" && pwd)
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
case "$prefix/" in
    "$repo"/*) echo "build_lammps.sh: $prefix is inside the repository; choose a prefix outside it" >&2; exit 2 ;;
esac

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

# apt-get source needs deb-src entries; Debian 12's images ship only binary ones. Add one for
# the suite this system runs (bookworm), once, in its own file so it is easy to remove.
codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
# deb822 form with the same Signed-By as the image's debian.sources: a one-line "deb-src" list
# for the same URI without it makes apt refuse every source ("Conflicting values set for option
# Signed-By").
src_list=/etc/apt/sources.list.d/sphlab-deb-src.sources
if ! apt-get source --print-uris lammps >/dev/null 2>&1; then
    echo "adding $src_list (deb-src for $codename)"
    printf '%s\n' 'Types: deb-src' 'URIs: http://deb.debian.org/debian' "Suites: $codename" \
        'Components: main' 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' |
        "${sudo_cmd[@]}" tee "$src_list" >/dev/null
    if ! "${sudo_cmd[@]}" apt-get update; then
        "${sudo_cmd[@]}" rm -f "$src_list"   # never leave apt broken for the rest of the machine
        echo "build_lammps.sh: apt-get update failed with the deb-src entry; removed it" >&2
        exit 1
    fi
fi

# Build tools only: CMake, a C++ compiler, MPI where the system has it (2 ranks for the
# two-rank comparison). dpkg-dev provides dpkg-source, which apt-get source needs to unpack.
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends cmake g++ make dpkg-dev \
    libopenmpi-dev openmpi-bin

cd "$prefix"
srcdir=$(find . -maxdepth 1 -type d -name 'lammps-*' | sort | tail -n 1)
if [ -z "$srcdir" ]; then
    apt-get source lammps
    srcdir=$(find . -maxdepth 1 -type d -name 'lammps-*' | sort | tail -n 1)
fi
[ -n "$srcdir" ] || { echo "build_lammps.sh: apt-get source lammps left no lammps-* directory" >&2; exit 1; }
echo "source: $prefix/${srcdir#./}"

# The SPH package alone (pair sph/taitwater/morris, fix sph, atom style sph), MPI if found,
# no OpenMP (the comparison with two ranks is by MPI) and no FFT. -O3 -march=native as sphlab's
# own Release build, so both programs get the same compiler and target.
build="$prefix/lammps-build"
cmake -S "$srcdir/cmake" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O3 -march=native -DNDEBUG" \
    -DPKG_SPH=yes -DBUILD_MPI=yes -DBUILD_OMP=no -DFFT=KISS -DBUILD_SHARED_LIBS=no \
    -DLAMMPS_EXCEPTIONS=no -DBUILD_TOOLS=no -DWITH_JPEG=no -DWITH_PNG=no -DWITH_FFMPEG=no \
    -DWITH_GZIP=no
nice -n 10 cmake --build "$build" -j "$(nproc)"
mkdir -p "$prefix/lammps"
cp "$build/lmp" "$prefix/lammps/lmp"
echo "$prefix/lammps/lmp"
