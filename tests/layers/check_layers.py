#!/usr/bin/env python3
"""The layers are enforced by include roots (cmake/include_root.cmake): a target sees only
its own folder and those of the targets it links. This compiles one header of every layer
against every target's include path and checks that exactly the layers at or below the
target compile, and that each refused one is refused because the header is not found.

usage: check_layers.py --compiler CXX [--implicit DIR:DIR:...] --target NAME=DIR:DIR:... [...]
(the compiler's implicit directories are left off, as CMake does: -I/usr/include would
break libstdc++'s #include_next)
"""
import argparse
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

# One header per layer, and which layers each target may include (itself and below).
# evolve/ is arranged by job (evolve/CMakeLists.txt), each folder a layer of its own.
HEADERS = {
    "core": "core/error.hpp",
    "trajectory": "trajectory/task_ids.hpp",
    "sims": "sims/task.hpp",
    "render": "render/scene.hpp",
    "play": "evolve/play/policy.hpp",
    "distribution": "evolve/distribution/game_pool.hpp",
    "training": "evolve/training/learner.hpp",
    "experiment": "evolve/experiment/experiment.hpp",
    "lgp": "evolve/lgp/program.hpp",
    "sbb": "evolve/sbb/team.hpp",
    "neat": "evolve/neat/genome.hpp",
    "sarsa": "evolve/sarsa/linear_sarsa.hpp",
    "cmaes": "evolve/cmaes/cmaes.hpp",
    "arenas": "evolve/arenas/acrobot_arena.hpp",
    "app": "app/commands.hpp",
}
SIMS = {"core", "trajectory", "sims"}
TRAINING = SIMS | {"play", "distribution", "training"}
EVOLVE = TRAINING | {"experiment", "lgp", "sbb", "neat", "sarsa", "cmaes", "arenas"}
BELOW = {
    "testbed_core": {"core"},
    "testbed_trajectory": {"core", "trajectory"},
    "testbed_sims": SIMS,
    "testbed_render": {"core", "trajectory", "render"},
    "testbed_evolve_play": SIMS | {"play"},
    "testbed_evolve_distribution": SIMS | {"play", "distribution"},
    "testbed_evolve_training": TRAINING,
    "testbed_evolve_experiment": TRAINING | {"experiment"},
    "testbed_evolve_lgp": SIMS | {"play", "lgp"},
    "testbed_evolve_sbb": TRAINING | {"lgp", "sbb"},
    "testbed_evolve_neat": TRAINING | {"neat"},
    "testbed_evolve_sarsa": TRAINING | {"sarsa"},
    "testbed_evolve_cmaes": TRAINING | {"cmaes"},
    "testbed_evolve_arenas": TRAINING | {"experiment", "lgp", "sbb", "sarsa", "arenas"},
    "testbed_evolve": EVOLVE,
    "testbed_cli": set(HEADERS),
}


def compiles(compiler, dirs, header):
    cmd = [compiler, "-std=c++20", "-fsyntax-only", "-x", "c++", "-"]
    cmd[1:1] = ["-I" + d for d in dirs]
    # Away from the source tree: a quoted include also searches the working directory.
    p = subprocess.run(cmd, input=f'#include "{header}"\n', capture_output=True, text=True,
                       cwd=tempfile.gettempdir())
    return p.returncode == 0, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--compiler", required=True)
    ap.add_argument("--implicit", default="", help="DIR:DIR:... the compiler searches anyway")
    ap.add_argument("--target", action="append", required=True, help="NAME=DIR:DIR:...")
    args = ap.parse_args()
    implicit = set(args.implicit.split(":"))
    failures = 0
    checks = []  # (target, layer, header, search path), in print order
    for spec in args.target:
        name, _, dirs = spec.partition("=")
        if name not in BELOW:
            print(f"{name}: not in this script's BELOW table   <-- WRONG: say what it may include")
            failures += 1
            continue
        search = [d for d in dict.fromkeys(dirs.split(":")) if d and d not in implicit]
        checks += [(name, layer, header, search) for layer, header in HEADERS.items()]
    # One compiler per core: about 240 compiles.
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        results = list(pool.map(lambda c: compiles(args.compiler, c[3], c[2]), checks))
    for (name, layer, header, _), (ok, err) in zip(checks, results):
        expected = layer in BELOW[name]
        refused_as_missing = not ok and "No such file" in err
        good = ok if expected else refused_as_missing
        verdict = "compiles" if ok else "refused"
        print(f"{name:28s} #include \"{header}\": {verdict}"
              f"{'' if good else '   <-- WRONG: expected ' + ('compiles' if expected else 'not found')}")
        if not good:
            failures += 1
            if err:
                print("    " + err.strip().replace("\n", "\n    "))
    print(f"{failures} wrong" if failures else "every layer sees only itself and the layers below")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
