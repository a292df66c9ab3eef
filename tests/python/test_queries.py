"""Backend queries from Python: hand-computed answers, a batch equal to the
same poses one by one (10,000 poses, both backends), the GIL released
during a batch, bad poses."""
import sys
import threading
import unittest

import numpy as np

import rrrt
from rrrt_test_support import NOTCH_CFG, cube

IDENTITY = np.array([0, 0, 0, 0, 0, 0, 1.0])


def at(x, y=0.0, z=0.0):
    return np.array([x, y, z, 0, 0, 0, 1.0])


def two_cubes():
    """Unit cubes: the robot at its body origin, the obstacle centred at x = 3."""
    v, f = cube()
    return rrrt.Scene(rrrt.Mesh(v, f, "robot"), [rrrt.Mesh(v + [3, 0, 0], f, "obstacle")])


class HandComputed(unittest.TestCase):
    def test_collide(self):
        for name in ("cgal", "fcl"):
            b = two_cubes().backend(name)
            self.assertEqual(b.name, name)
            self.assertIs(b.collide(IDENTITY), False)
            self.assertIs(b.collide(at(2.1)), True)
            np.testing.assert_array_equal(b.collide(np.stack([IDENTITY, at(2.1), at(5)])), [False, True, False])
        exact = two_cubes().backend("cgal")
        self.assertTrue(exact.exact and exact.capabilities["containment"])
        self.assertIs(exact.collide(at(2.0)), True)  # touching is collision
        v, f = cube(half=0.25)
        small = rrrt.Scene(rrrt.Mesh(v, f), [rrrt.Mesh(*cube(centre=(3, 0, 0)))]).backend("cgal")
        w = small.collide(at(3.0), witness=True)  # robot inside the closed obstacle, no surface contact
        self.assertEqual((w["in_collision"], w["by_containment"], w["undecided"]), (True, True, False))
        np.testing.assert_array_equal(w["pair"], [-1, -1, -1])
        w = exact.collide(at(2.1), witness=True)
        self.assertFalse(w["by_containment"])
        self.assertEqual(w["pair"][0], 0)
        self.assertTrue(0 <= w["pair"][1] < 12 and 0 <= w["pair"][2] < 12)

    def test_distance(self):
        b = two_cubes().backend("cgal")
        self.assertEqual(b.distance(IDENTITY), 2.0)
        self.assertEqual(b.distance(at(2.1)), 0.0)
        self.assertEqual(b.distance(at(3.0)), 0.0)
        d = b.distance(at(0.5), witnesses=True)
        self.assertEqual(d["distance"], 1.5)
        self.assertEqual(d["robot_point"][0], 1.0)
        self.assertEqual(d["obstacle_point"][0], 2.5)
        self.assertGreaterEqual(b.distance(IDENTITY, upper_bound=1.0), 1.0)
        self.assertAlmostEqual(two_cubes().backend("fcl").distance(IDENTITY), 2.0, places=9)

    def test_contacts(self):
        b = two_cubes().backend("cgal")
        c = b.contacts(at(1.9995), eps=1e-3)
        self.assertFalse(c["in_collision"])
        self.assertGreater(len(c["kind"]), 0)
        np.testing.assert_allclose(c["separation"], 5e-4, rtol=1e-6)
        np.testing.assert_allclose(c["normal"], np.tile([-1.0, 0, 0], (len(c["kind"]), 1)), atol=1e-12)
        self.assertTrue(set(c["kind"]) <= {"VF", "FV", "EE", "VE", "EV", "VV"})
        self.assertTrue(np.all(c["exact_side"] == 1))
        self.assertEqual(len(b.contacts(IDENTITY, eps=1e-3)["kind"]), 0)
        with self.assertRaises(RuntimeError):
            two_cubes().backend("fcl").contacts(IDENTITY)


