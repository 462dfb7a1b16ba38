"""SFAE, the MPEG-4 face animation engine, from Python.

The classes are VTK's own wrappings of the SFAE C++ modules, so they connect to any VTK
algorithm of Debian's python3-vtk9 (run /usr/bin/python3):

    from sfae import vtkSFAEFaceSource, vtkSFAEFapDeformFilter
    face = vtkSFAEFaceSource()
    deform = vtkSFAEFapDeformFilter()
    deform.SetInputConnection(face.GetOutputPort())
    deform.SetFap(fap_number("open_jaw"), 300)
    deform.Update()

Keep a Python reference to every upstream algorithm: VTK frees a source passed as a temporary
(`f.SetInputConnection(vtkSFAEFaceSource().GetOutputPort())`) and the pipeline then crashes.
"""

# Importing the VTK modules the SFAE classes derive from first lets VTK's wrapping resolve the base
# classes (vtkPolyDataAlgorithm, vtkObject) to the same Python types as `import vtk` gives.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .SFAEFilters import *  # noqa: F401,F403
from .SFAEFilters import vtkSFAEFapSequence as _vtkSFAEFapSequence
from .SFAEFilters import vtkSFAEFapTable

try:  # the widgets need VTK's rendering modules, which a headless script may not want
    from .SFAEWidgets import *  # noqa: F401,F403
except ImportError:  # pragma: no cover - only without the rendering modules
    pass


def fap_name(number):
    """The MPEG-4 name of FAP `number` (1..68), from SFAE's tables."""
    name = vtkSFAEFapTable.GetFapName(int(number))
    if not name:
        raise ValueError("FAP %r is not one of 1..68" % (number,))
    return name


def fap_number(name):
    """The number of the FAP called `name` ("open_jaw" -> 3), from SFAE's tables."""
    number = vtkSFAEFapTable.GetFapNumber(str(name))
    if number == 0:
        raise ValueError("no FAP is called %r" % (name,))
    return number


FAP_NAMES = {n: fap_name(n) for n in range(1, 69)}

__all__ = [name for name in dir() if name.startswith("vtkSFAE")] + [
    "FAP_NAMES",
    "fap_name",
    "fap_number",
    "read_fap",
    "FapError",
]


class FapError(RuntimeError):
    """A .fap file could not be read or written; the message is "FILE:LINE: what was expected"."""


def read_fap(path, unmasked="zero", interpolate_left_right=False, interpolate_lip=False):
    """Reads a .fap file into a vtkSFAEFapSequence; raises FapError on bad input."""
    if unmasked not in ("zero", "hold"):
        raise ValueError("unmasked must be 'zero' or 'hold', not %r" % (unmasked,))
    seq = _vtkSFAEFapSequence()
    seq.SetUnmaskedPolicy(
        _vtkSFAEFapSequence.UnmaskedHold if unmasked == "hold" else _vtkSFAEFapSequence.UnmaskedZero
    )
    seq.SetInterpolateLeftRight(bool(interpolate_left_right))
    seq.SetInterpolateInnerOuterLip(bool(interpolate_lip))
    # the C++ object also reports through VTK's error output; the exception carries the message
    shown = seq.GetGlobalWarningDisplay()
    seq.GlobalWarningDisplayOff()
    try:
        ok = seq.ReadFile(str(path))
    finally:
        seq.SetGlobalWarningDisplay(shown)
    if not ok:
        raise FapError(seq.GetErrorMessage())
    return seq
