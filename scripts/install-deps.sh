#!/usr/bin/env bash
# Installs what SeaState needs on Debian 12 that a fresh machine lacks (run as root; a no-op when
# everything is already there).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev nlohmann-json3-dev libcli11-dev zlib1g-dev libdeflate-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # FFTW: double precision for the grid evaluator's non-uniform FFT path (required), single
  # precision for the peer bench_evaluate times beside the evaluator.
  libfftw3-dev
  libvtk9-dev python3-vtk9
  # Charts saved as SVG, PDF or EPS: VTK's GL2PS exporter links the system gl2ps.
  libgl2ps-dev
  # `mpirun -np N seastate run` (SEASTATE_MPI): OpenMPI, which libvtk9-dev pulls in as well.
  openmpi-bin libopenmpi-dev
  # The GUI (Qt 5 with VTK's Qt widget) and what renders it here: Debian's VTK uses GLX only, so
  # tests and headless runs need Xvfb; Mesa's llvmpipe (libgl1-mesa-dri) is the OpenGL driver.
  qtbase5-dev libvtk9-qt-dev xvfb xauth libgl1-mesa-dri
  # Fuzzing (libFuzzer with clang), and the fault tests' mounts and immutable folders
  # (util-linux, mount, e2fsprogs).
  clang libclang-rt-14-dev util-linux mount e2fsprogs
  # clang-tidy (scripts/tidy.sh, the last stage of scripts/test.sh).
  clang-tidy
  # OpenFOAM v1912 (interFoam, blockMesh, setFields, postProcess): the `interop` tests run
  # SeaState's waveProperties through its irregularMultiDirectional wave model.
  openfoam
  # The Python module (SEASTATE_PYTHON) and its tests.
  python3-dev pybind11-dev python3-numpy python3-pytest
  # Sea.to_xarray (optional in the module; its test skips without it).
  python3-xarray
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run as root or install them with apt-get" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
