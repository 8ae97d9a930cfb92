# A sea's components and surface against an independent NumPy recomputation (eq. 5, 6, 7) and
# against the command line on the same options.
import math
import re

import numpy as np
import pytest

import seastate
from conftest import SOURCE, assert_components_match_cli, cli_json, run_cli

G = 9.8



def pm(w, u):
    return 8.1e-3 * G**2 / w**5 * np.exp(-0.74 * (G / (u * w)) ** 4)


def test_amplitudes_are_eq_6_over_the_bins_of_eq_7():
    m = 16
    sea = seastate.Sea(wind=10.0, direction=30.0, directions=m, seed=7)
    band = sea.band
    n = band["count"]
    assert len(sea) == n * m
    w_bins = band["w_min"] + (np.arange(n) + 0.5) * band["dw"]
    dtheta = math.pi / m
    relative = -math.pi / 2 + dtheta * (np.arange(m) + 0.5)
    weights = 2.0 / math.pi * np.cos(relative) ** 2 * dtheta
    weights /= weights.sum()  # the discrete normalisation (DESIGN 2.6)
    amplitude = np.sqrt(2.0 * pm(w_bins, 10.0)[:, None] * band["dw"] * weights[None, :]).ravel()
    np.testing.assert_allclose(sea.amplitude, amplitude, rtol=1e-13)
    np.testing.assert_allclose(sea.w, np.repeat(w_bins, m), rtol=1e-15)
    theta = np.tile(relative + math.radians(30.0), n)
    np.testing.assert_allclose(np.angle(np.exp(1j * (sea.theta - theta))), 0.0, atol=1e-14)
    np.testing.assert_allclose(sea.k, sea.w**2 / G, rtol=1e-14)  # deep water
    assert np.all(sea.dw == band["dw"]) and np.allclose(sea.dtheta, dtheta, rtol=1e-15)
    assert np.all((sea.phase >= 0.0) & (sea.phase < 2.0 * math.pi))
    assert np.all(sea.horizontal_scale == 1.0)


def test_finite_depth_satisfies_the_dispersion_relation():
    sea = seastate.Sea(wind=8.0, depth=6.0)
    k, w = sea.k, sea.w
    np.testing.assert_allclose(G * k * np.tanh(k * 6.0), w**2, rtol=1e-12)
    np.testing.assert_allclose(sea.horizontal_scale, 1.0 / np.tanh(k * 6.0), rtol=1e-12)


def eq5(sea, x0, z0, t):
    """Eq. 5 with the initial phase, summed in NumPy over every component."""
    p = (sea.k[None, :] * (x0[:, None] * np.cos(sea.theta) + z0[:, None] * np.sin(sea.theta))
         - sea.w * t + sea.phase)
    qa = sea.horizontal_scale * sea.amplitude
    dx = -np.sum(np.cos(sea.theta) * qa * np.sin(p), axis=1)
    dy = np.sum(sea.amplitude * np.cos(p), axis=1)
    dz = -np.sum(np.sin(sea.theta) * qa * np.sin(p), axis=1)
    return dx, dy, dz


@pytest.mark.parametrize("options", [dict(wind=10.0, direction=30.0, seed=3),
                                     dict(wind=14.0, spectrum="tma", fetch=80e3, depth=12.0)])
def test_surface_is_eq_5(options):
    sea = seastate.Sea(**options)
    rng = np.random.default_rng(5)
    x0 = rng.uniform(-300.0, 300.0, 50)
    z0 = rng.uniform(-300.0, 300.0, 50)
    times = np.array([0.0, 1.25, 400.0])
    fast = sea.surface(x0, z0, times)
    reference = sea.surface(x0, z0, times, evaluator="reference")
    for row, t in enumerate(times):
        expected = eq5(sea, x0, z0, t)
        for got_ref, got_fast, want in zip(reference, fast, expected):
            assert got_ref.shape == got_fast.shape == (3, 50)
            # Double sums of ~500 terms below 1 m: rounding well under 1e-12 m.
            np.testing.assert_allclose(got_ref[row], want, rtol=0, atol=1e-12)
            # The fast evaluator sums in float: a few 1e-6 m (docs/evaluator.md).
            np.testing.assert_allclose(got_fast[row], want, rtol=0, atol=2e-5)
    # The C++-side timing of the same evaluation (python/bench/surface_cost.py) runs.
    assert sea._evaluate_seconds(x0, z0, 1.25, repeats=2) > 0.0
    # One time as a number: outputs shaped like the points.
    dy = sea.surface(x0, z0, 1.25)[1]
    assert dy.shape == (50,) and np.array_equal(dy, fast[1][1])


def test_choppiness_scales_the_horizontal_terms():
    sea = seastate.Sea(wind=9.0)
    x0, z0 = np.array([1.0, 20.0]), np.array([3.0, -4.0])
    one = sea.surface(x0, z0, 2.0, evaluator="reference")
    half = sea.surface(x0, z0, 2.0, evaluator="reference", choppiness=0.5)
    np.testing.assert_allclose(half[0], 0.5 * one[0], rtol=1e-13)
    np.testing.assert_array_equal(half[1], one[1])


