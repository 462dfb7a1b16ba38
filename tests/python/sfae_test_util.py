"""Shared helpers of the Python tests: the face, FAP poses, feature points, distances."""

import math
import os

import sfae

SOURCE_DIR = os.environ.get("SFAE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TEST_DATA = os.environ.get("SFAE_TEST_DATA", os.path.join(SOURCE_DIR, "tests", "data"))
BINARY_DIR = os.environ.get("SFAE_BINARY_DIR", os.path.join(SOURCE_DIR, "build"))


class Face:
    """The built-in face and a deformation filter on it (kept alive together)."""

    def __init__(self):
        self.source = sfae.vtkSFAEFaceSource()
        self.source.Update()
        self.neutral = self.source.GetOutput()
        self.deform = sfae.vtkSFAEFapDeformFilter()
        self.deform.SetInputConnection(self.source.GetOutputPort())

    def pose(self, faps):
        """Deformed copy for {fap number: value} (every other FAP neutral)."""
        from vtkmodules.vtkCommonDataModel import vtkPolyData

        self.deform.ResetFaps()
        for n, v in faps.items():
            self.deform.SetFap(n, v)
        self.deform.Update()
        out = vtkPolyData()
        out.DeepCopy(self.deform.GetOutput())
        return out


def feature_point(polydata, code):
    fd = polydata.GetFieldData()
    codes, positions = fd.GetArray("FeaturePointCodes"), fd.GetArray("FeaturePointPositions")
    for k in range(codes.GetNumberOfTuples()):
        if int(codes.GetComponent(k, 0)) == code:
            return positions.GetTuple3(k)
    raise KeyError("no feature point %s" % sfae.vtkSFAEFapTable.GetFeaturePointName(code))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def max_point_distance(a, b):
    assert a.GetNumberOfPoints() == b.GetNumberOfPoints()
    return max(norm(sub(a.GetPoint(i), b.GetPoint(i))) for i in range(a.GetNumberOfPoints()))
