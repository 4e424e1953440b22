#!/usr/bin/env python3
"""The README is a front page: its first lines are the two commands .ci/run runs, the parts
table has one line per part (at most 160 characters, linking into docs/), the seeds' claims
take one line each, and it carries no histories: no issue numbers, no build hashes. Every
relative link it holds names a file that exists, and an anchor a heading of that file.

usage: check_front_page.py SOURCE_DIR
"""
import re
import sys
from pathlib import Path

MAX_ROW = 160  # the front page's limit on a line of the parts table


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    return {slug(line.lstrip("#")) for line in path.read_text().splitlines()
            if line.startswith("#")}


def main():
    root = Path(sys.argv[1])
    readme = (root / "README.md").read_text()
    lines = readme.splitlines()
    wrong = []

    # The two commands, first, and verbatim in .ci/run.
    block = readme.split("```sh\n", 1)[1].split("```", 1)[0].splitlines() if "```sh\n" in readme else []
    commands = [line.split("#", 1)[0].strip() for line in block]
    if len(commands) != 2 or not commands[0].startswith("scripts/setup"):
        wrong.append(f"the first code block should hold the two commands, setup first: {block}")
    ci = (root / ".ci" / "run").read_text().splitlines()
    for command in commands:
        if command not in ci:
            wrong.append(f".ci/run does not run the README's command verbatim: {command}")
    after_title = [line for line in lines[1:] if line.strip()]
    if not after_title or after_title[0] != "```sh":
        wrong.append("the commands are not the first thing under the title")

    # The parts table.
    section = readme.split("## The parts", 1)[1].split("\n## ", 1)[0] if "## The parts" in readme else ""
    rows = [line for line in section.splitlines() if line.startswith("| [")]
    if not rows:
        wrong.append("no parts table (rows '| [part](docs/...) | ... |' under '## The parts')")
    for row in rows:
        if len(row) > MAX_ROW:
            wrong.append(f"parts row of {len(row)} characters (at most {MAX_ROW}): {row[:60]}...")
        if not re.match(r"\| \[[^]]+\]\(docs/", row):
            wrong.append(f"parts row does not link into docs/: {row[:60]}...")

    # One line per seed.
    seeds = [line for line in lines if line.startswith("- **Seed ")]
    if len(seeds) < 2:
        wrong.append(f"expected one line per seed ('- **Seed 000** ...'), found {len(seeds)}")

    # No histories.
    for n, line in enumerate(lines, 1):
        if re.search(r"\bissues? \d+|#\d+\b", line, re.IGNORECASE):
            wrong.append(f"README.md:{n}: an issue number: {line.strip()[:80]}")
        for word in re.findall(r"\b[0-9a-f]{7,40}\b", line):
            if re.search(r"[a-f]", word) and re.search(r"\d", word):
                wrong.append(f"README.md:{n}: a build hash ({word}): {line.strip()[:80]}")

    # Relative links resolve.
    for target in re.findall(r"\]\(([^)\s]+)\)", readme):
        if re.match(r"[a-z]+:", target):
            continue
        file, _, anchor = target.partition("#")
        path = root / file if file else root / "README.md"
        if not path.exists():
            wrong.append(f"a link to a missing file: {target}")
        elif anchor and path.suffix == ".md" and anchor not in anchors(path):
            wrong.append(f"a link to a missing heading: {target}")

    for w in wrong:
        print("WRONG:", w)
    print(f"{len(wrong)} wrong" if wrong else "the README is a front page")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
