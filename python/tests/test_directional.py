# A sea's directional spectrum in wavespectra's conventions (Sea.directional_spectrum, and
# Sea.to_xarray when xarray is installed): the model's S(w) D(theta) in Hz and degrees coming
# from, whose Hs summed the wavespectra way is `seastate summary`'s.
import math
import subprocess
import sys

import numpy as np
import pytest

import seastate
from conftest import SOURCE, run_cli
from test_measured import NDBC, summary_value

G = 9.8


def pm(w, u):
    return 8.1e-3 * G**2 / w**5 * np.exp(-0.74 * (G / (u * w)) ** 4)


def wavespectra_dfarr(freq):
    """wavespectra's SpecArray.dfarr: half the distance to each neighbour, the full distance to
    the only neighbour at the ends."""
    fact = np.hstack((1.0, np.full(freq.size - 2, 0.5), 1.0))
    return fact * (np.hstack((0.0, np.diff(freq))) + np.hstack((np.diff(freq), 0.0)))


def wavespectra_hs(efth, freq, dirs):
    """wavespectra's hs of a 2-D spectrum: 4 sqrt(sum efth dfreq ddir), dd the direction step."""
    dd = abs(float(dirs[1] - dirs[0]))
    return 4.0 * math.sqrt(float(np.sum(efth * wavespectra_dfarr(freq)[:, None] * dd)))


def test_the_model_spectrum_in_hz_and_degrees_coming_from():
    m = 16
    sea = seastate.Sea(wind=10.0, direction=30.0, directions=m)
    s = sea.directional_spectrum()
    band = sea.band
    w = band["w_min"] + (np.arange(band["count"]) + 0.5) * band["dw"]
    np.testing.assert_allclose(s["freq"], w / (2 * np.pi), rtol=1e-15)
    np.testing.assert_allclose(s["dfreq"], band["dw"] / (2 * np.pi), rtol=1e-15)
    # Directions: theta = 30 deg + the bin offsets (toward, from +x toward +z); coming from,
    # on the compass, theta - 90 deg (docs/directions.md), sorted.
    offsets = -90.0 + 180.0 / m * (np.arange(m) + 0.5)
    dirs = np.sort(np.mod(30.0 + offsets - 90.0, 360.0))
    np.testing.assert_allclose(s["dir"], dirs, rtol=0, atol=1e-12)
    np.testing.assert_allclose(s["ddir"], 180.0 / m, rtol=1e-15)
    assert np.all(np.diff(s["dir"]) > 0) and np.all((s["dir"] >= 0) & (s["dir"] < 360))
    # efth = S(w) D(theta) in m^2 s/deg: 2 pi for rad/s -> Hz, pi / 180 for 1/rad -> 1/deg, with
    # the discrete normalisation of D (DESIGN 2.6).
    relative = np.radians(np.mod(s["dir"] + 90.0 - 30.0 + 180.0, 360.0) - 180.0)
    spreading = 2.0 / np.pi * np.cos(relative) ** 2
    spreading /= np.sum(spreading * np.pi / m)
    want = (pm(w, 10.0) * 2 * np.pi)[:, None] * (spreading * np.pi / 180.0)[None, :]
    assert s["efth"].shape == (band["count"], m)
    np.testing.assert_allclose(s["efth"], want, rtol=1e-12)
    # The waves come from 300 deg true (they travel toward theta = 30 deg, bearing 120).
    mean = np.degrees(np.arctan2(np.sum(s["efth"] * np.sin(np.radians(s["dir"]))),
                                 np.sum(s["efth"] * np.cos(np.radians(s["dir"])))))
    assert np.mod(mean, 360.0) == pytest.approx(300.0, abs=1e-9)


