#!/usr/bin/env python3
"""make bench: the measurements and report/bench.md (called by tests/bench/run_bench.sh).

  bench.py --bin BIN_DIR --out OUT.md [--rounds 3] [--baseline SIMULATE --baseline-rev REV]
           [--peer-edmd DIR] [--command TEXT]

Programs: "ours" is BIN_DIR/simulate; "baseline" a simulate built at another revision (run_bench.sh
builds it); the peer is F. Smallenburg's EDMD (github.com/FSmallenburg/EDMD, built outside this
repository): DIR/Cell/md (cell list) and DIR/Single/md (neighbour list, one event per particle),
and DIR/Multi/md (neighbour list, several events per particle) when present: the layout of an
EDMD checkout with each program compiled in its own folder.

Cases, each run by every program that can run it, ROUNDS times:
  box phi = 0.30 and 0.45 (params/bench/box_phi0*.json: N = 10976, FCC, kT = m = d = 1,
  t = 0..12 with Z over t = 2..12): ours, baseline and the peer;
  Leidenfrost S_1/8 and S_1/16 of both families, timed from near-steady starts: ours and baseline.
In a round the programs run one after another on a case, in the opposite order in the next round,
so every ratio ours/other is taken from one pair of runs; the table gives per case the median
rate of each program and the median of the paired ratios. The rate compared is collisions per
second of wall time (pair + floor collisions; the peer counts no other events).

The peer reads its start from init.sph in its working folder (written here: the FCC lattice its
own fcc() would build, radius 0.5); its parameters are globals in its source (maxtime = 10 for
Cell and Multi, 100 for Single; Single's thermostat is on, a compile-time constant: it redraws the
velocities of N/100 particles every 0.01 time units). It prints one line per
time unit ("Simtime: t, Collisions: c, Press: P*, ..."); the run is timed from its "Starting" line
(after set-up, as simulate times its run) to the line at t = 12, where it is stopped, or to its
last line when its maxtime is earlier (t = 10 for Cell). Z is the mean of the per-unit P*/n over
t > 2, with the standard error of those values (as simulate's Z from its per-tick values).

Then the cost per event against N (box phi 0.30), with peak RSS per particle and simulate's
engine_bytes_per_particle when its summary has that field; with the peer, its programs run the
same boxes (one run each, after ours) and a second table gives the collision rates of all.
"""
import argparse
import json
import math
import os
import pty
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

BOX_CASES = [("0.30", "params/bench/box_phi030.json"), ("0.45", "params/bench/box_phi045.json")]
FAMILIES = ["dissipative", "quasi_elastic"]
# Near-steady Leidenfrost starts (untimed, our build): S_1/8 from the lattice over t = 0..30 (the
# run of params/bench/leidenfrost_d1_8.json), S_1/16 from the S_1/8 profile over t = 0..6 (8e6
# and 3.2e7 events); each is coarse-grained into the FIELDS.h5 its timed runs start from. Their profiles are sampled on
# slabs of 0.25 d_1 every 0.02: at the default 0.05 and 0.1 a slab high in the dilute gas can hold
# a single sample, whose T = <v^2> - <v>^2 rounds to -6e-16, and simulate refuses a start profile
# with T < 0 (dissipative S_1/8 at 0.05 and 0.1 did); several samples of a particle falling under
# gravity differ in v_z.
PREP = {0.125: {}, 0.0625: {"t_eq": 2, "t_meas": 4, "dt_block": 2}}
PREP_SAMPLING = {"dz": 0.25, "dt_prof": 0.02}
# Timed windows (t_eq = 0, t_meas) per family and d, for about 1e7 events each: near-steady
# events per time unit at f2774b9 were 3.4e5 (dissipative S_1/8, N = 2400), 1.3e6 (dissipative
# S_1/16 and quasi-elastic S_1/8) and 5.3e6 (quasi-elastic S_1/16, N = 12800).
WINDOWS = {
    ("dissipative", 0.125): 30,
    ("dissipative", 0.0625): 8,
    ("quasi_elastic", 0.125): 8,
    ("quasi_elastic", 0.0625): 2,
}
SCAN_K = [7, 14, 28, 64]  # N = 4 k^3
SCAN_PHI = 0.30


def die(msg):
    sys.exit(f"bench: {msg}")


def tag(d):
    return f"d1_{round(1 / d)}"


def wait_with_rusage(proc):
    """Waits for proc; returns its rusage (CPU times, peak RSS in KiB)."""
    _, status, ru = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    return ru


