#!/usr/bin/env bash
# Hierarchical CSC benchmark: every size in its own process, so that peak RSS figures do not mix.
#   Testing/Benchmarks/csc_benchmark.sh <build dir> [256]
# With "256" it also runs the 256^3 cases (minutes, about 10 GB). Figures are noisy while other
# work shares the cores: the load average is printed with every case.
set -euo pipefail
build="${1:?usage: csc_benchmark.sh <build dir> [256]}"
bench="$build/bin/CSCBenchmark"
sizes=(64 128)
if [[ "${2:-}" == "256" ]]; then
  sizes+=(256)
fi
echo "machine: $(nproc) cores, $(grep MemTotal /proc/meminfo | awk '{printf "%.1f GiB", $2/1048576}'), OMP_NUM_THREADS=${OMP_NUM_THREADS:-unset}"
for n in "${sizes[@]}"; do
  "$bench" iteration "$n"
done
for n in "${sizes[@]}"; do
  "$bench" features "$n"
done
# the filter's default CSC features with LevelResolution Full, then Pyramid, in one process
for n in "${sizes[@]}"; do
  "$bench" features "$n" defaults=filter resolution=both
done
