#!/usr/bin/python3
"""Run one S_d of our pipeline (a RUN.json written by the scale stage) in LAMMPS granular and
write the result as a RUN.h5 that our coarsegrain and lfo stages read unchanged: our code side
by side with what a user would otherwise run.

  lmp_run.py --run RUN.json --out RUN.h5 --lmp /usr/bin/lmp [--tc1 1e-3] [--steps-per-contact 25]
  lmp_run.py --ours BIN/simulate --run RUN.json --out RUN.h5     (our simulate, timed the same way)

Model (the same system as our hard spheres, soft instead):
- pair_style gran/hooke: linear spring-dashpot, normal force k_n delta - m_eff gamma_n v_n, no
  tangential force (k_t = 0, x_mu = 0); fix nve/sphere; gravity g along -z; periodic in x, y.
- Contact duration t_c = tc1 * d (t_c scales with d like our TC model's) and restitution e = r:
  gamma_n = -2 ln(e) / t_c, k_n = m_eff (pi^2 / t_c^2 + gamma_n^2 / 4), m_eff = m / 2 for a pair.
- Floor: fix wall/gran hooke with the same t_c and e = r_wall (m_eff = m: k_wall = m (pi^2/t_c^2 +
  gamma_w^2/4), gamma_w = -2 ln(r_wall)/t_c), zplane, wiggle z A 2pi/omega. LAMMPS's wiggle puts
  the plane at lo + A - A cos(omega (step - step_fix) dt) with velocity A omega sin(...); with
  lo = -A that is -A cos(omega (t - t_fix)), which equals ours, A sin(omega t + phase), when
  t_fix = -(phase + pi/2)/omega (mod 2 pi/omega). The fix is defined at step N0 (reset_timestep)
  and the clock reset to 0, so t_fix = N0 dt: the phase is matched up to dt/2 (reported).
- Time step dt = dt_ts / M with M = ceil(steps_per_contact dt_ts / t_c): at least
  steps_per_contact steps per contact, and every sampling time is a whole number of steps.
- Initial state: a simple square lattice column (spacing 1.25 d) above the floor's highest point,
  Maxwellian velocities at T0 with zero lateral mean, from numpy's generator seeded with the run's
  seed. It is not our simulate's start; both discard t_eq.

Observables written to the RUN.h5 (the layout of ARCHITECTURE.md, so that coarsegrain and lfo read
it as they read ours):
- every dt_ts: z_cm, kinetic energy, potential energy M g z_cm, the floor work W(t) (the time
  integral of sum_i F_wall,i . v_i, from fix wall/gran's per-atom contact forces, sampled every
  --power-stride steps, a few samples per contact) and the pair dissipation D(t) = W(t) - [K + U](t) + [K + U](0): LAMMPS does not report
  the energy its dashpots remove, so D comes from the energy balance (the elastic energy stored
  in springs at the sampling instant is neglected; it does not accumulate). I_d = J_in is
  therefore an identity here up to the drift of K + U, not a check;
- every dt_prof (at t_eq + (k + 1/2) dt_prof, like ours): the profile sums of core::ProfileSampler
  (exact sphere-slab volumes, volume-weighted velocity moments, centre mass and kinetic flux per
  slab) in blocks of dt_block. The collisional momentum flux is not available from LAMMPS's
  dumps; it is written as zeros, so coarsegrain's hydrostatic check does not apply to these runs;
- snapshots every dt_snap from t_eq and the final state.
The summary (stdout, one JSON line, and OUT.json beside RUN.h5) has the wall and CPU time, steps,
t_c, dt, k_n, gamma_n, the phase error, the largest pair and floor overlaps seen at the samples.
"""
import argparse
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import time

import h5py
import numpy as np


