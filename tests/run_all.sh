#!/usr/bin/env bash
# Sets up and runs every test. It installs only what is missing: GoogleTest, ccache (every
# build goes through it), and clang with its runtime (for the fuzz build), from Debian; the Python packages of pyproject.toml's build
# requirements, dependencies and test and dask extras that are not installed at a version it
# allows, from PyPI. acoga itself it reinstalls every time (it is what is under test), without
# its dependencies and built in build/pip, so that only what changed is compiled again.
# Then it builds and runs the C++ suite under ctest, compares the planners' results with
# bench/results/result_hash/result_hashes.json (bench/result_hash.py, about a minute), runs the C++ suite
# again built with AddressSanitizer and UndefinedBehaviorSanitizer, again built with
# ThreadSanitizer (with the extension, under Python threads), runs the parser fuzz target for a
# short while, then runs the Python suite under pytest (the Python loaders' fuzz targets and a
# short soak of a failing Dask cluster among it). The README's test command; CI runs it too
# (.ci/run, without flags: everything). FUZZ_SECONDS (default 45) sets the fuzz run's length.
#
#   bash tests/run_all.sh            # everything (CI)
#   bash tests/run_all.sh --quick    # local work: the C++ suite, then the Python suite with
#                                    # pytest -x (it stops at the first failure); no result
#                                    # hashes, no sanitizer, TSan or fuzz build, no clang needed
#   bash tests/run_all.sh --python   # a Python-only change: acoga reinstalled, then the Python
#                                    # suite with pytest -x; no apt-get, no C++ build or suite
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
export PIP_ROOT_USER_ACTION=ignore PIP_DISABLE_PIP_VERSION_CHECK=1

quick=0
python_only=0
for arg in "$@"; do
  case "$arg" in
    --quick) quick=1 ;;
    --python) quick=1 python_only=1 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "usage: bash tests/run_all.sh [--quick | --python]" >&2; exit 2 ;;
  esac
done

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
apt_packages=()
[ "$python_only" -eq 1 ] || [ -f /usr/include/gtest/gtest.h ] || apt_packages+=(libgtest-dev)
[ "$python_only" -eq 1 ] || command -v ccache >/dev/null || apt_packages+=(ccache)
# libFuzzer comes with clang's runtime (Debian: libclang-rt-<version>-dev); --quick builds no fuzzer.
if [ "$quick" -eq 0 ] && { ! command -v clang++ >/dev/null ||
    [ ! -f "$(clang++ -print-resource-dir)/lib/linux/libclang_rt.fuzzer-x86_64.a" ]; }; then
  apt_packages+=(clang libclang-rt-dev)
