#!/usr/bin/env python3
"""How far this make's simulations are, and about how long the rest will take.

usage: pipeline_progress.py plan --make MAKE --results RESULTS_DIR --id ID [--jobs N] -- GOAL...
       pipeline_progress.py done --results RESULTS_DIR --id ID [--jobs N] RUN_DIR

plan (the Makefile's progress-plan, before the first run): asks `MAKE -n GOAL...` (make's own
judgement, with the command line's variables) which runs this make will do, keeps them in
RESULTS_DIR/.progress/ID.json and prints e.g.
  pipeline: 14 runs to do (this make), about 3 min with 2 jobs (cost model: 20 measured runs)
done (after each run; RUN_DIR relative to RESULTS_DIR): counts the planned runs this make
finished (RUN.h5 newer than the plan), e.g.
  pipeline: 5 of 14 runs done (this make); about 2 min left with 2 jobs
(a count already printed, when two runs ended together, is not printed again: ID.count).

The cost of a run is OVERHEAD_S + k N (t_eq + t_meas) / d seconds: a particle collides about
1/d times as often per unit time at diameter d (its mean free path shrinks like d, its speed does
not: the S_d are macroscopically identical), and k is measured on this machine. k comes from the
finished runs of the same family (simulate.json's wall time, scaled to the whole run when it was
resumed; in RESULTS_DIR and results/), those of the nearest d; for a family with none, from the
built-in k of the paper study's runs on a 2-core machine (BUILTIN_K) times how much faster or
slower the measured runs of other families were than theirs. The time left is a list schedule of
the runs still to do on the jobs (make's -j, from MAKEFLAGS, unless --jobs): longest first among
those whose chained start (the FIELDS.h5 of the next larger S_d) is ready, the running ones
first with what is left of their cost. Never fails the build: anything unreadable leaves that
run out of the estimate, and any error prints one line and exits 0.
"""
import argparse
import fcntl
import glob
import heapq
import json
import math
import os
import re
import subprocess
import sys
import time

OVERHEAD_S = 0.3  # start-up and writing of one run
# k [s] of the paper study's runs on an idle 2-core machine (make all, 2026-12-18: dissipative
# d = 1/8 and 1/16 about 95 s and 440 s for 300 and 380 time units, N = 2400 and 4800;
# quasi-elastic d = 1/8 and 1/16 about 620 s and 835 s for 500 and 200, N = 6400 and 12800):
# dissipative 1.65e-5 and 1.51e-5, quasi-elastic 2.42e-5 and 2.04e-5; the ci study's dissipative
# d = 2 and 1 runs give 1.5e-5 with OVERHEAD_S. A family is told by its restitution.
BUILTIN_K = {"dissipative": 1.6e-5, "quasi_elastic": 2.2e-5}


def builtin_k(run):
    return BUILTIN_K["quasi_elastic" if run["r"] >= 0.95 else "dissipative"]


def last_json(path):
    with open(path) as f:
        lines = [x for x in f.read().splitlines() if x.strip()]
    return json.loads(lines[-1])


def run_info(path):
    """The numbers of the cost model from RUN_DIR/RUN.json, and the S_d its start needs."""
    with open(os.path.join(path, "RUN.json")) as f:
        j = json.load(f)
    s, r = j["system"], j["run"]
    info = {"family": j.get("provenance", {}).get("family", "?"), "d": float(s["d"]),
            "N": int(s["N"]), "t": float(r["t_eq"]) + float(r["t_meas"]), "r": float(s["r"]),
            "parent": None}
    profile = (j.get("start") or {}).get("profile")
    if profile:
        info["parent"] = os.path.normpath(os.path.dirname(os.path.join(path, profile)))
    return info


def work(run):
    return run["N"] * run["t"] / run["d"]


def measured_runs(roots):
    """(run info, wall seconds of the whole run) of every finished run under the roots."""
    out, seen = [], set()
    for root in roots:
        for summary in glob.glob(os.path.join(root, "**", "simulate.json"), recursive=True):
            path = os.path.realpath(os.path.dirname(summary))
            if path in seen or not os.path.exists(os.path.join(path, "RUN.h5")):
                continue
            seen.add(path)
            try:
                s = last_json(summary)
                run = run_info(path)
                wall = float(s["wall_s"])
                # a resumed run's wall time covers only the events after the resume
                if s.get("events_per_s", 0) > 0 and s.get("events", 0) > 0:
                    wall = max(wall, float(s["events"]) / float(s["events_per_s"]))
                if "extended_from_t_meas" in s or wall <= 0:
                    continue
                out.append((run, wall))
            except (OSError, ValueError, KeyError, IndexError, TypeError):
                continue
    return out


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


