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
import subprocess
import sys

# One header per layer, and which layers each target may include (itself and below).
HEADERS = {
    "core": "core/error.hpp",
    "trajectory": "trajectory/task_ids.hpp",
    "sims": "sims/task.hpp",
    "render": "render/scene.hpp",
    "evolve": "evolve/policy.hpp",
    "app": "app/commands.hpp",
}
BELOW = {
    "testbed_core": {"core"},
    "testbed_trajectory": {"core", "trajectory"},
    "testbed_sims": {"core", "trajectory", "sims"},
    "testbed_render": {"core", "trajectory", "render"},
    "testbed_evolve": {"core", "trajectory", "sims", "evolve"},
    "testbed_cli": set(HEADERS),
}


def compiles(compiler, dirs, header):
    cmd = [compiler, "-std=c++20", "-fsyntax-only", "-x", "c++", "-"]
    cmd[1:1] = ["-I" + d for d in dirs]
    p = subprocess.run(cmd, input=f'#include "{header}"\n', capture_output=True, text=True)
    return p.returncode == 0, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--compiler", required=True)
    ap.add_argument("--implicit", default="", help="DIR:DIR:... the compiler searches anyway")
    ap.add_argument("--target", action="append", required=True, help="NAME=DIR:DIR:...")
    args = ap.parse_args()
    implicit = set(args.implicit.split(":"))
    failures = 0
    for spec in args.target:
        name, _, dirs = spec.partition("=")
        allowed = BELOW[name]
        search = [d for d in dict.fromkeys(dirs.split(":")) if d and d not in implicit]
        for layer, header in HEADERS.items():
            ok, err = compiles(args.compiler, search, header)
            expected = layer in allowed
            refused_as_missing = not ok and "No such file" in err
            good = ok if expected else refused_as_missing
            verdict = "compiles" if ok else "refused"
            print(f"{name:20s} #include \"{header}\": {verdict}"
                  f"{'' if good else '   <-- WRONG: expected ' + ('compiles' if expected else 'not found')}")
            if not good:
                failures += 1
                if err:
                    print("    " + err.strip().replace("\n", "\n    "))
    print(f"{failures} wrong" if failures else "every layer sees only itself and the layers below")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
