#!/usr/bin/env python3
"""The JSON Schemas of docs/schema/ against the files they describe.

usage: schema_check.py SOURCE_DIR SCALE_BINARY

Checks that each schema is a valid draft 2020-12 schema; that every params/reference/*.json,
params/study/*.json and params/bench/*.json (RUN.json files and studies) validates; that every RUN.json the
scale stage writes for the ci, paper, extended, drive and relaxation studies and for the thermal
family validates, and one that starts from another run
(start_from); and that altered copies with a value out of range, a misspelt key, a missing key,
an empty start_from or start_from beside start are refused. Exit 0 on success, 1 on a failure,
77 when python3-jsonschema is missing (ctest: skipped).
"""
import copy
import glob
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("schema_check: python3-jsonschema is not installed", file=sys.stderr)
    sys.exit(77)


def load(path):
    with open(path) as f:
        return json.load(f)


def validator(src, name):
    schema = load(os.path.join(src, "docs", "schema", name + ".schema.json"))
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def errors(v, doc):
    return [e.message for e in v.iter_errors(doc)]


def main(src, scale):
    fail = []
    v = {n: validator(src, n) for n in ("reference", "study", "run")}
    # params/bench holds RUN.json files (with a scene) and studies.
    bench = sorted(glob.glob(os.path.join(src, "params/bench/*.json")))
    files = {"reference": sorted(glob.glob(os.path.join(src, "params/reference/*.json"))),
             "study": sorted(glob.glob(os.path.join(src, "params/study/*.json")))
             + [p for p in bench if "scene" not in load(p)],
             "run": [p for p in bench if "scene" in load(p)]}
    with tempfile.TemporaryDirectory() as tmp:
        for study in ("ci", "paper", "extended", "drive", "relaxation"):
            families = load(os.path.join(src, "params/study", study + ".json"))["families"]
            for ref in (os.path.join(src, "params/reference", f + ".json") for f in families):
                out = os.path.join(tmp, study)
                subprocess.run([scale, "--reference", ref, "--study",
                                os.path.join(src, "params/study", study + ".json"), "--out", out],
                               check=True, stdout=subprocess.DEVNULL)
        # The thermal family (not in a committed study yet): a study of its own.
        thermal = load(os.path.join(src, "params/study/ci.json"))
        thermal.pop("fig1")
        thermal.update(name="thermal", families={"dissipative_thermal": {"diameters": [1, 0.5]}})
        with open(os.path.join(tmp, "thermal.json"), "w") as f:
            json.dump(thermal, f)
        subprocess.run([scale, "--reference",
                        os.path.join(src, "params/reference/dissipative_thermal.json"),
                        "--study", os.path.join(tmp, "thermal.json"),
                        "--out", os.path.join(tmp, "thermal")], check=True, stdout=subprocess.DEVNULL)
        written = sorted(glob.glob(os.path.join(tmp, "**", "RUN.json"), recursive=True))
        if not any(load(p)["system"]["floor"].get("kind") == "thermal" for p in written):
            fail.append("scale wrote no RUN.json with a thermal floor")
        if len(written) < 20:
            fail.append(f"scale wrote only {len(written)} RUN.json files")
        runs = [(p, load(p)) for p in files["run"] + written]
        for kind in ("reference", "study"):
            for p in files[kind]:
                fail += [f"{p}: {m}" for m in errors(v[kind], load(p))]
        for p, doc in runs:
            fail += [f"{p}: {m}" for m in errors(v["run"], doc)]
        print(f"schema_check: {len(files['reference'])} reference, {len(files['study'])} study, "
              f"{len(runs)} RUN.json files ({len(written)} written by scale) checked")
        # Altered copies must be refused.
        ref = load(files["reference"][0])
        study = load(files["study"][0])
        run = [doc for _, doc in runs if "kind" not in doc["system"].get("floor", {})][-1]
        bad = []
        for kind, doc, change in (
                ("reference", ref, lambda d: d.update(r=1.5)),
                ("reference", ref, lambda d: d.update(A=1.0)),
                ("reference", ref, lambda d: d.pop("F")),
                ("study", study, lambda d: d.update(seeds=[-1])),
                ("study", study, lambda d: d["run"].update(dt_tik=1)),
                ("run", run, lambda d: d["system"].update(N=0)),
                ("run", run, lambda d: d["run"].update(dt_ts=0)),
                ("run", run, lambda d: d.update(scene="slab")),
                ("reference", ref, lambda d: d.update(T_floor=10)),
                ("reference", ref, lambda d: d.update(floor="thermal", T_floor=10)),
                ("reference", ref, lambda d: d.update(floor="heated")),
                ("run", run, lambda d: d["system"].pop("floor")),
                ("run", run, lambda d: d["system"]["floor"].update(T=10)),
                ("run", run, lambda d: d["system"].update(floor={"kind": "thermal"})),
                ("run", run, lambda d: d["system"].update(floor={"kind": "thermal", "T": 0})),
                ("run", run, lambda d: d["system"].update(
                    floor={"kind": "thermal", "T": 10, "A": 0.1})),
                ("run", run, lambda d: d.update(start_from="")),
                ("run", run, lambda d: d.update(start={"profile": "F.h5"}, start_from="R.h5"))):
            d = copy.deepcopy(doc)
            change(d)
            if not errors(v[kind], d):
                bad.append(kind)
        if bad:
            fail.append(f"altered files accepted: {bad}")
        # A run started from another run's final state is allowed.
        d = copy.deepcopy(run)
        d.pop("start", None)
        d["start_from"] = "../base/RUN.h5"
        if errors(v["run"], d):
            fail.append(f"a start_from run refused: {errors(v['run'], d)}")
        # A thermal floor with its temperature alone is allowed.
        d = copy.deepcopy(run)
        d["system"]["floor"] = {"kind": "thermal", "T": 10}
        if errors(v["run"], d):
            fail.append(f"a thermal floor refused: {errors(v['run'], d)}")
        # A diameter given as a fraction is allowed.
        d = copy.deepcopy(study)
        next(iter(d["families"].values()))["diameters"].append("1/3")
        if errors(v["study"], d):
            fail.append(f"a fraction diameter refused: {errors(v['study'], d)}")
    for f in fail[:20]:
        print("schema_check: " + f, file=sys.stderr)
    return 1 if fail else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
