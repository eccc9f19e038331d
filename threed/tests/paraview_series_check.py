"""Reads a 3D run's snapshots/capsule.pvd as ParaView would, with VTK's own XML reader.

    paraview_series_check.py SNAPSHOT_DIR NODES ELEMENTS T1 T2 ...

Checks that the collection lists the snapshots at the times T1 < T2 < ..., and that every data set
it names reads with vtkXMLUnstructuredGridReader: NODES points, ELEMENTS quadratic triangles
(VTK cell type 22), the six node fields with their component counts, and a TimeValue field equal to
its time in the collection. Exit 0 when all holds, 1 with a message otherwise, 77 (skipped) when VTK's
Python module is missing.
"""
import sys
import xml.etree.ElementTree as ElementTree

try:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError:
    print("SKIP: VTK's Python module (Debian python3-vtk9) is not installed")
    sys.exit(77)

FIELDS = {"velocity": 3, "traction_jump": 3, "transverse_shear": 3, "normal": 3, "mean_curvature": 1,
          "principal_tensions": 3}
QUADRATIC_TRIANGLE = 22


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    directory, nodes, elements = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    times = [float(t) for t in sys.argv[4:]]
    root = ElementTree.parse(directory + "/capsule.pvd").getroot()
    if root.get("type") != "Collection":
        fail("capsule.pvd is not a VTK collection")
    steps = [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]
    if [t for t, _ in steps] != times:
        fail(f"the collection's times are {[t for t, _ in steps]}, expected {times}")
    for t, file in steps:
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(directory + "/" + file)
        reader.Update()
        grid = reader.GetOutput()
        if grid.GetNumberOfPoints() != nodes or grid.GetNumberOfCells() != elements:
            fail(f"{file}: {grid.GetNumberOfPoints()} points and {grid.GetNumberOfCells()} cells, "
                 f"expected {nodes} and {elements}")
        if any(grid.GetCellType(c) != QUADRATIC_TRIANGLE for c in range(elements)):
            fail(f"{file}: a cell is not a quadratic triangle")
        point_data = grid.GetPointData()
        for name, components in FIELDS.items():
            array = point_data.GetArray(name)
            if array is None or array.GetNumberOfComponents() != components or array.GetNumberOfTuples() != nodes:
                fail(f"{file}: no node field {name} of {components} components")
        time_value = grid.GetFieldData().GetArray("TimeValue")
        if time_value is None or abs(time_value.GetValue(0) - t) > 1e-12:
            fail(f"{file}: TimeValue {None if time_value is None else time_value.GetValue(0)}, expected {t}")
    print(f"capsule.pvd: {len(steps)} snapshots at {times}, each read by VTK with {nodes} points, "
          f"{elements} quadratic triangles, {len(FIELDS)} node fields and its TimeValue")


main()
