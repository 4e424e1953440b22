#!/usr/bin/env python3
"""Fuzz stage of the test suite (issue 16): malformed inputs for every reader of testbed.

For one reader it makes valid seed files with the testbed binary itself (or takes them
from the source tree), derives at least --count malformed variants from them, feeds each
to the command that reads it, and requires of every one: exit status 2, a message on
stderr naming the file, no signal, and an end within 10 s.

Every variant is malformed by construction, not by chance: a JSON prefix is never a
document; a control byte or a byte that is not UTF-8 is allowed nowhere in JSON, TOML or
rcssserver's ASCII logs; a structural character turned into another breaks the grammar;
a type swap or an out-of-range number is applied only to keys the reader must check.

  fuzz_readers.py --testbed build/testbed --source . --reader config --work /tmp/fz
Standard library only.
"""
import argparse
import concurrent.futures
import json
import lzma
import os
import random
import re
import shutil
import subprocess
import sys
import time

TIME_LIMIT_S = 10.0
CONTROL_BYTES = [b"\x00", b"\x01", b"\x1f"]  # and DEL, except in JSON (its strings allow it)
NOT_UTF8 = [b"\xff", b"\xfe", b"\xc3(", b"\xed\xa0\x80"]  # invalid byte, lone lead, surrogate

TINY_SBB = """[train]
task = "keepaway"
levels = 2
generations = 3
[sbb]
hosts = 10
gap = 5
[fitness]
games = 2
history = 4
[protocol]
report_at = [2]
host_games = 2
test_games = 10
other_fields = []
"""
TINY_NEAT = """[train]
task = "keepaway"
algorithm = "neat"
generations = 2
[neat]
population = 10
[fitness]
games = 2
history = 2
[protocol]
report_at = [1]
host_games = 2
test_games = 10
other_fields = []
"""
TINY_DOUBLEPOLE = """[train]
task = "doublepole"
algorithm = "neat"
generations = 2
[neat]
population = 10
[doublepole]
max_decisions = 50
"""

TINY_SARSA = """[train]
task = "keepaway"
algorithm = "sarsa"
generations = 2
[sarsa]
episodes_per_generation = 5
[protocol]
report_at = [1]
host_games = 1
test_games = 10
other_fields = []
"""


def run(cmd, cwd, timeout=120, ok=(0,)):
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=timeout)
    if r.returncode not in ok:
        sys.exit("fuzz: making a seed failed: %s\n%s" % (" ".join(cmd), r.stderr.decode()))


# ---------------------------------------------------------------------------------------
# Variants. Each generator yields (kind, bytes); `rng` makes the draw reproducible.

def truncations(data, rng, n, offsets=None):
    """Proper prefixes: at evenly spread and random offsets, or at n of `offsets`."""
    end = len(data.rstrip())
    if offsets is None:
        offsets = {int(end * i / n) for i in range(n)} | {rng.randrange(end) for _ in range(n)}
    offsets = sorted(o for o in offsets if o < end)
    for o in sorted(rng.sample(offsets, min(n, len(offsets)))):
        yield "truncated", data[:o]


def injections(data, rng, n, delete_too=True):
    """A control byte or a byte sequence that is not UTF-8, written over one position."""
    bytes_ = CONTROL_BYTES + NOT_UTF8 + ([b"\x7f"] if delete_too else [])
    for _ in range(n):
        at = rng.randrange(len(data))
        bad = rng.choice(bytes_)
        kind = "bad UTF-8" if bad in NOT_UTF8 else "control byte"
        yield kind, data[:at] + bad + data[at + 1:]


def common(data, rng, nesting):
    """Empty, binary, huge (sparse: only the size is checked) and deeply nested files."""
    yield "empty", b""
    yield "binary", bytes(rng.randrange(256) for _ in range(4096))
    yield "binary", b"\x89PNG\r\n\x1a\n" + bytes(rng.randrange(256) for _ in range(512))
    yield "huge", None  # made as a sparse file of 300 MiB
    for depth in (300, 5000, 200000):
        yield "deep nesting", nesting(data, depth)
    yield "trailing garbage", data.rstrip() + b"\n}}}garbage"


# JSON ------------------------------------------------------------------------------------

