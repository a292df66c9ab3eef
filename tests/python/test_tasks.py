"""Whole tasks from Python against the rrrt program: the discrete path
check and certification (same outcomes as `rrrt check`), planning (same
tree and statistics as `rrrt plan` for the same seed), rendering (the
pixels `rrrt render` writes) and validation (the counts `rrrt validate`
prints)."""
import json
import os
import re
import tempfile
import unittest

import numpy as np

import rrrt
from rrrt_test_support import BAD_INPUTS, GOOD_CFG, NOTCH_CFG, manifest, omplapp, run_rrrt

# good.cfg: a cube robot from x = 3 to x = -3, a cube obstacle in between.
THROUGH = np.array([[3, 0, 0, 0, 0, 0, 1], [-3, 0, 0, 0, 0, 0, 1.0]])
AROUND = np.array([[3, 0, 0, 0, 0, 0, 1], [3, 3, 0, 0, 0, 0, 1], [-3, 3, 0, 0, 0, 0, 1], [-3, 0, 0, 0, 0, 0, 1.0]])


class Paths(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.problem = rrrt.load_problem(GOOD_CFG)
        cls.tmp = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path_file(self, poses, name):
        f = os.path.join(self.tmp.name, name)
        rrrt.save_path(poses, f)
        return f

    def test_certify_like_the_cli(self):
        for poses, name in ((THROUGH, "through"), (AROUND, "around")):
            f = self.path_file(poses, name + ".path")
            c = rrrt.certify(self.problem, f)
            same = rrrt.certify(self.problem, poses)
            self.assertEqual({k: v for k, v in same.items() if k != "pose"}, {k: v for k, v in c.items() if k != "pose"})
            code, out, _ = run_rrrt("check", GOOD_CFG, "--path", f, "--certify", "--quiet")
            self.assertEqual(code, 0 if c["certified"] else 1)
            if c["certified"]:
                self.assertIn(f"path: certified (every segment proven collision-free; {c['clearance_queries']} "
                              "clearance queries)", out)
            else:
                self.assertEqual(c["outcome"], "collision")
                self.assertIn(f"path: collides at segment 0-1, s = {c['s']:.17g}", out)
                self.assertEqual(c["verdict"], f"collides at segment 0, s = {c['s']:.17g}")
                self.assertIs(self.problem.backend("cgal").collide(c["pose"]), True)
        self.assertFalse(rrrt.certify(self.problem, THROUGH)["certified"])
        self.assertTrue(rrrt.certify(self.problem, AROUND)["certified"])

    def test_certify_shared_path(self):
        cfg, path = omplapp(self, "alpha-1.5.cfg"), omplapp(self, "alpha-1.5.path")
        c = rrrt.certify(rrrt.load_problem(cfg), path)
        code, out, _ = run_rrrt("check", cfg, "--path", path, "--certify", "--quiet")
        self.assertEqual((code, c["certified"], c["segments"]), (0, True, 102))
        self.assertIn(f"{c['clearance_queries']} clearance queries", out)

    def test_check_path_like_the_cli(self):
        for poses, name in ((THROUGH, "through"), (AROUND, "around")):
            f = self.path_file(poses, name + ".path")
            for backend in ("cgal", "fcl"):
                c = rrrt.check_path(self.problem, f, backend=backend, resolution=0.05)
                code, out, _ = run_rrrt("check", GOOD_CFG, "--path", f, "--backend", backend, "--resolution", "0.05",
                                        "--quiet")
                self.assertEqual(code, 0 if c["free"] else 1)
                checked = f"{c['poses']} poses and {c['interpolated']} interpolated poses checked"
                self.assertIn(checked, out)
                for hit in c["colliding_segments"]:
                    self.assertIn(f"path segment {hit['segment']}-{hit['segment'] + 1}: {hit['description']} at t = "
                                  f"{hit['t']:.6g}", out)
        self.assertFalse(rrrt.check_path(self.problem, THROUGH)["free"])
        self.assertTrue(rrrt.check_path(self.problem, AROUND)["free"])

    def test_bad_paths(self):
        for path, expected, names in manifest("path"):
            with self.subTest(path=path):
                for call in (rrrt.certify, rrrt.check_path):
                    with self.assertRaises(ValueError) as caught:
                        call(self.problem, path)
                    self.assertIn(expected, str(caught.exception))
                    self.assertIn(os.path.normpath(names), str(caught.exception))
        with self.assertRaisesRegex(ValueError, r"path: expected an \(N, 7\) array of poses or a \.path file"):
            rrrt.certify(self.problem, THROUGH[0])
        with self.assertRaisesRegex(ValueError, "resolution: expected a finite"):
            rrrt.check_path(self.problem, AROUND, resolution=0)
        # One pose: the CLI's verdict.
        self.assertEqual(rrrt.certify(self.problem, THROUGH[:1])["verdict"],
                         "not certified: a path needs at least 2 poses")


class Planning(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.problem = rrrt.load_problem(NOTCH_CFG)

    def test_same_run_as_the_cli(self):
        r = rrrt.plan(self.problem, planner="rrrt", seed=3, max_iterations=300, params={"candidates": 8})
        with tempfile.TemporaryDirectory() as d:
            stats, path = os.path.join(d, "s.json"), os.path.join(d, "p.path")
            code, out, _ = run_rrrt("plan", NOTCH_CFG, "--planner", "rrrt", "--seed", "3", "--max-iterations", "300",
                                    "--param", "candidates=8", "--stats-json", stats, "--path-out", path, "--quiet")
            self.assertEqual(code, 0 if r.solved else 1)
            with open(stats) as f:
                cli = json.load(f)
            if r.solved:
                np.testing.assert_array_equal(rrrt.load_path(path), r.path)
        s = r.statistics
        for key in ("planner", "seed", "status", "solved", "certified", "iterations", "tree_size", "path_waypoints",
                    "collision_queries", "contact_queries", "settings"):
            self.assertEqual(s[key], cli[key], key)
        self.assertEqual(s["settings"]["candidates"], "8")
        self.assertEqual(r.status, s["status"])
        self.assertEqual(len(r.tree["poses"]), s["tree_size"])
        self.assertEqual(r.summary.split(":")[0], out.split(":")[0])

    def test_solves_certifies_and_repeats(self):
        r = rrrt.plan(self.problem, planner="birrrt", seed=1, time_limit=60, max_iterations=4000)
        self.assertTrue(r.solved, r.summary)
        self.assertTrue(r.certified)
        self.assertEqual(r.path.shape[1], 7)
        np.testing.assert_array_equal(r.path[0], self.problem.start)
        np.testing.assert_allclose(r.path[-1], self.problem.goal, atol=1e-12)
        self.assertTrue(rrrt.certify(self.problem, r.path)["certified"])
        t = r.tree
        self.assertTrue(np.all(t["parent"] < np.arange(len(t["parent"]))))
        self.assertTrue(set(t["tag"]) <= {"start", "free", "contact", "retracted", "enhancement", "goal"})
        again = rrrt.plan(self.problem, planner="birrrt", seed=1, time_limit=60, max_iterations=4000)
        np.testing.assert_array_equal(again.path, r.path)
        np.testing.assert_array_equal(again.tree["poses"], t["poses"])
        other = rrrt.plan(self.problem, planner="birrrt", seed=2, time_limit=60, max_iterations=4000)
        self.assertFalse(np.array_equal(other.tree["poses"][: len(t["poses"])], t["poses"][: len(other.tree["poses"])]))

    def test_ompl_planners_and_the_baseline(self):
        p = rrrt.load_problem(GOOD_CFG)
        r = rrrt.plan(p, planner="ompl:RRTConnect", seed=1, time_limit=20)
        self.assertTrue(r.solved, r.summary)
        self.assertTrue(rrrt.certify(p, r.path)["certified"])
        b = rrrt.plan(p, planner="omplapp:RRTConnect", seed=1, time_limit=20)
        s = b.statistics
        self.assertTrue(s["baseline"])
        self.assertEqual(s["backend"], "fcl")
        self.assertIn("omplapp", s)
        if b.solved:  # OMPL's answer; the exact verdict came after the clock
            self.assertEqual(s["path_check"], rrrt.certify(p, b.path)["verdict"])

    def test_timeout_is_a_status(self):
        r = rrrt.plan(rrrt.load_problem(NOTCH_CFG), planner="rrt", seed=1, max_iterations=20)
        self.assertFalse(r.solved)
        self.assertEqual(r.path.shape, (0, 7))
        self.assertEqual(r.statistics["stop_reason"], "iteration limit")

    def test_bad_requests(self):
        p = self.problem
        cases = [
            (dict(planner="nosuch"), "unknown planner 'nosuch' (known: portfolio, rrt, ranged-rrt, rrrt, birrt, birrrt)"),
            (dict(params={"nosuch": 1}), "unknown parameter 'nosuch'"),
            (dict(params={"range": -1}), "parameter range: -1 is out of range"),
            (dict(time_limit=0), "time_limit: 0.0 is not a positive number of seconds"),
            (dict(time_limit=float("nan")), "time_limit: nan is not a positive number of seconds"),
            (dict(memory_limit=-1), "memory_limit: -1.0 is not a positive number of MB"),
            (dict(max_iterations=0), "max_iterations: expected a whole number >= 1"),
            (dict(backend="ode"), "unknown collision backend 'ode'"),
        ]
        for kwargs, message in cases:
            with self.subTest(kwargs=kwargs):
                with self.assertRaises(ValueError) as caught:
                    rrrt.plan(p, max_iterations=kwargs.pop("max_iterations", 10), **kwargs)
                self.assertIn(message, str(caught.exception))

    def test_invalid_queries_name_the_cfg(self):
        cases = manifest("query")
        self.assertGreater(len(cases), 3)
        for cfg, expected, names in cases:
            with self.subTest(cfg=cfg):
                with self.assertRaises(ValueError) as caught:
                    rrrt.plan(rrrt.load_problem(cfg), planner="rrt", max_iterations=10)
                self.assertIn(expected, str(caught.exception))
                self.assertIn(os.path.normpath(names), str(caught.exception))


class Rendering(unittest.TestCase):
    def test_same_pixels_as_the_cli(self):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.image
        p = rrrt.load_problem(GOOD_CFG)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.path")
            rrrt.save_path(AROUND, path)
            mine, cli = os.path.join(d, "py.png"), os.path.join(d, "cli.png")
            image = rrrt.render(p, path=AROUND, out=mine, size=(160, 120), translucent=True, azimuth=60, ghosts=2)
            self.assertEqual((image.shape, image.dtype), ((120, 160, 4), np.uint8))
            code, _, err = run_rrrt("render", GOOD_CFG, "--path", path, "--out", cli, "--size", "160x120",
                                    "--translucent", "--azimuth", "60", "--ghosts", "2", "--quiet")
            self.assertEqual(code, 0, err)
            a, b = matplotlib.image.imread(mine), matplotlib.image.imread(cli)
            np.testing.assert_array_equal(a, b)
            np.testing.assert_array_equal(np.round(a * 255).astype(np.uint8), image[:, :, : a.shape[2]])
            self.assertGreater(len(np.unique(image.reshape(-1, 4), axis=0)), 10)  # not a blank image

    def test_plan_result_and_tree_file(self):
        p = rrrt.load_problem(NOTCH_CFG)
        r = rrrt.plan(p, planner="rrrt", seed=1, max_iterations=50)
        image = rrrt.render(p, path=None, tree=r, size="64x48", fit="scene", color_by="time")
        self.assertEqual(image.shape, (48, 64, 4))

    def test_bad_options(self):
        p = rrrt.load_problem(GOOD_CFG)
        cases = [
            (dict(size="40x0"), "--size: 40x0 is out of range (expected 1 to 16384 pixels each way)"),
            (dict(size="big"), "--size: 'big' is not WxH"),
            (dict(fit="all"), "--fit: 'all' is not a fit (expected content, scene or bounds)"),
            (dict(elevation=100), "--elevation: 100 is out of range"),
            (dict(colour="red"), "unknown option '--colour'"),
            (dict(out="/tmp/x.jpg"), "out: '/tmp/x.jpg' must name a .png file"),
            (dict(out="/no/such/dir/x.png"), "directory '/no/such/dir' does not exist"),
            (dict(tree=5), "tree: expected a PlanResult or the name of a tree file"),
            (dict(path=np.zeros((2, 5))), "path: expected a (7,) or (N, 7) array"),
        ]
        for kwargs, message in cases:
            with self.subTest(kwargs=kwargs):
                with self.assertRaises(ValueError) as caught:
                    rrrt.render(p, **kwargs)
                self.assertIn(message, str(caught.exception))


class Validation(unittest.TestCase):
    def test_counts_like_the_cli(self):
        v = rrrt.validate(rrrt.load_problem(NOTCH_CFG), samples=150, seed=4)
        code, out, _ = run_rrrt("validate", NOTCH_CFG, "--samples", "150", "--seed", "4", "--quiet")
        self.assertEqual(code, 0)
        for key, label in (("uniform", "uniform"), ("near_contact", "near-contact"), ("all", "all")):
            row = re.search(rf"^{label}\s+(\d+)\s+(\d+)\s+(\d+)\s+\S+\s+(\d+)\s+(\d+)$", out, re.M)
            c = v[key]
            self.assertEqual([int(x) for x in row.groups()],
                             [c["poses"], c["exact_collisions"], c["agree"], c["false_positive"], c["false_negative"]])
        k = len(v["disagreements"]["set"])
        self.assertEqual(k, v["all"]["false_positive"] + v["all"]["false_negative"])
        self.assertEqual(v["disagreements"]["poses"].shape, (k, 7))
        np.testing.assert_array_equal(v["disagreements"]["exact"], ~v["disagreements"]["fcl"])
        again = rrrt.validate(rrrt.load_problem(NOTCH_CFG), samples=150, seed=4)
        np.testing.assert_array_equal(again["disagreements"]["poses"], v["disagreements"]["poses"])
        with self.assertRaisesRegex(ValueError, "samples: expected 1 to"):
            rrrt.validate(rrrt.load_problem(NOTCH_CFG), samples=0)

    def test_several_backends_like_the_cli(self):
        problem = rrrt.load_problem(NOTCH_CFG)
        try:
            problem.backend("bullet")
        except ValueError as e:
            self.skipTest(str(e))  # configured with RRRT_WITH_BULLET=OFF
        v = rrrt.validate(problem, samples=40, seed=5, backends=["fcl", "bullet"])
        code, out, _ = run_rrrt("validate", NOTCH_CFG, "--samples", "40", "--seed", "5", "--backends", "fcl,bullet",
                                "--quiet")
        self.assertEqual(code, 0)
        self.assertEqual(sorted(v["backends"]), ["bullet", "fcl"])
        for name in ("fcl", "bullet"):
            b = v["backends"][name]
            for key, label in (("uniform", "uniform"), ("near_contact", "near-contact"), ("all", "all")):
                row = re.search(rf"^{name}\s+{label}\s+(\d+)\s+(\d+)\s+(\d+)\s+\S+\s+(\d+)\s+(\d+)", out, re.M)
                c = b[key]
                self.assertEqual([int(x) for x in row.groups()],
                                 [c["poses"], c["exact_collisions"], c["agree"], c["false_positive"],
                                  c["false_negative"]])
            np.testing.assert_array_equal(b["disagreements"]["exact"], ~b["disagreements"][name])
        # The first backend's figures at the top level, as with one backend.
        self.assertEqual(v["all"], v["backends"]["fcl"]["all"])
        self.assertTrue(v["backends"]["fcl"]["distance"])
        self.assertFalse(v["backends"]["bullet"]["distance"])
        self.assertTrue(np.isnan(v["backends"]["bullet"]["disagreements"]["bullet_distance"]).all())
        with self.assertRaisesRegex(ValueError, "'cgal' is the exact reference"):
            rrrt.validate(problem, samples=3, backends=["cgal"])
        rows = rrrt.validate_suite(backends=["fcl", "bullet"])
        gap = next(r for r in rows if r["case"] == "vertex_above_face_1e-20")
        self.assertEqual((gap["truth"], gap["cgal"], gap["bullet"]), (False, False, True))

    def test_degenerate_suite(self):
        rows = rrrt.validate_suite()
        code, out, _ = run_rrrt("validate", "--suite", "degenerate", "--quiet")
        self.assertEqual(code, 0)
        cgal = sum(r["cgal"] == r["truth"] for r in rows)
        fcl = sum(r["fcl"] == r["truth"] for r in rows)
        self.assertIn(f"{len(rows)} cases: cgal agrees with the exact ground truth in {cgal}, fcl in {fcl}", out)
        self.assertEqual(cgal, len(rows))


if __name__ == "__main__":
    unittest.main(verbosity=2)
