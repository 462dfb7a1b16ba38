"""The bindings compute what the C++ engine computes: the conformance checks of the C++ unit
tests (tests/unit/test_fap_deform.cpp, test_head_pose.cpp), run from Python, plus a comparison
with the sfae executable's own output."""

import json
import math
import os
import subprocess
import tempfile
import unittest

import sfae
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from sfae_test_util import TEST_DATA, Face, feature_point, max_point_distance, norm, sub

T = sfae.vtkSFAEFapTable


def is_eyelid(n):
    # the lids slide over the eyeball: their vertical FAP motion is exact, the lid-eyeball rule
    # may push them forward (z)
    return (
        T.GetFapFeaturePoint(n) // 100 == 3
        and T.GetFapUnitName(n) == "IRISD"
        and T.GetFapKind(n) == T.Translation
    )


DATA_DIR = os.path.join(os.path.dirname(os.path.dirname(TEST_DATA)), "data")


class Deformation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.face = Face()

    def expect_conformance(self, n, v):
        out = self.face.pose({n: v})
        fp = T.GetFapFeaturePoint(n)
        d = sub(feature_point(out, fp), feature_point(self.face.neutral, fp))
        amount = v * T.GetFapUnitSize(self.face.neutral, n)
        tol = 0.01 * abs(amount)
        if sfae.fap_name(n) == "open_jaw":
            self.assertAlmostEqual(d[1], -amount, delta=tol)
            return
        direction = [0.0, 0.0, 0.0]
        T.GetFapDirection(n, direction)
        for c in range(3):
            if is_eyelid(n) and c == 2:
                continue
            self.assertAlmostEqual(
                d[c], amount * direction[c], delta=tol, msg="%s v=%g axis %d" % (sfae.fap_name(n), v, c)
            )

    def test_every_translational_fap_moves_its_feature_point_exactly(self):
        # A quarter of the typical range, kept inside the part of the anatomical limit
        # (data/influence.json "limits") where values are used as sent.
        with open(os.path.join(DATA_DIR, "influence.json")) as f:
            influence = json.load(f)
        limits, knee = influence.get("limits", {}), influence.get("limit_knee", 0.8)

        def value(n, v, side):
            name = sfae.fap_name(n)
            if name in limits and abs(v) > 0.95 * knee * abs(limits[name][side]):
                return 0.95 * knee * limits[name][side]
            return v

        tested = 0
        for n in range(3, 69):
            if T.GetFapKind(n) != T.Translation:
                continue
            self.expect_conformance(n, value(n, 0.25 * T.GetFapMaxValue(n), 1))
            # backwards into the teeth the lips stop at the teeth (collision rule)
            into_teeth = sfae.fap_name(n) in ("push_b_lip", "push_t_lip")
            if T.IsFapBidirectional(n) and not into_teeth:
                self.expect_conformance(n, value(n, 0.25 * T.GetFapMinValue(n), 0))
            tested += 1
        self.assertEqual(tested, 56)

    def test_jaw_opens_by_value_times_mns(self):
        mns = T.GetFapUnitSize(self.face.neutral, 3)
        chin = T.GetFapFeaturePoint(3)
        for v in (50.0, 300.0, 1000.0):
            out = self.face.pose({3: v})
            dy = feature_point(out, chin)[1] - feature_point(self.face.neutral, chin)[1]
            self.assertAlmostEqual(dy, -v * mns, delta=0.01 * v * mns)
            self.assertGreater(self.face.deform.GetJawAngle(), 0.0)

    def test_eyeball_yaw_turns_the_pupil_by_the_angle(self):
        yaw = sfae.fap_number("yaw_l_eyeball")
        pupil = T.GetFapFeaturePoint(yaw)
        out = self.face.pose({yaw: 20000})
        centre = self.face.neutral.GetFieldData().GetArray("EyeballCenters").GetTuple3(0)
        u0 = sub(feature_point(self.face.neutral, pupil), centre)
        u1 = sub(feature_point(out, pupil), centre)
        angle = math.acos(sum(a * b for a, b in zip(u0, u1)) / (norm(u0) * norm(u1)))
        self.assertAlmostEqual(angle, 20000 * T.GetFapUnitSize(None, yaw), delta=1e-5)
        self.assertGreater(u1[0] - u0[0], 0.05, "positive yaw turns towards +x")

    def test_mirrored_faps_give_mirrored_feature_points(self):
        left = sfae.fap_number("raise_l_cornerlip")
        right = sfae.fap_number("raise_r_cornerlip")
        a, b = self.face.pose({left: 200}), self.face.pose({right: 200})
        pa, pb = T.GetFapFeaturePoint(left), T.GetFapFeaturePoint(right)
        da = sub(feature_point(a, pa), feature_point(self.face.neutral, pa))
        db = sub(feature_point(b, pb), feature_point(self.face.neutral, pb))
        self.assertAlmostEqual(da[0], -db[0], delta=1e-4)
        self.assertAlmostEqual(da[1], db[1], delta=1e-4)

    def test_a_fap_file_frame_poses_like_the_same_values_set_by_hand(self):
        seq = sfae.read_fap(os.path.join(os.environ.get("SFAE_SOURCE_DIR", "../.."), "examples", "fap", "smile.fap"))
        i = seq.GetNumberOfFrames() // 2
        seq.ApplyFrame(i, self.face.deform)
        self.face.deform.Update()
        from vtkmodules.vtkCommonDataModel import vtkPolyData

        played = vtkPolyData()
        played.DeepCopy(self.face.deform.GetOutput())
        values = {n: seq.GetValue(i, n) for n in range(3, 69) if seq.GetValue(i, n) != 0}
        self.assertTrue(values, "the middle of the smile sends FAPs")
        self.assertFalse(seq.IsSent(i, 1) or seq.IsSent(i, 2))
        by_hand = self.face.pose(values)
        self.assertEqual(max_point_distance(played, by_hand), 0.0)

    def played(self, seq, i):
        from vtkmodules.vtkCommonDataModel import vtkPolyData

        self.face.deform.ResetFaps()
        self.assertTrue(seq.ApplyFrame(i, self.face.deform))
        self.face.deform.Update()
        out = vtkPolyData()
        out.DeepCopy(self.face.deform.GetOutput())
        return out

    def test_the_decoding_options_pose_the_face(self):
        # unmasked_hold.fap: frame 1 leaves open_jaw (100 in frame 0) unmasked; interpolation.fap
        # frame 0 sends raise_l_cornerlip 80 and no right-side FAP.
        path = os.path.join(TEST_DATA, "unmasked_hold.fap")
        zero, hold = sfae.read_fap(path), sfae.read_fap(path, unmasked="hold")
        self.assertFalse(hold.IsSent(1, 3))
        self.assertTrue(hold.IsDefined(1, 3))
        self.assertFalse(zero.IsDefined(1, 3))
        held = self.played(hold, 1)
        self.assertEqual(max_point_distance(held, self.face.pose({3: 100, 4: 60})), 0.0)
        self.assertEqual(max_point_distance(self.played(zero, 1), self.face.pose({4: 60})), 0.0)
        self.assertTrue(hold.IsDefined(3, 1), "the viseme of frame 2 is held in frame 3")
        self.assertGreater(max_point_distance(self.played(hold, 3), self.played(zero, 3)), 0.3)

        path = os.path.join(TEST_DATA, "interpolation.fap")
        plain, lr = sfae.read_fap(path), sfae.read_fap(path, interpolate_left_right=True)
        lips = sfae.read_fap(path, interpolate_lip=True)
        self.assertTrue(lr.IsDefined(0, 13) and not lr.IsSent(0, 13))
        base = self.played(plain, 0)
        right = feature_point(self.played(lr, 0), 205)[1] - feature_point(base, 205)[1]
        self.assertGreater(right, 0.05, "the right corner rises with the left one")
        # Filled in, raise_l_cornerlip_o is a defined value: 8.3 rises by exactly 80 x MNS.
        neutral = self.face.pose({})
        mns = neutral.GetFieldData().GetArray("FAPU").GetComponent(3, 0) / 1024.0
        outer = feature_point(self.played(lips, 0), 803)[1] - feature_point(neutral, 803)[1]
        self.assertAlmostEqual(outer, 80 * mns, delta=0.01 * 80 * mns, msg="the outer corner")
        plain_outer = feature_point(base, 803)[1] - feature_point(neutral, 803)[1]
        self.assertGreater(abs(outer - plain_outer), 1e-3, "the option moves the outer corner")


