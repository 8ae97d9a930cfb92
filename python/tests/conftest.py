# Shared helpers of the module's tests: the seastate CLI of the same build (SEASTATE_CLI, set by
# ctest) and the source tree (SEASTATE_SOURCE).
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("SEASTATE_SOURCE", pathlib.Path(__file__).parents[2]))


def cli_path():
    path = os.environ.get("SEASTATE_CLI")
    if not path:
        pytest.skip("SEASTATE_CLI is not set (ctest sets it)")
    return path


def run_cli(*args):
    """Runs `seastate ARGS` in the source tree; returns (exit status, stdout, stderr)."""
    done = subprocess.run([cli_path(), *args], cwd=SOURCE, capture_output=True, text=True,
                          timeout=60)
    return done.returncode, done.stdout, done.stderr


def cli_json(*args):
    status, out, err = run_cli(*args)
    assert status == 0, err
    return json.loads(out)


def cli_error(*args):
    """The one-line message of a command the CLI rejects as bad input, without `seastate: ` and
    the ` (see seastate --help)` of parse errors."""
    status, out, err = run_cli(*args)
    assert status == 2 and out == "", (status, out, err)
    line = err.strip()
    assert line.startswith("seastate: ") and "\n" not in line, err
    return line[len("seastate: "):].removesuffix(" (see seastate --help)")


def assert_components_match_cli(sea, components, rtol=1e-12):
    """The module's component arrays against the CLI's JSON components: w, k, amplitude, phase
    and dw as they are; the CLI's directions are in degrees (theta_deg in [0, 360),
    dtheta_deg), the module's in radians (theta, absolute, from +x toward +z)."""
    for name in ("w", "k", "amplitude", "phase", "dw"):
        want = np.array([c[name] for c in components])
        np.testing.assert_allclose(getattr(sea, name), want, rtol=rtol, atol=0, err_msg=name)
    theta = np.radians([c["theta_deg"] for c in components])
    # The same direction, whatever turn each is given in: the difference wrapped to (-pi, pi].
    np.testing.assert_allclose(np.angle(np.exp(1j * (sea.theta - theta))), 0.0, atol=1e-12,
                               err_msg="theta")
    dtheta = np.radians([c["dtheta_deg"] for c in components])
    np.testing.assert_allclose(sea.dtheta, dtheta, rtol=rtol, atol=0, err_msg="dtheta")
