#!/usr/bin/env python3
"""How far a study's simulations are, and about how long the rest will take.

usage: pipeline_progress.py RESULTS_DIR JOBS RUN_DIR [RUN_DIR ...]

RUN_DIR are the runs' folders relative to RESULTS_DIR (runs.mk's RUN_DIRS). A run is done when its
RUN.h5 exists. The cost of a run still to do is estimated from the measured cost of the done run
of the nearest N (simulate.json's wall_s per particle and per unit of simulated time, times the
run's N and t_end from its RUN.json), and the rest is divided among JOBS parallel jobs. Prints one
line, e.g. "pipeline: 12 of 40 runs done; about 25 min left (2 jobs)". Never fails the build: any
unreadable file only leaves that run out of the estimate.
"""
import json
import math
import os
import sys


def last_json(path):
    with open(path) as f:
        lines = [x for x in f.read().splitlines() if x.strip()]
    return json.loads(lines[-1])


def size_and_length(run_json):
    with open(run_json) as f:
        j = json.load(f)
    return j["system"]["N"], j["run"]["t_eq"] + j["run"]["t_meas"]


def main(root, jobs, dirs):
    done, todo = [], []
    for d in dirs:
        path = os.path.join(root, d)
        try:
            n, t = size_and_length(os.path.join(path, "RUN.json"))
        except (OSError, ValueError, KeyError):
            continue
        if os.path.exists(os.path.join(path, "RUN.h5")):
            try:
                wall = last_json(os.path.join(path, "simulate.json"))["wall_s"]
                done.append((n, wall / (n * t)))
            except (OSError, ValueError, KeyError, IndexError):
                done.append((n, None))
        else:
            todo.append((n, t))
    line = f"pipeline: {len(done)} of {len(done) + len(todo)} runs done"
    rates = [(n, c) for n, c in done if c]
    if todo and rates:
        left = sum(n * t * min(rates, key=lambda r: abs(math.log(r[0] / n)))[1] for n, t in todo)
        left /= max(jobs, 1)
        line += (f"; about {left:.0f} s left" if left < 120 else f"; about {left / 60:.0f} min left")
        line += f" ({jobs} jobs)"
    print(line, file=sys.stderr)
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    try:
        main(sys.argv[1], int(sys.argv[2]), sys.argv[3:])
    except Exception as e:  # a progress line must never stop the pipeline
        print(f"pipeline: no progress estimate ({e})", file=sys.stderr)
    sys.exit(0)
