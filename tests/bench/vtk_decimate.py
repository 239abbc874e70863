#!/usr/bin/python3
"""Peers for tests/bench/surface_peers.sh: vtkDecimatePro (PreserveTopology on) and
vtkQuadricDecimation on an OFF file. Needs Debian's python3-vtk9 (run with /usr/bin/python3).
Usage: vtk_decimate.py pro|quadric IN.off OUT.ply REDUCTION
Prints: seconds used_vertices"""
import sys
import time

import vtk


def read_off(path):
    with open(path) as f:
        words = [w for line in f for w in line.split('#')[0].split()]
    if words[0] != 'OFF':
        raise SystemExit(path + ': not an OFF file')
    nv, nf = int(words[1]), int(words[2])
    pts = vtk.vtkPoints()
    pos = 4
    for _ in range(nv):
        pts.InsertNextPoint(float(words[pos]), float(words[pos + 1]), float(words[pos + 2]))
        pos += 3
    cells = vtk.vtkCellArray()
    for _ in range(nf):
        k = int(words[pos])
        ids = [int(w) for w in words[pos + 1:pos + 1 + k]]
        pos += 1 + k
        for j in range(1, k - 1):  # fan-triangulate polygons
            cells.InsertNextCell(3)
            for v in (ids[0], ids[j], ids[j + 1]):
                cells.InsertCellPoint(v)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(cells)
    return poly


def main():
    kind, src, out, reduction = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    poly = read_off(src)
    if kind == 'pro':
        f = vtk.vtkDecimatePro()
        f.PreserveTopologyOn()
        f.SplittingOff()
        f.BoundaryVertexDeletionOff()
    else:
        f = vtk.vtkQuadricDecimation()
    f.SetInputData(poly)
    f.SetTargetReduction(reduction)
    t0 = time.perf_counter()
    f.Update()
    seconds = time.perf_counter() - t0
    clean = vtk.vtkCleanPolyData()  # drop the points no triangle uses any more
    clean.SetInputData(f.GetOutput())
    clean.PointMergingOff()
    clean.Update()
    w = vtk.vtkPLYWriter()
    w.SetFileName(out)
    w.SetInputData(clean.GetOutput())
    w.Write()
    print('%.4f %d' % (seconds, clean.GetOutput().GetNumberOfPoints()))


main()
