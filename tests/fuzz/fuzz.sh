#!/usr/bin/env bash
# ./vlf fuzz TARGET SECONDS: runs the libFuzzer target tests/fuzz/fuzz_TARGET.cpp
# for SECONDS (tests/fuzz/README.md).
#   - build-fuzz/ is configured once with clang, ASan+UBSan and
#     -fsanitize=fuzzer-no-link on the core library, without VTK; only the
#     target is built (the first build of the core library takes minutes).
#   - the committed corpus tests/fuzz/corpus/TARGET/ is read, never written:
#     new inputs go to the scratch corpus build-fuzz/corpus/TARGET/, which
#     persists between runs.
#   - a finding (crash, sanitizer report, uncaught exception, timeout over
#     10 s, over 4 GB of memory, leak) is written to build-fuzz/findings/ and
#     the exit status is non-zero.
# VLF_FUZZ_NICE (default 10) is the niceness of the build and the fuzzer.
# VLF_FUZZ_KEEP_GOING=1 fuzzes on after a finding (libFuzzer's fork mode, one
# child at a time), for long runs that should collect every kind of finding.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dir="$root/build-fuzz"
say() { echo "vlf: $*" >&2; }

targets=()
for source in "$root"/tests/fuzz/fuzz_*.cpp; do
  name="$(basename "$source" .cpp)"
  targets+=("${name#fuzz_}")
done
usage() {
  say "usage: ./vlf fuzz TARGET SECONDS  (TARGET: ${targets[*]})"
  exit 2
}
[ $# -eq 2 ] || usage
target="$1" seconds="$2"
[ -f "$root/tests/fuzz/fuzz_$target.cpp" ] || { say "fuzz: unknown target '$target'"; usage; }
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { say "fuzz: SECONDS must be a positive whole number, not '$seconds'"; usage; }

command -v clang++ >/dev/null || { say "fuzz: clang++ is missing (Debian packages clang, libclang-rt-14-dev)"; exit 1; }
runtime="$(clang++ -print-resource-dir)/lib/linux/libclang_rt.fuzzer-$(uname -m).a"
[ -f "$runtime" ] || { say "fuzz: the libFuzzer runtime $runtime is missing (Debian package libclang-rt-14-dev)"; exit 1; }

niceness="${VLF_FUZZ_NICE:-10}"
mkdir -p "$dir"
# Configure and build under a lock: the ctest entries of several targets, or
# several people, may call this at once.
exec 9>"$dir/.build.lock"
flock 9
if [ ! -f "$dir/build.ninja" ]; then
  say "fuzz: configuring $dir (clang, ASan+UBSan, libFuzzer)"
  # -O1 -g without NDEBUG: assertions stay on and reports have line numbers.
  # The sanitizers are in CMAKE_CXX_FLAGS too so that CMake's own test
  # programs link against the runtime that the coverage hooks need.
  CC=clang CXX=clang++ cmake -S "$root" -B "$dir" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" \
    -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" \
    -DVLF_FUZZ=ON -DVLF_SANITIZE=ON -DVLF_WITH_VTK=OFF >"$dir/configure.log" 2>&1 ||
    { cat "$dir/configure.log" >&2; rm -f "$dir/build.ninja"; exit 1; }
fi
start=$SECONDS
if ! nice -n "$niceness" cmake --build "$dir" --target "fuzz_$target" -j "$(nproc)" >"$dir/build.log" 2>&1; then
  cat "$dir/build.log" >&2
  say "fuzz: building fuzz_$target failed"
  exit 1
fi
if [ $((SECONDS - start)) -gt 2 ]; then say "fuzz: built fuzz_$target in $((SECONDS - start)) s"; fi
flock -u 9
exec 9>&-

scratch="$dir/corpus/$target"
findings="$dir/findings"
log="$dir/fuzz-$target.log"
mkdir -p "$scratch" "$findings"
options=()
[ -f "$root/tests/fuzz/$target.dict" ] && options+=("-dict=$root/tests/fuzz/$target.dict")
[ "${VLF_FUZZ_KEEP_GOING:-0}" = 1 ] && options+=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
# vtp_scene: VTK's reader runs in a child process (vtkVLFSceneFile.cxx), whose
# crashes are the expected outcome. libFuzzer's malloc hook would report the
# child's huge allocations as the fuzzer's own; ASan refuses them instead
# (a null the child crashes on), so the hook is set above ASan's limit.
sanitizer_options=""
if [ "$target" = vtp_scene ]; then
  options+=(-malloc_limit_mb=4096)
  sanitizer_options="allocator_may_return_null=1:max_allocation_size_mb=2048:"
fi
stamp="$dir/.fuzz-$target.started"
touch "$stamp"
say "fuzz: $target for $seconds s (log: ${log#"$root"/})"
set +e
ASAN_OPTIONS="${sanitizer_options}detect_leaks=1:${ASAN_OPTIONS:-}" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}" \
  LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}" \
  nice -n "$niceness" "$dir/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -print_final_stats=1 -artifact_prefix="$findings/$target-" "${options[@]}" \
  "$scratch" "$root/tests/fuzz/corpus/$target" >"$log" 2>&1
status=$?
set -e

# The last status line "#N ..." counts every execution, of all jobs in fork
# mode (where stat:: lines are those of one job).
executions="$(grep -aoE '^#[0-9]+' "$log" | tail -1 | tr -d '#' || true)"
[ -n "$executions" ] || executions="$(grep -ao 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)"
corpus="$(find "$scratch" -type f | wc -l)"
artifacts="$(find "$findings" -name "$target-*" -newer "$stamp" | sort)"
artifact="$(echo "$artifacts" | tail -1)"
if [ "$status" -eq 0 ] && [ -z "$artifacts" ]; then
  say "fuzz: $target: ${executions:-?} executions in $seconds s, scratch corpus $corpus inputs, no findings"
  exit 0
fi
# The report: from the first line of a sanitizer, libFuzzer or the harness.
awk 'found || /^==[0-9]+==|runtime error:|ERROR: libFuzzer|vlf fuzz: |terminate called|^INFO: Running with entropic/ { if (!/^INFO: Running/) { found = 1; print } }' "$log" |
  grep -av '^#[0-9]' | head -n 150 >&2 || true # head may close the pipe early
count="$(echo "$artifacts" | grep -c . || true)"
say "fuzz: $target: $count finding(s) in ${executions:-?} executions (exit status $status):"
[ -n "$artifacts" ] && echo "$artifacts" | sed 's/^/vlf:   /' >&2
[ -n "$artifact" ] && say "fuzz: reproduce with: $dir/bin/fuzz_$target $artifact"
exit 1
