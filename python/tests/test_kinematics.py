# Kinematics below the surface (Sea.kinematics, Sea.particle_kinematics) against linear theory's
# closed forms recomputed in NumPy, the surface's own time derivative, and `seastate kinematics`.
import numpy as np
import pytest

import seastate
from conftest import SOURCE, cli_json

RHO = 1025.0


def linear_theory(sea, x, y, z, t, depth, gravity=9.8):
    """Linear wave theory (Dean and Dalrymple 1991, ch. 4) summed over the sea's components with
    NumPy's cosh and sinh: velocity, acceleration (..., 3) and dynamic pressure at fixed points."""
    k, w, a, theta = sea.k, sea.w, sea.amplitude, sea.theta
    p = k * (x[:, None] * np.cos(theta) + z[:, None] * np.sin(theta)) - w * t + sea.phase
    if np.isinf(depth):
        ch = sh = cc = np.exp(k * y[:, None])
    else:
        ch = np.cosh(k * (y[:, None] + depth)) / np.sinh(k * depth)
        sh = np.sinh(k * (y[:, None] + depth)) / np.sinh(k * depth)
        cc = np.cosh(k * (y[:, None] + depth)) / np.cosh(k * depth)
    horizontal = a * w * ch * np.cos(p)
    velocity = np.stack([np.sum(np.cos(theta) * horizontal, axis=1),
                         np.sum(a * w * sh * np.sin(p), axis=1),
                         np.sum(np.sin(theta) * horizontal, axis=1)], axis=-1)
    rate = a * w**2 * ch * np.sin(p)
    acceleration = np.stack([np.sum(np.cos(theta) * rate, axis=1),
                             -np.sum(a * w**2 * sh * np.cos(p), axis=1),
                             np.sum(np.sin(theta) * rate, axis=1)], axis=-1)
    pressure = RHO * gravity * np.sum(a * cc * np.cos(p), axis=1)
    eta = np.sum(a * np.cos(p), axis=1)
    return velocity, acceleration, pressure, eta


