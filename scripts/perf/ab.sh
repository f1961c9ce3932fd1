#!/usr/bin/env bash
# make ab A=REV [B=REV]: the cost of a step of two revisions, measured in
# one process with their steps alternating, so that both see the same
# drift of a shared machine (runs minutes apart differ by tens of per
# cent here; this resolves about 2 %). REV is anything git knows, or
# "worktree" (the default for B) for the files as they are.
#
# Each revision's library is built with its own Makefile and flags, then
# every symbol of it is prefixed (A_, B_) except those it takes from
# outside (libc, OpenMP, HDF5, GSL), and both link into one program.
# AB_N = 1e4 (default), 1e5 or 1e6 particles; AB_CALLS steps of each
# revision timed, after AB_STEPS steps of set-up; AB_THREADS threads
# (default 1) under OMP_WAIT_POLICY=AB_POLICY (default passive; "default"
# leaves OMP_WAIT_POLICY unset: the runtime's own choice). AB_WORDS: more
# parameters for both sides, as on sph1d's command line (an option set of
# make bench: AB_WORDS="gradh=1 hfac=1.0 alpha=0.8 alphau=0.5").
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
rev_a=${1:?usage: ab.sh REV_A [REV_B]}
rev_b=${2:-worktree}
case ${AB_N:-1e4} in
  1e4) dx=5.625e-5; nmax=10100; calls=${AB_CALLS:-3000} ;;
  1e5) dx=5.625e-6; nmax=101010; calls=${AB_CALLS:-300} ;;
  1e6) dx=5.625e-7; nmax=1010064; calls=${AB_CALLS:-40} ;;
  *) echo "ab.sh: AB_N must be 1e4, 1e5 or 1e6" >&2; exit 2 ;;
esac
steps=${AB_STEPS:-300}
threads=${AB_THREADS:-1}
policy=${AB_POLICY:-passive}
case $threads in
  [1-9] | [1-9][0-9]) ;;
  *) echo "ab.sh: AB_THREADS must be a number of threads, 1-99" >&2; exit 2 ;;
esac
case $policy in
  active | passive | default) ;;
  *) echo "ab.sh: AB_POLICY must be active, passive or default" >&2; exit 2 ;;
esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cc=${CC:-cc}
for side in A B; do
  rev=$rev_a; [ "$side" = B ] && rev=$rev_b
  src=$tmp/src_$side
  if [ "$rev" = worktree ]; then
    src=$root
  else
    if ! git -C "$root" rev-parse --verify --quiet "$rev^{commit}" >/dev/null; then
      echo "ab.sh: '$rev' is not a revision of $root" >&2
      exit 2
    fi
    mkdir -p "$src"
    git -C "$root" archive "$rev" | tar -x -C "$src"
  fi
  objects=()
  for f in "$src"/src/*.c; do
    name=$(basename "$f" .c)
    [ "$name" = main ] || objects+=("$tmp/obj_$side/$name.o")
  done
  # the library as that revision's Makefile builds it (no deps step)
  make -s -C "$src" -o .venv/.sph1d-deps BUILD="$tmp/obj_$side" "${objects[@]}"
  "$cc" -std=c99 -O2 -fopenmp -D_POSIX_C_SOURCE=200809L -I"$src/include" \
    $(pkg-config --cflags hdf5-serial 2>/dev/null || pkg-config --cflags hdf5) \
    -c "$root/scripts/perf/ab_driver.c" -o "$tmp/obj_$side/ab_driver.o"
  ld -r -o "$tmp/$side.o" "${objects[@]}" "$tmp/obj_$side/ab_driver.o"
  objcopy --prefix-symbols="${side}_" "$tmp/$side.o" "$tmp/${side}_prefixed.o"
  outside=()
  for sym in $(nm -u "$tmp/$side.o" | awk '{print $2}'); do
    outside+=(--redefine-sym "${side}_$sym=$sym")
  done
  objcopy "${outside[@]}" "$tmp/${side}_prefixed.o" "$tmp/${side}_side.o"
done
"$cc" -O2 -c "$root/scripts/perf/ab_main.c" -o "$tmp/ab_main.o"
hdf5_libs=$(pkg-config --libs hdf5-serial 2>/dev/null || pkg-config --libs hdf5)
"$cc" -fopenmp "$tmp/ab_main.o" "$tmp/A_side.o" "$tmp/B_side.o" -o "$tmp/ab" \
  $hdf5_libs $(gsl-config --libs) -lm
read -r -a words <<< "${AB_WORDS:-}"
echo "ab: A = $rev_a, B = $rev_b, N = ${AB_N:-1e4}, $threads thread(s), $policy${AB_WORDS:+, $AB_WORDS}"
if [ "$policy" = default ]; then unset OMP_WAIT_POLICY; else export OMP_WAIT_POLICY=$policy; fi
OMP_NUM_THREADS=$threads "$tmp/ab" "$root/runs/sod.in" "$dx" "$nmax" "$calls" "$steps" "${words[@]}"
