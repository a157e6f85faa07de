#!/usr/bin/env bash
# Sets up and runs every test: installs what they need (GoogleTest from Debian when missing,
# Eigen and the package with its test and dask extras from PyPI), builds and runs the C++ suite under
# ctest, then runs the Python suite under pytest. The README's test command; CI runs it too.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
export PIP_ROOT_USER_ACTION=ignore PIP_DISABLE_PIP_VERSION_CHECK=1

if [ ! -f /usr/include/gtest/gtest.h ]; then
  echo "== installing libgtest-dev (GoogleTest) with apt-get"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -q >/dev/null
  $SUDO apt-get install -y -q libgtest-dev >/dev/null
fi

echo "== installing acoga and its test dependencies"
"$PY" -m pip install -q cmeel-eigen
"$PY" -m pip install -q ".[test,dask]"

echo "== building the C++ tests and acoga-bench"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S . -B build/cpp "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/cpp -j 2

echo "== C++ tests (ctest)"
ctest --test-dir build/cpp --output-on-failure -j 2

echo "== Python tests (pytest)"
"$PY" -m pytest -q -p no:cacheprovider tests/python
