import numpy as np

from modexp import cpg


def test_control_array_matches_the_formula():
    rng = np.random.default_rng(1)
    m, nstep, dt = 3, 50, 0.01
    x = rng.uniform([0, -0.3, 1, 0] * m, [1, 0.3, 8, 6] * m, size=(2, 4 * m))
    u = cpg.control(x, nstep, dt, limit=np.pi / 2)
    assert u.shape == (2, nstep, m)
    for b in range(2):
        for i in range(m):
            A, O, w, phi = x[b, 4 * i:4 * i + 4]
            for k in (0, 17, nstep - 1):
                t = (k + 1) * dt
                assert np.isclose(u[b, k, i], A * np.sin(w * t + phi) + O)


def test_control_is_clipped_to_the_joint_range():
    x = np.array([[3.0, 1.0, 1.0, 0.0]])
    assert np.abs(cpg.control(x, 400, 0.01, limit=1.5)).max() == 1.5


def test_bounds_follow_the_config():
    lo, hi = cpg.bounds(2, {"amplitude": [0, 1], "offset": [-1, 1], "frequency": [2, 3], "phase": [0, 6]})
    assert lo.tolist() == [0, -1, 2, 0, 0, -1, 2, 0]
    assert hi.tolist() == [1, 1, 3, 6, 1, 1, 3, 6]
