#!/usr/bin/env bash
# Builds and runs every test, as CI does (.ci/run runs the README's test command, which calls this script).
#
#   tools/run_all_tests.sh [STAGE...]      default: release asan clang aarch64 s390x
#
#   release  g++ Release, -Werror, the whole suite (build/)
#   asan     g++ RelWithDebInfo under AddressSanitizer and UBSan, the whole suite (build-asan/)
#   clang    clang++ Release, -Werror, the whole suite (build-clang/)
#   aarch64  cross build with g++-aarch64-linux-gnu; the golden, determinism and portability tests under
#   s390x    qemu-aarch64-static / qemu-s390x-static (big-endian), checkpoints exchanged with build/'s
#            fillerpack (build-aarch64/, build-s390x/; needs the release stage's build)
#
# Each stage prints its wall time; the first failure stops the script with its exit status.
set -euo pipefail
cd "$(dirname "$0")/.."

stages=("$@")
if [ ${#stages[@]} -eq 0 ]; then stages=(release asan clang aarch64 s390x); fi

for stage in "${stages[@]}"; do
  start=$SECONDS
  echo "== $stage"
  case $stage in
    release)
      cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFPK_WERROR=ON -DFPK_REQUIRE_FORTRAN=ON
      cmake --build build -j2
      ctest --test-dir build --output-on-failure -j2 ;;
    asan)
      cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFPK_SANITIZE=ON -DFPK_WERROR=ON \
        -DFPK_REQUIRE_FORTRAN=ON
      cmake --build build-asan -j2
      ctest --test-dir build-asan --output-on-failure -j2 ;;
    clang)
      cmake -S . -B build-clang -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
        -DFPK_WERROR=ON -DFPK_REQUIRE_FORTRAN=ON
      cmake --build build-clang -j2
      ctest --test-dir build-clang --output-on-failure -j2 ;;
    aarch64 | s390x)
      if [ ! -x build/tools/fillerpack ]; then
        echo "$stage: needs build/tools/fillerpack for the checkpoint exchange: run the release stage first" >&2
        exit 2
      fi
      cmake -S . -B "build-$stage" -DCMAKE_TOOLCHAIN_FILE="cmake/toolchain-$stage-linux-gnu.cmake" \
        -DCMAKE_BUILD_TYPE=Release -DFPK_WERROR=ON -DFPK_TEST_SET=platform -DFPK_BENCH=OFF \
        -DFPK_NATIVE_FILLERPACK="$PWD/build/tools/fillerpack"
      cmake --build "build-$stage" -j2 --target fpk_tests fillerpack_cli
      ctest --test-dir "build-$stage" --output-on-failure -j2 ;;
    *)
      echo "unknown stage '$stage' (release, asan, clang, aarch64, s390x)" >&2
      exit 2 ;;
  esac
  echo "== $stage: passed in $((SECONDS - start)) s"
done
