#!/usr/bin/env python3
"""tools/pipeline_progress.py's model, on made-up runs: the schedule of the runs left on the
jobs (chained starts wait for the S_d before them), the cost of a run from the measured runs (the
nearest d of its family; the built-in speed times the machine's for a family not measured), the
job count from MAKEFLAGS and the dry run's MAKEFLAGS without the job server.

usage: test_progress_model.py SOURCE_DIR
"""
import importlib.util
import os
import sys
import unittest

spec = importlib.util.spec_from_file_location(
    "pipeline_progress", os.path.join(sys.argv[1] if len(sys.argv) > 1 else ".",
                                      "tools/pipeline_progress.py"))
pp = importlib.util.module_from_spec(spec)
spec.loader.exec_module(pp)


def run(family, d, N, t=100.0, r=0.9):
    return {"family": family, "d": d, "N": N, "t": t, "r": r, "parent": None}


class Schedule(unittest.TestCase):
    # two S_d, two seeds each; the second starts from the first's profile
    todo = {"a/1": 10.0, "a/2": 10.0, "b/1": 20.0, "b/2": 20.0}
    after = {"b/1": {"a/1", "a/2"}, "b/2": {"a/1", "a/2"}}

    def test_jobs_and_chain(self):
        self.assertAlmostEqual(pp.makespan(dict(self.todo), {}, self.after, 1), 60)
        self.assertAlmostEqual(pp.makespan(dict(self.todo), {}, self.after, 2), 30)
        # more jobs than runs cannot beat the chain (critical path 10 + 20)
        self.assertAlmostEqual(pp.makespan(dict(self.todo), {}, self.after, 8), 30)
        # unchained: all four at once
        self.assertAlmostEqual(pp.makespan(dict(self.todo), {}, {}, 4), 20)

    def test_running_first(self):
        todo = {k: v for k, v in self.todo.items() if k != "a/1"}
        # a/1 has 5 s left: a/2 ends at 10, then the b runs in parallel
        self.assertAlmostEqual(pp.makespan(todo, {"a/1": 5.0}, self.after, 2), 30)
        self.assertAlmostEqual(pp.makespan(todo, {"a/1": 15.0}, self.after, 2), 35)

    def test_longest_first(self):
        # 3 runs of 10, 10, 20 on 2 jobs: the 20 first gives 20, not 30
        self.assertAlmostEqual(pp.makespan({"x": 10.0, "y": 10.0, "z": 20.0}, {}, {}, 2), 20)


class Cost(unittest.TestCase):
    def test_no_measurement_uses_the_builtin_speed(self):
        m = pp.CostModel([])
        r = run("dissipative", 0.125, 2400, 300)
        # the paper study's dissipative d = 1/8 run: about 95 s
        self.assertAlmostEqual(m.cost(r), pp.OVERHEAD_S + pp.BUILTIN_K["dissipative"] * 2400 * 300 * 8)
        self.assertTrue(60 < m.cost(r) < 130, m.cost(r))
        self.assertIn("no run measured", m.describe())

    def test_nearest_d_of_the_family(self):
        fast, slow = run("dissipative", 1, 300), run("dissipative", 0.5, 600)
        wall_fast = pp.OVERHEAD_S + 1e-5 * pp.work(fast)
        wall_slow = pp.OVERHEAD_S + 4e-5 * pp.work(slow)
        m = pp.CostModel([(fast, wall_fast), (slow, wall_slow)])
        # d = 0.25 is nearest 0.5: its k, scaled by N t / d
        target = run("dissipative", 0.25, 1200)
        self.assertAlmostEqual(m.cost(target), pp.OVERHEAD_S + 4e-5 * pp.work(target))
        self.assertAlmostEqual(m.cost(run("dissipative", 2, 150)),
                               pp.OVERHEAD_S + 1e-5 * pp.work(run("dissipative", 2, 150)))
        self.assertIn("2 measured runs", m.describe())

    def test_other_family_scaled_by_the_machine(self):
        d = run("dissipative", 1, 300)
        # this machine runs the dissipative family 3 times slower than the built-in speed
        m = pp.CostModel([(d, pp.OVERHEAD_S + 3 * pp.BUILTIN_K["dissipative"] * pp.work(d))])
        q = run("quasi_elastic", 1, 800, r=0.99)
        self.assertAlmostEqual(m.cost(q), pp.OVERHEAD_S + 3 * pp.BUILTIN_K["quasi_elastic"] * pp.work(q))


class MakeFlags(unittest.TestCase):
    def test_jobs(self):
        for flags, jobs in ((" -j2 --jobserver-auth=3,4", 2), ("k -j12 --jobserver-auth=3,4 -- STUDY=ci", 12),
                            ("", 1), ("s -- JOBS=-j4", 1), (" -j --jobserver-auth=3,4", 1 << 20)):
            os.environ["MAKEFLAGS"] = flags
            self.assertEqual(pp.make_jobs(None), jobs, flags)
        self.assertEqual(pp.make_jobs(3), 3)

    def test_strip_jobs(self):
        self.assertEqual(pp.strip_jobs("k -j2 --jobserver-auth=3,4 -- STUDY=ci R=x"),
                         "k -- STUDY=ci R=x")
        self.assertEqual(pp.strip_jobs(" -j2 --jobserver-auth=3,4"), "")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
