# Measured seas from NDBC files and CSV tables, read as `seastate summary --spectrum-file` does.
import re

import numpy as np
import pytest

import seastate
from conftest import SOURCE, run_cli

NDBC = "data/ndbc/41010.data_spec"


def summary_value(text, label):
    line = next(line for line in text.splitlines() if line.strip().startswith(label))
    return float(re.findall(r"-?\d+\.\d+(?:e[-+]?\d+)?", line[len(label) + 2:])[0])


def test_ndbc_hs_equals_the_summarys():
    sea = seastate.Sea(spectrum_file=str(SOURCE / NDBC))
    status, out, err = run_cli("summary", "--spectrum-file", NDBC, "--precision", "12")
    assert status == 0, err
    assert sea.spectrum == "measured"
    # 12 significant digits printed (--precision 12).
    assert sea.diagnostics["hs_full"] == pytest.approx(
        summary_value(out, "Hs file (4 sqrt m0)"), rel=1e-11)
    assert sea.diagnostics["hs_components"] == pytest.approx(
        summary_value(out, "Hs components"), rel=1e-11)
    # A measured sea covers the full circle: 2 m directions per bin.
    assert len(sea) == int(re.search(r"K = (\d+)", out).group(1))


def test_ndbc_hs_is_4_sqrt_m0_of_the_file(tmp_path):
    # The first record of the .data_spec file: "value (frequency_Hz)" pairs after the date and
    # the separation frequency; bins edge at midpoints between the frequencies.
    line = next(l for l in (SOURCE / NDBC).read_text().splitlines() if not l.startswith("#"))
    pairs = re.findall(r"([\d.]+)\s*\(([\d.]+)\)", line)
    density = np.array([float(v) for v, _ in pairs])  # m^2/Hz
    f = np.array([float(x) for _, x in pairs])
    edges = np.concatenate(([f[0] - (f[1] - f[0]) / 2], (f[1:] + f[:-1]) / 2,
                            [f[-1] + (f[-1] - f[-2]) / 2]))
    m0 = np.sum(density * np.diff(edges))
    sea = seastate.Sea(spectrum_file=str(SOURCE / NDBC))
    assert sea.diagnostics["hs_full"] == pytest.approx(4.0 * np.sqrt(m0), rel=1e-6)


def test_csv_table_agrees_with_the_summary(tmp_path):
    table = tmp_path / "spectrum.csv"
    table.write_text("# f (Hz), S (m^2/Hz)\nf,S\n0.08,0.5\n0.1,2.0\n0.12,1.0\n0.14,0.25\n")
    status, out, err = run_cli("summary", "--spectrum-file", str(table), "--directions", "4",
                               "--precision", "12")
    assert status == 0, err
    sea = seastate.Sea(spectrum_file=str(table), directions=4)
    assert sea.diagnostics["hs_full"] == pytest.approx(summary_value(out, "Hs file (4 sqrt m0)"),
                                                       rel=1e-11)
