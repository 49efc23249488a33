#!/bin/sh
# Ranks x threads on this machine: `walker reproduce --quick` (156 trials) run locally and under
# mpirun in several ranks x threads combinations, wall time of each, and a check that every
# run's table rows equal the first one's byte for byte. Needs an MPI build:
#   cmake -S . -B build-mpi -DWALKER_MPI=ON && cmake --build build-mpi --target walker
#   tests/bench/bench_scale.sh build-mpi/walker
# Prints a Markdown table (experiments/CLUSTER.md shows one).
set -eu
walker=${1:?usage: bench_scale.sh WALKER_BINARY}
shift
mpirun=${MPIRUN:-mpirun --allow-run-as-root --oversubscribe}
work=$(mktemp -d "${TMPDIR:-/tmp}/walker_bench_scale_XXXXXX")
trap 'rm -rf "$work"' EXIT
export WALKER_DATA_DIR="${WALKER_DATA_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}"

rows() {  # the rows of every table of a run, one line per table
  for f in "$1"/*.json; do
    python3 -c 'import json,sys; print(sys.argv[1].rsplit("/",1)[1], json.dumps(json.load(open(sys.argv[1]))["rows"], sort_keys=True))' "$f"
  done
}

echo "| run | ranks x threads | wall s | speedup vs 1x1 | CPU s (all ranks) | rows equal |"
echo "| --- | --- | --- | --- | --- | --- |"
base=""
first=""
for cfg in "local 1 1" "local 1 2" "mpi 1 1" "mpi 1 2" "mpi 2 1" "mpi 2 2" "mpi 3 1"; do
  set -- $cfg
  kind=$1 ranks=$2 threads=$3
  out="$work/${kind}_${ranks}x${threads}"
  if [ "$kind" = local ]; then launch="$walker"; label="walker"; else launch="$mpirun -n $ranks $walker"; label="mpirun -n $ranks walker"; fi
  # Wall time and the CPU time of the whole process tree (on a shared machine the wall time
  # also measures the neighbours; the CPU time shows what MPI itself costs).
  times=$(python3 -c '
import resource, subprocess, sys, time
t0 = time.time()
with open(sys.argv[1], "w") as log:
    rc = subprocess.call(sys.argv[2], shell=True, stdout=log, stderr=subprocess.STDOUT)
wall = time.time() - t0
ru = resource.getrusage(resource.RUSAGE_CHILDREN)
print(f"{wall:.1f} {ru.ru_utime + ru.ru_stime:.1f} {rc}")' "$out.log" "$launch reproduce --quick --no_figures --replays none --threads $threads --out $out")
  set -- $times
  wall=$1 cpu=$2
  [ "$3" = 0 ] || { echo "failed: $label (see $out.log)"; cat "$out.log"; exit 1; }
  rows "$out" >"$out.rows"
  if [ -z "$first" ]; then first="$out.rows"; base=$wall; fi
  same=$(cmp -s "$first" "$out.rows" && echo yes || echo NO)
  speedup=$(python3 -c "print(f'{$base / $wall:.2f}')")
  echo "| $label --threads $threads | ${ranks}x${threads} | $wall | $speedup | $cpu | $same |"
done
echo
echo "machine: $(nproc) cores, $(uname -m); load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
