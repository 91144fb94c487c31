#!/usr/bin/python3
"""The d -> 0 limit and what sets it (docs/CLAIMS.md, "Tests of our own", items 1 to 4).

  beyond.py --study results/beyond --paper report/figures --extended report/extended/figures \\
            --out report/beyond [--reference params/reference] [--order-stride 1]
  beyond.py --redraw report/beyond

(1) The rate and the limit. Per family, from the committed study that reaches its smallest d
    (dissipative: --extended, quasi-elastic: --paper; their fig2.csv, fig3.csv and fig4.csv, the
    seeds per S_d from the steadiness table of the REPORT.md beside them): for neighbouring S_d
    the successive distance D_i of phi(z) and of T*(z) (version 4's, noise removed in
    quadrature) and the difference Delta_i of I_d/d, T*_tot, a_0 / d^(1/2) and omega_0; the rate
    p of a weighted log-log fit of D_i or |Delta_i| against the pair's geometric-mean d over the
    resolved pairs with both d <= 1/2; the limit X_0 of X(d) = X_0 + C d^p from the two smallest
    d; the test "p about 1/2": the t95 interval of p inside [0.25, 0.75].
(2) The floor layer per S_d (the same data, A_d and omega_d from params/reference): at the lowest
    slab with phi >= 0.01, R_u = A omega / sqrt(T*_0), R_c = omega / nu_E (Enskog, Carnahan-
    Starling), E = I_d (2 pi / omega) / ((3/2) (N / l^2) d^3 T*_tot); their exponents over
    d <= 1/2 inside 1/2, 1/2, 3/2 +- 0.25.
(3) The floor test (--study: dissipative and dissipative_thermal at d = 1 to 1/8, FIELDS.h5):
    Delta_p = p_thermal - p_vibrated of the successive distances' rates over the same pairs.
(4) a_0 against N at fixed d (--study: dissipative, dissipative_l7p5, dissipative_l10 at d = 1,
    1/2, 1/4; LFO.h5, FIELDS.h5 and the runs' snapshots): alpha of ln a_0 = c_d + alpha ln N,
    inside -0.5 +- 0.25; an S_d leaves the fit when l > z_cm or the rms of the x-dependent part of
    <u_z>(x, z) is not below 0.1 sqrt(T*_tot); the bed's q6, solid fraction and solid layers
    (tools/analysis/order_profile.py) beside it.

Writes OUT/REPORT.md and OUT/figures/ (a CSV per figure, the figures as PNG and SVG drawn by
gnuplot from the CSVs alone with the scripts of tools/analysis/beyond_gnuplot/, redraw.json);
every input is read before anything is written, each file through a temporary name. --redraw DIR
draws DIR/figures again from its CSVs and redraw.json. Exit 2 on bad input (the message names
the file and the field), 1 when gnuplot fails. An S_d or a family missing from the study makes the
tests that need it inconclusive, with the reason in the report.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_io import die, write_atomic  # noqa: E402  tools/analysis/tool_io.py
import beyond_figures as bf  # noqa: E402
import beyond_items as bi  # noqa: E402
import beyond_report as rep  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", help="the beyond study's results folder (results/beyond)")
    ap.add_argument("--paper", help="the paper report's figures (report/figures): quasi-elastic")
    ap.add_argument("--extended", help="the extended report's figures (report/extended/figures): dissipative")
    ap.add_argument("--out", help="the report's folder (report/beyond)")
    ap.add_argument("--reference", default=os.path.join(bi.ROOT, "params", "reference"),
                    help="the reference systems (params/reference): A and omega of each family")
    ap.add_argument("--order-stride", type=int, default=1,
                    help="q6 on every k-th window snapshot (default 1: every one)")
    ap.add_argument("--redraw", metavar="DIR", help="draw DIR/figures again from its CSVs and redraw.json")
    a = ap.parse_args()
    if a.redraw:
        if a.study or a.out:
            die("--redraw takes no --study or --out")
        print("beyond.py: redrew " + ", ".join(bf.redraw(a.redraw)))
        return
    for opt in ("study", "paper", "extended", "out"):
        if getattr(a, opt) is None:
            die(f"--{opt} is required (or --redraw DIR)")
    if a.order_stride < 1:
        die("--order-stride must be >= 1")
    if not os.path.isdir(a.study):
        die(f"{a.study}: missing folder (run the beyond study first)")
    # every input first
    item1_fams = {"dissipative": bi.committed_family(a.extended, "dissipative"),
                  "quasi_elastic": bi.committed_family(a.paper, "quasi_elastic")}
    refs = {name: bi.read_reference(a.reference, name) for name in item1_fams}
    vib, th = bi.study_family(a.study, bi.VIBRATED, bi.FLOOR_D), bi.study_family(a.study, bi.THERMAL, bi.FLOOR_D)
    r4 = bi.item4(a.study, a.order_stride)
    # the statistics
    res1 = {n: bi.item1(f) for n, (f, _) in item1_fams.items() if f is not None}
    res2 = {n: bi.item2(f, refs[n]) for n, (f, _) in item1_fams.items() if f is not None}
    r3 = bi.item3(vib, th)
    fams = [f for f, _ in item1_fams.values() if f is not None]
    comments = [f"beyond.py {rep.tool_version()}; items 1-2 from " + ", ".join(
        f"{f['folder']} ({f['render']})" for f in fams) + f"; items 3-4 from {a.study}"]
    figs = [rep.fig_limits(fams, res1), rep.fig_successive(fams, res1), rep.fig_floor_layer(fams, res2),
            rep.fig_floor_test(r3), rep.fig_a0_N(r4)]
    os.makedirs(a.out, exist_ok=True)
    made = rep.write_figures(a.out, figs, comments)
    write_atomic(os.path.join(a.out, "REPORT.md"), rep.report(a, item1_fams, res1, res2, vib, th, r3, r4, made))
    print(f"beyond.py: wrote {os.path.join(a.out, 'REPORT.md')} and {len(made)} figures")


if __name__ == "__main__":
    main()