@pytest.mark.parametrize("options, args", [
    (dict(wind=10.0, direction=30.0), ["--wind", "10", "--direction", "30"]),
    (dict(wind=17.0, spectrum="jonswap", fetch=40e3, directions=8),
     ["--wind", "17", "--spectrum", "jonswap", "--fetch", "40000", "--directions", "8"]),
    (dict(spectrum_file=str(SOURCE / NDBC)), ["--spectrum-file", NDBC]),
])
def test_hs_the_wavespectra_way_is_the_summarys(options, args):
    sea = seastate.Sea(**options)
    s = sea.directional_spectrum()
    status, out, err = run_cli("summary", "--precision", "12", *args)
    assert status == 0, err
    want = summary_value(out, "Hs components")
    # The summary prints 12 significant digits with --precision 12.
    assert wavespectra_hs(s["efth"], s["freq"], s["dir"]) == pytest.approx(want, rel=1e-11)
    exact = 4.0 * math.sqrt(float(np.sum(s["efth"] * s["dfreq"][:, None] * s["ddir"])))
    assert exact == pytest.approx(sea.diagnostics["hs_components"], rel=1e-13)


def test_the_measured_mean_direction_is_the_summarys():
    sea = seastate.Sea(spectrum_file=str(SOURCE / NDBC))
    s = sea.directional_spectrum()
    status, out, err = run_cli("summary", "--precision", "12", "--spectrum-file", NDBC)
    assert status == 0, err
    line = next(x for x in out.splitlines() if x.strip().startswith("mean direction sea"))
    coming_from = float(line.split("waves from ")[1].split(" deg")[0])
    rad = np.radians(s["dir"])
    mean = np.degrees(np.arctan2(np.sum(s["efth"] * s["dfreq"][:, None] * np.sin(rad)),
                                 np.sum(s["efth"] * s["dfreq"][:, None] * np.cos(rad))))
    assert np.mod(mean, 360.0) == pytest.approx(coming_from, abs=1e-8)


def test_a_sea_that_is_no_grid_has_no_directional_spectrum():
    sea = seastate.Sea(wind=10.0, frequencies="random")
    with pytest.raises(ValueError, match="not a grid of frequency and direction bins"):
        sea.directional_spectrum()


def test_the_dataset_follows_wavespectra():
    xarray = pytest.importorskip("xarray")
    sea = seastate.Sea(spectrum_file=str(SOURCE / NDBC))
    ds = sea.to_xarray()
    assert isinstance(ds, xarray.Dataset)
    assert ds.efth.dims == ("freq", "dir")
    assert ds.efth.attrs["units"] == "m2 s degree-1"
    assert ds.freq.attrs["units"] == "Hz" and ds.dir.attrs["units"] == "degree"
    assert ds.dir.attrs["standard_name"] == "sea_surface_wave_from_direction"
    s = sea.directional_spectrum()
    np.testing.assert_array_equal(ds.efth.values, s["efth"])
    np.testing.assert_array_equal(ds.freq.values, s["freq"])
    np.testing.assert_array_equal(ds.dir.values, s["dir"])
    # Hs as a wavespectra user computes it, from the Dataset alone.
    dfarr = xarray.DataArray(wavespectra_dfarr(ds.freq.values), coords={"freq": ds.freq})
    dd = abs(float(ds.dir[1] - ds.dir[0]))
    hs = 4.0 * np.sqrt(float((ds.efth * dfarr * dd).sum(dim=["freq", "dir"])))
    assert hs == pytest.approx(sea.diagnostics["hs_components"], rel=1e-12)


def test_without_xarray_only_to_xarray_fails():
    # xarray hidden from a fresh interpreter: the module imports and works, to_xarray says why.
    code = ("import sys; sys.modules['xarray'] = None\n"
            "import seastate\n"
            "sea = seastate.Sea(wind=10.0)\n"
            "assert sea.directional_spectrum()['efth'].shape == (21, 16)\n"
            "try:\n"
            "    sea.to_xarray()\n"
            "except ImportError as e:\n"
            "    print(e)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("Sea.to_xarray needs xarray (Debian: python3-xarray)")