def run_simulate(simulate, params, work, label, keep=False):
    """One simulate run writing work/RUN.h5 (removed afterwards unless keep): its JSON summary
    with the CPU seconds and peak RSS of the process."""
    os.makedirs(work, exist_ok=True)
    out_h5 = os.path.join(work, "RUN.h5")
    with open(os.path.join(work, "stdout"), "w") as so, open(os.path.join(work, "stderr"), "w") as se:
        t_spawn = time.perf_counter()
        proc = subprocess.Popen([simulate, "--quiet", "--params", params, "--out", out_h5],
                                stdout=so, stderr=se, stdin=subprocess.DEVNULL)
        ru = wait_with_rusage(proc)
        process_wall = time.perf_counter() - t_spawn
    if proc.returncode != 0:
        err = open(os.path.join(work, "stderr")).read().strip()
        die(f"{label}: {simulate} --params {params} failed (exit {proc.returncode}): {err[-2000:]}")
    lines = open(os.path.join(work, "stdout")).read().splitlines()
    try:
        s = json.loads(lines[-1])
    except (IndexError, ValueError):
        die(f"{label}: {simulate} printed no JSON summary")
    if not keep:
        for f in (out_h5, out_h5 + ".ckpt"):
            if os.path.exists(f):
                os.remove(f)
    collisions = s["collisions_pair"] + s.get("collisions_floor", 0)
    return {
        "rate": collisions / s["wall_s"],
        "pair_rate": s["collisions_pair"] / s["wall_s"],
        "events_per_s": s["events_per_s"],
        "events": s["events"],
        "collisions": collisions,
        "wall_s": s["wall_s"],
        "cpu_s": ru.ru_utime + ru.ru_stime,
        "process_wall_s": process_wall,
        "rss_kib": ru.ru_maxrss,
        "t_end": s.get("t_end"),
        "Z": s.get("Z"),
        "Z_err": s.get("Z_err"),
        "energy_balance_rel_err": s.get("energy_balance_rel_err"),
        "engine_bytes_per_particle": s.get("engine_bytes_per_particle"),
        "h5": out_h5,
    }


def write_fcc_sph(path, n, phi):
    """The peer's init.sph: the FCC lattice of its fcc() (N = 4 k^3), radius 0.5, cubic box."""
    k = round((n / 4) ** (1 / 3))
    if 4 * k**3 != n:
        die(f"N = {n} is not 4 k^3")
    side = (n * math.pi / (6 * phi)) ** (1 / 3)
    a = side / k
    basis = ((0.25, 0.25, 0.25), (0.75, 0.75, 0.25), (0.75, 0.25, 0.75), (0.25, 0.75, 0.75))
    with open(path, "w") as f:
        f.write(f"{n}\n{side:.15g} {side:.15g} {side:.15g}\n")
        for i in range(k):
            for j in range(k):
                for m in range(k):
                    for bx, by, bz in basis:
                        f.write(f"a {(i + bx) * a:.15g} {(j + by) * a:.15g} {(m + bz) * a:.15g} 0.5\n")
    return side


LINE = re.compile(r"Simtime: ([-+.\deE]+), Collisions: (\d+), Press: ([-+.\deE]+), T: ([-+.\deE]+)")


