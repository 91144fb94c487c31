"""The figures of tools/analysis/beyond.py: CSV tables written whole or not at all, gnuplot drawing
each figure from its CSVs alone (scripts in tools/analysis/beyond_gnuplot/, one per figure), and
figures/redraw.json in the render's format ({"figures": [{"name", "script", "csvs", "legend"}]}),
from which `beyond.py --redraw DIR` draws them again without the study.

  from beyond_figures import write_csv, Figure, draw, redraw
"""
import json
import math
import os
import re
import subprocess

from tool_io import die, write_atomic  # tools/analysis/tool_io.py

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "beyond_gnuplot")


def cell(v):
    """A CSV cell: integers as such, floats with 17 significant digits (round trip), NaN as nan."""
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    v = float(v)
    return "nan" if math.isnan(v) else repr(v)


def write_csv(path, comments, header, rows):
    """A CSV with '# ' comment lines, a header of "name [unit]" cells and one line per row."""
    lines = ["# " + c for c in comments] + [",".join(header)]
    lines += [",".join(cell(v) for v in r) for r in rows]
    write_atomic(path, "\n".join(lines) + "\n")


class Figure:
    """One figure: its name (name.png, name.svg), script, CSVs (file names in the figures folder)
    and the gnuplot assignments (legend) that name its series and say which panels have data."""

    def __init__(self, name, script, csvs, legend):
        self.name, self.script, self.csvs, self.legend = name, script, list(csvs), legend

    def as_json(self):
        return {"name": self.name, "script": self.script, "csvs": self.csvs, "legend": self.legend}


def legend(**kv):
    """gnuplot assignments "a=1; b=\"text\"; " (strings without quotes or backslashes)."""
    out = ""
    for k, v in kv.items():
        if isinstance(v, str):
            out += f'{k}="{v}"; '
        else:
            out += f"{k}={v:g}; " if isinstance(v, float) else f"{k}={v}; "
    return out


PLAIN = re.compile(r'^\s*[A-Za-z_][A-Za-z0-9_]*=("[^"\'`\\]*"|[0-9.eE+-]+)\s*$')


def check_figure(fig, where):
    """A figure of redraw.json must name files in its own folder and carry plain assignments (it
    goes to `gnuplot -e`): the rule of render's figures_from_redraw_json."""
    for name in [fig.name, fig.script] + fig.csvs:
        if not name or "/" in name or name.startswith(".."):
            die(f"{where}: key figures: \"{name}\" must be a file name (no folder)")
    for piece in fig.legend.split(";"):
        if piece.strip() and not PLAIN.match(piece):
            die(f"{where}: key figures: the legend of {fig.name} must be gnuplot assignments of "
                "numbers or plain strings")


def gp_string(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def draw(fig, folder):
    """Draw fig from its CSVs in folder into folder/<name>.png and .svg (through temporary names,
    renamed once gnuplot has written both). Exit 1 when gnuplot fails."""
    tmp = {ext: os.path.join(folder, f".{fig.name}.tmp{os.getpid()}.{ext}") for ext in ("png", "svg")}
    var = f"gpdir={gp_string(SCRIPTS)}; " + fig.legend + "".join(f"csv{i + 1}={gp_string(os.path.join(folder, c))}; "
                               for i, c in enumerate(fig.csvs))
    var += f"out_png={gp_string(tmp['png'])}; out_svg={gp_string(tmp['svg'])}"
    script = os.path.join(SCRIPTS, fig.script)
    try:
        p = subprocess.run(["gnuplot", "-e", var, script], capture_output=True, text=True)
    except OSError as e:
        print(f"beyond.py: gnuplot cannot run ({e})")
        raise SystemExit(1)
    if p.returncode != 0 or not all(os.path.exists(t) and os.path.getsize(t) > 0 for t in tmp.values()):
        for t in tmp.values():
            if os.path.exists(t):
                os.remove(t)
        print(f"beyond.py: gnuplot failed on {script} (status {p.returncode}): {p.stderr.strip()}")
        raise SystemExit(1)
    for ext, t in tmp.items():
        os.replace(t, os.path.join(folder, f"{fig.name}.{ext}"))


def write_redraw(folder, figs):
    write_atomic(os.path.join(folder, "redraw.json"),
                 json.dumps({"figures": [f.as_json() for f in figs]}, indent=2, sort_keys=True) + "\n")


def redraw(report_dir):
    """Draw every figure of report_dir/figures/redraw.json (or report_dir/redraw.json) again from
    the CSVs beside it. Exit 2 when redraw.json or a CSV it names is missing or malformed."""
    folder = os.path.join(report_dir, "figures")
    if not os.path.exists(os.path.join(folder, "redraw.json")):
        folder = report_dir
    path = os.path.join(folder, "redraw.json")
    if not os.path.exists(path):
        die(f"{path}: missing (write the report first: beyond.py --study ... --out {report_dir})")
    try:
        j = json.load(open(path))
        figs = [Figure(f["name"], f["script"], f["csvs"], f["legend"]) for f in j["figures"]]
    except (ValueError, KeyError, TypeError) as e:
        die(f"{path}: key figures: must be an array of {{name, script, csvs, legend}} ({e})")
    for f in figs:
        check_figure(f, path)
        for c in f.csvs:
            if not os.path.exists(os.path.join(folder, c)):
                die(f"{os.path.join(folder, c)}: missing (named by redraw.json)")
        if not os.path.exists(os.path.join(SCRIPTS, f.script)):
            die(f"{path}: key figures: script {f.script} is not in {SCRIPTS}")
    for f in figs:
        draw(f, folder)
    return [f.name for f in figs]
