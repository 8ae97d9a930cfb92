# Bad input raises ValueError with the command line's message (for options), or one naming the
# argument (for arrays); never a crash.
import math

import numpy as np
import pytest

import seastate
from conftest import SOURCE, cli_error

NDBC = str(SOURCE / "data/ndbc/41010.data_spec")
MISSING = str(SOURCE / "data/ndbc/no-such-file.data_spec")

# Keywords of Sea and the same options on the command line.
OPTION_CASES = [
    (dict(wind=-1.0), ["--wind", "-1"]),
    (dict(wind=150.0), ["--wind", "150"]),
    (dict(wind=math.nan), ["--wind", "nan"]),
    (dict(gravity=-math.inf), ["--gravity", "-inf"]),
    (dict(spectrum="bretschneider"), ["--spectrum", "bretschneider"]),
    (dict(spectrum="tma"), ["--spectrum", "tma"]),
    (dict(depth=-2.0), ["--depth", "-2"]),
    (dict(directions=0), ["--directions", "0"]),
    (dict(directions=2**70), ["--directions", str(2**70)]),
    (dict(seed=-1), ["--seed", "-1"]),
    (dict(spreading="cos2s", s=0.0), ["--spreading", "cos2s", "--s", "0"]),
    (dict(spreading="wide"), ["--spreading", "wide"]),
    (dict(frequencies="jittered"), ["--frequencies", "jittered"]),
    (dict(frequencies="periodic", frequency_period=0.5),
     ["--frequencies", "periodic", "--frequency-period", "0.5"]),
    (dict(frequency_period=2e7), ["--frequency-period", "2e7"]),
    (dict(frequency_period=math.inf), ["--frequency-period", "inf"]),
    (dict(frequencies="periodic", frequency_period=10.0),
     ["--frequencies", "periodic", "--frequency-period", "10"]),
    (dict(w_min=2.0, w_max=1.0, dw=0.1), ["--w-min", "2", "--w-max", "1", "--dw", "0.1"]),
    (dict(w_min=0.5, w_max=1.0, dw=0.3), ["--w-min", "0.5", "--w-max", "1", "--dw", "0.3"]),
    (dict(fetch=0.0, spectrum="jonswap"), ["--fetch", "0", "--spectrum", "jonswap"]),
    (dict(spectrum_file=MISSING), ["--spectrum-file", MISSING]),
    (dict(spectrum_file=NDBC, record="1999-01-01 00:00"),
     ["--spectrum-file", NDBC, "--record", "1999-01-01 00:00"]),
    (dict(spectrum_file=NDBC, spectrum="pm"), ["--spectrum-file", NDBC, "--spectrum", "pm"]),
    (dict(record="2020-06-08 03:50"), ["--record", "2020-06-08 03:50"]),
]


@pytest.mark.parametrize("keywords,args", OPTION_CASES)
def test_sea_options_raise_the_clis_message(keywords, args):
    message = cli_error("summary", *args)
    with pytest.raises(ValueError) as error:
        seastate.Sea(**keywords)
    assert str(error.value) == message


def test_an_incomplete_band_names_a_missing_option():
    # CLI11 keeps an option's partners in a set ordered by address: which of the two missing
    # ones it names varies between processes, for the CLI as for the module.
    messages = {"--w-min requires --w-max", "--w-min requires --dw"}
    assert cli_error("summary", "--w-min", "0.5") in messages
    with pytest.raises(ValueError) as error:
        seastate.Sea(w_min=0.5)
    assert str(error.value) in messages


def test_spectrum_and_table_options_raise_the_clis_message():
    w = np.array([1.0])
    with pytest.raises(ValueError) as error:
        seastate.spectrum(w, wind=-3.0)
    assert str(error.value) == cli_error("summary", "--wind", "-3")
    with pytest.raises(ValueError) as error:
        seastate.spectrum(w, spectrum="tma", wind=10.0)
    assert str(error.value) == cli_error("summary", "--spectrum", "tma")
    with pytest.raises(ValueError) as error:
        seastate.spreading(w, spreading="cos2s", s=-1.0)
    assert str(error.value) == cli_error("summary", "--spreading", "cos2s", "--s", "-1")
    with pytest.raises(ValueError) as error:
        seastate.sea_state(-1.0)
    assert str(error.value) == cli_error("summary", "--wind", "-1")


GOOD = np.zeros(4)
BAD_ARRAYS = [
    ([0.0, 1.0, 2.0, 3.0], "a NumPy array of float64 (got list)"),
    (np.arange(4), "a NumPy array of float64 (got dtype int64)"),
    (np.zeros(4, dtype=np.float32), "a NumPy array of float64 (got dtype float32)"),
    (np.zeros(4, dtype=">f8"), "a NumPy array of float64 (got dtype >f8)"),
    (np.zeros((2, 2)), "one-dimensional (got 2 dimensions)"),
    (np.zeros(8)[::2], "C-contiguous"),
    (np.array([0.0, math.nan, 0.0, 0.0]), "finite (element 1 is nan)"),
    (np.array([0.0, 0.0, math.inf, 0.0]), "finite (element 2 is inf)"),
]


@pytest.mark.parametrize("array,reason", BAD_ARRAYS)
def test_bad_arrays_raise(array, reason):
    sea = seastate.Sea(wind=6.0, directions=2)
    calls = {
        "w": lambda: seastate.spectrum(array),
        "theta": lambda: seastate.spreading(array),
        "x0": lambda: sea.surface(array, GOOD, 0.0),
        "z0": lambda: sea.surface(GOOD, array, 0.0, evaluator="reference"),
        "t": lambda: sea.gauge(0.0, 0.0, array),
        "eta": lambda: seastate.record_statistics(np.arange(4.0), array),
    }
    for name, call in calls.items():
        with pytest.raises(ValueError) as error:
            call()
        assert str(error.value).startswith(name + " must be ") and reason in str(error.value)


def test_other_bad_arguments_raise():
    sea = seastate.Sea(wind=6.0, directions=2)
    cases = [
        (lambda: sea.surface(np.zeros(3), np.zeros(2), 0.0),
         "x0 and z0 must have the same length (got 3 and 2)"),
        (lambda: sea.surface(GOOD, GOOD, math.nan), "t must be finite (got nan)"),
        (lambda: sea.surface(GOOD, GOOD, np.array([[0.0]])), "t must be one-dimensional"),
        (lambda: sea.surface(GOOD, GOOD, 0.0, evaluator="gpu"),
         "evaluator must be fast or reference (got gpu)"),
        (lambda: sea.surface(GOOD, GOOD, 0.0, choppiness=11.0), "choppiness"),
        (lambda: sea.gauge(math.inf, 0.0, GOOD), "finite"),
        (lambda: seastate.record_statistics(np.arange(10.0), np.zeros(10)), "64"),
    ]
    for call, text in cases:
        with pytest.raises(ValueError) as error:
            call()
        assert text in str(error.value)
    # Empty arrays are fine: empty results.
    assert sea.surface(np.zeros(0), np.zeros(0), np.zeros(0))[1].shape == (0, 0)
    assert seastate.spectrum(np.zeros(0)).shape == (0,)
