#!/usr/bin/env bash
# The CI steps after ./test (issue 10). `.ci/run` calls the step `ci`, which is all three of
# the issue's extra checks in ONE clang build (build-ci/):
#   -fsanitize=address,undefined,fuzzer-no-link and -DGRASP_EXPENSIVE_CHECKS=ON, -O1:
#   (a) the suite runs under ASan/UBSan with the expensive postconditions on,
#   (b) the libFuzzer targets, linked from the same instrumented libraries, run for
#       FUZZ_SECONDS each from tests/fuzz/corpus/.
# The separate steps stay for manual use, each in its own build directory:
#   asan       gcc, -fsanitize=address,undefined, the suite          (build-asan/)
#   expensive  gcc Release, -DGRASP_EXPENSIVE_CHECKS=ON, the suite   (build-expensive/)
#   fuzz       clang, the kernel and the checker, the fuzz targets   (build-fuzz/)
# Under a sanitizer, tests labelled `no_sanitizer` are skipped (docs/ROBUSTNESS.md says why
# for each) and the Python test gets the sanitizer runtime preloaded (GRASP_TEST_PRELOAD).
# ccache is used when present. Measured times on the 2-core shared machine:
# docs/ROBUSTNESS.md (CI section).
# Usage: tools/ci-extra.sh [ci] [asan] [expensive] [fuzz]   (default: ci)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=$(nproc)
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
steps=("$@")
if ((${#steps[@]} == 0)); then steps=(ci); fi
supp=$root/tests/sanitizer-suppressions/ubsan.supp
fuzz_targets=(polygon_text polygon_json finger certificate)
t0=$(date +%s)

# The suite of build dir $1 under ASan/UBSan (halt on the first report; leaks are errors).
sanitized_suite() {
  (cd "$1" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp" \
    ctest --output-on-failure -j "$jobs" -LE no_sanitizer)
}

# The fuzz targets of build dir $1, FUZZ_SECONDS each, with $2 (if any) preloaded. New
# inputs go to a scratch corpus; a crash leaves crash-* in $1/ and fails the step: keep it
# in tests/fuzz/corpus/<target>/ as a regression case (the corpus-replay test then runs it
# in every suite).
run_fuzzers() {
  for t in "${fuzz_targets[@]}"; do
    mkdir -p "$1/corpus-$t"
    (cd "$1" && LD_PRELOAD="${2:-}" UBSAN_OPTIONS="halt_on_error=1:suppressions=$supp" \
      "./tests/fuzz/fuzz_$t" -max_total_time="$FUZZ_SECONDS" -max_len=65536 -timeout=20 -rss_limit_mb=2048 \
      "corpus-$t" "$root/tests/fuzz/corpus/$t")
  done
}

for step in "${steps[@]}"; do
  s0=$(date +%s)
  case "$step" in
    ci)
      # -shared-libasan: the executables and the Python extension share one runtime, the
      # one preloaded into the (uninstrumented) interpreter for the Python test. The
      # coverage ignorelist keeps the instrumentation out of IFUNC resolvers (its comment).
      rt=$(clang++ -print-file-name=libclang_rt.asan-x86_64.so)
      CXX=clang++ cmake -S . -B build-ci -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASP_BUILD_BENCH=OFF \
        -DGRASP_EXPENSIVE_CHECKS=ON -DGRASP_BUILD_FUZZ=ON "${launcher[@]}" \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
        -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer -shared-libasan -fsanitize-coverage-ignorelist=$root/tests/sanitizer-suppressions/coverage-ignorelist.txt" \
        -DCMAKE_EXE_LINKER_FLAGS="-Wl,-rpath,$(dirname "$rt")" -DCMAKE_SHARED_LINKER_FLAGS="-Wl,-rpath,$(dirname "$rt")" \
        -DCMAKE_MODULE_LINKER_FLAGS="-Wl,-rpath,$(dirname "$rt")" \
        -DGRASP_TEST_PRELOAD="$rt"
      cmake --build build-ci -j "$jobs"
      b=$(date +%s); echo "ci-extra: ci build took $(( b - s0 )) s"
      sanitized_suite build-ci
      f=$(date +%s); echo "ci-extra: ci suite took $(( f - b )) s"
      # libFuzzer puts libstdc++ before the shared ASan runtime in the link: preloaded.
      run_fuzzers build-ci "$rt"
      echo "ci-extra: ci fuzzing took $(( $(date +%s) - f )) s"
      ;;
    asan)
      # libstdc++ is preloaded with gcc's ASan runtime: otherwise its __cxa_throw interceptor
      # finds no real __cxa_throw in the interpreter and the first C++ exception aborts.
      cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASP_BUILD_BENCH=OFF "${launcher[@]}" \
        -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
        -DGRASP_TEST_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libstdc++.so)"
      cmake --build build-asan -j "$jobs"
      sanitized_suite build-asan
      ;;
    expensive)
      cmake -S . -B build-expensive -DCMAKE_BUILD_TYPE=Release -DGRASP_BUILD_BENCH=OFF -DGRASP_EXPENSIVE_CHECKS=ON "${launcher[@]}"
      cmake --build build-expensive -j "$jobs"
      (cd build-expensive && ctest --output-on-failure -j "$jobs")
      ;;
    fuzz)
      CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASP_BUILD_TESTS=OFF \
        -DGRASP_BUILD_BENCH=OFF -DGRASP_BUILD_FUZZ=ON "${launcher[@]}" \
        -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
      cmake --build build-fuzz -j "$jobs" --target "${fuzz_targets[@]/#/fuzz_}"
      run_fuzzers build-fuzz
      ;;
    *) echo "ci-extra: unknown step '$step' (ci, asan, expensive, fuzz)" >&2; exit 2 ;;
  esac
  echo "ci-extra: $step took $(( $(date +%s) - s0 )) s"
done
echo "ci-extra: total $(( $(date +%s) - t0 )) s"
