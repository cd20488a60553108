#!/usr/bin/env bash
# deps.sh -- install the Debian 12 packages Rift needs to build, test and plot.
#
# Idempotent: when every package is installed (dpkg-query) it does nothing; otherwise it runs
# `apt-get update` once and installs only the missing ones, without recommends.  Run as root
# (e.g. in CI or a container: no sudo needed), or as a user with sudo.  On a system without
# dpkg/apt it lists the packages and exits 0, leaving it to CMake to report what is missing.
#
#   deps.sh           install the packages to build, test and plot (what CI installs)
#   deps.sh --docs    also doxygen, for the reference documentation (cmake --build build --target docs)
#   deps.sh --list    print the package names (add --docs to include doxygen)
set -euo pipefail

packages=(
  petsc-dev            # PETSc 3.18 (pkg-config PETSc), pulls in Open MPI's development files
  libhdf5-openmpi-dev  # parallel HDF5
  libeigen3-dev        # Eigen 3
  openmpi-bin          # mpicxx, mpiexec
  g++ make             # compilers and make (mpicxx wraps g++; cmake only recommends them)
  cmake pkg-config
  python3-numpy python3-h5py python3-matplotlib python3-pil   # share/rift/*.py post-processing (Pillow: the GIF animation)
  python3-scipy                                                # share/rift/bending_operator.py: the continuum reference (sparse solve)
)

say() { echo "deps.sh: $*"; }

list=0
for arg in "$@"; do
  case $arg in
    --list) list=1 ;;
    --docs) packages+=(doxygen) ;; # optional: not in the default list, so CI does not install it
    *)
      say "unknown argument '$arg' (use --docs and/or --list)" >&2
      exit 2
      ;;
  esac
done

# --list: print the package names (one source of truth for .ci/run)
if ((list)); then
  echo "${packages[*]}"
  exit 0
fi

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  say "no dpkg-query/apt-get here (not Debian?): install the equivalents of: ${packages[*]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null || true)
  [[ $status == ii* ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  say "all ${#packages[@]} packages already installed (${packages[*]}); nothing to do"
  exit 0
fi

say "missing: ${missing[*]}"
if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  say "not root and no sudo: run as root: apt-get install ${missing[*]}" >&2
  exit 1
fi

say "running: ${as_root[*]:+${as_root[*]} }apt-get update"
"${as_root[@]}" apt-get update
say "running: DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
say "installed: ${missing[*]}"