class CostModel:
    def __init__(self, measured):
        self.n = len(measured)
        self.k = {}  # family -> [(d, k)]
        ratios = []
        for run, wall in measured:
            k = max(wall - OVERHEAD_S, 0.05 * wall) / work(run)
            self.k.setdefault(run["family"], []).append((run["d"], k))
            ratios.append(k / builtin_k(run))
        self.speed = median(ratios) if ratios else 1.0

    def describe(self):
        if not self.n:
            return "cost model: the paper study's speed, no run measured here yet"
        return f"cost model: {self.n} measured run{'s' if self.n > 1 else ''}"

    def cost(self, run):
        ks = self.k.get(run["family"])
        if ks:
            gap = min(abs(math.log(d / run["d"])) for d, _ in ks)
            k = median([k for d, k in ks if abs(math.log(d / run["d"])) <= gap + 1e-9])
        else:
            k = builtin_k(run) * self.speed
        return OVERHEAD_S + k * work(run)


def makespan(todo, running, after, jobs):
    """Wall time until every run ends: todo {run: cost} not started, running {run: time left},
    after {run: runs it must wait for}; at most `jobs` at once, longest ready run first."""
    t, events, done = 0.0, [], set()
    for r, left in running.items():
        heapq.heappush(events, (left, r))
    waiting = dict(todo)
    free = max(jobs - len(running), 0)
    while waiting or events:
        ready = sorted((r for r in waiting if after.get(r, set()) <= done),
                       key=lambda r: -waiting[r])
        for r in ready[:free]:
            heapq.heappush(events, (t + waiting.pop(r), r))
            free -= 1
        if not events:  # what is left waits for runs outside the plan: count it serially
            return t + sum(waiting.values())
        t, r = heapq.heappop(events)
        done.add(r)
        free += 1
    return t


def duration(s):
    if s < 9.95:
        return f"{s:.1f} s"
    if s < 90:
        return f"{s:.0f} s"
    if s < 600:
        return f"{s / 60:.1f} min"
    if s < 5400:
        return f"{s / 60:.0f} min"
    return f"{s / 3600:.1f} h"


def make_jobs(given):
    if given:
        return given
    m = re.search(r"(?:^|\s)-j(\d*)(?:\s|$)", os.environ.get("MAKEFLAGS", "").split(" -- ")[0])
    if not m:
        return 1
    return int(m.group(1)) if m.group(1) else 1 << 20  # -j alone: no limit


