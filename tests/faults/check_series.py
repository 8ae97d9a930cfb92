#!/usr/bin/python3
"""Checks a SeaState export folder the way ParaView would open it: surface.pvd and components.pvd
parse, list strictly increasing times, and every file they list reads completely with VTK's XML
reader (same point count for every surface frame, no VTK error). Prints the frame count.
Usage: check_series.py FOLDER [MIN_FRAMES]"""
import os
import sys
import xml.etree.ElementTree as ET

import vtk


class ErrorCatcher:
    def __init__(self):
        self.errors = []

    def __call__(self, caller, event):
        self.errors.append(event)


def check_pvd(folder, name):
    tree = ET.parse(os.path.join(folder, name))
    collection = tree.getroot().find("Collection")
    if collection is None:
        raise SystemExit(f"{name}: no Collection element")
    times = []
    points = set()
    for data_set in collection.findall("DataSet"):
        path = os.path.join(folder, data_set.get("file"))
        times.append(float(data_set.get("timestep")))
        reader = vtk.vtkXMLPolyDataReader()
        catcher = ErrorCatcher()
        reader.AddObserver("ErrorEvent", catcher)
        reader.GetExecutive().AddObserver("ErrorEvent", catcher)
        reader.SetFileName(path)
        if not os.path.isfile(path):
            raise SystemExit(f"{name} lists {path}, which is not on disk")
        reader.Update()
        output = reader.GetOutput()
        if catcher.errors or output is None or output.GetNumberOfPoints() == 0:
            raise SystemExit(f"{name} lists {path}, which does not read completely")
        points.add(output.GetNumberOfPoints())
    if any(b <= a for a, b in zip(times, times[1:])):
        raise SystemExit(f"{name}: times do not increase: {times}")
    if name == "surface.pvd" and len(points) > 1:
        raise SystemExit(f"{name}: frames differ in point count: {sorted(points)}")
    return times


def main():
    folder = sys.argv[1]
    minimum = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    vtk.vtkObject.GlobalWarningDisplayOff()
    surface_times = check_pvd(folder, "surface.pvd")
    component_times = check_pvd(folder, "components.pvd")
    frames, components = len(surface_times), len(component_times)
    # The two indexes are renamed one after the other, so a kill between them leaves one frame
    # more in one of them; both still list only complete files, of the same instants.
    common = min(frames, components)
    if surface_times[:common] != component_times[:common]:
        raise SystemExit("surface.pvd and components.pvd list different times")
    if abs(components - frames) > 1:
        raise SystemExit(f"surface.pvd lists {frames} frames, components.pvd {components}")
    if frames < minimum:
        raise SystemExit(f"surface.pvd lists {frames} frames, expected at least {minimum}")
    print(frames)


main()