def fail(msg, code=2):
    print("lmp_run.py: " + msg, file=sys.stderr)
    sys.exit(code)


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def load_run(path):
    with open(path) as f:
        text = f.read()
    j = json.loads(text)
    if j.get("scene") != "leidenfrost":
        fail(path + ": scene must be leidenfrost")
    s, r = j["system"], j["run"]
    if s["floor"].get("kind") == "thermal":
        fail(path + ": system.floor.kind: thermal is not modelled by the LAMMPS cross-check "
             "(its fix wall/gran drives a vibrating wall only); use a vibrating floor")
    p = dict(N=int(s["N"]), d=float(s["d"]), l=float(s["l"]), r=float(s["r"]),
             r_wall=float(s.get("r_wall", s["r"])), g=float(s["g"]),
             A=float(s["floor"]["A"]), omega=float(s["floor"]["omega"]),
             phase=float(s["floor"].get("phase", 0.0)), seed=int(r["seed"]), T0=float(r["T0"]),
             t_eq=float(r["t_eq"]), t_meas=float(r["t_meas"]), dt_ts=float(r["dt_ts"]),
             dt_prof=float(r["dt_prof"]), dt_snap=float(r.get("dt_snap", 0.0)), dz=float(r["dz"]),
             dt_block=float(r.get("dt_block", 5.0)), z_top=float(r["z_top"]))
    return text, j, p


def whole(x, unit, what):
    n = round(x / unit)
    if n < 0 or abs(n * unit - x) > 1e-9 * max(1.0, abs(x)):
        fail(f"{what} = {x} is not a whole number of {unit}")
    return int(n)


# ------------------------------------------------------------------------------------------------
# Sphere-slab volumes (docs/PHYSICS.md section 4), vectorised over particles; the same formula as
# core/slab_volume.h: V = pi (u_b - u_a) (R^2 - (u_a^2 + u_a u_b + u_b^2)/3), u clipped to [-R, R].
class Profiles:
    def __init__(self, d, mass, dz, z_lo, z_top):
        self.d, self.mass, self.dz, self.z_lo = d, mass, dz, z_lo
        self.K = int(math.ceil((z_top - z_lo) / dz * (1 - 1e-9)))
        self.span = int(math.ceil(d / dz)) + 2
        self.blocks = []
        self.above = 0
        self.reset()

    def reset(self):
        K = self.K
        self.vol = np.zeros(K)
        self.vv = np.zeros((K, 3))
        self.v2 = np.zeros(K)
        self.cm = np.zeros(K)
        self.kf = np.zeros(K)
        self.samples = 0

    def add(self, z, v):
        R = 0.5 * self.d
        K, dz, z_lo = self.K, self.dz, self.z_lo
        k0 = np.floor((z - R - z_lo) / dz).astype(np.int64)
        ks = k0[:, None] + np.arange(self.span)[None, :]
        ua = np.clip(z_lo + ks * dz - z[:, None], -R, R)
        ub = np.clip(z_lo + (ks + 1) * dz - z[:, None], -R, R)
        V = math.pi * (ub - ua) * (R * R - (ua * ua + ua * ub + ub * ub) / 3.0)
        ok = (ks >= 0) & (ks < K) & (V > 0)
        kk, VV = ks[ok], V[ok]
        rows = np.nonzero(ok)[0]
        vr = v[rows]
        self.vol += np.bincount(kk, VV, K)
        for c in range(3):
            self.vv[:, c] += np.bincount(kk, VV * vr[:, c], K)
        self.v2 += np.bincount(kk, VV * (vr * vr).sum(1), K)
        kc = np.floor((z - z_lo) / dz).astype(np.int64)
        kc[kc < 0] = 0
        top = kc >= K
        self.above += int(top.sum())
        kc, vz = kc[~top], v[~top, 2]
        self.cm += np.bincount(kc, np.full(kc.size, self.mass), K)
        self.kf += np.bincount(kc, self.mass * vz * vz, K)
        self.samples += 1

    def close(self, t0, duration):
        self.blocks.append((t0, duration, self.samples, self.vol, self.vv, self.v2, self.cm,
                            self.kf))
        self.reset()


