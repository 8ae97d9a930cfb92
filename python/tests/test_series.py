# write_series: the ParaView series `seastate run` writes, from Python, read back with VTK's own
# readers (python3-vtk9) and compared with the module's surface and with the command's files.
import filecmp
import json
import signal
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest
from vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import seastate
from conftest import SOURCE, cli_error, run_cli

ARRAYS = ["Displacement", "Height", "Jacobian", "Normals", "RestPosition"]


def small_scenario(tmp_path, **output):
    """The wind rise of moderate-to-rough.json on a small grid, its rest positions exported too.
    Spacing 1 m: the coarsest level (4 m) still holds the shortest wave (9.85 m at 2.5 rad/s)
    twice, so no level drops or fades a component (docs/grid.md, anti-aliasing)."""
    scenario = json.loads((SOURCE / "data/scenarios/moderate-to-rough.json").read_text())
    scenario["grid"] = {"cells": 32, "levels": 3, "spacing": 1.0}
    scenario["output"] = {"fps": 4, "duration": 1.5, "arrays": ARRAYS, **output}
    path = tmp_path / "scenario.json"
    path.write_text(json.dumps(scenario))
    return path


def read_pvd(path):
    root = ElementTree.parse(path).getroot()
    assert root.get("type") == "Collection"
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0, path
    return reader.GetOutput()


def point_array(data, name):
    array = data.GetPointData().GetArray(name)
    assert array is not None, name
    return vtk_to_numpy(array)


def test_the_series_is_the_surface_of_the_session(tmp_path):
    scenario = small_scenario(tmp_path)
    out = tmp_path / "series"
    summary = seastate.write_series(str(scenario), str(out))
    assert summary["frames"] == 7  # t = 0, 0.25, ..., 1.5
    assert summary["bytes"] > 0 and summary["directory"] == str(out)
    frames = read_pvd(out / "surface.pvd")
    assert [t for t, _ in frames] == [i / 4 for i in range(7)]
    session = seastate.Session(str(scenario))
    for t, name in frames:
        data = read_vtp(out / name)
        points = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
        rest = point_array(data, "RestPosition").astype(float)
        displacement = point_array(data, "Displacement").astype(float)
        assert points.shape == rest.shape == displacement.shape and len(points) > 1000
        np.testing.assert_array_equal(rest[:, 1], 0.0)
        np.testing.assert_allclose(points, rest + displacement, rtol=0, atol=1e-4)
        np.testing.assert_allclose(point_array(data, "Height"), displacement[:, 1], rtol=0,
                                   atol=1e-6)
        session.advance_to(t)
        x0 = np.ascontiguousarray(rest[:, 0])
        z0 = np.ascontiguousarray(rest[:, 2])
        want = np.stack(session.sea().surface(x0, z0, t, evaluator="reference"), axis=-1)
        # Both sum in float (the export keeps float32): a few 1e-6 m, docs/evaluator.md.
        np.testing.assert_allclose(displacement, want, rtol=0, atol=2e-5)
        field = data.GetFieldData()
        assert vtk_to_numpy(field.GetArray("TimeValue"))[0] == pytest.approx(t, abs=1e-12)
    # The component points of each frame are the session's live components then.
    session = seastate.Session(str(scenario))
    components = read_pvd(out / "components.pvd")
    assert [t for t, _ in components] == [t for t, _ in frames]
    for t, name in components:
        data = read_vtp(out / name)
        session.advance_to(t)
        sea = session.sea()
        np.testing.assert_array_equal(point_array(data, "Id"), session.ids)
        # float32 or float64 in the file: to float32's rounding.
        for array, want in (("Amplitude", sea.amplitude), ("Frequency", sea.w),
                            ("Direction", sea.theta), ("TargetAmplitude", session.target)):
            np.testing.assert_allclose(point_array(data, array), want, rtol=2e-7, atol=1e-12,
                                       err_msg=array)
        points = vtk_to_numpy(data.GetPoints().GetData())
        np.testing.assert_allclose(points[:, 0], sea.k * np.cos(sea.theta), rtol=2e-7, atol=1e-7)
        np.testing.assert_allclose(points[:, 2], sea.k * np.sin(sea.theta), rtol=2e-7, atol=1e-7)
    assert (out / "spectrum.csv").is_file()


