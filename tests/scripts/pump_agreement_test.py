#!/usr/bin/env python3
"""scripts/pump-agreement on policies whose answer is known: a NEAT network built to be the
pump must agree with it on every decision, one built to be its opposite on almost none.

A one-generation NEAT run on the acrobot gives a valid policy file; its genome is then
replaced by two outputs that read dtheta1 alone (steep sigmoids, so the argmax is the sign)
and a third held low by the bias:
  pump:      action 0 (-1 N m) when dtheta1 >= 0, action 2 (+1 N m) when it is negative;
  opposite:  the same with actions 0 and 2 swapped.
The opposite's count cannot be exactly 0: where the trace prints the rate as +-0.0000 (its
4 decimals), the script counts either torque as the pump's, and the first decision from
rest is one of those.

  pump_agreement_test.py --testbed build/testbed --source . --work /tmp/pa
Standard library only.
"""
import json
import os
import re
import shutil
import sys

from script_test_kit import arguments, finish, run

TINY_NEAT_ACROBOT = """[train]
task = "acrobot"
algorithm = "neat"
generations = 1
[neat]
population = 10
[fitness]
points = 2
point_gap = 1
[acrobot]
case = 1
max_decisions = 300
"""

STEEP = 1000.0


def genome(pump):
    # Inputs 1-4: theta1, theta2, dtheta1, dtheta2 (raw); 5: bias; 6-8: actions 0, 1, 2.
    nodes = [[1, "input"], [2, "input"], [3, "input"], [4, "input"], [5, "bias"],
             [6, "output"], [7, "output"], [8, "output"]]
    sign = 1.0 if pump else -1.0
    wiring = [(3, 6, sign * STEEP), (3, 8, -sign * STEEP), (5, 7, -STEEP)]
    links = [{"enabled": True, "in": i, "out": o, "innovation": n + 1, "mutation_num": 0.0,
              "recurrent": False, "weight": w} for n, (i, o, w) in enumerate(wiring)]
    return nodes, links


def main():
    args = arguments()
    config = os.path.join(args.work, "tiny.toml")
    with open(config, "w") as f:
        f.write(TINY_NEAT_ACROBOT)
    trained = os.path.join(args.work, "trained")
    run([args.testbed, "train", config, "--out", trained, "--quiet"])
    with open(os.path.join(trained, "champion.json")) as f:
        champion = json.load(f)

    batch = os.path.join(args.work, "batch")
    configs = [{"name": "pump", "file": "tiny.toml", "set": []},
               {"name": "opposite", "file": "tiny.toml", "set": []}]
    os.makedirs(os.path.join(batch, "runs"))
    with open(os.path.join(batch, "experiment.json"), "w") as f:
        json.dump({"configs": configs}, f)
    for c in configs:
        nodes, links = genome(c["name"] == "pump")
        champion["policy"]["nodes"], champion["policy"]["links"] = nodes, links
        run_dir = os.path.join(batch, "runs", c["name"] + "-run01")
        os.makedirs(run_dir)
        with open(os.path.join(run_dir, "champion.json"), "w") as f:
            json.dump(champion, f)
        with open(os.path.join(run_dir, "summary.json"), "w") as f:
            json.dump({"status": "finished", "final_champion": {"generalisation_solved": 0.5}}, f)
    # A run still going (its summary says so) is left out, not counted with its latest champion.
    going = os.path.join(batch, "runs", "pump-run02")
    shutil.copytree(os.path.join(batch, "runs", "pump-run01"), going)
    with open(os.path.join(going, "summary.json"), "w") as f:
        json.dump({"status": "running", "final_champion": {"generalisation_solved": 0.5}}, f)

    script = os.path.join(args.source, "scripts", "pump-agreement")
    out = run([sys.executable, script, batch, "--testbed", args.testbed]).stdout
    print(out)
    shares = {m.group(1): float(m.group(2))
              for m in re.finditer(r"^(\w+)-run01\s+\d+\s+(\S+)", out, re.M)}
    failures = []
    if "pump-run02                   (not finished: left out)" not in out or \
            "pump: median 100.0 % of decisions as the pump (1 run," not in out:
        failures.append("the unfinished run was not left out")
    if shares.get("pump") != 100.0:
        failures.append(f"the pump itself agrees on {shares.get('pump')} %, not 100 %")
    if shares.get("opposite") is None or shares["opposite"] > 5.0:
        failures.append(f"the opposite rule agrees on {shares.get('opposite')} %, not under 5 %")
    # Bad input: not a batch directory, exit 2 naming it.
    bad = run([sys.executable, script, args.work, "--testbed", args.testbed], check=False)
    if bad.returncode != 2 or args.work not in bad.stderr:
        failures.append(f"a directory without runs/ gave exit {bad.returncode}: {bad.stderr}")
    finish(failures, "pump-agreement")


if __name__ == "__main__":
    main()
