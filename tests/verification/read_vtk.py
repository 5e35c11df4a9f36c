#!/usr/bin/python3
"""Reads a grainlab VTK collection (.pvd) and the files it lists with VTK's own XML readers
and prints what they hold as JSON, for the verification tests to compare with the run's other
outputs. Run it with Debian's python3-vtk9 (/usr/bin/python3); it exits with status 1 and a
message when VTK is missing or a file does not read."""
import json
import os
import sys
import xml.etree.ElementTree as ElementTree

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError as error:
    sys.exit(f"read_vtk.py: VTK for Python is missing (apt-get install python3-vtk9): {error}")


def arrays(data):
    """Every array of a vtkPointData or vtkCellData, by name, as nested lists."""
    return {data.GetArrayName(k): vtk_to_numpy(data.GetArray(k)).tolist()
            for k in range(data.GetNumberOfArrays())}


def read(path):
    reader = (vtkXMLUnstructuredGridReader() if path.endswith(".vtu")
              else vtkXMLPolyDataReader())
    if not reader.CanReadFile(path):
        sys.exit(f"read_vtk.py: {path}: not a readable VTK XML file")
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    cells = []
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        cells.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    points = data.GetPoints()
    return {
        "class": data.GetClassName(),
        "points": vtk_to_numpy(points.GetData()).tolist() if points else [],
        "cell_types": [data.GetCellType(c) for c in range(data.GetNumberOfCells())],
        "cells": cells,
        "point_data": arrays(data.GetPointData()),
        "cell_data": arrays(data.GetCellData()),
    }


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: read_vtk.py COLLECTION.pvd")
    collection = sys.argv[1]
    folder = os.path.dirname(collection)
    datasets = []
    for d in ElementTree.parse(collection).getroot().iter("DataSet"):
        entry = {"time": float(d.get("timestep")), "part": int(d.get("part")),
                 "file": d.get("file")}
        entry.update(read(os.path.join(folder, d.get("file"))))
        datasets.append(entry)
    json.dump({"datasets": datasets}, sys.stdout)


if __name__ == "__main__":
    main()
