"""The sfae package: import next to vtk, class hierarchy, pipeline plumbing, the FAP table and the
FAP sequence wrapper (read, edit, write, errors)."""

import os
import tempfile
import unittest

import sfae
import vtk  # noqa: F401  (the sfae classes must coexist with the full vtk package)
from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm

from sfae_test_util import SOURCE_DIR, TEST_DATA


class Import(unittest.TestCase):
    def test_filters_are_vtk_algorithms(self):
        for name in (
            "vtkSFAEFaceSource",
            "vtkSFAEFapDeformFilter",
            "vtkSFAEAuxiliaryDeformFilter",
            "vtkSFAEFurrowFilter",
            "vtkSFAEPointNormals",
            "vtkSFAEWrinkleFilter",
            "vtkSFAEHeadPoseFilter",
            "vtkSFAELatticeSource",
        ):
            obj = getattr(sfae, name)()
            self.assertIsInstance(obj, vtkPolyDataAlgorithm, name)
            self.assertEqual(obj.GetClassName(), name)

    def test_effect_filters_share_their_abstract_base(self):
        for name in ("vtkSFAEAuxiliaryDeformFilter", "vtkSFAEFurrowFilter", "vtkSFAEWrinkleFilter"):
            obj = getattr(sfae, name)()
            self.assertIsInstance(obj, sfae.vtkSFAEEffectFilter, name)
            self.assertTrue(obj.GetCalibrationFile().endswith(".json"), name)
            self.assertEqual(obj.GetPrecomputeCount(), 0)
            t = obj.GetMTime()
            obj.ReloadCalibration()
            self.assertGreater(obj.GetMTime(), t, name)
        with self.assertRaises(TypeError):
            sfae.vtkSFAEEffectFilter()

    def test_clamped_setters_clamp(self):
        f = sfae.vtkSFAEFapDeformFilter()
        f.SetWeightFunction(99)
        self.assertEqual(f.GetWeightFunction(), sfae.vtkSFAEFapDeformFilter.Wendland)
        h = sfae.vtkSFAEHeadPoseFilter()
        h.SetNeckFadeLength(-3)
        self.assertEqual(h.GetNeckFadeLength(), 0.0)

    def test_setters_modify_only_on_change(self):
        f = sfae.vtkSFAEFapDeformFilter()
        f.SetFap(3, 100)
        t = f.GetMTime()
        f.SetFap(3, 100)
        self.assertEqual(f.GetMTime(), t)
        f.SetFap(3, 101)
        self.assertGreater(f.GetMTime(), t)
        self.assertEqual(f.GetFap(3), 101)


class FapTable(unittest.TestCase):
    def test_names_and_numbers_round_trip(self):
        T = sfae.vtkSFAEFapTable
        self.assertEqual(T.GetNumberOfFaps(), 68)
        for n in range(1, 69):
            self.assertEqual(T.GetFapNumber(T.GetFapName(n)), n)
            self.assertEqual(sfae.fap_number(sfae.fap_name(n)), n)
        self.assertEqual(sfae.fap_name(3), "open_jaw")
        self.assertEqual(T.GetFapName(0), "")
        self.assertEqual(T.GetFapNumber("no_such_fap"), 0)
        with self.assertRaises(ValueError):
            sfae.fap_number("no_such_fap")

    def test_open_jaw_entry(self):
        T = sfae.vtkSFAEFapTable
        self.assertEqual(T.GetFapUnitName(3), "MNS")
        self.assertEqual(T.GetFapKind(3), T.Translation)
        self.assertEqual(T.GetFeaturePointName(T.GetFapFeaturePoint(3)), "2.1")
        d = [0.0, 0.0, 0.0]
        T.GetFapDirection(3, d)
        self.assertEqual(d, [0.0, -1.0, 0.0])
        self.assertFalse(T.IsFapBidirectional(3))
        self.assertGreater(T.GetFapMaxValue(3), 0)

    def test_unit_size_reads_the_model(self):
        src = sfae.vtkSFAEFaceSource()
        src.Update()
        fapu = src.GetOutput().GetFieldData().GetArray("FAPU")
        mns0 = fapu.GetComponent(3, 0)
        size = sfae.vtkSFAEFapTable.GetFapUnitSize(src.GetOutput(), 3)
        self.assertGreater(size, 0)
        self.assertAlmostEqual(size * 1024, mns0, places=9)  # the FAPU is X0 / 1024
        self.assertAlmostEqual(sfae.vtkSFAEFapTable.GetFapUnitSize(None, 48), 1e-5)