# ------------------------------------------------------------------------------------------------
def lattice(p, rng):
    N, d, l = p["N"], p["d"], p["l"]
    n = max(1, int(math.floor(l / (1.25 * d) + 1e-9)))
    s = l / n
    if s < d * 1.01:
        fail("base too small for the lattice start")
    per = n * n
    dzl = 1.25 * d
    z0 = p["A"] + 0.5 * d + 0.25 * d
    pos = np.zeros((N, 3))
    for i in range(N):
        layer, k = divmod(i, per)
        a, b = divmod(k, n)
        pos[i] = ((a + 0.5) * s, (b + 0.5) * s, z0 + layer * dzl)
    vel = rng.normal(0.0, math.sqrt(p["T0"]), (N, 3))
    vel[:, 0] -= vel[:, 0].mean()
    vel[:, 1] -= vel[:, 1].mean()
    return pos, vel


def write_data(path, p, pos, vel):
    d, l = p["d"], p["l"]
    rho = 6.0 / math.pi
    zlo = -p["A"] - 1.0 * d
    zhi = max(p["z_top"], pos[:, 2].max() + d)
    with open(path, "w") as f:
        f.write("LAMMPS data file, tools/lammps/lmp_run.py\n\n")
        f.write(f"{p['N']} atoms\n1 atom types\n\n")
        f.write(f"0 {l:.17g} xlo xhi\n0 {l:.17g} ylo yhi\n{zlo:.17g} {zhi:.17g} zlo zhi\n\n")
        f.write("Atoms # sphere\n\n")
        for i in range(p["N"]):
            x, y, z = pos[i]
            f.write(f"{i+1} 1 {d:.17g} {rho:.17g} {x:.17g} {y:.17g} {z:.17g}\n")
        f.write("\nVelocities\n\n")
        for i in range(p["N"]):
            vx, vy, vz = vel[i]
            f.write(f"{i+1} {vx:.17g} {vy:.17g} {vz:.17g} 0 0 0\n")


def contact_params(p, tc1, spc):
    d = p["d"]
    m = d ** 3
    tc = tc1 * d
    gam = -2.0 * math.log(p["r"]) / tc
    kn = 0.5 * m * (math.pi ** 2 / tc ** 2 + gam ** 2 / 4.0)
    gam_w = -2.0 * math.log(p["r_wall"]) / tc
    kn_w = m * (math.pi ** 2 / tc ** 2 + gam_w ** 2 / 4.0)
    M = int(math.ceil(spc * p["dt_ts"] / tc - 1e-9))
    dt = p["dt_ts"] / M
    period = 2 * math.pi / p["omega"]
    # fix defined at step N0, clock reset to 0: wall = -A cos(omega (t - N0 dt)) = A sin(omega t +
    # phase) needs N0 dt = -(phase + pi/2)/omega mod period
    t_fix = (-(p["phase"] + 0.5 * math.pi) / p["omega"]) % period
    N0 = int(round(t_fix / dt))
    phase_err = ((-p["omega"] * N0 * dt - 0.5 * math.pi - p["phase"] + math.pi) % (2 * math.pi)) - math.pi
    return dict(m=m, t_c=tc, gamma_n=gam, k_n=kn, gamma_wall=gam_w, k_wall=kn_w, M=M, dt=dt,
                period=period, N0=N0, phase_error=phase_err)


def system_lines(p, c, data):
    """The system both inputs share: box, particles from `data`, contacts, gravity, integrator."""
    return f"""units lj
atom_style sphere
dimension 3
boundary p p fm
atom_modify map array
read_data {data}
comm_modify vel yes
neighbor {0.3 * p['d']:.10g} bin
neigh_modify delay 0 every 1 check yes
pair_style gran/hooke {c['k_n']:.17g} 0 {c['gamma_n']:.17g} 0 0 0
pair_coeff * *
fix grav all gravity {p['g']:.17g} vector 0 0 -1
fix integ all nve/sphere
timestep {c['dt']:.17g}
"""


