#!/usr/bin/env bash
# Sets up and runs every test: installs what they need (GoogleTest, clang and its runtime from
# Debian when missing, Eigen and the package with its test and dask extras from PyPI), builds and runs
# the C++ suite under ctest, again built with AddressSanitizer and UndefinedBehaviorSanitizer,
# again built with ThreadSanitizer (with the extension, under Python threads), runs the parser fuzz
# target for a short while, then runs the Python suite under pytest (the Python loaders' fuzz targets
# and a short soak of a failing Dask cluster among it). The
# README's test command; CI runs it too. FUZZ_SECONDS (default 45) sets the fuzz run's length.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
export PIP_ROOT_USER_ACTION=ignore PIP_DISABLE_PIP_VERSION_CHECK=1

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
apt_packages=()
[ -f /usr/include/gtest/gtest.h ] || apt_packages+=(libgtest-dev)
# libFuzzer comes with clang's runtime (Debian: libclang-rt-<version>-dev).
if ! command -v clang++ >/dev/null || [ ! -f "$(clang++ -print-resource-dir)/lib/linux/libclang_rt.fuzzer-x86_64.a" ]; then
  apt_packages+=(clang libclang-rt-dev)
fi
if [ ${#apt_packages[@]} -gt 0 ]; then
  echo "== installing ${apt_packages[*]} with apt-get"
  $SUDO apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${apt_packages[@]}" >/dev/null
fi

echo "== installing acoga and its test dependencies"
"$PY" -m pip install -q cmeel-eigen pybind11
"$PY" -m pip install -q ".[test,dask]"

echo "== building the C++ tests and acoga-bench"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S . -B build/cpp "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/cpp -j 2

echo "== C++ tests (ctest)"
ctest --test-dir build/cpp --output-on-failure -j 2

echo "== C++ tests built with AddressSanitizer + UndefinedBehaviorSanitizer (build/asan)"
cmake -S . -B build/asan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACOGA_SANITIZE=ON \
  -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/asan -j 2 --target acoga_tests
# Any report fails the test that triggered it (-fno-sanitize-recover=all aborts on UB too).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j 2

echo "== C++ tests and the extension built with ThreadSanitizer (build/tsan)"
cmake -S . -B build/tsan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACOGA_TSAN=ON -DACOGA_PYTHON_MODULE=ON \
  -Dpybind11_DIR="$("$PY" -m pybind11 --cmakedir)" -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/tsan -j 2 --target acoga_tests _core tsan_canary
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1  # any report fails the test or script
# Three single-threaded tests that take minutes under TSan are left out; the threaded path of the
# one of them that uses plan_many is what the Concurrency tests exercise.
ctest --test-dir build/tsan --output-on-failure -j 2 \
  -E '^(ThesisCases\.|DistanceMatrix\.MatchesDefinition|AStarMovingAI\.Maze512$)'
# The same package with the TSan-built extension, in a normal CPython with libtsan preloaded.
rm -rf build/tsan/python && mkdir -p build/tsan/python && cp -r python/acoga build/tsan/python/
cp build/tsan/tests/tsan/_core.*.so build/tsan/python/acoga/ && cp build/tsan/tests/tsan/tsan_canary.*.so build/tsan/python/
# The interpreter itself, not a launcher: a shell-script shim (pyenv's python3) would run under
# libtsan too, and bash crashes there.
PY_BIN=$("$PY" -c 'import sys; print(sys.executable)')
tsan_python() {
  LD_PRELOAD="$(g++ -print-file-name=libtsan.so)" PYTHONPATH="$PWD/build/tsan/python" "$PY_BIN" tests/tsan/plan_many_threads.py "$@"
}
tsan_python | tee build/tsan/python.log
# Silence counts only if the TSan-built package was the one imported.
grep -q "^acoga from $PWD/build/tsan/python/" build/tsan/python.log || {
  echo "the TSan exercise did not import build/tsan/python/acoga" >&2; exit 1; }
# Silence proves something only if a race would be seen: a deliberate one must be reported.
must_report_race() {
  if "$@" >build/tsan/canary.log 2>&1 || ! grep -q "ThreadSanitizer: data race" build/tsan/canary.log; then
    cat build/tsan/canary.log; echo "ThreadSanitizer did not report the canary's race: $*" >&2; exit 1
  fi
}
must_report_race build/tsan/tests/cpp/acoga_tests --gtest_also_run_disabled_tests --gtest_filter='*TsanCanary*'
must_report_race tsan_python --canary
unset TSAN_OPTIONS
echo "TSan: no report from the C++ tests or the extension; both canaries reported"

echo "== fuzzing the .map / .scen parsers for ${FUZZ_SECONDS:-45} s (build/fuzz, clang + libFuzzer)"
cmake -S . -B build/fuzz "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DACOGA_FUZZ=ON -DBUILD_TESTING=OFF -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/fuzz -j 2 --target fuzz_movingai
mkdir -p build/fuzz/corpus build/fuzz/artifacts
# Seeds: the real benchmark files, the kept regression inputs and the thesis maps. A crash,
# a sanitizer report, a leak, a 10 s hang or 2 GB of memory stops it with a non-zero status
# and an input in build/fuzz/artifacts/ (keep it in tests/data/fuzz/movingai/).
if ! build/fuzz/tests/fuzz/fuzz_movingai -max_total_time="${FUZZ_SECONDS:-45}" -max_len=16384 -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -dict=tests/fuzz/movingai.dict \
    -artifact_prefix=build/fuzz/artifacts/ build/fuzz/corpus \
    maps/benchmarks/movingai tests/data/fuzz/movingai maps >build/fuzz/ci_run.log 2>&1; then
  tail -n 60 build/fuzz/ci_run.log
  echo "fuzzing found a failing input: see build/fuzz/artifacts/" >&2
  exit 1
fi
grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)" build/fuzz/ci_run.log || true

echo "== Python tests (pytest)"
"$PY" -m pytest -q -p no:cacheprovider tests/python