class Pipeline(unittest.TestCase):
    def test_head_pose_rotates_the_head_about_the_spine(self):
        face = Face()
        head = sfae.vtkSFAEHeadPoseFilter()
        head.SetInputConnection(face.deform.GetOutputPort())
        pitch, yaw, roll = (sfae.fap_number(x) for x in ("head_pitch", "head_yaw", "head_roll"))
        values = {pitch: 10000, yaw: -15000, roll: 5000}
        face.deform.ResetFaps()
        for n, v in values.items():
            face.deform.SetFap(n, v)
        head.Update()
        out = head.GetOutput()
        au = T.GetFapUnitSize(None, pitch)
        m = [[0.0] * 3 for _ in range(3)]
        sfae.vtkSFAEHeadPoseFilter.RotationMatrix(values[pitch] * au, values[yaw] * au, values[roll] * au, m)
        pivot = feature_point(face.neutral, T.GetFapFeaturePoint(pitch))
        checked = 0
        for i in range(0, face.neutral.GetNumberOfPoints(), 7):
            p = face.neutral.GetPoint(i)
            if p[1] < pivot[1]:
                continue  # the neck blends below the spine
            r = sub(p, pivot)
            expected = [pivot[a] + sum(m[a][b] * r[b] for b in range(3)) for a in range(3)]
            self.assertLess(norm(sub(out.GetPoint(i), expected)), 1e-4)
            checked += 1
        self.assertGreater(checked, 100)

    def test_furrows_and_wrinkles_respond_to_their_faps(self):
        face = Face()
        furrow = sfae.vtkSFAEFurrowFilter()
        furrow.SetInputConnection(face.deform.GetOutputPort())
        normals = sfae.vtkSFAEPointNormals()
        normals.SetInputConnection(furrow.GetOutputPort())
        wrinkle = sfae.vtkSFAEWrinkleFilter()
        wrinkle.SetInputConnection(normals.GetOutputPort())

        def bulge():
            furrow.Update()
            a = furrow.GetOutput().GetPointData().GetArray("FurrowBulge")
            return max(a.GetValue(i) for i in range(a.GetNumberOfTuples()))

        face.deform.ResetFaps()
        self.assertEqual(bulge(), 0.0)
        for name in ("stretch_l_cornerlip", "raise_l_cornerlip"):
            face.deform.SetFap(sfae.fap_number(name), 300)
        self.assertGreater(bulge(), 0.01, "a smile builds the nasolabial fold")

        def tilt():
            wrinkle.Update()
            n0 = normals.GetOutput().GetPointData().GetNormals()
            n1 = wrinkle.GetOutput().GetPointData().GetNormals()
            return max(norm(sub(n0.GetTuple3(i), n1.GetTuple3(i))) for i in range(n0.GetNumberOfTuples()))

        face.deform.ResetFaps()
        self.assertEqual(tilt(), 0.0, "neutral brows leave the normals untouched")
        for name in ("raise_l_i_eyebrow", "raise_r_i_eyebrow", "raise_l_m_eyebrow", "raise_r_m_eyebrow"):
            face.deform.SetFap(sfae.fap_number(name), 250)
        self.assertGreater(tilt(), 0.02, "raised brows tilt the forehead normals")

    def test_python_face_equals_the_sfae_executable_face(self):
        exe = os.environ.get("SFAE_EXE")
        if not exe or not os.path.exists(exe):
            self.skipTest("SFAE_EXE is not set")
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "face.vtp")
            subprocess.run([exe, "export", "--out", path], check=True, capture_output=True)
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(path)
            reader.Update()
            exported = reader.GetOutput()
        face = Face()
        self.assertEqual(exported.GetNumberOfPoints(), face.neutral.GetNumberOfPoints())
        self.assertEqual(exported.GetNumberOfPolys(), face.neutral.GetNumberOfPolys())
        self.assertLess(max_point_distance(exported, face.neutral), 1e-6)


if __name__ == "__main__":
    unittest.main()