def lammps_input(p, c, n_eq, n_meas, n_half):
    M, S = c["M"], c["S"]
    return f"""# generated by tools/lammps/lmp_run.py
{system_lines(p, c, "data.lmp")}reset_timestep {c['N0']}
fix w all wall/gran hooke {c['k_wall']:.17g} 0 {c['gamma_wall']:.17g} 0 0 0 zplane {-p['A']:.17g} NULL wiggle z {p['A']:.17g} {c['period']:.17g} contacts
reset_timestep 0
compute ke all ke
variable zcm equal xcm(all,z)
variable pe equal mass(all)*xcm(all,z)*{p['g']:.17g}
variable pw atom f_w[4]*vz
compute pw all reduce sum v_pw
variable zw atom f_w[1]*(f_w[7]+1000)-1000
compute zw all reduce max v_zw
variable ow atom f_w[1]*(f_w[8]-(z-f_w[7]))
compute ow all reduce max v_ow
compute pl all pair/local dist
compute dmin all reduce min c_pl
fix tsi all ave/time {M} 1 {M} v_zcm c_ke v_pe c_zw c_ow c_dmin file ts_inst.txt format " %.12g"
fix tsp all ave/time {S} {M // S} {M} c_pw file ts_pw.txt format " %.12g"
thermo_style custom step time atoms ke c_ow c_dmin
thermo {M * 1000}
run {n_eq}
dump dp all custom {n_half} dump.txt id x y z vx vy vz
dump_modify dp sort id format float %.10g
run {n_meas}
write_data final.lmp nocoeff
"""


def bare_input(p, c, n_steps):
    """The same system with nothing measured: what a user's plain run costs."""
    return f"""# generated by tools/lammps/lmp_run.py (bare timing run from the final state)
{system_lines(p, c, "final.lmp")}fix w all wall/gran hooke {c['k_wall']:.17g} 0 {c['gamma_wall']:.17g} 0 0 0 zplane {-p['A']:.17g} NULL wiggle z {p['A']:.17g} {c['period']:.17g}
thermo_style custom step time atoms ke
thermo {n_steps}
run {n_steps}
"""


def read_aves(path, ncol):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            a = line.split()
            if len(a) == ncol + 1:
                rows.append([float(x) for x in a])
    return np.array(rows)


def read_dump(path, N):
    """Yields (step, array [N, 7]) per frame of a LAMMPS custom dump (id x y z vx vy vz)."""
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            for _ in range(4):
                f.readline()
            f.readline()  # ITEM: ATOMS ...
            block = np.loadtxt([f.readline() for _ in range(n)], ndmin=2)
            if n != N:
                fail(f"{path}: frame at step {step} has {n} atoms, expected {N} (atoms lost)", 1)
            yield step, block


def fixed(v):
    """A string (or an array of them) as fixed-length bytes: h5py writes Python strings as
    variable-length strings, which our readers refuse (they live in HDF5's unchecksummed
    global heap, docs/RELIABILITY.md)."""
    if isinstance(v, bytes):
        return np.bytes_(v)
    if isinstance(v, str):
        return np.bytes_(v.encode())
    a = np.asarray(v)
    if a.dtype.kind in "OUS":
        return np.array([x.encode() if isinstance(x, str) else bytes(x) for x in a.flat]).reshape(a.shape)
    return v


def fix_string_attrs(f):
    """Rewrites every variable-length string attribute of file f as fixed-length."""
    objects = [f]
    f.visit(lambda name: objects.append(f[name]))
    for o in objects:
        for k in list(o.attrs):
            t = o.attrs.get_id(k).dtype
            info = h5py.check_string_dtype(t)
            if info is not None and info.length is None:
                o.attrs[k] = fixed(o.attrs[k])