def test_the_files_are_those_of_seastate_run(tmp_path):
    scenario = small_scenario(tmp_path)
    ours = tmp_path / "python"
    theirs = tmp_path / "cli"
    seastate.write_series(str(scenario), str(ours), frames=3)
    status, out, err = run_cli("run", "--scenario", str(scenario), "--out", str(theirs),
                               "--frames", "3")
    assert status == 0, err
    names = sorted(p.name for p in ours.iterdir())
    assert names == sorted(p.name for p in theirs.iterdir())
    assert "surface_000002.vtp" in names and "components.csv" in names
    _, mismatch, errors = filecmp.cmpfiles(ours, theirs, names, shallow=False)
    assert mismatch == [] and errors == []


def test_duration_fps_and_force(tmp_path):
    scenario = small_scenario(tmp_path)
    out = tmp_path / "series"
    assert seastate.write_series(str(scenario), str(out), duration=1.0, fps=2.0)["frames"] == 3
    assert [t for t, _ in read_pvd(out / "surface.pvd")] == [0.0, 0.5, 1.0]
    with pytest.raises(ValueError, match="use force=True to write there anyway") as error:
        seastate.write_series(str(scenario), str(out), frames=1)
    # The command line's message, with the keyword for its option.
    cli = cli_error("run", "--scenario", str(scenario), "--out", str(out), "--frames", "1")
    assert str(error.value) == cli.replace("--force", "force=True")
    assert len(read_pvd(out / "surface.pvd")) == 3  # untouched
    assert seastate.write_series(str(scenario), str(out), frames=1, force=True)["frames"] == 1
    assert len(read_pvd(out / "surface.pvd")) == 1
    assert not (out / "surface_000002.vtp").exists()


def test_bad_input_raises_and_writes_nothing(tmp_path):
    scenario = small_scenario(tmp_path)
    out = tmp_path / "series"
    with pytest.raises(ValueError, match=r"fps must be a number in"):
        seastate.write_series(str(scenario), str(out), fps=0.0)
    with pytest.raises(ValueError, match=r"frames must be an integer in \[1, "):
        seastate.write_series(str(scenario), str(out), frames=0)
    with pytest.raises(ValueError, match="duration must be a time in"):
        seastate.write_series(str(scenario), str(out), duration=-1.0)
    with pytest.raises(ValueError, match="not both"):
        seastate.write_series(str(scenario), str(out), duration=1.0, frames=2)
    assert not out.exists()
    broken = tmp_path / "broken.json"
    broken.write_text('{"wind": [{"time": 0, "speed": -4, "direction": 0}]}')
    with pytest.raises(ValueError) as error:
        seastate.write_series(str(broken), str(out))
    assert str(error.value) == cli_error("run", "--scenario", str(broken), "--out", str(out))
    assert not out.exists()
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    with pytest.raises(ValueError, match="cannot write to"):
        seastate.write_series(str(scenario), str(a_file))
    assert a_file.read_text() == "x"


def test_ctrl_c_stops_after_complete_frames(tmp_path):
    scenario = small_scenario(tmp_path, duration=1e5)
    out = tmp_path / "series"
    code = textwrap.dedent(f"""
        import sys, seastate
        print("started", flush=True)
        try:
            seastate.write_series({str(scenario)!r}, {str(out)!r})
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
    """)
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "started"
    # Wait for frames to be listed, then interrupt.
    for _ in range(600):
        if (out / "surface.pvd").exists() and len(read_pvd(out / "surface.pvd")) >= 3:
            break
        try:
            child.wait(timeout=0.05)
        except subprocess.TimeoutExpired:
            pass
    child.send_signal(signal.SIGINT)
    rest, _ = child.communicate(timeout=60)
    assert child.returncode == 3 and rest.strip() == "interrupted"
    frames = read_pvd(out / "surface.pvd")
    assert 3 <= len(frames) < 400000
    for _, name in frames:
        assert read_vtp(out / name).GetNumberOfPoints() > 1000
    assert not [p.name for p in out.iterdir() if p.name.endswith(".tmp")]
