#!/usr/bin/env python3
"""make check: study files and the reference systems of their families against the JSON Schemas.

usage: check_study.py STUDY_JSON [STUDY_JSON ...]

Each study (params/study/<name>.json) is validated against docs/schema/study.schema.json, and for
each of its families the reference system params/reference/<family>.json (which must exist and
name that family) against docs/schema/reference.schema.json; fig1.family must be one of the
study's families. Every problem is printed on its own line with the file, the key path and the
rule it breaks (an unknown key with the keys allowed there and the nearest of them), e.g.
  params/study/x.json: key run.t_mesa: unknown key (additionalProperties: the keys of run are
  T0, dt_block, ...); did you mean t_meas?
Exit 0 when every file is valid, 2 when one is not (or is missing, or is not JSON). The scale
stage checks the rest (N an integer, the windows' rules between keys) when it runs.
"""
import difflib
import json
import os
import sys

try:
    import jsonschema
except ImportError:
    print("check: needs python3-jsonschema (apt-get install -y --no-install-recommends "
          "python3-jsonschema)", file=sys.stderr)
    sys.exit(2)

SCHEMAS = "docs/schema"


def key_path(parts):
    """The key path as the stages write it: run.t_meas, families.dissipative.diameters[2]."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (("." if out else "") + str(p))
    return out


def nearest(name, allowed):
    close = difflib.get_close_matches(name, allowed, n=1, cutoff=0.6)
    return f"; did you mean {close[0]}?" if close else ""


def describe(error):
    """One line per problem of a jsonschema error: the key path, what is wrong, the rule."""
    path = list(error.absolute_path)
    where = key_path(path)
    rule = error.validator
    if rule == "additionalProperties" and isinstance(error.instance, dict):
        allowed = sorted(error.schema.get("properties", {}))
        if not allowed:  # keys of free names whose values are wrong are reported below them
            return [f"key {where}: {error.message}"]
        extra = [k for k in error.instance if k not in allowed]
        return [f"key {key_path(path + [k])}: unknown key (additionalProperties: the keys of "
                f"{where or 'the file'} are {', '.join(allowed)}){nearest(k, allowed)}"
                for k in extra]
    if rule == "required" and isinstance(error.instance, dict):
        return [f"key {key_path(path + [k])}: missing (required)"
                for k in error.validator_value if k not in error.instance]
    what = error.schema.get("description", "")
    value = json.dumps(error.instance)
    if len(value) > 60:
        value = value[:57] + "..."
    line = f"key {where or '(the file)'}: {value}: {error.message} ({rule}"
    if rule in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "minItems",
                "minProperties", "pattern", "const", "enum", "type", "minLength"):
        line += f" {json.dumps(error.validator_value)}"
    line += ")"
    return [line + (f"; {what}" if what else "")]


def load(path, problems):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        problems.append(f"{path}: cannot read: {e.strerror}")
    except json.JSONDecodeError as e:
        problems.append(f"{path}: not JSON: line {e.lineno} column {e.colno}: {e.msg}")
    return None


def validate(path, doc, validator, problems):
    errors = sorted(validator.iter_errors(doc), key=lambda e: [str(p) for p in e.absolute_path])
    for e in errors:
        problems += [f"{path}: {line}" for line in describe(e)]
    return not errors


def validator(name):
    with open(os.path.join(SCHEMAS, name + ".schema.json")) as f:
        return jsonschema.Draft202012Validator(json.load(f))


def check_study(path, study_v, reference_v, problems):
    """The study's problems and those of its references; returns the references checked."""
    doc = load(path, problems)
    if doc is None:
        return []
    validate(path, doc, study_v, problems)
    families = doc.get("families") if isinstance(doc, dict) else None
    if not isinstance(families, dict):
        return []
    refs = []
    known = sorted(f[:-5] for f in os.listdir("params/reference") if f.endswith(".json"))
    for family in families:
        ref = os.path.join("params/reference", family + ".json")
        if not os.path.exists(ref):
            problems.append(f"{path}: key families.{family}: no reference system {ref} (the "
                            f"families: {', '.join(known)}){nearest(family, known)}")
            continue
        refs.append(ref)
        rdoc = load(ref, problems)
        if rdoc is not None and validate(ref, rdoc, reference_v, problems) and \
                rdoc["family"] != family:
            problems.append(f"{ref}: key family: {json.dumps(rdoc['family'])} is not the file's "
                            f"name \"{family}\" (the study's key families.{family} reads it)")
    fig1 = doc.get("fig1")
    if isinstance(fig1, dict) and isinstance(fig1.get("family"), str) and \
            fig1["family"] not in families:
        problems.append(f"{path}: key fig1.family: {json.dumps(fig1['family'])} is not one of "
                        f"the study's families ({', '.join(families)})")
    return refs


def main(paths):
    study_v, reference_v = validator("study"), validator("reference")
    problems = []
    for path in paths:
        if not os.path.exists(path):
            studies = sorted(f[:-5] for f in os.listdir("params/study") if f.endswith(".json"))
            name = os.path.basename(path)[:-5] if path.endswith(".json") else path
            problems.append(f"{path}: no such study file (STUDY=<name> reads params/study/"
                            f"<name>.json; the studies: {', '.join(studies)})"
                            f"{nearest(name, studies)}")
            continue
        before = len(problems)
        refs = check_study(path, study_v, reference_v, problems)
        if len(problems) == before:
            print(f"check: {path}: valid (study.schema.json), with "
                  f"{', '.join(refs) or 'no reference'} (reference.schema.json)")
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"check: {len(problems)} problem(s); the keys and their ranges: "
              f"{SCHEMAS}/*.schema.json", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1:]))