def h5_write(out, text, p, c, ts, prof, snaps, wall_s, version):
    tmp = out + ".tmp"
    with h5py.File(tmp, "w", libver="latest") as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1], dtype=np.int64)
        f.create_group("h5md/author").attrs["name"] = fixed("granular-leidenfrost tools/lammps")
        cr = f.create_group("h5md/creator")
        cr.attrs["name"] = fixed("LAMMPS via tools/lammps/lmp_run.py")
        cr.attrs["version"] = fixed(version)
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = np.int64(3)
        box.attrs["boundary"] = fixed(np.array(["periodic", "periodic", "none"]))
        T = len(snaps)
        st = np.array([s[0] for s in snaps], dtype=np.int64)
        tt = np.array([s[1] for s in snaps], dtype=np.float64)
        edges = np.tile([p["l"], p["l"], p["z_top"]], (T, 1))  # a cuboid: H5MD's vector form
        for name, val in (("position", np.array([s[2] for s in snaps])),
                          ("velocity", np.array([s[3] for s in snaps])), ("box/edges", edges)):
            g = f.create_group("particles/all/" + name) if name != "box/edges" else box.create_group("edges")
            # one step and time, position's, hard-linked into the others (H5MD)
            g["step"] = st if name == "position" else f["particles/all/position/step"]
            g["time"] = tt if name == "position" else f["particles/all/position/time"]
            g["value"] = val
        for name, val in ts["values"].items():
            g = f.create_group("observables/" + name)
            g.create_dataset("step", data=ts["step"], compression="gzip")
            g.create_dataset("time", data=ts["time"], compression="gzip")
            g.create_dataset("value", data=val, compression="gzip")
        pr = f.create_group("profiles")
        pr.attrs["z_lo"] = np.float64(prof.z_lo)
        pr.attrs["dz"] = np.float64(prof.dz)
        pr.attrs["n_slabs"] = np.int64(prof.K)
        pr.attrs["samples_above_top"] = np.int64(prof.above)
        B = prof.blocks
        pr["block_t0"] = np.array([b[0] for b in B], dtype=np.float64)
        pr["block_duration"] = np.array([b[1] for b in B], dtype=np.float64)
        pr["block_samples"] = np.array([b[2] for b in B], dtype=np.int64)
        for name, i in (("volume", 3), ("volume_v", 4), ("volume_v2", 5), ("centre_mass", 6),
                        ("kinetic_flux", 7)):
            pr.create_dataset(name, data=np.array([b[i] for b in B]), compression="gzip")
        pr.create_dataset("collision_flux", data=np.zeros((len(B), prof.K)), compression="gzip")
        a = f.attrs
        a["run_json"] = fixed(text)
        a["scene"] = fixed("leidenfrost")
        a["seed"] = np.uint64(p["seed"])
        a["code_version"] = fixed(version)
        a["N"] = np.int64(p["N"])
        for k, v in (("d", p["d"]), ("l", p["l"]), ("L", 0.0), ("z_top", p["z_top"]),
                     ("mass", c["m"]), ("g", p["g"]), ("t_eq", p["t_eq"]), ("t_meas", p["t_meas"]),
                     ("t_end", p["t_eq"] + p["t_meas"]), ("wall_s", wall_s),
                     ("energy_balance_rel_err", 0.0)):
            a[k] = np.float64(v)
        a["events_steps"] = np.int64(ts["step"][-1])
    os.replace(tmp, out)


def reformat(path):
    """Rewrites an HDF5 file with the newest format (superblock >= 2, with metadata checksums,
    which our io layer requires) and fixed-length strings; the content is unchanged."""
    tmp = path + ".tmp"
    with h5py.File(path, "r") as src, h5py.File(tmp, "w", libver="latest") as dst:
        for k, v in src.attrs.items():
            dst.attrs[k] = v
        for k in src:
            src.copy(src[k], dst, name=k)
        fix_string_attrs(dst)
    os.replace(tmp, path)