def run_edmd(binary, case, work, label):
    """One peer run in `work` (init.sph there), timed from its output lines as they appear.

    It runs on a pseudo-terminal so that its stdout is line-buffered; every line is time-stamped
    when read. The run stops at the line t = case t_end (SIGTERM) or when the program ends."""
    t_end, t_eq, n_dens = case["t_end"], case["t_eq"], case["n_dens"]
    master, slave = pty.openpty()
    t_spawn = time.perf_counter()
    proc = subprocess.Popen([binary], cwd=work, stdin=subprocess.DEVNULL, stdout=slave,
                            stderr=slave, close_fds=True)
    os.close(slave)
    buf, text, t_start, rows, stopped = b"", [], None, [], False
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the program ended and the terminal closed
            chunk = b""
        now = time.perf_counter()
        if not chunk:
            break
        buf += chunk
        *lines, buf = buf.split(b"\n")
        for raw in lines:
            line = raw.decode(errors="replace").rstrip("\r")
            text.append(line)
            if t_start is None and line.strip() == "Starting":
                t_start = now
            m = LINE.match(line)
            if m and not stopped:
                rows.append((float(m.group(1)), int(m.group(2)), float(m.group(3)), now))
                if rows[-1][0] >= t_end - 1e-9:
                    proc.send_signal(signal.SIGTERM)
                    stopped = True
    os.close(master)
    ru = wait_with_rusage(proc)
    t_exit = time.perf_counter()
    tail = "\n".join(text[-15:])
    if not stopped and proc.returncode != 0:
        die(f"{label}: {binary} failed (exit {proc.returncode}) in {work}:\n{tail}")
    if t_start is None or len(rows) < 2:
        die(f"{label}: {binary} printed no 'Starting' and 'Simtime:' lines:\n{tail}")
    if any("Too many neighbors" in line for line in text):
        die(f"{label}: {binary}: too many neighbours (its MAXNEIGH):\n{tail}")
    t_last, coll, _, t_wall = rows[-1]
    z = [p / n_dens for (t0, _, _, _), (t1, _, p, _) in zip(rows, rows[1:]) if t0 >= t_eq - 1e-9]
    z_err = math.sqrt(statistics.variance(z) / len(z)) if len(z) > 1 else float("nan")
    wall = t_wall - t_start
    return {
        "rate": coll / wall,
        "pair_rate": coll / wall,
        "events_per_s": None,
        "events": None,
        "collisions": coll,
        "wall_s": wall,
        "cpu_s": ru.ru_utime + ru.ru_stime,
        "process_wall_s": t_exit - t_spawn,
        "rss_kib": ru.ru_maxrss,
        "t_end": t_last,
        "Z": statistics.mean(z) if z else float("nan"),
        "Z_err": z_err,
        "energy_balance_rel_err": None,
    }


def scan_peers(programs, n, t_meas, work):
    """The peer's programs on one box of the cost-per-event scan (the same FCC lattice, N and
    phi as ours, to t = t_meas or the program's compiled maxtime): {program name: result}."""
    out = {}
    for p in programs:
        if p["kind"] != "edmd":
            continue
        pdir = os.path.join(work, p["name"].replace(" ", "_"))
        os.makedirs(pdir)
        side = write_fcc_sph(os.path.join(pdir, "init.sph"), n, SCAN_PHI)
        case = {"t_end": t_meas, "t_eq": 0, "n_dens": n / side**3}
        out[p["name"]] = run_edmd(p["path"], case, pdir, f"scan N = {n}, {p['name']}")
        progress(f"scan N = {n}, {p['name']}: {out[p['name']]['rate']:.4g} collisions/s")
    return out


def scale_one(bindir, family, study, out):
    """RUN.json of the single family/d/seed of a one-diameter study (scale)."""
    res = subprocess.run([os.path.join(bindir, "scale"), "--reference",
                          f"params/reference/{family}.json", "--study", study, "--out", out],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if res.returncode != 0:
        die(f"scale {family} {study}: {res.stderr.strip()}")
    d = json.load(open(study))["families"][family]["diameters"][0]
    return os.path.join(out, family, tag(d), "seed1", "RUN.json")


def set_start(run_json, fields):
    """Makes RUN.json start from the coarse-grained profile FIELDS.h5 (a relative path)."""
    j = json.load(open(run_json))
    j["start"] = {"profile": os.path.relpath(fields, os.path.dirname(run_json))}
    json.dump(j, open(run_json, "w"), indent=2)


def study_file(path, d, settings):
    """A one-diameter study for both families: params/bench/leidenfrost_d1_8.json with d and
    the run settings replaced."""
    s = json.load(open("params/bench/leidenfrost_d1_8.json"))
    s["name"] = "bench"
    for fam in s["families"]:
        s["families"][fam] = {"diameters": [d]}
    s["run"].update(settings)
    s["lfo_segment"] = min(s["lfo_segment"], s["run"]["t_meas"])
    json.dump(s, open(path, "w"), indent=2)
    return path


def progress(msg):
    print(f"bench: {msg}", file=sys.stderr, flush=True)


def prepare_leidenfrost(bindir, work):
    """Untimed near-steady starts with our build; returns {(family, d): FIELDS.h5}."""
    fields_of = {}
    for fam in FAMILIES:
        fields = None
        for d in (0.125, 0.0625):
            pdir = os.path.join(work, "prep", fam, tag(d))
            os.makedirs(pdir)
            study = study_file(os.path.join(pdir, "study.json"), d, {**PREP[d], **PREP_SAMPLING})
            run = scale_one(bindir, fam, study, pdir)
            if fields:
                set_start(run, fields)
            s = run_simulate(os.path.join(bindir, "simulate"), run, os.path.dirname(run),
                             f"preparation {fam} {tag(d)}", keep=True)
            fields = os.path.join(pdir, "FIELDS.h5")
            res = subprocess.run([os.path.join(bindir, "coarsegrain"), "--out", fields, s["h5"]],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if res.returncode != 0:
                die(f"coarsegrain of the preparation {fam} {tag(d)}: {res.stderr.strip()[-2000:]}")
            os.remove(s["h5"])
            fields_of[(fam, d)] = fields
            progress(f"prepared {fam} {tag(d)}: t = 0..{s['t_end']:g}, {s['events']} events, "
                     f"{s['wall_s']:.1f} s")
    return fields_of


def timed_leidenfrost_run(bindir, work, fam, d, fields):
    """RUN.json of the timed window of (fam, d), starting from the profile FIELDS.h5."""
    tdir = os.path.join(work, "timed", fam, tag(d))
    os.makedirs(tdir)
    w = WINDOWS[(fam, d)]
    study = study_file(os.path.join(tdir, "study.json"), d,
                       {"t_eq": 0, "t_meas": w, "dt_block": w / 2})
    run = scale_one(bindir, fam, study, tdir)
    set_start(run, fields)
    return run, w


def fmt(x, spec):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def git(*args):
    res = subprocess.run(["git", *args], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    return res.stdout.strip() if res.returncode == 0 else ""


def binary_version(simulate):
    """The code version a build records (BUILD/generated/code_version.txt beside BUILD/bin)."""
    f = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(simulate))), "generated",
                     "code_version.txt")
    return open(f).read().strip() if os.path.exists(f) else "unknown"