def alive(pid):
    """A process that runs (a zombie, killed but not reaped, does not)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return True


def running_since(path):
    """When the run in path started, if a live recipe runs it now (the Makefile's `timed`
    writes simulate.json.tmp<shell pid> when the run starts and renames it when it ends)."""
    for tmp in glob.glob(os.path.join(path, "simulate.json.tmp*")):
        pid = tmp.rsplit(".tmp", 1)[1]
        if pid.isdigit() and alive(int(pid)):
            try:
                return os.path.getmtime(tmp)
            except OSError:
                pass
    return None


def plan_path(results, ident):
    return os.path.join(results, ".progress", f"{ident}.json")


def dependencies(runs, root):
    """run -> the planned runs of the S_d whose FIELDS.h5 its chained start reads."""
    by_sd = {}
    for r in runs:
        by_sd.setdefault(os.path.dirname(r), set()).add(r)
    after = {}
    for r, info in runs.items():
        if info["parent"]:
            sd = os.path.relpath(info["parent"], root)
            after[r] = by_sd.get(sd, set()) - {r}
    return after


def estimate(root, names, jobs, started=None):
    """Wall seconds until the runs `names` (folders relative to root) end, and the model."""
    runs = {}
    for name in names:
        try:
            runs[name] = run_info(os.path.join(root, name))
        except (OSError, ValueError, KeyError, TypeError):
            continue
    model = CostModel(measured_runs([root, "results"]))
    now = time.time()
    todo, running = {}, {}
    for name, info in runs.items():
        cost = model.cost(info)
        since = running_since(os.path.join(root, name))
        if since is not None:
            running[name] = max(cost - (now - since), 0.05 * cost)
        else:
            todo[name] = cost
    return makespan(todo, running, dependencies(runs, root), jobs), model


def strip_jobs(flags):
    """MAKEFLAGS without the job options: the dry run needs no job server (and has none)."""
    head, sep, tail = flags.partition(" -- ")
    words = [w for w in head.split(" ") if not w.startswith(("-j", "--jobserver"))]
    return " ".join(words) + sep + tail


def remove_dead_plans(results):
    for p in glob.glob(os.path.join(results, ".progress", "*")):
        ident = os.path.basename(p).split(".")[0]
        if not ident.isdigit() or not alive(int(ident)):
            try:
                os.remove(p)
            except OSError:
                pass


def plan(args):
    env = dict(os.environ, MAKEFLAGS=strip_jobs(os.environ.get("MAKEFLAGS", "")))
    dry = subprocess.run([args.make, "-n", "--no-print-directory", "FORCE=", "PROGRESS_DRY_RUN=1",
                          *args.goals],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, env=env,
                         timeout=300)
    names = []
    for p in re.findall(r"--params (\S+)/RUN\.json", dry.stdout):
        name = os.path.relpath(p, args.results)
        if name not in names:
            names.append(name)
    remove_dead_plans(args.results)
    if dry.returncode != 0 or not names:
        return
    os.makedirs(os.path.join(args.results, ".progress"), exist_ok=True)
    path = plan_path(args.results, args.id)
    with open(path + ".part", "w") as f:
        json.dump({"started": time.time(), "runs": names}, f)
    os.replace(path + ".part", path)
    try:
        os.remove(path[:-5] + ".count")  # a plan of this make before (a restart)
    except OSError:
        pass
    jobs = make_jobs(args.jobs)
    left, model = estimate(args.results, names, jobs)
    print(f"pipeline: {len(names)} run{'s' if len(names) > 1 else ''} to do (this make), about "
          f"{duration(left)} with {min(jobs, len(names))} job{'s' if min(jobs, len(names)) > 1 else ''}"
          f" ({model.describe()})", file=sys.stderr)


def done(args):
    path = plan_path(args.results, args.id)
    try:
        f = open(path)
        p = json.load(f)
    except (OSError, ValueError):
        print(f"pipeline: {args.run} done (no plan of this make to count against)",
              file=sys.stderr)
        return
    # Runs that end together would print the same count: under a lock, the first prints it.
    fcntl.flock(f, fcntl.LOCK_EX)
    finished, rest = [], []
    for name in p["runs"]:
        h5 = os.path.join(args.results, name, "RUN.h5")
        if os.path.exists(h5) and os.path.getmtime(h5) >= p["started"]:
            finished.append(name)
        else:
            rest.append(name)
    counted = path[:-5] + ".count"
    try:
        with open(counted) as c:
            if int(c.read()) >= len(finished):
                return
    except (OSError, ValueError):
        pass
    with open(counted, "w") as c:
        c.write(str(len(finished)))
    line = f"pipeline: {len(finished)} of {len(p['runs'])} runs done (this make)"
    if rest:
        jobs = make_jobs(args.jobs)
        left, _ = estimate(args.results, rest, jobs)
        line += f"; about {duration(left)} left with {min(jobs, len(rest))} job" + \
                ("s" if min(jobs, len(rest)) > 1 else "")
    else:
        line += f", in {duration(time.time() - p['started'])}"
    print(line, file=sys.stderr)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    a = sub.add_parser("plan")
    a.add_argument("--make", required=True)
    a.add_argument("--results", required=True)
    a.add_argument("--id", required=True)
    a.add_argument("--jobs", type=int)
    a.add_argument("goals", nargs="*")
    b = sub.add_parser("done")
    b.add_argument("--results", required=True)
    b.add_argument("--id", required=True)
    b.add_argument("--jobs", type=int)
    b.add_argument("run")
    args = ap.parse_args(argv)
    (plan if args.command == "plan" else done)(args)


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except SystemExit:
        raise
    except Exception as e:  # a progress line must never stop the pipeline
        print(f"pipeline: no progress estimate ({type(e).__name__}: {e})", file=sys.stderr)
    sys.exit(0)