def run_lammps(args):
    text, j, p = load_run(args.run)
    c = contact_params(p, args.tc1, args.steps_per_contact)
    M = c["M"]
    c["S"] = args.power_stride if M % args.power_stride == 0 else 1
    n_ts_eq = whole(p["t_eq"], p["dt_ts"], "run.t_eq / dt_ts")
    n_ts_meas = whole(p["t_meas"], p["dt_ts"], "run.t_meas / dt_ts")
    n_half = M * whole(0.5 * p["dt_prof"], p["dt_ts"], "run.dt_prof/2 / dt_ts")
    whole(p["dt_block"], p["dt_prof"], "run.dt_block / dt_prof")
    n_eq, n_meas = n_ts_eq * M, n_ts_meas * M
    work = args.work or (os.path.splitext(args.out)[0] + ".lmpwork")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rng = np.random.default_rng(p["seed"])
    pos, vel = lattice(p, rng)
    write_data(os.path.join(work, "data.lmp"), p, pos, vel)
    with open(os.path.join(work, "in.lmp"), "w") as f:
        f.write(lammps_input(p, c, n_eq, n_meas, n_half))
    cpu0, w0 = child_cpu(), time.monotonic()
    with open(os.path.join(work, "screen.txt"), "w") as scr:
        rc = subprocess.call([args.lmp, "-in", "in.lmp", "-log", "log.lammps", "-nocite"],
                             cwd=work, stdout=scr, stderr=subprocess.STDOUT)
    wall_s, cpu_s = time.monotonic() - w0, child_cpu() - cpu0
    if rc != 0:
        fail(f"LAMMPS exited {rc}; see {work}/screen.txt", 1)
    version = "LAMMPS (unknown version)"
    with open(os.path.join(work, "log.lammps")) as f:
        first = f.readline().strip()
        if first.startswith("LAMMPS"):
            version = first
    loop = []
    with open(os.path.join(work, "log.lammps")) as f:
        for line in f:
            if line.startswith("Loop time of"):
                loop.append(float(line.split()[3]))

    # time series: step 0, M, 2M, ... (instantaneous) and the mean power over each M steps
    inst = read_aves(os.path.join(work, "ts_inst.txt"), 6)
    pw = read_aves(os.path.join(work, "ts_pw.txt"), 1)
    # the second run repeats the boundary step in ave/time output: keep the first of each step
    _, iu = np.unique(inst[:, 0], return_index=True)
    inst = inst[np.sort(iu)]
    _, iu = np.unique(pw[:, 0], return_index=True)
    pw = pw[np.sort(iu)]
    steps = inst[:, 0].astype(np.int64)
    want = np.arange(0, n_eq + n_meas + 1, M, dtype=np.int64)
    if steps.size != want.size or np.any(steps != want):
        fail(f"{work}/ts_inst.txt: {steps.size} samples, expected {want.size} every {M} steps", 1)
    pmap = dict(zip(pw[:, 0].astype(np.int64), pw[:, 1]))
    W = np.zeros(steps.size)
    for i in range(1, steps.size):
        W[i] = W[i - 1] + pmap.get(int(steps[i]), np.nan) * M * c["dt"]
    if not np.all(np.isfinite(W)):
        fail(f"{work}/ts_pw.txt: missing floor-power samples", 1)
    t = steps * c["dt"]
    K, U = inst[:, 2], inst[:, 3]
    D = W - (K + U - K[0] - U[0])
    floor_z = -p["A"] * np.cos(p["omega"] * (t - c["N0"] * c["dt"]))
    zw = inst[:, 4]
    touch = zw > -500
    phase_check = float(np.max(np.abs(zw[touch] - p["A"] * np.sin(p["omega"] * t[touch] + p["phase"])))) if touch.any() else float("nan")
    ow = inst[:, 5]
    dmin = inst[:, 6]
    meas = t >= p["t_eq"] - 1e-9
    ts = dict(step=steps, time=np.round(t / p["dt_ts"]) * p["dt_ts"],
              values=dict(z_cm=inst[:, 1], kinetic_energy=K, potential_energy=U,
                          dissipated_energy=D, floor_work=W, floor_z=floor_z))

    # profiles and snapshots from the dump (every dt_prof / 2 from t_eq)
    prof = Profiles(p["d"], c["m"], p["dz"], -p["dz"] * math.ceil(p["A"] / p["dz"]) if p["A"] > 0 else 0.0, p["z_top"])
    snaps = []
    n_block = whole(p["dt_block"], p["dt_prof"], "dt_block/dt_prof")
    snap_every = whole(p["dt_snap"], 0.5 * p["dt_prof"], "dt_snap/(dt_prof/2)") if p["dt_snap"] > 0 else 0
    n_prof = 0
    last = None
    for step, a in read_dump(os.path.join(work, "dump.txt"), p["N"]):
        h = (step - n_eq) // n_half
        x, v = a[:, 1:4], a[:, 4:7]
        x[:, 0] %= p["l"]
        x[:, 1] %= p["l"]
        if h % 2 == 1:
            prof.add(x[:, 2], v)
            n_prof += 1
            if n_prof % n_block == 0:
                b = n_prof // n_block - 1
                prof.close(p["t_eq"] + b * p["dt_block"], p["dt_block"])
        elif snap_every and h % snap_every == 0 and step < n_eq + n_meas:
            snaps.append((step, step * c["dt"], x.copy(), v.copy()))
        last = (step, x.copy(), v.copy())
    if prof.samples:
        prof.close(p["t_eq"] + len(prof.blocks) * p["dt_block"], prof.samples * p["dt_prof"])
    want_prof = whole(p["t_meas"], p["dt_prof"], "t_meas/dt_prof")
    if n_prof != want_prof:
        fail(f"{work}/dump.txt: {n_prof} profile samples, expected {want_prof}", 1)
    snaps.append((last[0], last[0] * c["dt"], last[1], last[2]))
    h5_write(args.out, text, p, c, ts, prof, snaps, wall_s, version)
    t_sim = p["t_eq"] + p["t_meas"]
    summary = dict(code="lammps", version=version, run=args.run, out=args.out, N=p["N"], d=p["d"],
                   seed=p["seed"], t_sim=t_sim, wall_s=wall_s, cpu_s=cpu_s,
                   loop_s=sum(loop), wall_per_time=wall_s / t_sim, cpu_per_time=cpu_s / t_sim,
                   steps=n_eq + n_meas, power_stride=c["S"], t_c=c["t_c"], tc1=args.tc1, dt=c["dt"],
                   steps_per_contact=c["t_c"] / c["dt"], k_n=c["k_n"], gamma_n=c["gamma_n"],
                   k_wall=c["k_wall"], gamma_wall=c["gamma_wall"], r=p["r"], r_wall=p["r_wall"],
                   phase_error=c["phase_error"], wall_z_check=phase_check,
                   max_pair_overlap_over_d=float(max(0.0, (p["d"] - dmin.min()) / p["d"])),
                   max_floor_overlap_over_d=float(max(0.0, ow.max()) / p["d"]),
                   mean_drift_K_U=float((K[-1] + U[-1]) - (K[meas][0] + U[meas][0])),
                   profile_samples=n_prof, profile_blocks=len(prof.blocks), h5_libver="latest")
    if args.bare > 0:
        n_bare = int(round(args.bare / c["dt"]))
        with open(os.path.join(work, "in.bare"), "w") as f:
            f.write(bare_input(p, c, n_bare))
        cpu0, w0 = child_cpu(), time.monotonic()
        with open(os.path.join(work, "screen_bare.txt"), "w") as scr:
            rc = subprocess.call([args.lmp, "-in", "in.bare", "-log", "log_bare.lammps", "-nocite"],
                                 cwd=work, stdout=scr, stderr=subprocess.STDOUT)
        bw, bc = time.monotonic() - w0, child_cpu() - cpu0
        if rc != 0:
            fail(f"LAMMPS (bare timing run) exited {rc}; see {work}/screen_bare.txt", 1)
        bl = 0.0
        with open(os.path.join(work, "log_bare.lammps")) as f:
            for line in f:
                if line.startswith("Loop time of"):
                    bl += float(line.split()[3])
        summary.update(bare_t=args.bare, bare_wall_s=bw, bare_cpu_s=bc, bare_loop_s=bl,
                       bare_wall_per_time=bw / args.bare, bare_cpu_per_time=bc / args.bare)
    with open(os.path.splitext(args.out)[0] + ".json", "w") as f:
        json.dump(summary, f, indent=1)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    print(json.dumps(summary))