CASES = [
    ["--wind", "12", "--spectrum", "jonswap", "--fetch", "50000", "--direction", "30",
     "--directions", "8", "--depth", "40", "--seed", "7"],
    ["--wind", "7", "--spreading", "cos2s", "--s", "4", "--frequencies", "random", "--w-min",
     "0.5", "--w-max", "2.5", "--dw", "0.05", "--gravity", "9.81", "--seed", "3",
     "--direction", "-135"],
    ["--spectrum-file", "data/ndbc/41010w2019part.txt.gz", "--record", "2019-02-06 01:40",
     "--directions", "6"],
    ["--wind", "10", "--frequencies", "periodic", "--frequency-period", "2400", "--directions",
     "4", "--seed", "5"],
]


def keywords(args):
    """CLI arguments as the module's keywords."""
    options = {}
    for name, value in zip(args[::2], args[1::2]):
        key = name[2:].replace("-", "_")
        if key in ("directions", "seed"):
            options[key] = int(value)
        elif key in ("spectrum", "spreading", "frequencies", "spectrum_file", "record"):
            options[key] = value
        else:
            options[key] = float(value)
    return options


@pytest.mark.parametrize("args", CASES)
def test_components_agree_with_the_cli(args):
    options = keywords(args)
    if "spectrum_file" in options:
        options["spectrum_file"] = str(SOURCE / options["spectrum_file"])
    sea = seastate.Sea(**options)
    cli = cli_json("components", "--format", "json", *args)
    assert len(sea) == len(cli["components"]) > 0
    assert_components_match_cli(sea, cli["components"])
    assert sea.sea_state_class == cli["class"]
    assert sea.spectrum == cli["spectrum"]
    for key in ("w_min", "w_max", "dw", "count"):
        assert sea.band[key] == pytest.approx(cli["band"][key], rel=1e-12)
    for key in ("hs_full", "hs_band", "hs_components"):
        if cli.get(key) is not None:
            assert sea.diagnostics[key] == pytest.approx(cli[key], rel=1e-12)


def summary_numbers(text, label):
    line = next(line for line in text.splitlines() if line.strip().startswith(label))
    return [float(x) for x in re.findall(r"-?\d+\.?\d*(?:e[-+]?\d+)?", line[len(label) + 2:])]


@pytest.mark.parametrize("args", CASES[:2])
def test_summary_agrees_with_the_cli(args):
    sea = seastate.Sea(**keywords(args))
    status, out, err = run_cli("summary", *args, "--precision", "12")
    assert status == 0, err
    d = sea.diagnostics
    # The summary prints 12 significant digits with --precision 12.
    assert summary_numbers(out, "Hs full spectrum")[0] == pytest.approx(d["hs_full"], rel=1e-11)
    assert summary_numbers(out, "Hs simulated band")[0] == pytest.approx(d["hs_band"], rel=1e-11)
    assert summary_numbers(out, "Hs components")[0] == pytest.approx(d["hs_components"],
                                                                     rel=1e-11)
    assert summary_numbers(out, "peak frequency")[0] == pytest.approx(d["w_peak"], rel=1e-11)
    assert summary_numbers(out, "Tp / Tm01 / Tm02") == pytest.approx(
        [d["tp"], d["tm01"], d["tm02"]], rel=1e-11)


def test_a_long_evaluation_releases_the_gil():
    # While a reference evaluation runs in a thread, Python code runs on in this one: a call
    # holding the GIL would let it make no steps between the start and the end flags.
    import threading
    sea = seastate.Sea(wind=10.0)
    x0 = np.linspace(0.0, 1000.0, 4000)
    flags = {"started": False, "done": False}

    def work():
        flags["started"] = True
        sea.surface(x0, x0, 0.0, evaluator="reference")
        flags["done"] = True

    thread = threading.Thread(target=work)
    thread.start()
    while not flags["started"]:
        pass
    steps = 0
    while not flags["done"]:
        steps += 1
    thread.join()
    assert steps > 1000


def test_periodic_frequencies_are_multiples_of_two_pi_over_the_period():
    # Each w is n 2 pi / T for a whole n, a different one per component; T = 2400 s, not the
    # default 3600 s, whose multiples these are not all.
    sea = seastate.Sea(wind=10.0, frequencies="periodic", frequency_period=2400.0, directions=4)
    multiples = sea.w * 2400.0 / (2.0 * np.pi)
    np.testing.assert_allclose(multiples, np.round(multiples), atol=1e-6)
    assert len(set(np.round(multiples).astype(int))) == len(sea)
    default = sea.w * 3600.0 / (2.0 * np.pi)
    assert np.max(np.abs(default - np.round(default))) > 0.1
