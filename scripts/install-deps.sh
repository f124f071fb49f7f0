#!/usr/bin/env bash
# Installs the Debian 12 packages that ringtire builds, tests and plots with. Idempotent: a package
# that is already installed is not fetched again, and nothing is installed when all are present.
set -euo pipefail

packages=(
  cmake g++ make pkg-config git
  libeigen3-dev              # dense linear algebra (Eigen3::Eigen)
  libboost-program-options-dev
  libgtest-dev libgmock-dev  # GoogleTest for ctest
  libtomlplusplus-dev        # parameter and sweep files (TOML)
  nlohmann-json3-dev         # JSON output
  libsuitesparse-dev         # sparse direct solver
  libceres-dev               # ringtire fit: least squares with bounds, robust losses, covariance
  libhdf5-dev                # sweep output
  libgnuplot-iostream-dev gnuplot-nox
  libpng-dev                 # the figure lint reads the plots gnuplot renders
  libkainjow-mustache-dev    # HTML report templates
  chromium libxml2-utils     # headless browser and xmllint for the check of the HTML report
  python3-h5py               # the test that h5py reads sweep output (the users' reader)
  pybind11-dev python3-dev   # the Python module (import ringtire)
  python3-numpy python3-pytest  # its arrays and its tests
  python3-matplotlib         # the plotting example of docs/python.md
  clang                      # the fuzz build (scripts/fuzz.sh): Clang 14 with libFuzzer
  libclang-rt-14-dev         # its runtimes: libFuzzer, AddressSanitizer, UBSan
  libomp-14-dev              # OpenMP for Clang (OpenMP::OpenMP_CXX in the fuzz build)
  slurmctld slurmd slurm-client munge  # the test that runs a sweep-plan job on a local Slurm
  libopenmpi-dev openmpi-bin  # mpirun -n K ringtire sweep (cli/mpi_run.cc) and its test (mpi_test)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: must run as root to install packages" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
