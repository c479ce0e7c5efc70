# Shared set-up for scripts/test and scripts/serve: install the Debian
# packages uavroute builds with (only those missing), then configure and build
# into build/. Sourced, not run.

UAVROUTE_PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-dev libboost-program-options-dev nlohmann-json3-dev
  catch2 libsqlite3-dev liblemon-dev libcgal-dev libgmp-dev libmpfr-dev
  libbenchmark-dev libspdlog-dev python3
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
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DUAVROUTE_WERROR="$werror"
  cmake --build build -j"$(nproc)"
}