fi
if [ ${#apt_packages[@]} -gt 0 ]; then
  echo "== installing ${apt_packages[*]} with apt-get"
  $SUDO apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${apt_packages[@]}" >/dev/null
fi

# The requirements of pyproject.toml (as written there) that the environment does not meet: not
# installed, installed at a version outside their range, or without what an extra of theirs
# brings (dask[distributed]: distributed). Only those go to pip.
missing=$("$PY" - <<'EOF'
import importlib.metadata as md
import tomllib

try:
    from packaging.requirements import Requirement
except ImportError:  # pip carries a copy
    from pip._vendor.packaging.requirements import Requirement

with open("pyproject.toml", "rb") as f:
    project = tomllib.load(f)
wanted = (project["build-system"]["requires"] + project["project"]["dependencies"]
          + [r for extra in ("test", "dask") for r in project["project"]["optional-dependencies"][extra]])


def met(text, extra="", seen=frozenset()):
    r = Requirement(text)
    if r.marker is not None and not r.marker.evaluate({"extra": extra}):
        return True  # not for this platform, or for an extra not asked for
    try:
        version = md.version(r.name)
    except md.PackageNotFoundError:
        return False
    if not r.specifier.contains(version, prereleases=True):
        return False
    return all(met(dep, e, seen | {(r.name, e)}) for e in r.extras if (r.name, e) not in seen
               for dep in md.requires(r.name) or [])


for r in wanted:
    if not met(r):
        print(r)
EOF
)
# Every build below (the extension's too) goes through ccache: a fresh clone of a commit built
# before on this machine compiles nothing again. Paths under the clone are hashed relative to it
# and the build folder is not hashed, so two clones share the cache; no object embeds the
# clone's path (the C++ tests find the repository at run time, tests/cpp/test_support.hpp).
if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
fi

if [ -n "$missing" ]; then
  mapfile -t missing_list <<<"$missing"
  echo "== installing ${missing_list[*]} with pip"
  "$PY" -m pip install -q "${missing_list[@]}"
fi
echo "== installing acoga from this tree (built in build/pip)"
# Without build isolation: the build requirements are those installed above, not fetched again.
"$PY" -m pip install -q --no-deps --no-build-isolation --config-settings=build-dir=build/pip .

if [ "$python_only" -eq 1 ]; then
  echo "== Python tests (pytest -x; --python: no C++ build or suite)"
  "$PY" -m pytest -q -x -p no:cacheprovider tests/python
  exit 0
fi

echo "== building the C++ tests and acoga-bench"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# Eigen's CMake config where pip put cmeel-eigen: a venv made with --system-site-packages sees it
# in the system's site-packages, where the CMakeLists's own hint (this Python's) does not look.
eigen=(-DCMAKE_PREFIX_PATH="$("$PY" -c 'import importlib.metadata as m; print(m.distribution("cmeel-eigen").locate_file("cmeel.prefix"))')")
cmake -S . -B build/cpp "${generator[@]}" "${eigen[@]}" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/cpp -j 2

echo "== C++ tests (ctest)"
# ctest's limit a test (--timeout) is a hang guard only: the longest test takes 30 s (TSan), and
# CTest's default of 1,500 s could be reached by a sanitizer build on a heavily loaded machine.
ctest_timeout=(--timeout 3600)
ctest --test-dir build/cpp --output-on-failure -j 2 "${ctest_timeout[@]}"

if [ "$quick" -eq 1 ]; then
  echo "== Python tests (pytest -x; --quick: no result hashes, sanitizer, TSan or fuzz builds)"
  "$PY" -m pytest -q -x -p no:cacheprovider tests/python
  exit 0
fi

echo "== the planners' results against bench/results/result_hash/result_hashes.json (bench/result_hash.py)"
"$PY" bench/result_hash.py compare bench/results/result_hash/result_hashes.json --bench build/cpp/bench/acoga-bench

echo "== C++ tests built with AddressSanitizer + UndefinedBehaviorSanitizer (build/asan)"
cmake -S . -B build/asan "${generator[@]}" "${eigen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACOGA_SANITIZE=ON \
  -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/asan -j 2 --target acoga_tests
# Any report fails the test that triggered it (-fno-sanitize-recover=all aborts on UB too).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j 2 "${ctest_timeout[@]}"

echo "== C++ tests and the extension built with ThreadSanitizer (build/tsan)"
cmake -S . -B build/tsan "${generator[@]}" "${eigen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACOGA_TSAN=ON -DACOGA_PYTHON_MODULE=ON \
  -Dpybind11_DIR="$("$PY" -m pybind11 --cmakedir)" -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/tsan -j 2 --target acoga_tests _core tsan_canary
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1  # any report fails the test or script
# Three single-threaded tests that take minutes under TSan are left out; the threaded path of the
# one of them that uses plan_many is what the Concurrency tests exercise.
ctest --test-dir build/tsan --output-on-failure -j 2 "${ctest_timeout[@]}" \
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
cmake -S . -B build/fuzz "${generator[@]}" "${eigen[@]}" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DACOGA_FUZZ=ON -DBUILD_TESTING=OFF -DPython3_EXECUTABLE="$(command -v "$PY")" >/dev/null
cmake --build build/fuzz -j 2 --target fuzz_movingai
mkdir -p build/fuzz/corpus build/fuzz/artifacts
# Seeds: the real benchmark files, the kept regression inputs and the thesis maps. A crash,
# a sanitizer report, a leak, a 60 s hang or 2 GB of memory stops it with a non-zero status
# and an input in build/fuzz/artifacts/ (keep it in tests/data/fuzz/movingai/). The hang limit
# is on the wall clock: an input (16 kB at most, -max_len) parses in milliseconds, so 60 s is a
# hang on a loaded machine too, never a slow input.
if ! build/fuzz/tests/fuzz/fuzz_movingai -max_total_time="${FUZZ_SECONDS:-45}" -max_len=16384 -timeout=60 \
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
