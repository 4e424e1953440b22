#!/usr/bin/env python3
"""Fault injection of `testbed experiment --cooperate` (issue 32), as a preempting
scheduler would treat it: four cooperating processes on one tiny batch, and a seeded driver
that SIGKILLs or SIGTERMs random ones at random moments and starts replacements, until the
batch has finished. Then, for each of 20 kill schedules, the batch must be one process's:

- every planned run there once, each identical to a single-process batch's (wall times,
  throughput and provenance aside: scripts/compare-runs), and nothing else under runs/;
- the baselines identical, and written once (the file never replaced after it appeared);
- no run left claimed (every claim lock free once the processes are gone);
- no process exiting 0 while a run it did not see held is unfinished: one that says every
  run finished does so with baselines.json in place, and one that leaves runs to others
  names as their holders processes of this batch.

  cooperate_faults_test.py --testbed build/testbed --source . --work /tmp/cf [--schedules N]
Standard library only.
"""
import fcntl
import importlib.machinery
import importlib.util
import json
import os
import random
import re
import signal
import subprocess
import sys
import time

from script_test_kit import arguments, finish, run

TINY = """[train]
task = "keepaway"
levels = 2
generations = 3
[sbb]
hosts = 6
gap = 3
[fitness]
games = 2
history = 4
[protocol]
report_at = [1, 3]
host_games = 2
test_games = 10
other_fields = []
"""

SPEC = """[experiment]
name = "faults"
runs = 3
[tests]
test_games = 10
baselines = ["random"]
[[config]]
name = "shared"
file = "tiny.toml"
[[config]]
name = "plain"
file = "tiny.toml"
set = ["fitness.sharing=false"]
"""

RUNS = [f"{c}-run0{i}" for i in (1, 2, 3) for c in ("shared", "plain")]
PROCESSES = 4


def compare_runs_module(source):
    path = os.path.join(source, "scripts", "compare-runs")
    loader = importlib.machinery.SourceFileLoader("compare_runs", path)
    spec = importlib.util.spec_from_loader("compare_runs", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def finished(batch, name):
    try:
        with open(os.path.join(batch, "runs", name, "summary.json")) as f:
            return '"status": "finished"' in f.read()
    except OSError:
        return False


def claim_free(batch, name):
    path = os.path.join(batch, "claims", name, "lock")
    if not os.path.exists(path):
        return True
    with open(path, "a") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return True
        except BlockingIOError:
            return False


class Driver:
    def __init__(self, testbed, batch, rng):
        self.testbed, self.batch, self.rng = testbed, batch, rng
        self.live = {}  # pid -> (Popen, log path, the kill count when it started)
        self.started = set()
        self.signalled = set()
        self.kills = 0
        self.logs = 0
        self.baselines_seen = None  # (inode, mtime_ns) when baselines.json first appeared
        self.failures = []

    def start(self):
        self.logs += 1
        log = os.path.join(self.batch + ".logs", f"p{self.logs}.log")
        with open(log, "w") as out:
            p = subprocess.Popen([self.testbed, "experiment", "spec.toml", "--out", self.batch,
                                  "--cooperate", "--threads", "1"], stdout=out,
                                 stderr=subprocess.STDOUT)
        self.live[p.pid] = (p, log, self.kills)
        self.started.add(p.pid)

    def watch_baselines(self):
        path = os.path.join(self.batch, "baselines.json")
        if not os.path.exists(path):
            return
        st = os.stat(path)
        seen = (st.st_ino, st.st_mtime_ns)
        if self.baselines_seen is None:
            self.baselines_seen = seen
        elif seen != self.baselines_seen:
            self.failures.append(f"{self.batch}: baselines.json written twice")

    def reap(self):
        for pid, (p, log, kills_at_start) in list(self.live.items()):
            code = p.poll()
            if code is None:
                continue
            del self.live[pid]
            self.watch_baselines()
            with open(log) as f:
                text = f.read()
            if code != 0:
                if pid not in self.signalled:
                    self.failures.append(f"{log}: exit {code} unasked: {text[-300:]}")
                continue
            # With no kill since it started, every holder it saw is alive or has finished
            # its run: a free claim on an unfinished run now is one it left behind.
            if self.kills == kills_at_start:
                for r in RUNS:
                    if not finished(self.batch, r) and claim_free(self.batch, r):
                        self.failures.append(f"{log}: exited 0 with {r} unfinished and free")
            if "runs finished; write the report" in text:
                if not os.path.exists(os.path.join(self.batch, "baselines.json")):
                    self.failures.append(f"{log}: said every run finished, no baselines.json")
            else:
                holders = re.findall(r"\(process (\d+)\)", text)
                if not holders or any(int(h) not in self.started for h in holders):
                    self.failures.append(f"{log}: exited 0 naming holders {holders}: {text[-300:]}")

    def kill_one(self):
        pid = self.rng.choice(sorted(self.live))
        p = self.live[pid][0]
        self.signalled.add(pid)
        self.kills += 1
        p.send_signal(self.rng.choice([signal.SIGKILL, signal.SIGTERM]))
        try:
            p.wait(timeout=20)  # a SIGTERMed one stops at its next generation's end
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()

    def done(self):
        return os.path.exists(os.path.join(self.batch, "baselines.json")) and all(
            finished(self.batch, r) for r in RUNS)


def schedule(args, seed, compare):
    rng = random.Random(seed)
    batch = f"batch{seed:02d}"
    os.makedirs(batch + ".logs")
    d = Driver(args.testbed, batch, rng)
    for _ in range(PROCESSES):
        d.start()
    kills = rng.randint(2, 6)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        time.sleep(rng.uniform(0.02, 0.25))
        d.reap()
        d.watch_baselines()
        if kills > 0 and d.live:
            d.kill_one()
            kills -= 1
            d.reap()
            d.start()  # the scheduler's replacement
        if not d.live:
            if d.done():
                break
            d.start()  # resubmitted: the batch is not finished
    for p, _, _ in list(d.live.values()):
        p.wait(timeout=60)
    d.reap()
    failures = d.failures
    if not d.done():
        failures.append(f"{batch}: not finished after its schedule")
        return failures
    names = sorted(os.listdir(os.path.join(batch, "runs")))
    if names != sorted(RUNS):
        failures.append(f"{batch}: runs/ holds {names}")
    for r in RUNS:
        _, differences = compare.compare(os.path.join("reference", "runs", r),
                                         os.path.join(batch, "runs", r))
        if differences:
            failures.append(f"{batch}/runs/{r}: {differences[:2]}")
        if not claim_free(batch, r):
            failures.append(f"{batch}: {r} still claimed")
    with open(os.path.join("reference", "baselines.json")) as a, \
            open(os.path.join(batch, "baselines.json")) as b:
        if compare.strip(json.load(a)) != compare.strip(json.load(b)):
            failures.append(f"{batch}: baselines differ from one process's")
    return failures


def main():
    args = arguments()
    os.chdir(args.work)
    schedules = int(os.environ.get("TESTBED_FAULT_SCHEDULES", "20"))
    with open("tiny.toml", "w") as f:
        f.write(TINY)
    with open("spec.toml", "w") as f:
        f.write(SPEC)
    run([args.testbed, "experiment", "spec.toml", "--out", "reference", "--quiet"])
    compare = compare_runs_module(args.source)
    failures = []
    start = time.monotonic()
    for seed in range(schedules):
        failures += schedule(args, seed, compare)
    print(f"{schedules} kill schedules in {time.monotonic() - start:.1f} s")
    finish(failures, "cooperate_faults")


if __name__ == "__main__":
    main()
