#!/usr/bin/python3
"""The rules of H5MD 1.1 (and of its units module 1.0) that apply to RUN.h5, checked on a file.

usage: h5md_check.py FILE.h5 ...     exit 0 when every file keeps every rule, 1 otherwise

Each rule is one function below, named after the part of the specification it reads:
  metadata        /h5md: version Integer[2] = [1, 1]; author with name, creator with name and
                  version (fixed-length scalar strings); every module's version Integer[2]
  elements        every time-dependent element (a group with value and step, in particles/*
                  and observables): step Integer, explicit [n] or fixed []; time (optional)
                  Float or Integer of step's shape; explicit step and time monotonically
                  increasing (non-decreasing: RUN.h5's step counts events, and two samples with
                  no event between them share one); value's first dimension n
  box             particles/<group>/box: dimension Integer[] = D, boundary String[D] of
                  "periodic" | "none"; edges present unless every boundary is none, as a dataset
                  [D] (cuboid) or [D][D] (triclinic), or an element whose value is [n][D] or
                  [n][D][D]; a time-dependent box's step and time hard links to position's
  particles       position, velocity [n][N][D]; image Integer [n][N][D], present only with
                  position, its step and time hard links to position's; species Integer or
                  Enumeration [N], mass Float [N], id Integer [N] and unique; one N throughout
  units           with the units module: its version [1, 0] and a system attribute; every unit
                  a scalar string of factors separated by spaces (at most one number, first; a
                  symbol once, with an optional signed non-zero power); the symbols those the
                  system attribute declares ("<symbol> = ...")
and the rules of this project (docs/FORMATS.md) where H5MD allows more than one way:
  shared_sampling elements sampled at the same steps share their step and time (hard links:
                  H5MD's "may", read here as "must")
  cuboid_box      a box whose edges matrix is diagonal is a cuboid: stored as the vector
  images          a group with a periodic boundary and positions has an image element
  timeline        the positions' first time is 0 (the initial state); every time dataset
                  strictly increasing (the time, not the step, tells samples apart)
  unit_presence   every Float value and time dataset of an element carries a unit, no step or
                  Integer count does
Where RUN.h5 departs from the units module on purpose (fixed-length strings where it asks for
variable-length ones, to keep HDF5's global heap out of the file: docs/RELIABILITY.md), the
check accepts both string kinds and says nothing.
"""
import re
import sys

import h5py
import numpy as np

INTEGER, FLOAT = "iu", "f"


