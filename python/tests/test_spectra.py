# Spectra, spreading and the sea-state table against their closed forms, recomputed in NumPy.
import math

import numpy as np
import pytest

import seastate
from conftest import SOURCE

G = 9.8


def test_pierson_moskowitz_is_eq_1():
    w = np.linspace(0.05, 6.0, 400)
    for u in (3.0, 10.0, 24.0):
        exponent = 0.74 * (G / (u * w)) ** 4
        expected = 8.1e-3 * G**2 / w**5 * np.exp(-exponent)
        # Rounding: a few ulps of the power terms, plus the exponent's own rounding (about one
        # ulp of it) carried into exp: relative 1e-15 (8 + exponent).
        error = np.abs(seastate.spectrum(w, wind=u) - expected)
        assert np.all(error <= 1e-15 * (8.0 + exponent) * expected)


def test_spectrum_is_zero_at_and_below_zero_frequency():
    assert np.all(seastate.spectrum(np.array([-1.0, 0.0]), wind=10.0) == 0.0)


def jonswap(w, u, fetch, gamma=3.3):
    alpha = 0.076 * (u**2 / (fetch * G)) ** 0.22
    wp = 22.0 * (G**2 / (u * fetch)) ** (1.0 / 3.0)
    sigma = np.where(w <= wp, 0.07, 0.09)
    r = np.exp(-((w - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return alpha * G**2 / w**5 * np.exp(-1.25 * (wp / w) ** 4) * gamma**r


def test_jonswap_is_hasselmanns_below_the_fully_developed_fetch():
    # g F / U^2 = 4900 for 10 m/s over 50 km: below the cap (about 1.5e4), so the fit applies.
    w = np.linspace(0.3, 5.0, 300)
    np.testing.assert_allclose(seastate.spectrum(w, spectrum="jonswap", wind=10.0, fetch=50e3),
                               jonswap(w, 10.0, 50e3), rtol=1e-12)


def test_tma_is_jonswap_times_the_depth_function():
    w = np.linspace(0.3, 5.0, 300)
    h = 5.0
    wh = w * math.sqrt(h / G)
    phi = np.where(wh <= 1.0, wh**2 / 2.0, np.where(wh < 2.0, 1.0 - (2.0 - wh) ** 2 / 2.0, 1.0))
    np.testing.assert_allclose(
        seastate.spectrum(w, spectrum="tma", wind=10.0, fetch=50e3, depth=h),
        jonswap(w, 10.0, 50e3) * phi, rtol=1e-12)


def test_spreading_closed_forms():
    theta = np.linspace(-1.5, 1.5, 61)
    np.testing.assert_allclose(seastate.spreading(theta), 2.0 / math.pi * np.cos(theta) ** 2,
                               rtol=1e-14)
    np.testing.assert_allclose(seastate.spreading(theta, spreading="paper-literal"),
                               2.0 / math.pi * np.cos(theta / 2.0) ** 2, rtol=1e-14)
    s = 10.0
    norm = 2.0 ** (2 * s - 1) * math.gamma(s + 1) ** 2 / (math.pi * math.gamma(2 * s + 1))
    np.testing.assert_allclose(seastate.spreading(theta, spreading="cos2s", s=s),
                               norm * np.cos(theta / 2.0) ** (2 * s), rtol=1e-12)
    assert seastate.spreading(np.array([2.0]))[0] == 0.0  # ITTC: nothing beyond pi/2


def test_sea_state_table_is_the_data_file():
    rows = [line.split(",") for line in (SOURCE / "data/sea_states.csv").read_text().splitlines()
            if line and not line.startswith("#") and not line.startswith("class")]
    table = seastate.sea_state_table()
    assert len(table) == len(rows) == 6
    for row, entry in zip(rows, table):
        assert entry["class"] == int(row[0]) and entry["name"] == row[1]
        assert entry["u_lo"] == float(row[2])
        band = entry["band"]
        assert (band["w_min"], band["w_max"], band["dw"], band["count"]) == (
            float(row[4]), float(row[5]), float(row[6]), int(row[7]))
        # Every wind of the class finds it.
        middle = entry["u_lo"] + 0.25 if math.isinf(entry["u_hi"]) else (
            entry["u_lo"] + entry["u_hi"]) / 2.0
        assert seastate.sea_state(middle) == entry
        assert seastate.sea_state(entry["u_lo"])["class"] == entry["class"]
