#!/usr/bin/env python3
"""scripts/gather-see-log and scripts/slice-rcss-reference's see.log cut (issue 37): the
see messages of a diagnostic reference run gathered into one see.log (every receiver's
SEE lines, ordered by cycle, the ball and players kept, flags and lines left out, the
players' other output skipped), and a slice keeping the sees of its episodes only; a
folder without player output is an error.

  see_log_scripts_test.py --testbed build/testbed --source . --work /tmp/sl
Standard library only.
"""
import lzma
import os
import sys

from script_test_kit import arguments, finish, run

KEEPER = """some output of the player
SEE keepers 1 (see 0 ((f c) 37 27) ((b) 36.6 27) ((P) 3 121) ((l t) 3.5 -59))
SEE keepers 1 (see 12 ((f r b) 60.3 13) ((p "takers" 2) 4.1 -30 0 0 10 20) ((B) 1.2 170))
HEAR keepers 1 (hear 12 -27 opp "0Ey")
SEE keepers 1 (see 31 ((p "keepers") 22.2 5))
"""
TAKER = """SEE takers 2 (see 5 ((b) 8.2 -1 0 -0) ((g l) 60.3 -39))
SEE takers 2 (see 30)
"""
KWY = "# Keepers: 3\n# Takers:  2\n# Region:  20 x 20\n1\t0\t10\t10\to\n2\t10\t25\t15\tt\n3\t25\t40\t15\to\n"


def main():
    args = arguments()
    os.chdir(args.work)
    gather = [sys.executable, os.path.join(args.source, "scripts", "gather-see-log")]
    slicer = [sys.executable, os.path.join(args.source, "scripts", "slice-rcss-reference")]
    failures = []
    os.makedirs("run")
    for name, text in (("keeper1.out", KEEPER), ("taker2.out", TAKER), ("ka.kwy", KWY)):
        with open(os.path.join("run", name), "w") as f:
            f.write(text)
    with open("run/ka.rcg", "w") as f:
        f.write("ULG5\n" + "".join(f"(show {t} (b 0 0 0 0))\n" for t in range(0, 41)))
    run(gather + ["run"])
    with open("run/see.log") as f:
        lines = f.read().splitlines()
    want = ['SEE keepers 1 (see 0 ((b) 36.6 27) ((P) 3 121))',
            'SEE takers 2 (see 5 ((b) 8.2 -1 0 -0))',
            'SEE keepers 1 (see 12 ((p "takers" 2) 4.1 -30 0 0 10 20) ((B) 1.2 170))',
            'SEE takers 2 (see 30)',
            'SEE keepers 1 (see 31 ((p "keepers") 22.2 5))']
    if lines != want:
        failures.append("gather-see-log wrote:\n  " + "\n  ".join(lines))

    # Two episodes end at cycle 25: the slice keeps the sees up to it.
    run(slicer + ["run", "slice", "2"])
    with lzma.open("slice/see.log.xz", "rt") as f:
        kept = f.read().splitlines()
    if kept != want[:3]:
        failures.append("the slice kept:\n  " + "\n  ".join(kept))

    os.makedirs("empty")
    bad = run(gather + ["empty"], check=False)
    if bad.returncode == 0 or "no keeper*.out" not in bad.stderr:
        failures.append(f"a folder without player output: {bad.returncode} {bad.stderr}")
    finish(failures, "see_log_scripts")


if __name__ == "__main__":
    main()
