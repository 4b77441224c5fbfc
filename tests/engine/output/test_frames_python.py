#!/usr/bin/python3
"""Frames read back by VTK's own Python reader (python3-vtk9), the way
ParaView reads them: a short run of the bar demo, then every .vtu of the
.pvd is read and checked for its fields, sizes and time, with VTK's warnings
and errors turned into a failure.

usage: test_frames_python.py IMPACT_BINARY SCENE [ELEMENT CELLS VTK_CELL_TYPE]
(the bar demo as another element: tet4 600 VTK_TETRA, hex8_full 100
VTK_HEXAHEDRON; their hourglass model is set to none)"""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import vtk


class Collect(vtk.vtkOutputWindow):
    """VTK's output window, collecting every warning and error."""

    def __init__(self):
        super().__init__()
        self.messages = []

    def DisplayText(self, text):  # noqa: N802 (VTK's name)
        self.messages.append(text)

    DisplayErrorText = DisplayWarningText = DisplayGenericWarningText = DisplayText


def main(impact, scene, element=None, cells=100, cell_type="VTK_HEXAHEDRON"):
    out = tempfile.mkdtemp(prefix="impact_frames_")
    extra = []
    if element:
        extra = ["--set", "bodies.0.element=" + element, "--set", "bodies.0.hourglass.model=none"]
    subprocess.run([impact, "run", scene, "--out", out, "--quiet", "--set", "end_time=2.0e-5",
                    "--set", "output.frames=3"] + extra, check=True)
    window = Collect()
    vtk.vtkOutputWindow.SetInstance(window)
    pvd = ET.parse(os.path.join(out, "bar.pvd")).getroot()
    assert pvd.get("type") == "Collection", pvd.attrib
    sets = pvd.find("Collection").findall("DataSet")
    times = [float(d.get("timestep")) for d in sets]
    # frames: 3 -> t = 0, T/2, T (the run clamps its last step onto end_time).
    assert len(times) == 3, times
    assert times[0] == 0.0 and abs(times[-1] - 2.0e-5) <= 1e-12 * 2.0e-5, times
    assert times == sorted(times), times
    for d in sets:
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(out, d.get("file")))
        reader.Update()
        grid = reader.GetOutput()
        assert grid.GetNumberOfPoints() == 404, grid.GetNumberOfPoints()
        assert grid.GetNumberOfCells() == int(cells), grid.GetNumberOfCells()
        assert all(grid.GetCellType(i) == getattr(vtk, cell_type) for i in range(int(cells)))
        pd, cd = grid.GetPointData(), grid.GetCellData()
        for name, comps in [("displacement", 3), ("velocity", 3), ("contact_force", 3)]:
            a = pd.GetArray(name)
            assert a is not None and a.GetNumberOfComponents() == comps, name
        s = cd.GetArray("stress")
        assert s is not None and s.GetNumberOfComponents() == 6
        assert s.GetComponentName(0) == "XX" and s.GetComponentName(5) == "XZ"
        body = grid.GetFieldData().GetAbstractArray("body")
        assert body is not None and body.GetValue(0) == "bar"
        # At t = 0 every node but the 4 that the wall stops at once (the bar
        # starts 1e-7 m above it) moves at exactly -10 m/s; later the speeds stay
        # within the 10 m/s of the impact plus the ringing behind the front
        # (measured below 2%; 5% bound).
        vz = [pd.GetArray("velocity").GetComponent(i, 2) for i in range(404)]
        if float(d.get("timestep")) == 0.0:
            assert sum(1 for v in vz if v == -10.0) == 400, sorted(vz)[:8]
        assert max(abs(v) for v in vz) <= 10.5, (min(vz), max(vz))
    assert not window.messages, window.messages
    print(f"read {len(sets)} frames at t = {times}: fields and sizes as written")


if __name__ == "__main__":
    main(*sys.argv[1:])
