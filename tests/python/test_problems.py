"""Problems, meshes, paths and poses from Python; the bad-input corpus gives
the CLI's messages as rrrt.InputError (a ValueError)."""
import os
import tempfile
import unittest

import numpy as np

import rrrt
from rrrt_test_support import BAD_INPUTS, GOOD_CFG, NOTCH_CFG, cube, manifest, omplapp, run_rrrt


class Problems(unittest.TestCase):
    def test_load_problem(self):
        p = rrrt.load_problem(GOOD_CFG)
        self.assertEqual(p.name, "corpus")
        np.testing.assert_array_equal(p.start, [3, 0, 0, 0, 0, 0, 1])
        np.testing.assert_array_equal(p.goal, [-3, 0, 0, 0, 0, 0, 1])
        np.testing.assert_array_equal(p.bounds[0], [-5, -5, -5])
        np.testing.assert_array_equal(p.bounds[1], [5, 5, 5])
        self.assertIsNone(p.time_limit)
        self.assertEqual(p.robot.num_triangles, 12)
        self.assertGreater(p.world.num_triangles, 0)
        self.assertIn("corpus", repr(p))

    def test_robot_recentred_as_the_cli_says(self):
        # robot_origin = mean: the body-frame robot is the mesh shifted by the
        # origin `rrrt mesh-info` reports (OMPL.app's rule).
        p = rrrt.load_problem(GOOD_CFG)
        mesh = rrrt.load_mesh(p.robot_mesh)
        code, out, _ = run_rrrt("mesh-info", p.robot_mesh, "--json")
        self.assertEqual(code, 0)
        import json
        origin = np.array(json.loads(out)["robot_origin"])
        np.testing.assert_allclose(p.robot.vertices, mesh.vertices - origin, rtol=0, atol=1e-12)

    def test_mesh_stats_match_mesh_info(self):
        import json
        for f in (os.path.join(BAD_INPUTS, "good", "robot.obj"), os.path.join(BAD_INPUTS, "good", "world.obj")):
            stats = rrrt.load_mesh(f).stats()
            code, out, _ = run_rrrt("mesh-info", f, "--json")
            self.assertEqual(code, 0)
            cli = json.loads(out)
            for key in ("vertices", "distinct_points", "triangles", "closed", "components", "consistently_oriented"):
                self.assertEqual(stats[key], cli[key], key)
            self.assertEqual(stats["edges"], cli["edges"])
            self.assertEqual(stats["duplicate_triangles"], cli["duplicate_triangles"])
            np.testing.assert_array_equal(stats["bounds"][0], cli["bounds"]["min"])

    def test_mesh_from_numpy(self):
        v, f = cube(half=1.0)
        m = rrrt.Mesh(v, f, name="cube")
        np.testing.assert_array_equal(m.vertices, v)
        np.testing.assert_array_equal(m.faces, f)
        s = m.stats()
        self.assertEqual((s["vertices"], s["triangles"], s["edges"]["total"], s["edges"]["boundary"]), (8, 12, 18, 0))
        self.assertTrue(s["closed"])
        self.assertTrue(s["consistently_oriented"])
        self.assertEqual(s["components"], 1)
        self.assertEqual(s["degenerate_triangles"]["total"], 0)
        # A zero-area (collinear) triangle and a repeated index, counted apart.
        m2 = rrrt.Mesh([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2], [0, 0, 1]])
        d = m2.stats()["degenerate_triangles"]
        self.assertEqual((d["collinear"], d["repeated_index"], d["first"]), (1, 1, [0, 1]))

    def test_bad_mesh_arrays(self):
        v, f = cube()
        cases = [
            (lambda: rrrt.Mesh(v[:, :2], f), r"vertices: expected a \(V, 3\) array of numbers, got shape \(8, 2\)"),
            (lambda: rrrt.Mesh(v, f.astype(float)), r"faces: expected an \(F, 3\) array of integer vertex indices"),
            (lambda: rrrt.Mesh(v, f[:, :2]), r"faces: expected an \(F, 3\)"),
            (lambda: rrrt.Mesh(v, f + 1), r"faces\[\d+\]: vertex index 8 out of range \(expected 0 to 7\)"),
            (lambda: rrrt.Mesh(v, -f), r"faces\[\d+\]: vertex index -\d out of range"),
            (lambda: rrrt.Mesh(np.where(v > 0, np.nan, v), f), r"vertices\[\d+\]: not a finite point"),
            (lambda: rrrt.Mesh("abc", f), r"vertices: expected"),
        ]
        for call, pattern in cases:
            with self.assertRaisesRegex(rrrt.InputError, pattern):
                call()
        self.assertTrue(issubclass(rrrt.InputError, ValueError))

    def test_scene_from_numpy_and_an_empty_robot(self):
        v, f = cube()
        scene = rrrt.Scene(rrrt.Mesh(v, f), [rrrt.Mesh(v + 3, f)])
        self.assertEqual(len(scene.obstacles), 1)
        self.assertIs(scene.backend("cgal").collide([0, 0, 0, 0, 0, 0, 1]), False)
        empty = rrrt.Scene(rrrt.Mesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=int)), [rrrt.Mesh(v, f)])
        with self.assertRaises(ValueError):
            empty.backend("cgal")
        with self.assertRaisesRegex(ValueError, "unknown collision backend 'ode', expected one of: cgal, fcl"):
            scene.backend("ode")

    def test_paths_round_trip(self):
        poses = rrrt.random_poses([-1, -1, -1], [1, 1, 1], 20, seed=3)
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "p.path")
            rrrt.save_path(poses, f)
            np.testing.assert_array_equal(rrrt.load_path(f), poses)

    def test_random_poses_are_seeded(self):
        p = rrrt.load_problem(NOTCH_CFG)
        a = rrrt.random_poses(p, 500, seed=7)
        self.assertEqual(a.shape, (500, 7))
        np.testing.assert_array_equal(a, rrrt.random_poses(p, 500, seed=7))
        self.assertFalse(np.array_equal(a, rrrt.random_poses(p, 500, seed=8)))
        lo, hi = p.bounds
        self.assertTrue(np.all(a[:, :3] >= lo) and np.all(a[:, :3] <= hi))
        np.testing.assert_allclose(np.linalg.norm(a[:, 3:], axis=1), 1, rtol=0, atol=1e-15)

    def test_shared_problem(self):
        p = rrrt.load_problem(omplapp(self, "alpha-1.5.cfg"))
        self.assertEqual((p.robot.num_triangles, p.world.num_triangles), (2016, 2016))


class BadInputCorpus(unittest.TestCase):
    """Each corpus file: the exception carries the message the CLI prints."""

    def expect_corpus(self, kind, call, at_least):
        cases = manifest(kind)
        self.assertGreater(len(cases), at_least)
        for path, expected, names in cases:
            with self.subTest(path=path):
                with self.assertRaises(ValueError) as caught:
                    call(path)
                self.assertIn(expected, str(caught.exception))
                self.assertIn(os.path.normpath(names), str(caught.exception))

    def test_meshes(self):
        self.expect_corpus("mesh", rrrt.load_mesh, 50)

    def test_problems(self):
        self.expect_corpus("problem", rrrt.load_problem, 20)

    def test_paths(self):
        self.expect_corpus("path", rrrt.load_path, 10)

    def test_line_numbers(self):
        with self.assertRaisesRegex(ValueError, r"bad_number\.cfg:6: key 'start\.y': 'abc' is not a number"):
            rrrt.load_problem(os.path.join(BAD_INPUTS, "problems", "bad_number.cfg"))


if __name__ == "__main__":
    unittest.main(verbosity=2)
