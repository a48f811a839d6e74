#!/usr/bin/env bash
# The CI steps after ./test (issue 10), called by .ci/run:
#   (a) a build with -fsanitize=address,undefined runs the suite,
#   (b) a build with -DGRASP_EXPENSIVE_CHECKS=ON runs it,
#   (c) the libFuzzer targets (clang) run for FUZZ_SECONDS each from tests/fuzz/corpus/.
# Each in its own build directory (build-asan, build-expensive, build-fuzz); ccache is used
# when present. Measured time on the 2-core shared machine: docs/ROBUSTNESS.md.
# Usage: tools/ci-extra.sh [asan] [expensive] [fuzz]   (default: all three)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=$(nproc)
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
steps=("$@")
if ((${#steps[@]} == 0)); then steps=(asan expensive fuzz); fi
t0=$(date +%s)

for step in "${steps[@]}"; do
  s0=$(date +%s)
  case "$step" in
    asan)
      cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASP_BUILD_BENCH=OFF "${launcher[@]}" \
        -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
      cmake --build build-asan -j "$jobs"
      # The suppressions (tests/sanitizer-suppressions/ubsan.supp) say why each is there.
      (cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
        UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizer-suppressions/ubsan.supp" \
        ctest --output-on-failure -j "$jobs")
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
      targets=(polygon_text polygon_json finger certificate)
      cmake --build build-fuzz -j "$jobs" --target "${targets[@]/#/fuzz_}"
      for t in "${targets[@]}"; do
        # New inputs go to a scratch corpus; a crash leaves crash-* in build-fuzz/ and
        # fails the step: keep it in tests/fuzz/corpus/$t/ as a regression case.
        mkdir -p "build-fuzz/corpus-$t"
        (cd build-fuzz && UBSAN_OPTIONS="halt_on_error=1:suppressions=$root/tests/sanitizer-suppressions/ubsan.supp" \
          "./tests/fuzz/fuzz_$t" -max_total_time="$FUZZ_SECONDS" -max_len=65536 -timeout=20 -rss_limit_mb=2048 \
          "corpus-$t" "$root/tests/fuzz/corpus/$t")
      done
      ;;
    *) echo "ci-extra: unknown step '$step' (asan, expensive, fuzz)" >&2; exit 2 ;;
  esac
  echo "ci-extra: $step took $(( $(date +%s) - s0 )) s"
done
echo "ci-extra: total $(( $(date +%s) - t0 )) s"
