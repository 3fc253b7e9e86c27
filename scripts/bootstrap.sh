#!/usr/bin/env bash
# Installs the Debian packages tactus needs to build and test, then makes the
# project's one Python environment, .venv (the tactus package from python/ and
# what every script and Python test needs; Debian 12 refuses system-wide pip).
# Idempotent: installs only what is missing or changed, and says what. Works as
# root (no sudo needed) or through sudo. Usage: scripts/bootstrap.sh [--slurm] [--java] [--check]
#   --slurm   also the single-node Slurm of the sweep test (ctest -L slurm);
#             not needed to build or for the default test run.
#   --java    also a headless JDK and Debian's LCM Java library, for the Java types that
#             let lcm-spy decode every channel (scripts/lcm-spy.sh); not needed otherwise.
#   --check   only report what is missing; exit 1 if anything is.
set -euo pipefail

# One package per line: name, then what it is for. Every issue that adds a
# dependency adds it here.
PACKAGES=(
  "cmake               build system (>= 3.25)"
  "ninja-build         build tool"
  "g++                 C++20 compiler"
  "make                top-level Makefile"
  "pkg-config          finds ODE, LCM, OSMesa, fuzzylite"
  "libeigen3-dev       linear algebra (core); unsupported/Eigen/AutoDiff (planning brackets)"
  "libyaml-cpp-dev     config files"
  "liburdfdom-dev      robot model (kinematics)"
  "libcli11-dev        command-line parsing (apps)"
  "nlohmann-json3-dev  JSON output (apps)"
  "libgtest-dev        unit tests"
  "libgmock-dev        unit tests"
  "libbenchmark-dev    benchmarks"
  "liborocos-kdl-dev   KDL, benchmark comparison only (not linked into tactus)"
  "clang               clang++ for the libFuzzer targets (board codec fuzz test)"
  "libclang-rt-14-dev  libFuzzer and sanitizer runtimes for clang 14"
  "liblcm-dev          LCM messaging (comms)"
  "liblcm-bin          lcm-gen, generates the LCM types at build time"
  "libglib2.0-dev      needed by lcm.pc"
  "libode-dev          rigid-body physics of the simulated test bed (sim)"
  "libfuzzylite-dev    fuzzylite (GPL-3.0), fuzzy test/benchmark reference only (not linked into tactus)"
  "libsystemd-dev      sd_notify for Type=notify and the watchdog (app)"
  "libosmesa6-dev      off-screen OpenGL, Mesa llvmpipe (render)"
  "libassimp-dev       mesh loading (render)"
  "libpng-dev          PNG output (render)"
  "python3             the base of the project's Python environment (.venv)"
  "python3-venv        makes .venv (with pip) on Debian's Python"
  "python3-dev         Python headers for the in-process bindings (apps/python)"
  "pybind11-dev        the in-process Python bindings (tactus_native)"
  "iproute2            network namespaces for the UDP multicast end-to-end test"
  "rt-tests            cyclictest, for scripts/latency_vs_cyclictest.sh"
  "python3-matplotlib  the plots of scenario reports (scripts/tactus_report.py)"
  "python3-yaml        results/families.yaml (scripts/results.py, make results)"
  "chromium            headless browser of tactus-view's test (software WebGL)"
  "chromium-driver     drives it (the test's selenium)"
)

# With --slurm only: a Slurm controller, node daemon and client, and munge
# (its authentication), for tests/apps/slurm_sweep_test.sh, which runs
# scripts/sweep_slurm.sh on a Slurm it starts itself (the packages' own
# services are not used).
SLURM_PACKAGES=(
  "slurm-wlm           slurmctld, slurmd and sbatch/squeue/sinfo (the Slurm sweep test)"
  "munge               Slurm's authentication (the Slurm sweep test)"
)

# With --java only: what builds build/generated/java/tactus_lcm.jar and runs lcm-spy.
JAVA_PACKAGES=(
  "default-jdk-headless javac and jar for the Java LCM types (lcm-spy)"
  "liblcm-java         LCM's Java library and lcm-spy (/usr/share/java/lcm.jar)"
  "libjchart2d-java    lcm-spy's charts"
)

check_only=0
for arg in "$@"; do
  case "$arg" in
    --check) check_only=1 ;;
    --slurm) PACKAGES+=("${SLURM_PACKAGES[@]}") ;;
    --java) PACKAGES+=("${JAVA_PACKAGES[@]}") ;;
    *) echo "usage: $0 [--slurm] [--java] [--check]" >&2; exit 2 ;;
  esac
done

missing=()
for entry in "${PACKAGES[@]}"; do
  pkg=${entry%% *}
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

# The project's one Python environment: .venv at the top of the tree, made from Debian's
# python3, with the tactus package (python/: client, LCM types, log reader; matplotlib for
# the report plots) and PyYAML (scripts/results.py). Remade when python/, the .lcm types or
# this list change. A failed pip is an error, never hidden.
ROOT=$(cd "$(dirname "$0")/.." && pwd)
VENV="$ROOT/.venv"
PIP_EXTRA=(pyyaml)
python_env() {
  local stamp="$VENV/.tactus-installed" want base
  want=$(cat "$ROOT"/python/pyproject.toml "$ROOT"/python/setup.py "$ROOT"/python/tactus/*.py \
             "$ROOT"/src/comms/lcmtypes/*.lcm <(printf '%s\n' "${PIP_EXTRA[@]}") | sha256sum | cut -c1-16)
  if [[ -x "$VENV/bin/python" && -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
    echo "bootstrap: Python environment .venv up to date"
    return 0
  fi
  if [[ $check_only -eq 1 ]]; then
    echo "bootstrap: Python environment .venv missing or out of date"
    return 1
  fi
  base=/usr/bin/python3
  [[ -x $base ]] || base=$(command -v python3)
  if [[ ! -x "$VENV/bin/python" ]]; then
    echo "bootstrap: python3 -m venv .venv"
    "$base" -m venv "$VENV"
  fi
  echo "bootstrap: pip install ./python[plot,view,record,test] ${PIP_EXTRA[*]} into .venv"
  if ! "$VENV/bin/python" -m pip install -q --disable-pip-version-check "$ROOT/python[plot,view,record,test]" \
       "${PIP_EXTRA[@]}"; then
    echo "bootstrap: pip install into .venv failed (see above)" >&2
    exit 1
  fi
  # The compiled bindings (tactus_native) are the CMake build's: build/python on the path.
  local site
  site=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
  echo "$ROOT/build/python" > "$site/tactus-build.pth"
  echo "$want" > "$stamp"
}

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "bootstrap: all ${#PACKAGES[@]} packages present"
  python_env
  exit $?
fi

echo "bootstrap: missing packages: ${missing[*]}"
if [[ $check_only -eq 1 ]]; then python_env || true; exit 1; fi

if [[ $(id -u) -eq 0 ]]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  echo "bootstrap: not root and no sudo; install them with: apt-get install ${missing[*]}" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
echo "bootstrap: apt-get update"
"${SUDO[@]}" apt-get update -q
echo "bootstrap: apt-get install ${missing[*]}"
"${SUDO[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
python_env
echo "bootstrap: done"