def run_ours(args):
    text, j, p = load_run(args.run)
    cpu0, w0 = child_cpu(), time.monotonic()
    with open(os.path.splitext(args.out)[0] + ".simulate.json", "w") as so:
        rc = subprocess.call([args.ours, "--params", args.run, "--out", args.out], stdout=so)
    wall_s, cpu_s = time.monotonic() - w0, child_cpu() - cpu0
    if rc != 0:
        fail(f"{args.ours} exited {rc}", 1)
    with open(os.path.splitext(args.out)[0] + ".simulate.json") as f:
        sim = json.loads(f.read().strip().splitlines()[-1])
    t_sim = p["t_eq"] + p["t_meas"]
    summary = dict(code="ours", run=args.run, out=args.out, N=p["N"], d=p["d"], seed=p["seed"],
                   t_sim=t_sim, wall_s=wall_s, cpu_s=cpu_s, loop_s=sim.get("wall_s"),
                   wall_per_time=wall_s / t_sim, cpu_per_time=cpu_s / t_sim,
                   events=sim.get("events"), collisions_pair=sim.get("collisions_pair"),
                   collisions_floor=sim.get("collisions_floor"),
                   energy_balance_rel_err=sim.get("energy_balance_rel_err"))
    with open(os.path.splitext(args.out)[0] + ".json", "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps(summary))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", required=True, help="RUN.json written by the scale stage")
    ap.add_argument("--out", required=True, help="RUN.h5 to write")
    ap.add_argument("--lmp", help="the LAMMPS binary")
    ap.add_argument("--ours", help="our simulate binary instead of LAMMPS")
    ap.add_argument("--tc1", type=float, default=1e-3, help="contact duration at d = 1 (t_c = tc1 d)")
    ap.add_argument("--steps-per-contact", type=float, default=25.0)
    ap.add_argument("--power-stride", type=int, default=5,
                    help="sample the floor power every this many steps (W is their mean times the time)")
    ap.add_argument("--work", help="LAMMPS working folder (default OUT without .h5 + .lmpwork)")
    ap.add_argument("--bare", type=float, default=0.0,
                    help="then time this many time units of the same system from its final state "
                         "with nothing measured")
    ap.add_argument("--reformat", action="store_true",
                    help="only rewrite OUT (a RUN.h5 of an earlier version of this script) in the "
                         "newest HDF5 format")
    ap.add_argument("--keep", action="store_true", help="keep the LAMMPS working folder")
    args = ap.parse_args()
    if not os.path.exists(args.run):
        fail(args.run + ": no such file")
    if args.reformat:
        reformat(args.out)
        summ = os.path.splitext(args.out)[0] + ".json"
        with open(summ) as f:
            s = json.load(f)
        s["h5_libver"] = "latest"
        with open(summ, "w") as f:
            json.dump(s, f, indent=1)
        return
    if args.ours:
        run_ours(args)
    elif args.lmp:
        run_lammps(args)
    else:
        fail("give --lmp LAMMPS or --ours SIMULATE")


if __name__ == "__main__":
    main()
