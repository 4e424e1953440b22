#!/usr/bin/env python3
"""scripts/batch-archive on a tiny keepaway batch: what `save` packs, `restore` brings back
byte for byte, and `testbed experiment` then trains only the runs the archive lacked, to the
same champions as the batch that never stopped (runs are deterministic for a seed).

  batch_archive_test.py --testbed build/testbed --source . --work /tmp/ba
Standard library only.
"""
import fcntl
import filecmp
import json
import os
import shutil
import sys

from script_test_kit import arguments, finish, run

# The README's main job cut to 2 phases x 3 generations of 10 hosts: well under a second a run.
TINY = ["train.generations=6", "sbb.hosts=10", "sbb.gap=5", "fitness.games=2",
        "fitness.history=6"]


def spec(name, runs, quick):
    def config(label, extra):
        sets = ", ".join(json.dumps(x) for x in TINY + extra)
        return f'[[config]]\nname = "{label}"\nfile = {json.dumps(quick)}\nset = [{sets}]\n'
    return (f'[experiment]\nname = "{name}"\nruns = {runs}\n'
            '[tests]\nreport_at = [1, 6]\nhost_games = 4\ntest_games = 30\n'
            'other_fields = [15]\nbaselines = ["random"]\n' +
            config("shared", []) + config("plain", ["fitness.sharing=false"]))


RUNS = ["shared-run01", "plain-run01", "shared-run02", "plain-run02"]


def files_under(directory):
    return sorted(os.path.relpath(os.path.join(root, f), directory)
                  for root, _, names in os.walk(directory) for f in names if f != "lock")


def main():
    args = arguments()
    os.chdir(args.work)
    quick = os.path.join(args.source, "assets", "experiments", "quick.toml")
    for name, text in (("spec.toml", spec("tiny-archive", 2, quick)),
                       ("other.toml", spec("another", 1, quick))):
        with open(name, "w") as f:
            f.write(text)
    script = [sys.executable, os.path.join(args.source, "scripts", "batch-archive")]
    failures = []

    # The batch that never stopped, and its archive.
    run([args.testbed, "experiment", "spec.toml", "--out", "whole", "--quiet"])
    out = run(script + ["save", "whole", "archive"]).stdout
    packed = sorted(os.listdir("archive/runs"))
    if packed != sorted(r + ".tar.xz" for r in RUNS) or "4 run(s) saved" not in out:
        failures.append(f"save packed {packed}: {out}")
    for f in ("experiment.json", "baselines.json"):
        if not filecmp.cmp(os.path.join("whole", f), os.path.join("archive", f), shallow=False):
            failures.append(f"archive/{f} is not the batch's")
    # Saving again adds nothing and rewrites no archive.
    stamps = {f: os.stat(os.path.join("archive/runs", f)).st_mtime_ns for f in packed}
    out = run(script + ["save", "whole", "archive"]).stdout
    if "0 run(s) saved, 4 held already" not in out or stamps != {
            f: os.stat(os.path.join("archive/runs", f)).st_mtime_ns for f in packed}:
        failures.append(f"a second save changed the archive: {out}")

    # Restore into an empty place: every file of every run comes back as it was.
    run(script + ["restore", "archive", "copy"])
    for r in RUNS:
        a, b = os.path.join("whole/runs", r), os.path.join("copy/runs", r)
        if files_under(a) != files_under(b) or any(
                not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False)
                for f in files_under(a)):
            failures.append(f"{r} came back different")

    # A machine lost mid-batch: the archive lacks one run (it was not finished at the last
    # save) and the new batch directory holds another one half done.
    os.remove("archive/runs/plain-run02.tar.xz")
    os.remove("archive/baselines.json")
    os.makedirs("resumed/runs/shared-run02")
    shutil.copy("whole/experiment.json", "resumed/experiment.json")
    with open("resumed/runs/shared-run02/summary.json", "w") as f:
        json.dump({"status": "running"}, f)
    out = run(script + ["restore", "archive", "resumed"]).stdout
    if "3 run(s) restored" not in out:
        failures.append(f"restore over a half-done run: {out}")
    out = run([args.testbed, "experiment", "spec.toml", "--out", "resumed"]).stdout
    if out.count("finished earlier") != 3 or "plain-run02: starting" not in out:
        failures.append(f"the resumed batch did not train just the missing run:\n{out}")
    for r in RUNS:
        for f in ("champion.json", "config.toml"):
            if not filecmp.cmp(os.path.join("whole/runs", r, f), os.path.join("resumed/runs", r, f),
                               shallow=False):
                failures.append(f"resumed {r}/{f} differs from the batch that never stopped")
    if not os.path.isfile("resumed/baselines.json"):
        failures.append("the resumed batch wrote no baselines")

    # Bad input: exit 2 naming the file, nothing changed.
    run([args.testbed, "experiment", "other.toml", "--out", "other", "--quiet"])
    before = files_under("archive")
    bad = run(script + ["save", "other", "archive"], check=False)
    if bad.returncode != 2 or "other/experiment.json: name is \"another\"" not in bad.stderr:
        failures.append(f"saving another batch: exit {bad.returncode}: {bad.stderr}")
    if files_under("archive") != before:
        failures.append("saving another batch changed the archive")
    other_before = files_under("other")
    bad = run(script + ["restore", "archive", "other"], check=False)
    if bad.returncode != 2 or "other/experiment.json: name is" not in bad.stderr or \
            files_under("other") != other_before:
        failures.append(f"restoring into another batch: exit {bad.returncode}: {bad.stderr}")
    os.makedirs("torn/runs")
    shutil.copy("whole/experiment.json", "torn/experiment.json")
    with open("torn/runs/shared-run01.tar.xz", "wb") as f:
        f.write(b"\xfd7zXZ\x00 cut off")
    bad = run(script + ["restore", "torn", "fresh"], check=False)
    if bad.returncode != 2 or "torn/runs/shared-run01.tar.xz: not a readable run archive" \
            not in bad.stderr or os.path.exists("fresh/runs/shared-run01"):
        failures.append(f"a torn archive: exit {bad.returncode}: {bad.stderr}")
    # A batch an experiment is training in (it holds DIR/lock) is not touched.
    with open("resumed/lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_SH)
        bad = run(script + ["restore", "archive", "resumed"], check=False)
    if bad.returncode != 2 or "resumed/lock: a testbed experiment is running" not in bad.stderr:
        failures.append(f"restoring into a batch in use: exit {bad.returncode}: {bad.stderr}")
    bad = run(script + ["save", "nowhere", "archive"], check=False)
    if bad.returncode != 2 or "nowhere: no experiment.json" not in bad.stderr:
        failures.append(f"not a batch: exit {bad.returncode}: {bad.stderr}")

    finish(failures, "batch-archive")


if __name__ == "__main__":
    main()
