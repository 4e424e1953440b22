#!/usr/bin/env python3
"""scripts/compare-runs (issue 31), which decides whether a pinned build reproduced an
archived run: a run trained twice agrees, as a directory and as a RUN.tar.xz, though its
wall times differ; the same config with another seed, or one changed byte in a file, is a
difference naming the file and the place; bad input exits 2.

  compare_runs_test.py --testbed build/testbed --source . --work /tmp/cr
Standard library only.
"""
import os
import shutil
import subprocess
import sys
import tarfile

from script_test_kit import arguments, finish, run

TINY = ["--set", "train.generations=4", "--set", "sbb.hosts=10", "--set", "sbb.gap=5",
        "--set", "fitness.games=2", "--set", "fitness.history=6"]


def main():
    args = arguments()
    os.chdir(args.work)
    quick = os.path.join(args.source, "assets", "experiments", "quick.toml")
    script = [sys.executable, os.path.join(args.source, "scripts", "compare-runs")]
    failures = []
    for name, seed in (("first", "1"), ("again", "1"), ("other", "2")):
        run([args.testbed, "train", quick, "--out", name, "--quiet", "--seed", seed] + TINY)
    with tarfile.open("first.tar.xz", "w:xz") as tar:
        tar.add("first", arcname="first")

    same = run(script + ["first", "again"], check=False)
    if same.returncode != 0 or not same.stdout.startswith("identical: "):
        failures.append(f"a run trained twice differs: {same.returncode} {same.stdout}")
    packed = run(script + ["first.tar.xz", "again"], check=False)
    if packed.returncode != 0:
        failures.append(f"the packed run differs from its twin: {packed.stdout}")

    other = run(script + ["first", "other"], check=False)
    if other.returncode != 1 or "config.toml: content" not in other.stdout:
        failures.append(f"another seed is not a difference in config.toml: {other.stdout}")

    shutil.copytree("first", "edited")
    with open("edited/generations.jsonl") as f:
        lines = f.read().splitlines()
    lines[2] = lines[2].replace('"generation":3', '"generation":33')
    with open("edited/generations.jsonl", "w") as f:
        f.write("\n".join(lines) + "\n")
    edited = run(script + ["first", "edited"], check=False)
    if edited.returncode != 1 or "generations.jsonl: [2].generation: 3 against 33" not in edited.stdout:
        failures.append(f"an edited generation is not named: {edited.stdout}")
    os.remove("edited/champion.json")
    missing = run(script + ["first", "edited"], check=False)
    if "champion.json: only in first" not in missing.stdout:
        failures.append(f"a missing file is not named: {missing.stdout}")

    for bad in (["first"], ["first", "nowhere"], ["first", quick]):
        out = run(script + bad, check=False)
        if out.returncode != 2:
            failures.append(f"{bad}: exit {out.returncode}, not 2: {out.stdout}{out.stderr}")
    finish(failures, "compare_runs")


if __name__ == "__main__":
    main()
