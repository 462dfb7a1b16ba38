#!/usr/bin/python3
"""SFAE from Python: the face pipeline as one VTK algorithm (vtkSFAEFacePipeline), posed with FAPs,
playing a .fap file, writing frames (PNG) and meshes (.vtp).

    face -> FAP deformation -> auxiliary -> furrows -> normals -> wrinkles -> head pose

Run with Debian's /usr/bin/python3 (the one python3-vtk9 is built for), the sfae package on the
path and, for the pictures, an X server (xvfb-run -a ... when headless):

    PYTHONPATH=build/lib/python3/site-packages xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
        /usr/bin/python3 examples/python/sfae_pipeline.py --fap examples/fap/smile.fap --out out
"""

import argparse
import os
import sys

import sfae
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def write_mesh(algorithm, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(algorithm.GetOutputPort())
    writer.SetFileName(path)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    if not writer.Write():
        raise RuntimeError("could not write " + path)


class Renderer:
    """An offscreen front view of the pipeline's output, saved as PNG."""

    def __init__(self, algorithm, size=(480, 600)):
        # imported here so the script also runs without rendering (--no-render)
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL implementation)
        from vtkmodules.vtkIOImage import vtkPNGWriter
        from vtkmodules.vtkRenderingCore import (
            vtkActor,
            vtkPolyDataMapper,
            vtkRenderer,
            vtkRenderWindow,
            vtkWindowToImageFilter,
        )

        self.mapper = vtkPolyDataMapper()
        self.mapper.SetInputConnection(algorithm.GetOutputPort())
        self.mapper.SetScalarModeToUsePointFieldData()
        self.mapper.SelectColorArray("BaseColor")
        self.mapper.SetColorModeToDirectScalars()
        self.mapper.ScalarVisibilityOn()
        self.actor = vtkActor()
        self.actor.SetMapper(self.mapper)
        self.actor.GetProperty().SetInterpolationToGouraud()
        self.actor.GetProperty().SetSpecular(0.15)
        self.renderer = vtkRenderer()
        self.renderer.AddActor(self.actor)
        self.renderer.SetBackground(0.18, 0.2, 0.24)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(*size)
        self.window.AddRenderer(self.renderer)
        self.grab = vtkWindowToImageFilter()
        self.grab.SetInput(self.window)
        self.grab.ReadFrontBufferOff()
        self.png = vtkPNGWriter()
        self.png.SetInputConnection(self.grab.GetOutputPort())
        self.framed = False

    def save(self, path):
        if not self.framed:  # frame the neutral face once, so every picture has the same camera
            self.window.Render()
            cam = self.renderer.GetActiveCamera()
            cam.SetPosition(0, 0, 1)
            cam.SetFocalPoint(0, 0, 0)
            cam.SetViewUp(0, 1, 0)
            self.renderer.ResetCamera()
            cam.Zoom(1.5)
            self.framed = True
        self.window.Render()
        self.grab.Modified()
        self.png.SetFileName(path)
        self.png.Write()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fap", help=".fap file to play")
    parser.add_argument("--out", required=True, help="output directory")
    parser.add_argument("--every", type=int, default=1, help="keep every N-th frame of the file")
    parser.add_argument("--no-render", action="store_true", help="write meshes only (no X needed)")
    # the .fap decoding options of the sfae command line
    parser.add_argument("--unmasked", choices=("zero", "hold"), default="zero",
                        help="FAPs a frame does not send: zero (default) or hold")
    parser.add_argument("--interpolate-lr", action="store_true",
                        help="copy a side's FAPs to the other side when 0")
    parser.add_argument("--interpolate-lips", action="store_true",
                        help="copy inner/outer lip FAPs when one is 0")
    args = parser.parse_args(argv)
    if args.every < 1:
        parser.error("--every must be at least 1")
    os.makedirs(args.out, exist_ok=True)

    # The whole chain; its stages are there to configure (pipe.GetFurrowFilter(), ...), and a
    # change to any of them re-executes it. SetInputConnection(model) runs it on another head.
    pipe = sfae.vtkSFAEFacePipeline()
    deform = pipe.GetDeformFilter()  # what a vtkSFAEFapSequence frame poses
    view = None if args.no_render else Renderer(pipe)

    # 1. a pose set FAP by FAP: a smile with raised brows, looking a little to the left
    pose = {
        "stretch_l_cornerlip": 250,
        "stretch_r_cornerlip": 250,
        "raise_l_cornerlip": 150,
        "raise_r_cornerlip": 150,
        "raise_l_i_eyebrow": 200,
        "raise_r_i_eyebrow": 200,
        "head_yaw": 8000,
    }
    for name, value in pose.items():
        deform.SetFap(sfae.fap_number(name), value)
    pipe.Update()
    write_mesh(pipe, os.path.join(args.out, "pose.vtp"))
    if view:
        view.save(os.path.join(args.out, "pose.png"))
    print("pose: %d FAPs set, wrote pose.vtp%s" % (len(pose), " and pose.png" if view else ""))

    # 2. a viseme and an expression (FAPs 1 and 2)
    deform.ResetFaps()
    deform.SetViseme(10, 0, 63)  # viseme 10 ("aa", as in car) at full weight
    deform.SetExpression(1, 63, 0, 0)  # joy at full intensity
    pipe.Update()
    write_mesh(pipe, os.path.join(args.out, "viseme_expression.vtp"))
    if view:
        view.save(os.path.join(args.out, "viseme_expression.png"))

    # 3. a .fap file, frame by frame
    if args.fap:
        seq = sfae.read_fap(args.fap, unmasked=args.unmasked,
                            interpolate_left_right=args.interpolate_lr,
                            interpolate_lip=args.interpolate_lips)
        for k in range(seq.GetNumberOfWarnings()):
            print(seq.GetWarning(k), file=sys.stderr)
        written = 0
        for i in range(0, seq.GetNumberOfFrames(), args.every):
            seq.ApplyFrame(i, deform)
            pipe.Update()
            stem = os.path.join(args.out, "frame_%05d" % i)
            if view:
                view.save(stem + ".png")
            if i == 0 or i + args.every >= seq.GetNumberOfFrames():
                write_mesh(pipe, stem + ".vtp")
            written += 1
        print(
            "played %s: %d frames at %g fps (%.2f s), wrote %d frames"
            % (args.fap, seq.GetNumberOfFrames(), seq.GetFps(), seq.GetDuration(), written)
        )
    deform.ResetFaps()
    return 0


if __name__ == "__main__":
    sys.exit(main())
