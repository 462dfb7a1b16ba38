"""vtkSFAEFacePipeline, the whole chain as one VTK algorithm: it gives the bytes of the chain
built by hand, re-executes when any of its stages changes, runs on a connected model, and a
failed stage leaves an empty output that recovers."""

import os
import tempfile
import unittest

from vtkmodules.vtkCommonDataModel import vtkPolyData

import sfae
from sfae_test_util import SOURCE_DIR

POSE = {"open_jaw": 300, "raise_l_cornerlip": 200, "raise_r_cornerlip": 200,
        "raise_l_i_eyebrow": 250, "head_yaw": 9000}


def chain():
    """The same stages wired one by one, as any VTK user can."""
    stages = [sfae.vtkSFAEFaceSource(), sfae.vtkSFAEFapDeformFilter(),
              sfae.vtkSFAEAuxiliaryDeformFilter(), sfae.vtkSFAEFurrowFilter(),
              sfae.vtkSFAEPointNormals(), sfae.vtkSFAEWrinkleFilter(),
              sfae.vtkSFAEHeadPoseFilter()]
    for up, down in zip(stages, stages[1:]):
        down.SetInputConnection(up.GetOutputPort())
    return stages


def copy(algorithm):
    algorithm.Update()
    out = vtkPolyData()
    out.DeepCopy(algorithm.GetOutput())
    return out


def same_points_and_normals(a, b):
    if a.GetNumberOfPoints() != b.GetNumberOfPoints() or a.GetNumberOfPoints() == 0:
        return False
    na, nb = a.GetPointData().GetArray("Normals"), b.GetPointData().GetArray("Normals")
    return all(a.GetPoint(i) == b.GetPoint(i) and na.GetTuple3(i) == nb.GetTuple3(i)
               for i in range(a.GetNumberOfPoints()))


class FacePipelineClass(unittest.TestCase):
    def test_gives_the_bytes_of_the_chain_built_by_hand(self):
        stages = chain()
        pipe = sfae.vtkSFAEFacePipeline()
        for name, value in POSE.items():
            stages[1].SetFap(sfae.fap_number(name), value)
            pipe.SetFap(sfae.fap_number(name), value)
        stages[1].SetExpression(1, 40, 0, 0)
        pipe.SetExpression(1, 40, 0, 0)
        self.assertTrue(same_points_and_normals(copy(stages[-1]), copy(pipe)))

    def test_a_change_on_a_stage_re_executes_it(self):
        pipe = sfae.vtkSFAEFacePipeline()
        neutral = copy(pipe)
        pipe.GetDeformFilter().SetFap(sfae.fap_number("open_jaw"), 400)
        opened = copy(pipe)
        self.assertFalse(same_points_and_normals(neutral, opened))
        seq = sfae.read_fap(os.path.join(SOURCE_DIR, "examples", "fap", "smile.fap"))
        seq.ApplyFrame(seq.GetNumberOfFrames() - 1, pipe.GetDeformFilter())
        smiled = copy(pipe)
        self.assertFalse(same_points_and_normals(opened, smiled))
        pipe.ResetFaps()
        self.assertTrue(same_points_and_normals(neutral, copy(pipe)))

    def test_bypassing_a_stage_changes_the_face_where_that_stage_acts(self):
        pipe = sfae.vtkSFAEFacePipeline()
        pipe.SetFap(sfae.fap_number("raise_l_cornerlip"), 300)
        pipe.SetFap(sfae.fap_number("raise_r_cornerlip"), 300)
        with_furrows = copy(pipe)
        pipe.SetFurrowsEnabled(False)
        self.assertFalse(pipe.GetFurrowsEnabled())
        without = copy(pipe)
        self.assertFalse(same_points_and_normals(with_furrows, without))
        self.assertIsNone(without.GetPointData().GetArray("FurrowBulge"))

    def test_runs_on_a_connected_model(self):
        source = sfae.vtkSFAEFaceSource()
        pipe = sfae.vtkSFAEFacePipeline()
        pipe.SetInputConnection(source.GetOutputPort())
        pipe.SetFap(sfae.fap_number("open_jaw"), 300)
        stages = chain()
        stages[1].SetFap(sfae.fap_number("open_jaw"), 300)
        self.assertTrue(same_points_and_normals(copy(stages[-1]), copy(pipe)))

    def test_a_failed_stage_leaves_an_empty_output_and_recovers(self):
        pipe = sfae.vtkSFAEFacePipeline()
        pipe.SetFap(sfae.fap_number("open_jaw"), 300)
        good = copy(pipe)
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "furrows.json")
            with open(bad, "w") as fh:
                fh.write('{"furrows": [ {"name": }')
            pipe.GetFurrowFilter().SetCalibrationFile(bad)
            pipe.Update()  # VTK prints the stage's error (file, line): expected here
            self.assertEqual(pipe.GetOutput().GetNumberOfPoints(), 0)
            pipe.GetFurrowFilter().SetCalibrationFile(
                os.path.join(SOURCE_DIR, "data", "furrows.json"))
            self.assertTrue(same_points_and_normals(good, copy(pipe)))


if __name__ == "__main__":
    unittest.main()