class BatchEqualsSingle(unittest.TestCase):
    """10,000 seeded poses in the notch scene, near and far from contact."""

    @classmethod
    def setUpClass(cls):
        cls.problem = rrrt.load_problem(NOTCH_CFG)
        cls.poses = rrrt.random_poses(cls.problem, 10000, seed=11)

    def test_collide(self):
        for name in ("cgal", "fcl"):
            b = self.problem.backend(name)
            batch = b.collide(self.poses)
            self.assertEqual((batch.shape, batch.dtype), ((10000,), np.bool_))
            single = np.array([b.collide(p) for p in self.poses])
            np.testing.assert_array_equal(batch, single)
            self.assertTrue(0 < batch.sum() < len(batch), name)  # both answers occur
            w = b.collide(self.poses, witness=True)
            np.testing.assert_array_equal(w["in_collision"], batch)
            for i in np.flatnonzero(batch)[:200]:
                np.testing.assert_array_equal(w["pair"][i], b.collide(self.poses[i], witness=True)["pair"])

    def test_distance(self):
        for name in ("cgal", "fcl"):
            b = self.problem.backend(name)
            batch = b.distance(self.poses)
            single = np.array([b.distance(p) for p in self.poses])
            np.testing.assert_array_equal(batch, single)
            # Zero exactly where the exact backend says collision.
            if name == "cgal":
                np.testing.assert_array_equal(batch == 0, b.collide(self.poses))
        b = self.problem.backend("cgal")
        w = b.distance(self.poses[:500], witnesses=True)
        for i in range(500):
            one = b.distance(self.poses[i], witnesses=True)
            for key in ("distance", "robot_point", "obstacle_point", "pair"):
                np.testing.assert_array_equal(w[key][i], one[key])

    def test_contacts(self):
        b = self.problem.backend("cgal")
        batch = b.contacts(self.poses, eps=0.05)
        self.assertGreater(len(batch["kind"]), 0)
        np.testing.assert_array_equal(batch["in_collision"], b.collide(self.poses))
        for i in np.unique(batch["pose"])[:300]:
            one = b.contacts(self.poses[i], eps=0.05)
            rows = batch["pose"] == i
            for key in ("kind", "triangles", "robot_feature", "obstacle_feature", "robot_point", "normal",
                        "separation", "exact_side"):
                np.testing.assert_array_equal(batch[key][rows], one[key], key)


class Gil(unittest.TestCase):
    def test_batch_releases_the_gil(self):
        # With a switch interval far longer than the batch, this thread gets
        # the GIL back while the batch runs only if the batch released it.
        b = rrrt.load_problem(NOTCH_CFG).backend("cgal")
        poses = rrrt.random_poses(rrrt.load_problem(NOTCH_CFG), 20000, seed=2)
        started, state = threading.Event(), {"done": False}

        def work():
            started.set()
            b.distance(poses)
            state["done"] = True

        old = sys.getswitchinterval()
        sys.setswitchinterval(30.0)
        try:
            t = threading.Thread(target=work)
            t.start()
            started.wait()
            seen_running = not state["done"]
            t.join()
        finally:
            sys.setswitchinterval(old)
        self.assertTrue(seen_running, "the batch query held the GIL")
        self.assertTrue(state["done"])


class BadPoses(unittest.TestCase):
    def test_messages(self):
        b = two_cubes().backend("cgal")
        cases = [
            (np.zeros(6), r"poses: expected a \(7,\) or \(N, 7\) array \(x y z qx qy qz qw\), got shape \(6,\)"),
            (np.zeros((4, 6)), r"got shape \(4, 6\)"),
            (np.zeros((2, 7, 1)), r"got shape \(2, 7, 1\)"),
            ([[0, 0, 0, 0, 0, 0, 1], [0, 0, 0, 0, 0, 0, 2]], r"poses\[1\]: quaternion .* \(expected 1 within 1e-6\)"),
            ([0, 0, np.nan, 0, 0, 0, 1], r"poses: .*finite"),
            ("seven", r"poses: expected a \(7,\) or \(N, 7\) array of numbers"),
            (None, r"poses: expected"),
        ]
        for poses, pattern in cases:
            for query in (b.collide, b.distance, b.contacts):
                with self.subTest(poses=repr(poses), query=query.__name__):
                    with self.assertRaisesRegex(rrrt.InputError, pattern):
                        query(poses)
        with self.assertRaisesRegex(ValueError, "upper_bound: expected a positive number"):
            b.distance(IDENTITY, upper_bound=0)
        with self.assertRaisesRegex(ValueError, "eps: expected a finite distance >= 0"):
            b.contacts(IDENTITY, eps=-1)
        # Quaternions within 1e-6 of unit length are normalized, as in .path files.
        self.assertIs(b.collide([2.1, 0, 0, 0, 0, 0, 1 + 5e-7]), True)
        self.assertEqual(b.collide(np.zeros((0, 7))).shape, (0,))


if __name__ == "__main__":
    unittest.main(verbosity=2)