class FapSequence(unittest.TestCase):
    def test_reads_the_example_files(self):
        for name in ("smile.fap", "talk.fap", "look_around.fap"):
            seq = sfae.read_fap(os.path.join(SOURCE_DIR, "examples", "fap", name))
            self.assertGreater(seq.GetNumberOfFrames(), 1, name)
            self.assertGreater(seq.GetFps(), 0)
            self.assertAlmostEqual(
                seq.GetDuration(),
                (seq.GetFrameNumber(seq.GetNumberOfFrames() - 1) - seq.GetFrameNumber(0) + 1)
                / seq.GetFps(),
            )

    def test_bad_file_raises_with_file_and_line(self):
        path = os.path.join(TEST_DATA, "bad_value_text.fap")
        with self.assertRaises(sfae.FapError) as ctx:
            sfae.read_fap(path)
        self.assertIn("bad_value_text.fap:", str(ctx.exception))
        seq = sfae.vtkSFAEFapSequence()
        seq.GlobalWarningDisplayOff()
        self.assertEqual(seq.ReadFile(path), 0)
        seq.GlobalWarningDisplayOn()
        self.assertIn("bad_value_text.fap", seq.GetErrorMessage())
        self.assertEqual(seq.GetNumberOfFrames(), 0, "a failed read leaves the sequence as it was")
        with self.assertRaises(sfae.FapError):
            sfae.read_fap(os.path.join(TEST_DATA, "does_not_exist.fap"))

    def test_unmasked_policy(self):
        path = os.path.join(TEST_DATA, "unmasked_hold.fap")
        zero, hold = sfae.read_fap(path, unmasked="zero"), sfae.read_fap(path, unmasked="hold")
        differs = False
        for i in range(zero.GetNumberOfFrames()):
            for n in range(3, 69):
                if not zero.IsSent(i, n):
                    self.assertEqual(zero.GetValue(i, n), 0.0)
                differs = differs or zero.GetValue(i, n) != hold.GetValue(i, n)
        self.assertTrue(differs, "the fixture holds values the zero policy drops")

    def test_build_write_and_read_back(self):
        seq = sfae.vtkSFAEFapSequence()
        seq.Initialize("python test", 30)
        for k in range(4):
            i = seq.AddFrame(-1)
            self.assertEqual(i, k)
            seq.SetValue(i, sfae.fap_number("open_jaw"), 100 * k)
            seq.SetValue(i, sfae.fap_number("raise_l_i_eyebrow"), -12.5 * k)
        seq.SetViseme(2, 10, 3, 40)
        seq.SetExpression(3, 1, 63, 2, 10)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "out.fap")
            self.assertEqual(seq.WriteFile(path), 1, seq.GetErrorMessage())
            back = sfae.read_fap(path)
        self.assertEqual(back.GetName(), "python test")
        self.assertEqual(back.GetFps(), 30)
        self.assertEqual(back.GetNumberOfFrames(), 4)
        for i in range(4):
            self.assertEqual(back.GetValue(i, 3), 100 * i)
            self.assertEqual(back.GetValue(i, 31), -12.5 * i)
        v, e = [0] * 4, [0] * 6
        back.GetViseme(2, v)
        back.GetExpression(3, e)
        self.assertEqual(v[:3], [10, 3, 40])
        self.assertEqual(e[:4], [1, 63, 2, 10])
        self.assertTrue(back.IsSent(2, 1))
        self.assertFalse(back.IsSent(1, 1))

    def test_bad_edits_are_refused(self):
        seq = sfae.vtkSFAEFapSequence()
        seq.GlobalWarningDisplayOff()
        seq.Initialize("x", 25)
        seq.AddFrame(5)
        self.assertEqual(seq.AddFrame(5), -1, "frame numbers must increase")
        seq.SetValue(0, 2, 1.0)
        self.assertIn("3..68", seq.GetErrorMessage())
        seq.SetViseme(0, 15, 0, 0)
        self.assertIn("visemes", seq.GetErrorMessage())
        self.assertFalse(seq.IsSent(0, 1))
        seq.SetFps(0)
        self.assertEqual(seq.GetFps(), 25)
        self.assertFalse(seq.ApplyFrame(3, sfae.vtkSFAEFapDeformFilter()))
        seq.GlobalWarningDisplayOn()


if __name__ == "__main__":
    unittest.main()