class Checker:
    def __init__(self, f):
        self.f = f
        self.failures = []

    def fail(self, rule, where, what):
        self.failures.append(f"[{rule}] {where}: {what}")

    def expect(self, ok, rule, where, what):
        if not ok:
            self.fail(rule, where, what)
        return ok

    # ---- helpers ---------------------------------------------------------------------------

    def time_dependent_elements(self):
        """{path: group} of every group holding value and step, under particles and observables."""
        found = {}

        def visit(name, obj):
            if isinstance(obj, h5py.Group) and "value" in obj and "step" in obj:
                found[obj.name] = obj
        for root in ("particles", "observables"):
            if root in self.f:
                self.f[root].visititems(visit)
        return found

    def string_attr(self, obj, name, rule, fixed=False):
        """The scalar string attribute `name` of obj (None, and a failure, when it is not one)."""
        where = f"{obj.name} attribute {name}"
        if name not in obj.attrs:
            self.fail(rule, where, "missing")
            return None
        aid = obj.attrs.get_id(name)
        info = h5py.check_string_dtype(aid.dtype)
        if not self.expect(info is not None, rule, where, f"type {aid.dtype}, expected a string"):
            return None
        self.expect(aid.shape == (), rule, where, f"shape {aid.shape}, expected a scalar")
        if fixed:
            self.expect(info.length is not None, rule, where, "a variable-length string, "
                        "expected fixed-length")
        v = obj.attrs[name]
        return v.decode() if isinstance(v, bytes) else str(v)

    def version_attr(self, obj, rule):
        where = f"{obj.name} attribute version"
        v = obj.attrs.get("version")
        if not self.expect(v is not None, rule, where, "missing"):
            return None
        v = np.asarray(v)
        self.expect(v.dtype.kind in INTEGER and v.shape == (2,), rule, where,
                    f"{v.dtype}{list(v.shape)}, expected Integer[2]")
        return v.tolist()

    # ---- the rules ---------------------------------------------------------------------------

    def metadata(self):
        if not self.expect("h5md" in self.f, "metadata", "/", "no h5md group (mandatory)"):
            return
        h = self.f["h5md"]
        version = self.version_attr(h, "metadata")
        self.expect(version in (None, [1, 1]), "metadata", "/h5md attribute version",
                    f"{version}, expected [1, 1]")
        for group, names in (("author", ("name",)), ("creator", ("name", "version"))):
            if self.expect(group in h, "metadata", "/h5md", f"no {group} group"):
                for name in names:
                    self.string_attr(h[group], name, "metadata", fixed=True)
        if "author" in h and "email" in h["author"].attrs:
            email = self.string_attr(h["author"], "email", "metadata", fixed=True)
            self.expect(email is None or re.fullmatch(r"[^@\s]+@[^@\s]+\.[^@\s]+", email),
                        "metadata", "/h5md/author attribute email", f"{email!r} is no address")
        for module in h.get("modules", {}).values():
            self.version_attr(module, "metadata")

    def elements(self):
        for path, g in self.time_dependent_elements().items():
            step, value = g["step"], g["value"]
            if not self.expect(step.dtype.kind in INTEGER, "elements", step.name,
                               f"type {step.dtype}, expected Integer"):
                continue
            self.expect(step.ndim in (0, 1), "elements", step.name,
                        f"rank {step.ndim}, expected [variable] or a scalar")
            if "time" in g:
                time = g["time"]
                self.expect(time.dtype.kind in FLOAT + INTEGER, "elements", time.name,
                            f"type {time.dtype}, expected Float or Integer")
                self.expect(time.shape == step.shape, "elements", time.name,
                            f"shape {time.shape}, step's is {step.shape}")
            if step.ndim != 1:
                continue
            n = step.shape[0]
            self.expect(value.ndim >= 1 and value.shape[0] == n, "elements", value.name,
                        f"shape {value.shape}, expected [{n}][...] (the length of step)")
            for series in [step] + ([g["time"]] if "time" in g and g["time"].ndim == 1 else []):
                v = series[()]
                self.expect(np.all(np.diff(v) >= 0), "elements", series.name,
                            "not monotonically increasing")

    def box(self):
        for group in self.f.get("particles", {}).values():
            where = f"{group.name}/box"
            if not self.expect("box" in group, "box", group.name, "no box group (required)"):
                continue
            box = group["box"]
            D = box.attrs.get("dimension")
            if not self.expect(D is not None and np.asarray(D).shape == () and
                               np.asarray(D).dtype.kind in INTEGER, "box",
                               f"{where} attribute dimension", f"{D!r}, expected Integer[]"):
                continue
            D = int(D)
            boundary = [b.decode() if isinstance(b, bytes) else str(b)
                        for b in np.atleast_1d(box.attrs.get("boundary", []))]
            self.expect(len(boundary) == D and set(boundary) <= {"periodic", "none"}, "box",
                        f"{where} attribute boundary",
                        f"{boundary}, expected {D} of 'periodic' | 'none'")
            if "edges" not in box:
                self.expect(set(boundary) == {"none"}, "box", where,
                            "no edges, yet some boundary is periodic")
                continue
            edges = box["edges"]
            if isinstance(edges, h5py.Dataset):
                self.expect(edges.shape in ((D,), (D, D)), "box", edges.name,
                            f"shape {edges.shape}, expected [{D}] (cuboid) or [{D}][{D}]")
                continue
            value = edges["value"]
            self.expect(value.ndim in (2, 3) and value.shape[1:] in ((D,), (D, D)), "box",
                        value.name, f"shape {value.shape}, expected [n][{D}] (cuboid) or "
                        f"[n][{D}][{D}] (triclinic)")
            self.hard_links(edges, group.get("position"), "box")

    def hard_links(self, element, position, rule):
        """step and time of `element` hard links to those of `position` (H5MD: must)."""
        if not self.expect(position is not None, rule, element.name,
                           "time-dependent, but the group has no position"):
            return
        for name in ("step", "time"):
            if name in position or name in element:
                self.expect(name in element and name in position and
                            element[name] == position[name], rule, f"{element.name}/{name}",
                            f"not a hard link to {position.name}/{name}")

    def particles(self):
        for group in self.f.get("particles", {}).values():
            D = int(group["box"].attrs.get("dimension", 3)) if "box" in group else 3
            counts = {}
            for name in ("position", "velocity", "image"):
                if name not in group:
                    continue
                value = group[name]["value"]
                if self.expect(value.ndim == 3 and value.shape[2] == D, "particles", value.name,
                               f"shape {value.shape}, expected [n][N][{D}]"):
                    counts[value.name] = value.shape[1]
            if "image" in group:
                image = group["image"]
                self.expect(image["value"].dtype.kind in INTEGER, "particles",
                            image["value"].name, f"type {image['value'].dtype}: the images are "
                            "whole periods, expected Integer")
                if "position" in group:
                    self.expect(image["value"].shape == group["position/value"].shape,
                                "particles", image["value"].name, "shape differs from position's")
                self.hard_links(image, group.get("position"), "particles")
            for name, kinds in (("species", INTEGER), ("mass", FLOAT), ("id", INTEGER)):
                if name not in group or not isinstance(group[name], h5py.Dataset):
                    continue
                ds = group[name]
                enum = h5py.check_enum_dtype(ds.dtype) is not None
                self.expect(ds.dtype.kind in kinds or (name == "species" and enum), "particles",
                            ds.name, f"type {ds.dtype}")
                if self.expect(ds.ndim == 1, "particles", ds.name, f"shape {ds.shape}, "
                               "expected [N] (time-independent)"):
                    counts[ds.name] = ds.shape[0]
                if name == "id":
                    self.expect(len(np.unique(ds[()])) == ds.shape[0], "particles", ds.name,
                                "identifiers are not unique")
            self.expect(len(set(counts.values())) <= 1, "particles", group.name,
                        f"particle counts differ: {counts}")

    UNIT_FACTOR = re.compile(r"(?P<symbol>[A-Za-z_][A-Za-z0-9_]*?)(?P<power>[+-][1-9][0-9]*)?")
    NUMBER = re.compile(r"[0-9]+(\.[0-9]+)?([+-][0-9]+)?")

    def unit_symbols(self, text):
        """The symbols of a unit string, or None when it breaks the module's grammar."""
        factors = text.split(" ")
        symbols = []
        for i, factor in enumerate(factors):
            if i == 0 and self.NUMBER.fullmatch(factor):
                continue
            m = self.UNIT_FACTOR.fullmatch(factor)
            if m is None:
                return None
            symbols.append(m.group("symbol"))
        return symbols if len(set(symbols)) == len(symbols) and symbols else None

    def units(self):
        if "h5md/modules/units" not in self.f:
            return
        module = self.f["h5md/modules/units"]
        version = self.version_attr(module, "units")
        self.expect(version in (None, [1, 0]), "units", f"{module.name} attribute version",
                    f"{version}, expected [1, 0]")
        system = self.string_attr(module, "system", "units") or ""
        declared = set(re.findall(r"([A-Za-z_][A-Za-z0-9_]*) =", system))

        def visit(name, obj):
            if "unit" not in obj.attrs:
                return
            text = self.string_attr(obj, "unit", "units")
            if text is None:
                return
            symbols = self.unit_symbols(text)
            if not self.expect(symbols is not None, "units", f"{obj.name} attribute unit",
                               f"{text!r} is not a unit string (factors separated by one space, "
                               "each symbol once, an optional signed power)"):
                return
            unknown = sorted(set(symbols) - declared)
            self.expect(not unknown, "units", f"{obj.name} attribute unit",
                        f"symbols {unknown} are not declared by the system {system!r}")
        self.f.visititems(visit)

    def shared_sampling(self):
        for root in ("particles", "observables"):
            by_steps = {}
            for path, g in self.time_dependent_elements().items():
                if path.startswith(f"/{root}/") and g["step"].ndim == 1:
                    key = (path.split("/")[2] if root == "particles" else "",
                           g["step"][()].tobytes())
                    by_steps.setdefault(key, []).append(g)
            for elements in by_steps.values():
                first = elements[0]
                for g in elements[1:]:
                    for name in ("step", "time"):
                        if name in g and name in first:
                            self.expect(g[name] == first[name], "shared_sampling",
                                        f"{g.name}/{name}", f"sampled as {first.name} but not "
                                        f"a hard link to {first.name}/{name}")

    def cuboid_box(self):
        for group in self.f.get("particles", {}).values():
            edges = group.get("box/edges")
            if edges is None:
                continue
            value = edges if isinstance(edges, h5py.Dataset) else edges["value"]
            if value.ndim >= 2 and value.shape[-1] == value.shape[-2]:
                D = value.shape[-1]
                self.expect(np.any(value[()] * (1 - np.eye(D)) != 0), "cuboid_box", value.name,
                            "a diagonal matrix: a cuboid box, stored by H5MD as the vector of "
                            "its edges")

    def images(self):
        for group in self.f.get("particles", {}).values():
            boundary = [b.decode() if isinstance(b, bytes) else str(b)
                        for b in np.atleast_1d(group["box"].attrs.get("boundary", []))]
            if "position" in group and "periodic" in boundary:
                self.expect("image" in group, "images", group.name, "positions in a periodic "
                            "box without an image element (no unwrapped trajectory)")

    def timeline(self):
        for group in self.f.get("particles", {}).values():
            time = group.get("position/time")
            if time is not None and time.ndim == 1 and time.shape[0]:
                self.expect(time[0] == 0, "timeline", time.name,
                            f"starts at {time[0]}, not at the initial state t = 0")
        for g in self.time_dependent_elements().values():
            if "time" in g and g["time"].ndim == 1:
                self.expect(np.all(np.diff(g["time"][()]) > 0), "timeline", g["time"].name,
                            "two samples at one time")

    def unit_presence(self):
        if "h5md/modules/units" not in self.f:
            return
        for g in self.time_dependent_elements().values():
            self.expect("unit" not in g["step"].attrs, "unit_presence", g["step"].name,
                        "a step is a count: no unit")
            for name in ("value", "time"):
                if name not in g:
                    continue
                ds = g[name]
                if ds.dtype.kind in FLOAT:
                    self.expect("unit" in ds.attrs, "unit_presence", ds.name, "no unit")
                else:
                    self.expect("unit" not in ds.attrs, "unit_presence", ds.name,
                                "an Integer count with a unit")

    RULES = ("metadata", "elements", "box", "particles", "units", "shared_sampling",
             "cuboid_box", "images", "timeline", "unit_presence")

    def run(self):
        for rule in self.RULES:
            getattr(self, rule)()
        return self.failures


def check(path):
    """The rules `path` breaks, one line each ([] when it keeps them all)."""
    with h5py.File(path, "r") as f:
        return Checker(f).run()


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    bad = 0
    for path in argv[1:]:
        failures = check(path)
        for failure in failures:
            print(f"h5md_check: {path}: {failure}", file=sys.stderr)
        bad += bool(failures)
        if not failures:
            print(f"h5md_check: {path}: keeps the {len(Checker.RULES)} rules")
    return 1 if bad else 0

if __name__ == "__main__":
    sys.exit(main(sys.argv))
