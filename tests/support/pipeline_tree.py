"""A scratch copy of the pipeline for tests that run make: the Makefile, mk/, tools/,
params/reference/ and the study files given, with build/bin linked to the stage binaries under
test and the Makefile's `build` rule replaced by a no-op (the binaries are given), as
tests/reliability/make_concurrent.sh builds its tree.

    tree = PipelineTree(source_dir, bin_dir)           # in a fresh temporary folder
    tree.add_study("tiny", {...})                     # or tree.copy_study("params/study/x.json")
    tree.make("tiny", "pipeline")                     # raises with make's output on failure
    tree.results("tiny")                              # <tree>/results/tiny

test_main(module) runs a test script's unittest cases with SOURCE_DIR and BIN_DIR from its
command line.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

STAGES = ("scale", "simulate", "coarsegrain", "lfo", "fit", "continuum", "render")


class PipelineTree:
    def __init__(self, source_dir, bin_dir, extra=()):
        """extra: further folders of the source tree to copy (e.g. "python")."""
        self.src = Path(source_dir).resolve()
        self._tmp = tempfile.TemporaryDirectory(prefix="pipeline_tree_")
        self.root = Path(self._tmp.name)
        shutil.copy(self.src / "Makefile", self.root)
        for d in ("mk", "tools", "params/reference", *extra):
            shutil.copytree(self.src / d, self.root / d,
                            ignore=shutil.ignore_patterns("__pycache__"))
        (self.root / "params/study").mkdir(parents=True)
        b = self.root / "build/bin"
        b.mkdir(parents=True)
        for s in STAGES:
            os.symlink(Path(bin_dir).resolve() / s, b / s)
        (self.root / "build/.deps-ok").touch()
        # render finds its gnuplot scripts in ./stages/render/gnuplot when not beside its source
        (self.root / "stages/render").mkdir(parents=True)
        os.symlink(self.src / "stages/render/gnuplot", self.root / "stages/render/gnuplot")
        (self.root / "no_build.mk").write_text("build:\n\t@true\n")

    def add_study(self, name, study):
        (self.root / "params/study" / f"{name}.json").write_text(json.dumps(study, indent=1))

    def copy_study(self, relative_path):
        p = self.src / relative_path
        shutil.copy(p, self.root / "params/study" / p.name)
        return p.stem

    def make(self, study, *goals, jobs=2):
        cmd = ["make", "-f", "Makefile", "-f", "no_build.mk", f"STUDY={study}", f"-j{jobs}",
               *goals]
        r = subprocess.run(cmd, cwd=self.root, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stdout[-4000:]}")
        return r.stdout

    def results(self, study):
        return self.root / "results" / study

    def close(self):
        self._tmp.cleanup()


def test_main(module):
    """The command line of a test script that uses a tree: SOURCE_DIR BIN_DIR [unittest
    arguments]; sets module.SRC and module.BIN (resolved paths), then runs its tests."""
    if len(sys.argv) < 3:
        print(module.__doc__, file=sys.stderr)
        sys.exit(2)
    module.SRC, module.BIN = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
    unittest.main(module=module, argv=sys.argv[:1] + sys.argv[3:], verbosity=2)
