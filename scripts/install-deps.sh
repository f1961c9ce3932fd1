#!/usr/bin/env bash
# Sets up what sph1d needs; safe to run again. As root it apt-installs only
# the missing Debian packages; otherwise it prints the apt command to run.
# Then it creates .venv from requirements.txt and installs the package sph1d
# (scripts/sph1d/, pyproject.toml) into it, editable.
#   scripts/install-deps.sh            build, test and analysis
#   scripts/install-deps.sh --report   also pdflatex for `make report`
#   scripts/install-deps.sh --hardening  clang (libFuzzer), valgrind
#   scripts/install-deps.sh --movie    ffmpeg for `make movie`
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential pkg-config libhdf5-dev hdf5-tools libgsl-dev
          python3-venv)
if [[ "${1:-}" == "--report" ]]; then
  packages+=(texlive-latex-base texlive-latex-recommended
             texlive-latex-extra texlive-fonts-recommended poppler-utils)
fi
if [[ "${1:-}" == "--movie" ]]; then
  packages+=(ffmpeg)
fi
if [[ "${1:-}" == "--hardening" ]]; then
  packages+=(clang libclang-rt-dev libomp-dev valgrind)
fi

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null \
      | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]})); then
  cmd="apt-get install -y --no-install-recommends ${missing[*]}"
  if [[ $(id -u) -eq 0 ]]; then
    echo "install-deps: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    $cmd -qq
  else
    echo "install-deps: missing Debian packages. Run as root:"
    echo "  sudo apt-get update && sudo $cmd"
    exit 1
  fi
else
  echo "install-deps: Debian packages present"
fi

[[ -n "${1:-}" ]] && exit 0  # the extras only; .venv is the base set-up

python=${PYTHON:-python3}
if [[ ! -x .venv/bin/python ]]; then
  echo "install-deps: creating .venv with $($python --version)"
  "$python" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check \
  -r requirements.txt
# The Python package sph1d (scripts/sph1d/, pyproject.toml), editable: the
# scripts' code as the installed package. The build's egg_info step leaves
# scripts/sph1d.egg-info, a second copy of the metadata of .venv's dist-info
# on the path: it goes.
.venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps -e .
rm -rf scripts/sph1d.egg-info
echo "install-deps: .venv ready ($(.venv/bin/python --version))"