def test_one_regular_wave_is_airy_theory():
    # One frequency bin, one direction: a single Airy wave in 20 m of water.
    sea = seastate.Sea(wind=10.0, direction=40.0, directions=1, w_min=0.9, w_max=1.0, dw=0.1,
                       depth=20.0)
    assert len(sea) == 1
    a, w, k, theta, phi = (float(v[0]) for v in (sea.amplitude, sea.w, sea.k, sea.theta,
                                                  sea.phase))
    x = np.array([0.0, 12.0, -30.0])
    y = np.array([-a, -5.0, -19.5])  # -a: at or below the surface whatever the phase
    z = np.array([3.0, -7.0, 40.0])
    t = 2.75
    got = sea.kinematics(x, y, z, t)
    assert got["wet"].all()
    p = k * (x * np.cos(theta) + z * np.sin(theta)) - w * t + phi
    h = 20.0
    u = a * w * np.cosh(k * (y + h)) / np.sinh(k * h) * np.cos(p)
    v = a * w * np.sinh(k * (y + h)) / np.sinh(k * h) * np.sin(p)
    assert got["velocity"].shape == (3, 3) and got["dynamic_pressure"].shape == (3,)
    scale = a * w
    np.testing.assert_allclose(got["velocity"][:, 0], u * np.cos(theta), rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(got["velocity"][:, 1], v, rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(got["velocity"][:, 2], u * np.sin(theta), rtol=0, atol=1e-13 * scale)
    # Local acceleration: the time derivative, dp/dt = -w.
    ax = a * w**2 * np.cosh(k * (y + h)) / np.sinh(k * h) * np.sin(p)
    ay = -a * w**2 * np.sinh(k * (y + h)) / np.sinh(k * h) * np.cos(p)
    np.testing.assert_allclose(got["acceleration"][:, 0], ax * np.cos(theta), rtol=0,
                               atol=1e-13 * scale * w)
    np.testing.assert_allclose(got["acceleration"][:, 1], ay, rtol=0, atol=1e-13 * scale * w)
    np.testing.assert_allclose(got["acceleration"][:, 2], ax * np.sin(theta), rtol=0,
                               atol=1e-13 * scale * w)
    pd = RHO * 9.8 * a * np.cosh(k * (y + h)) / np.cosh(k * h) * np.cos(p)
    np.testing.assert_allclose(got["dynamic_pressure"], pd, rtol=1e-13, atol=1e-13 * RHO * 9.8 * a)
    # The dispersion relation the formulas rest on.
    assert w**2 == pytest.approx(9.8 * k * np.tanh(k * h), rel=1e-12)
    np.testing.assert_allclose(got["elevation"], a * np.cos(p), rtol=0, atol=1e-15)


@pytest.mark.parametrize("depth", [None, 25.0])
def test_a_sea_is_the_sum_of_its_components(depth):
    sea = seastate.Sea(wind=12.0, direction=-20.0, seed=9, depth=depth)
    h = np.inf if depth is None else depth
    rng = np.random.default_rng(3)
    x = rng.uniform(-200.0, 200.0, 40)
    z = rng.uniform(-200.0, 200.0, 40)
    y = -rng.uniform(2.0, 20.0, 40)  # below any trough of this sea (Hs about 3 m)
    times = np.array([0.0, 7.5, 1000.25])
    got = sea.kinematics(x, y, z, times)
    assert got["velocity"].shape == (3, 40, 3) and got["wet"].shape == (3, 40)
    assert got["wet"].all()
    for row, t in enumerate(times):
        velocity, acceleration, pressure, eta = linear_theory(sea, x, y, z, t, h)
        # Sums of a few hundred terms of at most 1 m/s: rounding far below 1e-12.
        np.testing.assert_allclose(got["velocity"][row], velocity, rtol=0, atol=1e-12)
        np.testing.assert_allclose(got["acceleration"][row], acceleration, rtol=0, atol=1e-12)
        np.testing.assert_allclose(got["dynamic_pressure"][row], pressure, rtol=0,
                                   atol=1e-12 * RHO * 9.8)
        np.testing.assert_allclose(got["elevation"][row], eta, rtol=0, atol=1e-12)


def test_a_surface_particle_moves_with_the_surface():
    sea = seastate.Sea(wind=9.0, direction=15.0, seed=2, depth=30.0)
    rng = np.random.default_rng(8)
    x0 = rng.uniform(-100.0, 100.0, 25)
    z0 = rng.uniform(-100.0, 100.0, 25)
    y0 = np.zeros(25)
    t, dt = 11.0, 1e-3
    got = sea.particle_kinematics(x0, y0, z0, t)
    # At y0 = 0 the particle is the surface's (eq. 5, reference evaluator).
    dx, dy, dz = sea.surface(x0, z0, t, evaluator="reference")
    np.testing.assert_allclose(got["position"], np.stack([x0 + dx, dy, z0 + dz], axis=-1),
                               rtol=0, atol=1e-12)
    np.testing.assert_allclose(got["displacement"], dy, rtol=0, atol=1e-12)
    # Its velocity is the surface's time derivative: a central difference, whose error is
    # dt^2 w^3 a / 6 (below 1e-6 m/s here) plus rounding 1e-16 / dt.
    ahead = np.stack(sea.surface(x0, z0, t + dt, evaluator="reference"), axis=-1)
    behind = np.stack(sea.surface(x0, z0, t - dt, evaluator="reference"), axis=-1)
    np.testing.assert_allclose(got["velocity"], (ahead - behind) / (2 * dt), rtol=0, atol=2e-6)
    now = np.stack([dx, dy, dz], axis=-1)
    np.testing.assert_allclose(got["acceleration"], (ahead - 2 * now + behind) / dt**2, rtol=0,
                               atol=2e-4)


def test_wheeler_puts_the_mean_level_field_at_the_surface():
    sea = seastate.Sea(wind=11.0, seed=5, depth=40.0)
    x = np.linspace(-50.0, 50.0, 11)
    z = np.zeros(11)
    t = 4.0
    eta = sea.kinematics(x, np.full(11, -40.0), z, t)["elevation"]
    at_surface = sea.kinematics(x, eta, z, t, wheeler=True)
    # Linear theory's field at y = 0 (which is in the air under a trough: recomputed here).
    at_mean_level, _, _, _ = linear_theory(sea, x, np.zeros(11), z, t, 40.0)
    assert at_surface["wet"].all()
    np.testing.assert_allclose(at_surface["velocity"], at_mean_level, rtol=0, atol=1e-12)
    # The bed stays the bed: y = -h maps to -h.
    bed = sea.kinematics(x, np.full(11, -40.0), z, t, wheeler=True)
    unstretched = sea.kinematics(x, np.full(11, -40.0), z, t)
    np.testing.assert_allclose(bed["velocity"], unstretched["velocity"], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(bed["velocity"][:, 1], 0.0)


def test_a_point_above_the_surface_is_dry():
    sea = seastate.Sea(wind=8.0, seed=1)
    got = sea.kinematics(np.array([0.0, 0.0]), np.array([10.0, -1.0]), np.array([0.0, 0.0]), 0.0)
    np.testing.assert_array_equal(got["wet"], [False, True])
    np.testing.assert_array_equal(got["velocity"][0], 0.0)
    assert got["dynamic_pressure"][0] == 0.0 and got["dynamic_pressure"][1] != 0.0


def test_a_sessions_live_sea_has_its_kinematics():
    # At t = 0 a scenario's session holds the steady sea of its first wind (8 m/s, seed 4).
    session = seastate.Session(str(SOURCE / "data/scenarios/moderate-to-rough.json"))
    x = np.array([0.0, 25.0])
    y = np.array([-2.0, -9.0])
    z = np.array([5.0, -3.0])
    live = session.sea().kinematics(x, y, z, 0.0)
    steady = seastate.Sea(wind=8.0, seed=4).kinematics(x, y, z, 0.0)
    for name in ("velocity", "acceleration", "dynamic_pressure", "elevation"):
        np.testing.assert_allclose(live[name], steady[name], rtol=1e-12, atol=1e-12, err_msg=name)


POINTS = ["--at", "5,-3,2", "--at", "-40,0,12.5", "--column", "3,4,18,4"]


@pytest.mark.parametrize("mode", [[], ["--wheeler"], ["--lagrangian"]])
def test_agrees_with_the_cli(mode):
    options = ["--wind", "13", "--direction", "70", "--depth", "30", "--seed", "11"]
    cli = cli_json("kinematics", *options, *POINTS, *mode, "--duration", "3", "--dt", "0.25",
                   "--density", "1000", "--format", "json")
    sea = seastate.Sea(wind=13.0, direction=70.0, depth=30.0, seed=11)
    lagrangian = mode == ["--lagrangian"]
    suffix = "0" if lagrangian else ""
    points = cli["points"]
    x, y, z = (np.array([p[c + suffix] for p in points]) for c in "xyz")
    t = np.array(cli["t"])
    if lagrangian:
        got = sea.particle_kinematics(x, y, z, t, density=1000.0)
    else:
        got = sea.kinematics(x, y, z, t, wheeler=mode == ["--wheeler"], density=1000.0)
    assert got["velocity"].shape == (len(t), len(points), 3)
    for i in range(len(points)):
        n = str(i + 1)
        for c, name in enumerate(("u", "v", "w")):
            np.testing.assert_allclose(got["velocity"][:, i, c], cli[name + "_" + n], rtol=1e-12,
                                       atol=1e-12)
        for c, name in enumerate(("ax", "ay", "az")):
            np.testing.assert_allclose(got["acceleration"][:, i, c], cli[name + "_" + n],
                                       rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(got["dynamic_pressure"][:, i], cli["p_dyn_" + n], rtol=1e-12,
                                   atol=1e-9)
        if not lagrangian:
            np.testing.assert_array_equal(~got["wet"][:, i], np.array(cli["dry_" + n]) == 1.0)


def test_bad_input_raises():
    sea = seastate.Sea(wind=10.0, depth=15.0)
    one = np.zeros(1)
    with pytest.raises(ValueError, match="below the bed"):
        sea.kinematics(one, np.array([-16.0]), one, 0.0)
    with pytest.raises(ValueError, match="rest depth"):
        sea.particle_kinematics(one, np.array([0.5]), one, 0.0)
    with pytest.raises(ValueError, match="y must be finite"):
        sea.kinematics(one, np.array([np.nan]), one, 0.0)
    with pytest.raises(ValueError, match="x and z must have the same length"):
        sea.kinematics(one, one, np.zeros(2), 0.0)
    with pytest.raises(ValueError, match="density"):
        sea.kinematics(one, one, one, 0.0, density=-1.0)
    with pytest.raises(ValueError, match="choppiness"):
        sea.particle_kinematics(one, one, one, 0.0, choppiness=11.0)
    with pytest.raises(ValueError, match="z0 must be a NumPy array of float64"):
        sea.particle_kinematics(one, one, [0.0], 0.0)
    with pytest.raises(ValueError, match="t must be one-dimensional"):
        sea.kinematics(one, one, one, np.zeros((2, 2)))
