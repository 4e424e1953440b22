"""What the tests of scripts/ share: their flags, running a command, ending with the failures."""
import argparse
import os
import shutil
import subprocess
import sys


def arguments():
    """--testbed, --source (both made absolute) and --work, emptied: every test's flags."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--testbed", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    args.testbed, args.source = os.path.abspath(args.testbed), os.path.abspath(args.source)
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    return args


def run(args, check=True):
    """Runs `args`; with `check`, a non-zero exit ends the test with its output."""
    out = subprocess.run(args, capture_output=True, text=True)
    if check and out.returncode != 0:
        sys.exit(f"{' '.join(args)} failed ({out.returncode}): {out.stdout}{out.stderr}")
    return out


def finish(failures, name):
    """Exits 1 listing `failures`, or prints that `name` is ok."""
    if failures:
        sys.exit("\n".join(failures))
    print(f"{name}: ok")
