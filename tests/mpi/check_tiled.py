#!/usr/bin/python3
"""Reads a space-parallel SeaState series back with VTK and compares it with a serial run of the
same fixed grid: surface.pvd lists one .pvtp per frame at the serial times; each reads with
vtkXMLPPolyDataReader as PIECES pieces whose triangles together are the serial grid's, whose
distinct rest positions are the serial grid's vertices, and whose every point array equals the
serial frame's at the same rest position, bit for bit (shared edge vertices included).
Usage: check_tiled.py SERIAL_FOLDER TILED_FOLDER PIECES"""
import os
import sys
import xml.etree.ElementTree as ET

import vtk


def pvd(folder):
    root = ET.parse(os.path.join(folder, "surface.pvd")).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def by_rest(data):
    """{(x0, z0): the point and every point array's values there} of a poly data."""
    pd = data.GetPointData()
    rest = pd.GetArray("RestPosition")
    points = data.GetPoints().GetData()
    arrays = [pd.GetArray(i) for i in range(pd.GetNumberOfArrays())]
    values = {}
    for i in range(data.GetNumberOfPoints()):
        x0, _, z0 = rest.GetTuple(i)
        value = (points.GetTuple(i),) + tuple(a.GetTuple(i) for a in arrays)
        if (x0, z0) in values and values[(x0, z0)] != value:
            raise SystemExit(f"two pieces disagree at rest position {(x0, z0)}")
        values[(x0, z0)] = value
    return values


def main():
    serial_folder, tiled_folder, pieces = sys.argv[1], sys.argv[2], int(sys.argv[3])
    serial, tiled = pvd(serial_folder), pvd(tiled_folder)
    if [t for t, _ in serial] != [t for t, _ in tiled]:
        raise SystemExit("the tiled series has other times than the serial one")
    shared = 0
    for (t, serial_file), (_, tiled_file) in zip(serial, tiled):
        if not tiled_file.endswith(".pvtp"):
            raise SystemExit(f"surface.pvd lists {tiled_file}, not a .pvtp")
        reader = vtk.vtkXMLPPolyDataReader()
        reader.SetFileName(os.path.join(tiled_folder, tiled_file))
        reader.Update()
        if reader.GetNumberOfPieces() != pieces:
            raise SystemExit(f"{tiled_file}: {reader.GetNumberOfPieces()} pieces, expected {pieces}")
        whole = reader.GetOutput()
        one = vtk.vtkXMLPolyDataReader()
        one.SetFileName(os.path.join(serial_folder, serial_file))
        one.Update()
        reference = one.GetOutput()
        if whole.GetNumberOfPolys() != reference.GetNumberOfPolys():
            raise SystemExit(f"{tiled_file}: {whole.GetNumberOfPolys()} triangles, serial "
                             f"{reference.GetNumberOfPolys()}")
        got, expected = by_rest(whole), by_rest(reference)
        if len(got) != reference.GetNumberOfPoints():
            raise SystemExit(f"{tiled_file}: {len(got)} distinct points, serial "
                             f"{reference.GetNumberOfPoints()}")
        if got != expected:
            bad = next(k for k in expected if got.get(k) != expected[k])
            raise SystemExit(f"{tiled_file}: values differ from the serial frame at {bad}")
        shared = whole.GetNumberOfPoints() - len(got)
        if pieces > 1 and shared <= 0:
            raise SystemExit(f"{tiled_file}: the pieces share no edge vertex")
    print(f"{len(tiled)} frames of {pieces} pieces read back: {len(expected)} points "
          f"({shared} edge points in two pieces), every array equal to the serial run's")


main()