STRUCTURAL_SWAP = {b":": b",", b",": b":", b"{": b"[", b"[": b"{", b"}": b"]", b"]": b"}",
                   b'"': b"'"}


def json_outside_strings(data):
    """Offsets of the bytes outside string literals, and of structural characters."""
    outside, structural, in_string, escaped = [], [], False, False
    for i, c in enumerate(data):
        ch = bytes([c])
        if in_string:
            if escaped:
                escaped = False
            elif ch == b"\\":
                escaped = True
            elif ch == b'"':
                in_string = False
                structural.append(i)
            continue
        outside.append(i)
        if ch == b'"':
            in_string = True
            structural.append(i)
        elif ch in STRUCTURAL_SWAP:
            structural.append(i)
    return outside, structural


BAD_NUMBERS = [b"NaN", b"Infinity", b"-Infinity", b"1e999", b"-1e999", b"0x10", b"1.", b"01",
               b"+1", b".5"]
NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?")


def json_variants(data, rng, count, checked):
    """`checked`: {top-level key: values it must refuse} (type swaps and ranges)."""
    share = max(count // 4, 20)
    yield from truncations(data, rng, share)
    yield from injections(data, rng, share, delete_too=False)
    _, structural = json_outside_strings(data)
    for at in rng.sample(structural, min(share, len(structural))):
        yield "structure", data[:at] + STRUCTURAL_SWAP[data[at:at + 1]] + data[at + 1:]
    outside, _ = json_outside_strings(data)
    outside_set = set(outside)
    numbers = [m for m in NUMBER.finditer(data) if m.start() in outside_set]
    for m in rng.sample(numbers, min(share, len(numbers))):
        yield "bad number", data[:m.start()] + rng.choice(BAD_NUMBERS) + data[m.end():]
    doc = json.loads(data)
    for key, values in checked.items():
        for v in values:
            changed = dict(doc)
            if v is DELETE:
                del changed[key]
                yield "missing key", json.dumps(changed).encode()
            else:
                changed[key] = v
                yield "type or range", json.dumps(changed).encode()

    def nest(d, depth):
        return b"[" * depth + b"]" * depth
    yield from common(data, rng, nest)
    # Deep nesting inside a valid document, where a value would be.
    first = next(m for m in numbers)
    yield "deep nesting", data[:first.start()] + b"[" * 400 + b"]" * 400 + data[first.end():]


DELETE = object()
NOT_A_STRING = [1, [], {}, None, True]
NOT_AN_INTEGER = ["1", 1.5, [], {}, None, True, 1e308, -1e308, 4294967297, -4294967297]


def format_keys(version_extra=()):
    return {"format": NOT_A_STRING + ["testbed-other", "", DELETE],
            "version": NOT_AN_INTEGER + [0, 99, -1, DELETE] + list(version_extra)}


# TOML ------------------------------------------------------------------------------------

def toml_value_lines(text):
    """(line index, key, value) of every `key = value` line."""
    out = []
    for i, line in enumerate(text.split("\n")):
        m = re.match(r"^\s*([A-Za-z0-9_.]+)\s*=\s*(.+?)\s*$", line)
        if m:
            out.append((i, m.group(1), m.group(2)))
    return out


def toml_cut_inside_token(data):
    """Offsets where a prefix ends inside a string, a table header or right after '='."""
    ok, quote, header = set(), None, False
    text = data.decode()
    comment = False
    for i, ch in enumerate(text):
        if comment:
            comment = ch != "\n"
            continue
        if quote:
            if ch == quote:
                quote = None
            else:
                ok.add(i + 1)  # the prefix ends inside the string
            continue
        if ch == "#":
            comment = True
        elif ch in "\"'":
            quote = ch
            ok.add(i + 1)
        elif ch == "[" and (i == 0 or text[i - 1] == "\n"):
            header = True
        elif ch == "]" and header:
            header = False
        elif header:
            ok.add(i + 1)
        elif ch == "=":
            ok.add(i + 1)
    return ok


def toml_variants(data, rng, count, replace_value):
    """`replace_value(key, value)`: the values a line's key must refuse."""
    share = max(count // 5, 25)
    yield from truncations(data, rng, share, toml_cut_inside_token(data))
    yield from injections(data, rng, share)
    lines = data.decode().split("\n")
    entries = toml_value_lines(data.decode())
    swaps = []
    for i, key, value in entries:
        for bad in replace_value(key, value):
            changed = list(lines)
            changed[i] = "%s = %s" % (key, bad)
            swaps.append(("type or range", "\n".join(changed).encode()))
    for v in rng.sample(swaps, min(2 * share, len(swaps))):
        yield v
    for i, key, value in rng.sample(entries, min(share // 2, len(entries))):
        changed = list(lines)
        changed.insert(i + 1, lines[i])  # a key defined twice
        yield "duplicate key", "\n".join(changed).encode()
        changed = list(lines)
        changed.insert(i + 1, key.split(".")[-1] + "_typo = 1")
        yield "unknown key", "\n".join(changed).encode()
    headers = [i for i, l in enumerate(lines) if l.startswith("[") and not l.startswith("[[")]
    for i in headers[:3]:
        yield "duplicate table", ("\n".join(lines) + "\n" + lines[i] + "\n").encode()

    def nest(d, depth):
        if depth > 10000:
            return b"x" + b".x" * depth + b" = 1\n"
        return b"x = " + b"[" * depth + b"]" * depth + b"\n"
    for kind, v in common(data, rng, nest):
        if kind == "trailing garbage":
            v = data + b"\n= garbage"
        if kind != "empty" or allow_empty_variant[0]:
            yield kind, v
    yield "deep nesting", data + b"\nnest = " + b"{a = " * 300 + b"1" + b"}" * 300 + b"\n"


allow_empty_variant = [False]


def config_value_swaps(key, value):
    """A config's values of the wrong type, and numbers no key accepts."""
    if value.startswith('"') or value.startswith("'"):
        return ["1", "true", "[1]", "{ a = 1 }", '"no-such-choice"']
    if value in ("true", "false"):
        return ['"yes"', "1", "[true]"]
    if value.startswith("["):
        return ['"x"', "true", "[[1]]", '["x"]', "[nan]", "[1e999]"]
    return ['"1"', "true", "[1]", "nan", "inf", "-inf", "1e999", "1e300", "-1e300",
            "9223372036854775808"]


def spec_value_swaps(key, value):
    if key in ("file",):
        return ['"no-such-config.toml"', "1", '""', '"/dev/zero"']
    if key in FREE_TEXT:  # any string is a name
        return ["1", "true", "[1]", "{ a = 1 }"]
    return config_value_swaps(key, value)


FREE_TEXT = ("name", "description")


# ---------------------------------------------------------------------------------------
# Readers: seeds, the command that reads a variant, and the keys a reader must check.

class Reader:
    def __init__(self, name, suffix, seeds, command, variants):
        self.name, self.suffix, self.seeds, self.command = name, suffix, seeds, command
        self.variants = variants


def policy_keys():
    keys = format_keys()
    keys.update({"algorithm": NOT_A_STRING + ["lstm", DELETE],
                 "task": NOT_A_STRING + ["chess", DELETE],
                 "task_id": NOT_A_STRING + ["keepaway-v99", "keepaway-v0", "chess-v1"]})
    return keys


def make_policy(work, testbed, config_text, name):
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, name + ".toml"), "w") as f:
        f.write(config_text)
    run([testbed, "train", name + ".toml", "--out", name, "--quiet"], work)
    return os.path.join(work, name, "champion.json")


def readers(args):
    src, tb, work = args.source, args.testbed, args.work
    experiments = os.path.join(src, "assets", "experiments")
    rcss = os.path.join(src, "tests", "data", "keepaway-rcss", "sayfix-hand-20")

    def config_seeds():
        return [os.path.join(experiments, f) for f in
                ("quick.toml", "keepaway-neat.toml", "keepaway-sarsa.toml",
                 "acrobot-sbb-case1.toml")]

    def spec_seeds():
        return [os.path.join(experiments, f) for f in
                ("seed000-keepaway.toml", "seed001-acrobot.toml")]

    def checkpoint_seed():
        os.makedirs(work, exist_ok=True)
        with open(os.path.join(work, "tiny.toml"), "w") as f:
            f.write(TINY_SBB)
        run([tb, "train", "tiny.toml", "--out", "seedrun", "--quiet", "--stop-after", "2"], work,
            ok=(130,))  # stopped, as an interrupt would
        return [os.path.join(work, "seedrun", "checkpoint.json")]

    def keepaway_trajectory_seed():
        os.makedirs(work, exist_ok=True)
        run([tb, "keepaway", "eval", "--policy", "always-hold", "--episodes", "1", "--record",
             "ep.json"], work)
        return [os.path.join(work, "ep.json")]

    def acrobot_trajectory_seed():
        os.makedirs(work, exist_ok=True)
        run([tb, "acrobot", "run", "--engine", "rk4", "--policy", "pump", "--record", "ep.json"],
            work)
        return [os.path.join(work, "ep.json")]

    def doublepole_trajectory_seed():
        policy = make_policy(work, tb, TINY_DOUBLEPOLE, "dp")
        run([tb, "eval", policy, "--record", "ep.json"], work)
        return [os.path.join(work, "ep.json")]

    def rcss_seed(name, lines):
        def make():
            os.makedirs(work, exist_ok=True)
            path = os.path.join(rcss, name)
            raw = open(path, "rb").read()
            text = lzma.decompress(raw) if path.endswith(".xz") else raw
            kept = b"\n".join(text.split(b"\n")[:lines]) + b"\n"
            out = os.path.join(work, name.replace(".xz", ""))
            open(out, "wb").write(kept)
            return [out]
        return make

    def json_reader(checked):
        return lambda data, rng, n: json_variants(data, rng, n, checked)

    traj_keys = format_keys()
    traj_keys["task"] = NOT_A_STRING + ["soccer", DELETE]
    traj_keys["frames"] = [1, "x", {}, None, [], DELETE]
    traj_keys["task_id"] = NOT_A_STRING + ["keepaway-v99", "acrobot-height-v99", "chess-v1"]
    ktraj = dict(traj_keys)
    ktraj.update({"player_radius": [-1, 0, 1e300, "x", None, DELETE],
                  "ball_radius": [-1, 0, 1e300, "x", None, DELETE],
                  "keepers": [0, 1, 12, -1, 2.5, "3", None, DELETE],
                  "takers": [0, 12, -1, 1.5, "2", None, DELETE],
                  "length": [0, 4, 101, 1e300, -20, "20", None, DELETE],
                  "width": [0, 4, 101, 1e300, -20, "20", None, DELETE]})
    atraj = dict(traj_keys)
    atraj.update({"l1": [0, -1, 1e300, "1", None, DELETE], "l2": [0, -1, 1e300, None, DELETE],
                  "decisions": [-1, 1.5, "x", 10 ** 12, None, DELETE],
                  "columns": [[], ["t"], "t", None, DELETE]})
    dtraj = dict(traj_keys)
    dtraj.update({"pole1_half_m": [0, -1, 1e300, "0.5", None, DELETE],
                  "track_limit_m": [0, -2.4, 1e300, None, DELETE],
                  "force_n": [0, -10, 1e300, None, DELETE],
                  "velocities": [1, "true", None, DELETE],
                  "decisions": [-1, 1.5, "x", 10 ** 12, None, DELETE],
                  "columns": [[], ["t"], "t", None, DELETE]})
    ckpt = format_keys()
    ckpt.update({"config_hash": NOT_A_STRING + ["0" * 16, DELETE],
                 "level": NOT_AN_INTEGER + [2, -1, 99, DELETE],
                 "generation": NOT_AN_INTEGER + [-1, 10 ** 9, DELETE]})

    # The lines whose numbers the reader must check: every show but the last (a server
    # stopped mid-write leaves that one torn, and it is dropped), every command line's
    # time stamp (what a client sent is logged verbatim, malformed or not), every episode.
    number_lines = {
        "rcss-game-log": rb"\(show [^\n]*\n",
        "rcss-command-log": rb"(?m)^\d+,\d+",
        "rcss-episode-log": rb"(?m)^\d+\t[^\n]*",
    }

    def rcss_variants(data, rng, n):
        share = max(n // 4, 20)
        yield from injections(data, rng, 2 * share)
        pattern = number_lines[args.reader]
        lines = list(re.finditer(pattern, data))
        if args.reader == "rcss-game-log":
            lines = lines[:-1]
        for _ in range(2 * share):
            line = rng.choice(lines)
            nums = [m for m in NUMBER.finditer(data, line.start(), line.end())
                    if data[m.start() - 1:m.start()] not in (b"x", b".")]  # not in 0x1, 1.5
            m = rng.choice(nums)
            bad = rng.choice([b"abc", b"1e999", b"-1e999", b"nan", b"inf", b"--1", b"", b"1x"])
            yield "bad number", data[:m.start()] + bad + data[m.end():]
        # xz-compressed copies, cut short or with a byte flipped (the stream's CRC fails).
        packed = lzma.compress(data)
        for kind, v in truncations(packed, rng, share // 2):
            yield "xz " + kind, v
        for _ in range(share // 2):
            at = rng.randrange(len(packed))
            yield "xz flipped", packed[:at] + bytes([packed[at] ^ 0x5a]) + packed[at + 1:]
        yield "empty", b""
        yield "binary", bytes(rng.randrange(256) for _ in range(4096))
        yield "huge", None
        yield "xz bomb", lzma.compress(bytes(300 << 20))  # 300 MiB of zero bytes

    out = [
        Reader("config", ".toml", config_seeds, lambda f, d: [tb, "train", f, "--check"],
               lambda data, rng, n: toml_variants(data, rng, n, config_value_swaps)),
        Reader("spec", ".toml", spec_seeds, lambda f, d: [tb, "experiment", f, "--check"],
               lambda data, rng, n: toml_variants(data, rng, n, spec_value_swaps)),
        Reader("sbb-policy", ".json", lambda: [make_policy(work, tb, TINY_SBB, "sbb")],
               lambda f, d: [tb, "inspect", f], json_reader(policy_keys())),
        Reader("neat-policy", ".json", lambda: [make_policy(work, tb, TINY_NEAT, "neat")],
               lambda f, d: [tb, "inspect", f], json_reader(policy_keys())),
        Reader("sarsa-policy", ".json", lambda: [make_policy(work, tb, TINY_SARSA, "sarsa")],
               lambda f, d: [tb, "inspect", f], json_reader(policy_keys())),
        Reader("checkpoint", ".json", checkpoint_seed, None, json_reader(ckpt)),
        Reader("keepaway-trajectory", ".json", keepaway_trajectory_seed,
               lambda f, d: [tb, "render", "--trajectory", f, "--out", os.path.join(d, "frames"),
                             "--size", "160x120"], json_reader(ktraj)),
        Reader("acrobot-trajectory", ".json", acrobot_trajectory_seed,
               lambda f, d: [tb, "render", "--trajectory", f, "--out", os.path.join(d, "frames"),
                             "--size", "160x120"], json_reader(atraj)),
        Reader("doublepole-trajectory", ".json", doublepole_trajectory_seed,
               lambda f, d: [tb, "render", "--trajectory", f, "--out", os.path.join(d, "frames"),
                             "--size", "160x120"], json_reader(dtraj)),
        Reader("rcss-game-log", ".rcg", rcss_seed("ka.rcg.xz", 400),
               lambda f, d: [tb, "inspect", f], rcss_variants),
        Reader("rcss-command-log", ".rcl", rcss_seed("ka.rcl.xz", 3000),
               lambda f, d: [tb, "inspect", f], rcss_variants),
        Reader("rcss-episode-log", ".kwy", rcss_seed("ka.kwy", 60),
               lambda f, d: [tb, "inspect", f], rcss_variants),
    ]
    return {r.name: r for r in out}


# ---------------------------------------------------------------------------------------

def place(reader, index, kind, data, work, seed_path):
    """Writes variant `index` and returns (file to name, command)."""
    case = os.path.join(work, "cases", "%04d" % index)
    os.makedirs(case, exist_ok=True)
    if reader.name == "checkpoint":
        run_dir = os.path.join(case, "run")
        shutil.copytree(os.path.dirname(seed_path), run_dir)
        target = os.path.join(run_dir, "checkpoint.json")
        command = [args_global.testbed, "train", "--resume", run_dir, "--quiet"]
    else:
        name = "case%04d%s" % (index, reader.suffix)
        if kind.startswith("xz"):
            name += ".xz"
        if reader.name == "spec":
            # The spec's config files sit beside it.
            for f in os.listdir(os.path.dirname(seed_path)):
                if f.endswith(".toml") and not os.path.exists(os.path.join(case, f)):
                    os.symlink(os.path.join(os.path.dirname(seed_path), f), os.path.join(case, f))
        target = os.path.join(case, name)
        command = reader.command(target, case)
    if data is None:  # huge: a sparse file past every reader's size cap
        with open(target, "wb") as f:
            f.truncate(300 << 20)
    else:
        if os.path.lexists(target):
            os.unlink(target)
        with open(target, "wb") as f:
            f.write(data)
    return target, command


def check(index, kind, target, command, cwd):
    start = time.monotonic()
    try:
        r = subprocess.run(command, cwd=cwd, capture_output=True, timeout=TIME_LIMIT_S)
    except subprocess.TimeoutExpired:
        return index, kind, target, "did not end within %g s" % TIME_LIMIT_S, ""
    seconds = time.monotonic() - start
    err = r.stderr.decode(errors="replace")
    if r.returncode < 0:
        return index, kind, target, "killed by signal %d" % -r.returncode, err
    if r.returncode != 2:
        return index, kind, target, "exit %d (expected 2)" % r.returncode, err
    if os.path.basename(target) not in err:
        return index, kind, target, "the message does not name the file", err
    return index, kind, target, None, "%.2f" % seconds


args_global = None
RARE_KINDS = ("empty", "binary", "huge", "deep nesting", "trailing garbage", "xz bomb",
              "missing key", "duplicate table")


def main():
    global args_global
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--testbed", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--reader", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--count", type=int, default=300, help="at least this many variants")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--seed", type=int, default=16)
    args = p.parse_args()
    args.testbed = os.path.abspath(args.testbed)
    args_global = args
    all_readers = readers(args)
    if args.reader not in all_readers:
        sys.exit("fuzz: unknown reader '%s' (known: %s)" % (args.reader, ", ".join(all_readers)))
    reader = all_readers[args.reader]
    allow_empty_variant[0] = reader.name == "spec"  # an empty config is every default: valid
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    args.work = os.path.abspath(args.work)
    rng = random.Random(args.seed)
    seeds = reader.seeds()
    variants = []
    per_seed = -(-args.count // len(seeds))
    for seed in seeds:
        data = open(seed, "rb").read()
        for kind, v in reader.variants(data, rng, per_seed):
            variants.append((kind, v, seed))
    # Down to --count: every rare kind kept, the plentiful ones drawn.
    rare = [v for v in variants if v[0] in RARE_KINDS]
    plenty = [v for v in variants if v[0] not in RARE_KINDS]
    keep = set(rng.sample(range(len(plenty)), max(0, min(len(plenty), args.count - len(rare)))))
    variants = rare + [v for i, v in enumerate(plenty) if i in keep]
    cases = []
    for i, (kind, data, seed) in enumerate(variants):
        target, command = place(reader, i, kind, data, args.work, seed)
        cases.append((i, kind, target, command, os.path.dirname(target)))
    failures, counts = [], {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for index, kind, target, fault, detail in pool.map(lambda c: check(*c), cases):
            counts[kind] = counts.get(kind, 0) + 1
            if fault:
                failures.append((index, kind, target, fault, detail))
    summary = ", ".join("%s %d" % kv for kv in sorted(counts.items()))
    print("fuzz %s: %d malformed inputs from %d seed file%s (%s)" %
          (reader.name, len(cases), len(seeds), "" if len(seeds) == 1 else "s", summary))
    if len(cases) < args.count:
        failures.append((-1, "-", "-", "only %d variants (want %d)" % (len(cases), args.count),
                         ""))
    for index, kind, target, fault, detail in failures[:15]:
        print("FAIL %s [%s] %s: %s\n  %s" % (index, kind, target, fault,
                                            detail.strip()[:400].replace("\n", "\n  ")))
    if failures:
        print("fuzz %s: %d of %d failed (the cases stay in %s)" %
              (reader.name, len(failures), len(cases), args.work))
        return 1
    shutil.rmtree(args.work, ignore_errors=True)
    print("fuzz %s: every one exited 2 naming the file" % reader.name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
