# Eulerian gauges and record statistics on NumPy records.
import math

import numpy as np
import pytest

import seastate


def test_gauge_finds_the_rest_point_whose_displacement_reaches_it():
    sea = seastate.Sea(wind=12.0, direction=20.0, seed=4)
    times = np.arange(0.0, 30.0, 0.5)
    record = sea.gauge(15.0, -7.0, times)
    assert record["converged"].all() and set(record["status"]) == {"converged"}
    # At each time, the rest point moved by the reference surface lands on the gauge, and the
    # gauge's elevation is that point's height.
    for i, t in enumerate(times):
        x0, z0 = record["x0"][i : i + 1], record["z0"][i : i + 1]
        dx, dy, dz = sea.surface(x0, z0, t, evaluator="reference")
        assert abs(x0[0] + dx[0] - 15.0) < 1e-8 and abs(z0[0] + dz[0] + 7.0) < 1e-8
        assert record["eta"][i] == pytest.approx(dy[0], abs=1e-12)


def test_gauge_of_a_single_wave_is_its_eulerian_profile():
    # One component (one direction, one bin): a fixed point sees the trochoid, whose crest is
    # higher than its trough is deep, and whose mean is the set-down -k a^2 / 2 below zero.
    sea = seastate.Sea(wind=10.0, directions=1, w_min=0.8, w_max=0.9, dw=0.1)
    assert len(sea) == 1
    a, k, w = sea.amplitude[0], sea.k[0], sea.w[0]
    period = 2.0 * math.pi / w
    times = np.linspace(0.0, period, 2001)[:-1]
    eta = sea.gauge(0.0, 0.0, times)["eta"]
    assert eta.max() == pytest.approx(a, rel=1e-6) and eta.min() == pytest.approx(-a, rel=1e-6)
    assert eta.mean() == pytest.approx(-k * a**2 / 2.0, rel=0.05)


def test_record_statistics_of_a_sine():
    # eta = A sin(2 pi t / T): sigma = A / sqrt(2), Hs = 4 sigma, every wave 2 A high, Tz = T.
    amplitude, period, dt = 0.7, 8.0, 0.05
    t = np.arange(0.0, 4096 * dt, dt)
    eta = amplitude * np.sin(2.0 * math.pi * t / period + 0.3)
    stats = seastate.record_statistics(t, eta)
    assert stats["samples"] == t.size and stats["dt"] == pytest.approx(dt, rel=1e-12)
    assert stats["hs"] == pytest.approx(4.0 * amplitude / math.sqrt(2.0), rel=1e-3)
    assert stats["tz"] == pytest.approx(period, rel=1e-3)
    assert stats["hmax"] == pytest.approx(2.0 * amplitude, rel=1e-3)
    f, s = stats["frequency"], stats["density"]
    # The peak is the Welch bin nearest 1 / T: within half a bin.
    assert abs(1.0 / stats["tp"] - 1.0 / period) <= (f[1] - f[0]) / 2.0 + 1e-12
    assert f.shape == s.shape and f.dtype == np.float64
    # The Welch density integrates to the variance (Hann windows: to a few per cent here).
    assert np.sum(s) * (f[1] - f[0]) == pytest.approx(amplitude**2 / 2.0, rel=0.05)


def test_record_statistics_of_a_gauge_record_match_the_sea():
    # Ten minutes of a 10 m/s sea: Hs within the sampling scatter of the components' Hs.
    sea = seastate.Sea(wind=10.0, seed=11)
    times = np.arange(0.0, 1200.0, 0.5)
    stats = seastate.record_statistics(times, sea.gauge(0.0, 0.0, times)["eta"])
    assert stats["hs"] == pytest.approx(sea.diagnostics["hs_components"], rel=0.15)
