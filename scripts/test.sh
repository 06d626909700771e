#!/usr/bin/env bash
# Builds hymesh and runs every test (unit, property, snapshot, command line), installing any
# missing Debian package first; then the hardening runs (README "Robustness"): the unit and
# property tests built with AddressSanitizer + UndefinedBehaviorSanitizer in a separate build
# directory, and each libFuzzer target (clang) for a bounded time on its committed seed corpus.
# Ends with CTest's summary line of the main build. Usage: scripts/test.sh   (from anywhere)
# Environment: HYMESH_BUILD_DIR (main build), HYMESH_HARDENING=0 skips the sanitizer and fuzz
# runs, HYMESH_FUZZ_SECONDS (default 30) per fuzz target. HYMESH_UPDATE_SNAPSHOTS (rewrite the
# snapshot goldens) is refused when CI is set. HYMESH_WEB_TESTS=1 (off by default) also builds the
# browser site (scripts/install-deps.sh --web, scripts/web.sh) and runs tests/web/web_site.sh on it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [[ -n "${CI:-}" && -n "${HYMESH_UPDATE_SNAPSHOTS:-}" ]]; then
  echo "scripts/test.sh: HYMESH_UPDATE_SNAPSHOTS is refused when CI is set (goldens are updated by hand)" >&2
  exit 1
fi
"$root/scripts/install-deps.sh" --all
build="${HYMESH_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DHYMESH_WERROR=ON >/dev/null
cmake --build "$build" -j"$(nproc)"

if [[ "${HYMESH_HARDENING:-1}" != 0 ]]; then
  # ---- sanitizers: unit and property tests under ASan + UBSan (any report fails the run) ----
  asan="$build-asan"
  cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYMESH_SANITIZE=ON >/dev/null
  cmake --build "$asan" -j"$(nproc)" --target hymesh_unit_tests hymesh_property_tests
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  echo "sanitizers: unit tests and property tests under ASan + UBSan"
  (cd "$asan" && ./hymesh_unit_tests > unit-asan.log 2>&1) & unit_pid=$!
  (cd "$asan" && ./hymesh_property_tests > property-asan.log 2>&1) & property_pid=$!
  sanitizer_fail=0
  wait $unit_pid || { tail -40 "$asan/unit-asan.log"; sanitizer_fail=1; }
  wait $property_pid || { tail -40 "$asan/property-asan.log"; sanitizer_fail=1; }
  tail -n 2 "$asan/unit-asan.log" "$asan/property-asan.log"
  [[ $sanitizer_fail == 0 ]] || { echo "sanitizer run failed"; exit 1; }

  # ---- libFuzzer: each target for a bounded time on a copy of its committed corpus. A fixed
  # seed makes a run explore the same inputs each time (a finding is then reproducible, and CI
  # does not fail at random); fuzz longer and with other seeds by hand (README "Robustness"). ----
  fuzz="$build-fuzz"
  cmake -S "$root" -B "$fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DHYMESH_FUZZ=ON \
        -DBUILD_TESTING=OFF >/dev/null
  cmake --build "$fuzz" -j"$(nproc)" --target fuzz_domain_json fuzz_airfoil fuzz_pipeline fuzz_writers fuzz_lesson fuzz_command_line
  seconds="${HYMESH_FUZZ_SECONDS:-30}"
  for target in domain_json airfoil pipeline writers lesson command_line; do
    work="$fuzz/run-$target"
    rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
    cp "$root/tests/fuzz/corpus/$target/"* "$work/corpus/"
    echo "fuzz: $target for $seconds s"
    if ! LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp" "$fuzz/fuzz_$target" -seed=1 -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -max_len=8192 \
         -artifact_prefix="$work/artifacts/" "$work/corpus" > "$work/fuzz.log" 2>&1; then
      tail -60 "$work/fuzz.log"
      echo "fuzz: $target found a problem; the input is in $work/artifacts/"
      exit 1
    fi
    grep -E '^Done [0-9]+ runs' "$work/fuzz.log" || tail -n 1 "$work/fuzz.log"
  done
fi

if [[ "${HYMESH_WEB_TESTS:-0}" == 1 ]]; then
  # ---- the browser build (opt-in): the site, then its tests in headless Chromium ----
  "$root/scripts/install-deps.sh" --web
  HYMESH_JOBS="$(nproc)" "$root/scripts/web.sh"
  (cd "$build" && bash "$root/tests/web/web_site.sh" "$build/hymesh" "$root" "${HYMESH_WEB_BUILD:-$root/build-web}/site")
fi

cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
