#!/usr/bin/env python3
"""Independent check of the VTK XML files aeroel writes: structured grids (grid.vts,
flow.vts) and the flexible skin's polyline (skin.vtp).

    check_vts.py FILE.vts|FILE.vtp [ARRAY ...]

Parses the file with Python's XML parser (not our writer's code) and checks what ParaView
relies on: a StructuredGrid whose WholeExtent and Piece Extent agree, or a PolyData piece
whose lines' connectivity indexes its points and whose offsets end at the connectivity's
length; a Points array of 3 components per point, every PointData array holding exactly
points x components finite numbers, and each ARRAY named on the command line present.
Exits 1 with the reason.
"""
import math
import sys
import xml.etree.ElementTree as ET


def fail(message):
    print(f"{sys.argv[1]}: {message}")
    sys.exit(1)


def numbers(element):
    values = [float(v) for v in element.text.split()]
    if not all(math.isfinite(v) for v in values):
        fail(f"array {element.get('Name')} has non-finite values")
    return values


def main():
    root = ET.parse(sys.argv[1]).getroot()
    if root.tag != "VTKFile" or root.get("type") not in ("StructuredGrid", "PolyData"):
        fail("not a VTKFile of type StructuredGrid or PolyData")
    if root.get("type") == "PolyData":
        piece = root.find("PolyData/Piece")
        count = int(piece.get("NumberOfPoints"))
        lines = {a.get("Name"): [int(v) for v in a.text.split()] for a in piece.findall("Lines/DataArray")}
        connectivity, offsets = lines.get("connectivity", []), lines.get("offsets", [])
        if len(offsets) != int(piece.get("NumberOfLines")) or not offsets or offsets[-1] != len(connectivity):
            fail("Lines offsets do not match NumberOfLines and the connectivity")
        if any(i < 0 or i >= count for i in connectivity):
            fail("Lines connectivity indexes a point that does not exist")
    else:
        grid = root.find("StructuredGrid")
        piece = grid.find("Piece")
        extent = [int(v) for v in grid.get("WholeExtent").split()]
        if len(extent) != 6 or piece.get("Extent") != grid.get("WholeExtent"):
            fail("WholeExtent and Piece Extent differ or are malformed")
        count = 1
        for lo, hi in zip(extent[0::2], extent[1::2]):
            count *= hi - lo + 1
    points = piece.find("Points/DataArray")
    if points is None or points.get("NumberOfComponents") != "3" or len(numbers(points)) != 3 * count:
        fail(f"Points must hold 3 x {count} values")
    found = set()
    data = piece.find("PointData")
    for array in (data.findall("DataArray") if data is not None else []):
        components = int(array.get("NumberOfComponents", "1"))
        if len(numbers(array)) != components * count:
            fail(f"array {array.get('Name')} must hold {components} x {count} values")
        found.add(array.get("Name"))
    missing = set(sys.argv[2:]) - found
    if missing:
        fail(f"missing arrays {sorted(missing)}")
    print(f"{sys.argv[1]}: {count} points, arrays {sorted(found)}: ok")


if __name__ == "__main__":
    main()
