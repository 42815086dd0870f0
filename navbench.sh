#!/usr/bin/env bash
# navbench.sh: one-step set-up, build and run on a fresh Debian machine.
#   ./navbench.sh suite [navbench run options]   build (Release) and run the standard suite
#                                                (10 seeds, gated on bench/baseline.json), then
#                                                the real-data suites (../shared/data) and the
#                                                magnetic-disturbance study;
#                                                options given replace those defaults
#   ./navbench.sh test                           build (Release) and run the tests, then the tests
#                                                again under ASan+UBSan and the fuzzers (Clang,
#                                                build-sanitized/; NAVBENCH_SANITIZERS=0 skips)
# Missing Debian packages (cmake/packages.txt) are installed with apt-get first.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build="${NAVBENCH_BUILD_DIR:-$here/build}"
jobs=$(nproc 2>/dev/null || echo 2)

install_missing_packages() {
  local missing=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done < "$here/cmake/packages.txt"
  if ((${#missing[@]})); then
    echo "navbench.sh: installing ${missing[*]}"
    local sudo=""
    [[ $(id -u) -ne 0 ]] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
  fi
}

configure_and_build() {
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DNAVBENCH_PRECOMPILED_HEADERS=ON \
    -DNAVBENCH_UNITY_BUILD=ON >/dev/null
  cmake --build "$build" -j "$jobs"
}

cmd="${1:-}"
shift || true
case "$cmd" in
  suite)
    install_missing_packages
    configure_and_build
    if (($#)); then
      "$build/bench/navbench" run "$@"
    else
      # the real recordings (BROAD, x-io) run after the synthetic suite when they are there
      real=()
      [[ -d "$here/../shared/data/broad" ]] && real=(--real-data "$here/../shared/data")
      # then the magnetic-disturbance study (issue 17) on its suite, into results/disturbance-study
      "$build/bench/navbench" run --suite standard --seeds 10 --check --out "$here/results" "${real[@]}" \
        --disturbance-study disturbance
    fi
    ;;
  test)
    install_missing_packages
    configure_and_build
    ctest --test-dir "$build" --output-on-failure -j "$jobs"
    if [[ "${NAVBENCH_SANITIZERS:-1}" != 0 ]]; then
      "$here/cmake/sanitized_tests.sh" "${NAVBENCH_SANITIZED_BUILD_DIR:-$here/build-sanitized}"
    fi
    ;;
  *)
    echo "usage: ./navbench.sh suite [run options] | ./navbench.sh test" >&2
    exit 2
    ;;
esac
