// The viewer's key bindings, once: the key handler looks keys up here, the help overlay is
// written from here, and a test holds the README's key table to it
// (tests/unit/test_viewer_keys.cpp). A key added, changed or described here is added, changed or
// described in all three.
#pragma once

#include "SFAEWidgetsModule.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace sfae
{

/// What a key does. The viewer's key handler has one case for each.
enum class ViewerAction
{
  Unbound, ///< not a key of the viewer (X11 headers make "None" a macro)
  PreviousPage,
  NextPage,
  ToggleEllipsoids,
  ToggleGroupEllipsoids,
  ToggleWeights,
  ToggleAreas,
  ToggleFeaturePoints,
  PlayPause,
  StepBack,
  StepForward,
  FirstFrame,
  ToggleLoop,
  CameraFront,
  CameraSide,
  CameraThreeQuarter,
  CameraCloseup,
  ResetCamera,
  ResetFaps,
  CycleShading,
  ExportMesh,
  SaveFap,
  ToggleHelp,
  Quit,
};

/// One key as VTK names it (its X keysym: "e", "space", "Prior", "Left") and what it does.
struct BoundKey
{
  std::string_view keysym;
  ViewerAction action = ViewerAction::Unbound;
};

/// Where the help overlay puts a row: on a line of its own, or right of the row before it (the
/// overlay is a box over the face: short rows pair up to keep it low).
enum class HelpPlace
{
  OwnLine,
  BesidePrevious,
};

/// One row of the help overlay and of the README's key table.
struct KeyBinding
{
  std::string_view label; ///< the keys as the user reads them: "PgUp/PgDn", "1 2 3 4"
  /// The keys the row stands for, unused ones empty. A row without keys is done with the mouse
  /// (a click: the viewer's click observer, not the key handler).
  BoundKey keys[4];
  std::string_view help;        ///< the overlay's text: short, and ASCII, which any font draws
  std::string_view description; ///< the README table's text (Markdown)
  HelpPlace place = HelpPlace::OwnLine;
};

/// The rows in the order the help overlay and the README show them.
struct KeyBindingTable
{
  const KeyBinding* first = nullptr;
  std::size_t count = 0;
  const KeyBinding* begin() const { return first; }
  const KeyBinding* end() const { return first + count; }
  std::size_t size() const { return count; }
};
SFAEWIDGETS_EXPORT KeyBindingTable viewerKeyBindings();

/// The action of a keysym (as vtkRenderWindowInteractor::GetKeySym() gives it); Unbound for a key
/// the viewer does not use. Keysyms are case-sensitive: "E" (shift+e) is not "e".
SFAEWIDGETS_EXPORT ViewerAction viewerActionOfKey(std::string_view keysym);

/// The label of the row that holds this action's key ("h" for ToggleHelp); empty for Unbound.
SFAEWIDGETS_EXPORT std::string_view viewerKeyLabel(ViewerAction action);

/// The help overlay's text: "Keys" and a line per row, labels in a column.
SFAEWIDGETS_EXPORT std::string viewerKeyHelpText();

/// The README's key table, header included, one line per row, each ending in '\n'.
SFAEWIDGETS_EXPORT std::string viewerKeyMarkdownTable();

} // namespace sfae
