#!/usr/bin/env bash
# Install test: cmake --install the build tree into a scratch prefix, then build and run
# tests/install/embed.cxx against it
#   (a) with make and the installed share/rift/makefiles/rift.mk,
#   (b) with a CMake project using find_package(Rift REQUIRED) and Rift::rift,
#   (c) with `pkg-config --cflags --libs rift` (PKG_CONFIG_PATH = the install),
#   (d) with make and rift.mk from the source tree against the uninstalled build (RIFT_BUILD_DIR).
# Each program must print "embed ok" and load librift.so from where it was built against.
# Usage: run_install_test.sh SOURCE_DIR BUILD_DIR PREFIX [CONFIG]   (ctest passes these)
set -euo pipefail

src=$(cd "${1:?source dir}" && pwd)
build=$(cd "${2:?build dir}" && pwd)
prefix=${3:?install prefix}
config=${4:-}
cmake=${CMAKE_COMMAND:-cmake}
make=${MAKE_COMMAND:-make}
pkgconfig=${PKG_CONFIG:-pkg-config}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$build/test-install-work

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
unset MAKEFLAGS MFLAGS MAKELEVEL || true   # do not inherit a parent make's jobserver/flags

step() { printf '\n==== install test: %s\n' "$*"; }
die() { printf 'install test FAILED: %s\n' "$*" >&2; exit 1; }

# run NAME EXE [LAUNCHER...]: run, show the output, require "embed ok" and librift from $expect_lib
run() {
  local name=$1 exe=$2; shift 2
  local log=$work/$name.log
  [[ -x $exe ]] || die "$name: $exe was not built"
  local lib
  lib=$(ldd "$exe" | awk '/librift\.so/ && !found {print $3; found = 1}')
  [[ -n $lib ]] || die "$name: $exe does not load librift.so (ldd)"
  [[ $(realpath "$lib") == "$(realpath "$expect_lib")" ]] \
    || die "$name: $exe loads $lib, expected $expect_lib"
  echo "+ $* $exe   (librift: $lib)"
  "$@" "$exe" 2>&1 | tee "$log" || die "$name: $exe exited with an error"
  grep -q "embed ok" "$log" || die "$name: no 'embed ok' in the output"
  echo "$name: PASS"
}

rm -rf "$prefix" "$work"
mkdir -p "$work"

step "cmake --install $build --prefix $prefix"
"$cmake" --install "$build" --prefix "$prefix" ${config:+--config "$config"}
prefix=$(cd "$prefix" && pwd)
pcfile=$(find "$prefix" -name rift.pc -path '*/pkgconfig/*' -print -quit)
[[ -n $pcfile ]] || die "no rift.pc installed under $prefix"
libdir=$(dirname "$(dirname "$pcfile")")
expect_lib=$libdir/librift.so
[[ -e $expect_lib ]] || die "no $expect_lib"
[[ -f $prefix/share/rift/makefiles/rift.mk ]] || die "no share/rift/makefiles/rift.mk installed"
[[ -f $prefix/include/rift.h ]] || die "no include/rift.h installed"
if grep -rqs "$build" "$prefix/include" "$libdir/cmake" "$libdir/pkgconfig"; then
  die "the install refers to the build tree $build: $(grep -rls "$build" "$prefix/include" "$libdir/cmake" "$libdir/pkgconfig" | tr '\n' ' ')"
fi

step "(a) make + installed rift.mk"
mkdir -p "$work/make"
cp "$here/embed.cxx" "$work/make/"
cat > "$work/make/Makefile" <<'MK'
include $(RIFT_DIR)/share/rift/makefiles/rift.mk
all: embed
clean:
	rm -f embed
MK
"$make" -C "$work/make" RIFT_DIR="$prefix" embed
run make "$work/make/embed"

step "(b) CMake: find_package(Rift REQUIRED), Rift::rift"
mkdir -p "$work/cmake/src"
cp "$here/embed.cxx" "$work/cmake/src/"
cat > "$work/cmake/src/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.18)
project(RiftEmbed LANGUAGES CXX)
find_package(Rift 0.1 REQUIRED)
add_executable(embed embed.cxx)
target_link_libraries(embed PRIVATE Rift::rift)
CM
"$cmake" -S "$work/cmake/src" -B "$work/cmake/build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${config:+-DCMAKE_BUILD_TYPE="$config"}
"$cmake" --build "$work/cmake/build" ${config:+--config "$config"}
exe=$(find "$work/cmake/build" -name embed -type f -perm -u+x -print -quit)
run cmake "$exe"
run cmake-np2 "$exe" "${MPIEXEC:-mpiexec}" --oversubscribe -n 2

step "(c) pkg-config --cflags --libs rift"
export PKG_CONFIG_PATH=$libdir/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
flags=$("$pkgconfig" --cflags --libs rift) || die "pkg-config --cflags --libs rift failed"
echo "pkg-config --cflags --libs rift: $flags"
[[ $flags == *-lrift* ]] || die "pkg-config: no -lrift"
[[ $($pkgconfig --modversion rift) == [0-9]* ]] || die "pkg-config: no version"
# a plain C++ compiler (not the MPI wrapper): rift.pc must bring the MPI flags itself
cxx=$(command -v c++ || command -v g++ || command -v mpicxx) || die "no C++ compiler"
mkdir -p "$work/pkgconfig"
echo "+ $cxx -std=c++17 embed.cxx \$(pkg-config --cflags --libs rift) -Wl,-rpath,\$(pkg-config --variable=libdir rift)"
# shellcheck disable=SC2046
"$cxx" -std=c++17 -o "$work/pkgconfig/embed" "$here/embed.cxx" \
  $("$pkgconfig" --cflags rift) $("$pkgconfig" --libs rift) \
  -Wl,-rpath,"$("$pkgconfig" --variable=libdir rift)"
run pkgconfig "$work/pkgconfig/embed"

step "(d) make + source-tree rift.mk, uninstalled build (RIFT_BUILD_DIR)"
mkdir -p "$work/make-uninstalled"
cp "$here/embed.cxx" "$work/make-uninstalled/"
cat > "$work/make-uninstalled/Makefile" <<'MK'
include $(RIFT_DIR)/makefiles/rift.mk
MK
librift=$(find "$build" -maxdepth 3 -name librift.so -not -path "$prefix/*" -not -path "$work/*" -print -quit)
[[ -n $librift ]] || die "no librift.so in the build tree $build"
expect_lib=$librift
"$make" -C "$work/make-uninstalled" RIFT_DIR="$src" RIFT_BUILD_DIR="$(dirname "$librift")" embed
run make-uninstalled "$work/make-uninstalled/embed"

printf '\ninstall test: all PASS (prefix %s)\n' "$prefix"
