# Shared set-up for scripts/test and scripts/serve: install the Debian
# packages uavroute builds with (only those missing), then configure and build
# into build/. Sourced, not run.

UAVROUTE_PACKAGES=(
  # One package a line, so that changes to this list merge cleanly.
  build-essential
  cmake
  pkg-config
  ccache
  python3
  python3-venv
  python3-setuptools
  python3-wheel
  python3-jsonschema
  libeigen3-dev
  libboost-dev
  libcli11-dev
  nlohmann-json3-dev
  catch2
  libsqlite3-dev
  libsqlitecpp-dev
  liblemon-dev
  libcgal-dev
  libgmp-dev
  libmpfr-dev
  libbenchmark-dev
  libspdlog-dev
  libssl-dev
  libcli11-dev
  clang
  libclang-rt-14-dev
  libpqxx-dev
  postgresql
  libgeographiclib-dev
  libjs-leaflet
  chromium
  curl
)

uavroute_missing_packages() {
  local p missing=()
  for p in "${UAVROUTE_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  echo "${missing[@]}"
}

uavroute_install_packages() {
  local missing
  missing=$(uavroute_missing_packages)
  [ -z "$missing" ] && return 0
  echo "uavroute: installing Debian packages: $missing"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo="sudo"
    else
      echo "uavroute: missing packages ($missing); run as root or install them" >&2
      return 1
    fi
  fi
  # apt-get update only when something is missing, so a warm machine stays quick.
  $sudo apt-get update -q
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends $missing
}

uavroute_build() {
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  [ -n "${UAVROUTE_WERROR:-}" ] && werror="$UAVROUTE_WERROR"
  local launcher=()
  # ccache (when installed) makes rebuilds of a fresh clone quick; paths under
  # the source tree are hashed relative to it, so clones share the cache.
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    export CCACHE_BASEDIR="$PWD"
  fi
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DUAVROUTE_WERROR="$werror" "${launcher[@]}"
  cmake --build build -j"$(nproc)"
}

# The sanitizer build: clang with AddressSanitizer and UndefinedBehaviorSanitizer
# (any report fails the run) into build-asan/, with the libFuzzer harnesses.
uavroute_build_sanitized() {
  local launcher=()
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    export CCACHE_BASEDIR="$PWD"
  fi
  # With debug information ccache hashes the compiler's working directory;
  # mapped to "." it is the same in every clone, which then share the cache.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -fdebug-prefix-map=$PWD=." \
    -DUAVROUTE_FUZZ=ON -DUAVROUTE_BUILD_BENCHMARKS=OFF -DUAVROUTE_WERROR=ON "${launcher[@]}"
  cmake --build build-asan -j"$(nproc)"
}

# The light fuzzing build: the request harness alone, with UBSan and
# LeakSanitizer but without ASan, into build-fuzz/, for long runs (about
# twice the executions a second; docs/testing.md). Clang 14 links no UBSan
# runtime beside LSan's, so its standalone archives end the link line.
uavroute_build_fuzz_light() {
  local launcher=() rt
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    export CCACHE_BASEDIR="$PWD"
  fi
  rt="$(clang++ -print-resource-dir)/lib/linux"
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_CXX_FLAGS=-fsanitize=undefined,leak -fno-sanitize-recover=undefined -fno-omit-frame-pointer -fdebug-prefix-map=$PWD=." \
    "-DCMAKE_CXX_STANDARD_LIBRARIES=$rt/libclang_rt.ubsan_standalone-x86_64.a $rt/libclang_rt.ubsan_standalone_cxx-x86_64.a" \
    -DCMAKE_TRY_COMPILE_PLATFORM_VARIABLES=CMAKE_CXX_STANDARD_LIBRARIES \
    -DCMAKE_LIBRARY_ARCHITECTURE="$(gcc -print-multiarch)" \
    -DUAVROUTE_FUZZ=ON -DUAVROUTE_BUILD_BENCHMARKS=OFF -DUAVROUTE_WERROR=ON "${launcher[@]}"
  cmake --build build-fuzz -j"$(nproc)" --target request_fuzzer
}

# The ctest names (a regular expression for ctest -E) the sanitizer stage
# leaves out, each for a reason written here and in docs/testing.md:
# - the 100,000-point MST agreement: minutes under the sanitizers; the
#   release run covers it, and the smaller agreements run here;
# - the layer probes: they compile, they run nothing;
# - the end-to-end test of finding 10 (out of file descriptors): its server
#   runs with every descriptor in use on purpose, and there UBSan's vptr
#   check reports any object as "invalid vptr" (on a cache miss it needs a
#   descriptor of its own); the runtime does not let a suppression reach
#   that report, and the release run covers the test;
# - in the CI set (ci) also the end-to-end, PostgreSQL, CLI, Python, schema
#   and browser tests: they drive the same code through processes, and
#   under the sanitizers they would take most of the CI time
#   (UAVROUTE_SANITIZE=1 runs them; docs/testing.md has the figures).
uavroute_sanitize_skipped() {
  local skip="100,000|^layers: |out of file descriptors, it keeps accepting"
  [ "$1" = "ci" ] && skip="$skip|^e2e/|^pg[/.]|^cli\\.|^python\\.|^schema\\.|^browser\\."
  echo "$skip"
}