def cpu_model():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown CPU"


def loadavg():
    return " ".join(open("/proc/loadavg").read().split()[:3])


def peer_scan_table(scan, peer_scan):
    """Collisions per second against N, ours beside each peer program (one run each): how much
    each program's cost per collision grows from the smallest N of the scan."""
    names = ["ours"] + sorted({name for runs in peer_scan.values() for name in runs})
    rate = {n: {"ours": x["rate"], **{k: v["rate"] for k, v in peer_scan[n].items()}}
            for n, _, x in scan}
    n0 = scan[0][0]
    out = ["", "Collisions per second against N, ours beside the peer (the same boxes; the peer "
           "runs to t_meas or to its compiled maxtime); in brackets the cost per collision "
           f"relative to the same program at N = {n0}:", "",
           "| N | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for n, _, _ in scan:
        cells = [f"{rate[n][k]:.0f} [{rate[n0][k] / rate[n][k]:.2f}]" if k in rate[n] else "-"
                 for k in names]
        out.append(f"| {n} | " + " | ".join(cells) + " |")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True, help="our build's bin folder (simulate, scale, coarsegrain)")
    ap.add_argument("--out", required=True, help="the report (markdown)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--baseline", help="simulate of the baseline build")
    ap.add_argument("--baseline-rev", default="", help="the revision it was built from (for the report)")
    ap.add_argument("--peer-edmd", help="EDMD folder holding Cell/md and Single/md")
    ap.add_argument("--command", default="make bench", help="the command line, for the report")
    a = ap.parse_args()
    if a.rounds < 1:
        die(f"ROUNDS must be at least 1 (got {a.rounds})")

    for b in ("simulate", "scale", "coarsegrain"):
        f = os.path.join(a.bin, b)
        if not os.access(f, os.X_OK):
            die(f"no executable {f} (build first: make build)")
    programs = [{"name": "ours", "kind": "simulate", "path": os.path.join(a.bin, "simulate")}]
    if a.baseline:
        if not os.access(a.baseline, os.X_OK):
            die(f"no executable baseline simulate {a.baseline}")
        programs.append({"name": "baseline", "kind": "simulate", "path": a.baseline})
    if a.peer_edmd:
        for prog in ("Cell", "Single", "Multi"):
            f = os.path.join(a.peer_edmd, prog, "md")
            if prog == "Multi" and not os.path.exists(f):
                continue  # optional
            if not os.access(f, os.X_OK):
                die(f"no executable {f}: PEER_EDMD must be an EDMD folder with Cell/md and "
                    f"Single/md built (e.g. cd Cell && gcc -O3 mdCell.c -o md -lm)")
            programs.append({"name": f"EDMD {prog}", "kind": "edmd", "path": os.path.abspath(f)})

    load_start = loadavg()
    t_bench = time.perf_counter()
    work = tempfile.mkdtemp(prefix="bench.")
    try:
        # Cases: box (every program), then the Leidenfrost windows (our engine's builds).
        cases = []
        for phi, params in BOX_CASES:
            j = json.load(open(params))
            n, side = j["system"]["N"], j["system"]["L"]
            case = {"name": f"box, phi = {phi}, N = {n}", "kind": "box", "params": params,
                    "t_eq": j["run"]["t_eq"], "t_end": j["run"]["t_eq"] + j["run"]["t_meas"],
                    "n_dens": n / side**3, "programs": programs, "id": f"box{phi}"}
            if a.peer_edmd:
                pdir = os.path.join(work, "peer", case["id"])
                os.makedirs(pdir)
                peer_side = write_fcc_sph(os.path.join(pdir, "init.sph"), n, float(phi))
                if abs(peer_side - side) > 1e-9 * side:
                    die(f"{params}: L = {side} is not the side of N = {n} at phi = {phi}")
                case["peer_dir"] = pdir
            cases.append(case)
        progress("preparing the near-steady Leidenfrost starts (untimed, our build)")
        fields_of = prepare_leidenfrost(a.bin, work)
        engines = [p for p in programs if p["kind"] == "simulate"]
        for fam in FAMILIES:
            for d in (0.125, 0.0625):
                run, w = timed_leidenfrost_run(a.bin, work, fam, d, fields_of[(fam, d)])
                cases.append({"name": f"Leidenfrost {fam} S_1/{round(1 / d)}, t = 0..{w:g} from "
                                      f"its near-steady profile", "kind": "leidenfrost",
                              "params": run, "programs": engines, "id": f"{fam}_{tag(d)}"})

        results = {c["id"]: {p["name"]: [] for p in c["programs"]} for c in cases}
        for r in range(a.rounds):
            for c in cases:
                order = c["programs"] if r % 2 == 0 else c["programs"][::-1]
                for p in order:
                    rdir = os.path.join(work, "runs", c["id"], f"{p['name'].replace(' ', '_')}.{r}")
                    os.makedirs(rdir)
                    label = f"round {r + 1}/{a.rounds}, {c['name']}, {p['name']}"
                    if p["kind"] == "simulate":
                        res = run_simulate(p["path"], c["params"], rdir, label)
                    else:
                        os.symlink(os.path.join(c["peer_dir"], "init.sph"), os.path.join(rdir, "init.sph"))
                        res = run_edmd(p["path"], c, rdir, label)
                    results[c["id"]][p["name"]].append(res)
                    progress(f"{label}: {res['rate']:.4g} collisions/s, {res['wall_s']:.1f} s")
                    shutil.rmtree(rdir)

        # Cost per event against N (box, phi = 0.30, FCC start N = 4 k^3, about 9 events per
        # particle and time unit: t_meas ~ 2.5e5 / N, at least 1, for 2-9 million events per run;
        # the tick stays 1, as in the studies: every tick re-predicts all N), our build only.
        scan, peer_scan = [], {}
        for k in SCAN_K:
            n = 4 * k**3
            tm = max(1, round(2.5e5 / n))
            j = json.load(open("params/bench/box_phi030.json"))
            j["system"]["N"] = n
            j["system"]["L"] = (n * math.pi / 6 / SCAN_PHI) ** (1 / 3)
            j["run"].update(t_eq=0, t_meas=tm, dt_ts=0.5, dt_prof=0.5, dt_block=1)
            j["provenance"]["purpose"] = "make bench: cost per event against N"
            sdir = os.path.join(work, "scan", str(n))
            os.makedirs(sdir)
            pfile = os.path.join(sdir, "params.json")
            json.dump(j, open(pfile, "w"), indent=2)
            res = run_simulate(programs[0]["path"], pfile, sdir, f"scan N = {n}")
            scan.append((n, tm, res))
            progress(f"scan N = {n}: {res['events_per_s']:.4g} events/s, {res['wall_s']:.1f} s")
            peer_scan[n] = scan_peers(programs, n, tm, sdir)
    finally:
        shutil.rmtree(work, ignore_errors=True)

    # The report.
    names = [p["name"] for p in programs]
    out = ["# Benchmark (make bench)", ""]
    out.append(f"Machine: {os.cpu_count()} cores, {cpu_model()}; load average (1, 5, 15 min) "
               f"before start: {load_start}, at the end: {loadavg()}.")
    out.append(f"Code version: {git('describe', '--always', '--dirty') or 'unknown'} (ours: build "
               f"{binary_version(programs[0]['path'])}"
               + (f"; baseline: {a.baseline_rev}, build {binary_version(a.baseline)}" if a.baseline else "")
               + f"). Date: {time.strftime('%Y-%m-%dT%H:%MZ', time.gmtime())}. "
               f"Bench wall time {time.perf_counter() - t_bench:.0f} s.")
    out.append(f"Command: `{a.command}`; {a.rounds} round(s), one program at a time, single thread.")
    if a.peer_edmd:
        peer_rev = git("-C", a.peer_edmd, "describe", "--always", "--dirty") or "not a git checkout"
        out.append(f"Peer: EDMD (F. Smallenburg, github.com/FSmallenburg/EDMD; {peer_rev}) Cell/md (cell list), "
                   "Single/md (neighbour list, one event per particle; its source turns its thermostat "
                   "on) and Multi/md (neighbour list) when built, from the same FCC lattice; it counts "
                   "collisions only (events/s '-'), is timed from its 'Starting' line and runs to t = 12 "
                   "or to its compiled maxtime (Cell, Multi: 10; see the runs table).")
    out += ["",
            "Rates are collisions per second of wall time (pair + floor), the median over the rounds; "
            "a ratio is ours/program of the same round, the median of those paired ratios "
            "[min, max].", ""]
    out.append("| case | program | collisions/s | events/s | ratio ours/program [min, max] | physics check | wall s |")
    out.append("|---|---|---|---|---|---|---|")
    for c in cases:
        res = results[c["id"]]
        ours = res["ours"]
        for p in c["programs"]:
            rs = res[p["name"]]
            if p["name"] == "ours":
                ratio = "-"
            else:
                q = [o["rate"] / x["rate"] for o, x in zip(ours, rs)]
                ratio = f"{statistics.median(q):.3f} [{min(q):.3f}, {max(q):.3f}]"
            last = rs[-1]
            if c["kind"] == "box":
                check = f"Z = {fmt(last['Z'], '.4f')} +- {fmt(last['Z_err'], '.4f')}"
            else:
                check = f"energy balance {fmt(last['energy_balance_rel_err'], '.2g')}"
            out.append(f"| {c['name']} | {p['name']} | {fmt(median([x['rate'] for x in rs]), '.0f')} | "
                       f"{fmt(median([x['events_per_s'] for x in rs]), '.0f')} | {ratio} | {check} | "
                       f"{fmt(median([x['wall_s'] for x in rs]), '.2f')} |")
    shared = [x for c in cases for rs in results[c["id"]].values() for x in rs
              if x["cpu_s"] < 0.9 * x["process_wall_s"]]
    if shared:
        out += ["", f"**{len(shared)} of {sum(len(rs) for c in cases for rs in results[c['id']].values())} "
                "timed runs had less than 90% of a CPU (CPU share below): the machine was shared and "
                "their rates are low.**"]
    out += ["", "Every run (wall s is the timed part; CPU share = CPU time / wall time of the whole "
            "process, set-up included):", "",
            "| case | round | program | collisions/s | events/s | collisions | simulated t | wall s | CPU share |",
            "|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        for r in range(a.rounds):
            order = c["programs"] if r % 2 == 0 else c["programs"][::-1]
            for p in order:
                x = results[c["id"]][p["name"]][r]
                out.append(f"| {c['name']} | {r + 1} | {p['name']} | {x['rate']:.0f} | "
                           f"{fmt(x['events_per_s'], '.0f')} | {x['collisions']} | {fmt(x['t_end'], 'g')} | "
                           f"{x['wall_s']:.2f} | {x['cpu_s'] / x['process_wall_s']:.0%} |")
    out += ["", "Cost per event against N (ours): elastic box, phi = 0.30, FCC start, t_meas ~ 2.5e5 / N; "
            "peak RSS is the max resident set of the whole process (small N is dominated by the "
            "program itself); engine bytes per particle as simulate reports it ('-': not reported).",
            "", "| N | t_meas | events/s | ns per event | peak RSS bytes per particle | engine bytes per particle | wall s |",
            "|---|---|---|---|---|---|---|"]
    for n, tm, x in scan:
        out.append(f"| {n} | {tm} | {x['events_per_s']:.0f} | {1e9 * x['wall_s'] / x['events']:.0f} | "
                   f"{x['rss_kib'] * 1024 / n:.0f} | {fmt(x['engine_bytes_per_particle'], '.0f')} | "
                   f"{x['wall_s']:.2f} |")
    if any(peer_scan.values()):
        out += peer_scan_table(scan, peer_scan)
    text = "\n".join(out) + "\n"
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, a.out)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
