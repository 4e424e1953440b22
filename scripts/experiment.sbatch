#!/usr/bin/env bash
# One testbed batch (`testbed experiment`) as Slurm jobs. Each job is one MPI rank per
# node, each rank with every core of its node as threads, so a run's games spread over
# the job's cores (docs/cli.md, "Clusters"); the jobs of an array share the batch with
# --cooperate, each training the next run no other one holds. Results are byte-identical
# to one process either way. A job that reaches its time limit (or is preempted) keeps
# every finished generation: submit again and the batch continues where it stopped.
#
#   sbatch scripts/experiment.sbatch                       # seed 001, one job of 4 nodes
#   sbatch --array=1-16 --nodes=1 scripts/experiment.sbatch  # 16 runs at a time, a node each
#   SPEC=assets/experiments/seed000-keepaway.toml OUT=batches/seed000 sbatch scripts/experiment.sbatch
#   sbatch --export=ALL,SCALE=0.1,RUNS=20 scripts/experiment.sbatch
#
# Runs differ in length and a generation's games wait for its slowest one, so rather more
# array jobs of one node each than nodes per job: see docs/results.md for what a run costs.
#
# Outside Slurm the same script runs on this machine, e.g. RANKS=3 THREADS=1 (how it was
# checked: tests/app/mpi_cli_test.cpp). Submit from the repository root: rank 0's working
# directory holds the spec, the configs and the batch directory; the other nodes need only
# the same build of testbed at the same path (doubles travel between ranks as raw bits, so
# every node must be the same kind of machine).
#
#SBATCH --job-name=testbed-batch
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
#SBATCH --output=%x-%j.log
#SBATCH --requeue
# SIGTERM 5 minutes before the time limit: mpirun passes it to the ranks, which finish the
# generation in progress, write its checkpoint and stop.
#SBATCH --signal=B:TERM@300
set -euo pipefail

spec=${SPEC:-assets/experiments/seed001-acrobot.toml}
out=${OUT:-batches/$(basename "$spec" .toml)}
ranks=${RANKS:-${SLURM_NTASKS:-1}}
threads=${THREADS:-${SLURM_CPUS_PER_TASK:-1}}
testbed=${TESTBED:-build/testbed}
mpirun=${MPIRUN:-mpirun}

flags=(--out "$out" --threads "$threads" --cooperate)
[[ -n ${SCALE:-} ]] && flags+=(--scale "$SCALE")
[[ -n ${RUNS:-} ]] && flags+=(--runs "$RUNS")
[[ -n ${QUIET:-} ]] && flags+=(--quiet)

[[ -x $testbed ]] || { echo "experiment.sbatch: $testbed is not an executable (TESTBED=...)" >&2; exit 2; }
command -v "$mpirun" >/dev/null || { echo "experiment.sbatch: $mpirun not found (MPIRUN=...)" >&2; exit 2; }
# Check the spec and its configs before asking for the ranks.
"$testbed" experiment "$spec" "${flags[@]}" --check > /dev/null

echo "testbed batch: $spec -> $out on $ranks rank(s) x $threads thread(s) ($("$testbed" --version))"
# exec: the batch shell becomes mpirun, so Slurm's SIGTERM reaches it directly.
exec "$mpirun" -n "$ranks" "$testbed" experiment "$spec" "${flags[@]}"
