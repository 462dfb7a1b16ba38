"""examples/python/sfae_pipeline.py without rendering: it writes the meshes it promises, and they
show the poses (the rendering run is the ctest python.example_pipeline, under Xvfb)."""

import os
import subprocess
import sys
import tempfile
import unittest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from sfae_test_util import SOURCE_DIR, max_point_distance

EXAMPLE = os.path.join(SOURCE_DIR, "examples", "python", "sfae_pipeline.py")


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


class Example(unittest.TestCase):
    def test_writes_posed_meshes_and_plays_the_file(self):
        fap = os.path.join(SOURCE_DIR, "examples", "fap", "smile.fap")
        with tempfile.TemporaryDirectory() as d:
            run = subprocess.run(
                [sys.executable, EXAMPLE, "--fap", fap, "--out", d, "--every", "10", "--no-render"],
                capture_output=True,
                text=True,
            )
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertIn("played", run.stdout)
            files = sorted(os.listdir(d))
            frames = [f for f in files if f.startswith("frame_") and f.endswith(".vtp")]
            self.assertIn("pose.vtp", files)
            self.assertIn("viseme_expression.vtp", files)
            self.assertEqual(len(frames), 2, files)
            first, last = read(os.path.join(d, frames[0])), read(os.path.join(d, frames[-1]))
            pose = read(os.path.join(d, "pose.vtp"))
            self.assertGreater(pose.GetNumberOfPoints(), 1000)
            self.assertGreater(max_point_distance(pose, first), 0.1, "the pose moves the face")
            self.assertGreater(max_point_distance(first, last), 0.01, "the file animates it")

    def test_bad_file_exits_non_zero_with_the_reader_message(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(SOURCE_DIR, "tests", "data", "bad_fps_zero.fap")
            run = subprocess.run(
                [sys.executable, EXAMPLE, "--fap", bad, "--out", d, "--no-render"],
                capture_output=True,
                text=True,
            )
            self.assertNotEqual(run.returncode, 0)
            self.assertIn("bad_fps_zero.fap", run.stderr)


if __name__ == "__main__":
    unittest.main()
