"""What the scripts read from a batch directory of `testbed experiment` (DIR/runs/RUN/...)."""
import json
import os


def run_summary(run_dir):
    """RUN/summary.json, or None where there is none yet or it cannot be read."""
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def run_finished(run_dir):
    """Whether the run's summary says it finished: as `testbed experiment` counts a run done
    (src/app/experiment_command.cpp, finished_run); a run still going has no final champion."""
    summary = run_summary(run_dir)
    return isinstance(summary, dict) and summary.get("status") == "finished"
