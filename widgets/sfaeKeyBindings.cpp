#include "sfaeKeyBindings.h"

#include <algorithm>

namespace sfae
{
namespace
{

using A = ViewerAction;

// The keysyms are X's as VTK 9.1's X interactor reports them; "Page_Up" and "Page_Down" are
// X's other names of "Prior" and "Next", which an event log may use.
constexpr KeyBinding kBindings[] = {
    {"PgUp/PgDn",
     {{"Prior", A::PreviousPage},
      {"Page_Up", A::PreviousPage},
      {"Next", A::NextPage},
      {"Page_Down", A::NextPage}},
     "previous/next FAP group page",
     "previous / next FAP group page"},
    {"e",
     {{"e", A::ToggleEllipsoids}},
     "influence ellipsoid of the selected FAP",
     "influence ellipsoid of the selected FAP"},
    {"g",
     {{"g", A::ToggleGroupEllipsoids}},
     "ellipsoids of the whole group (with e)",
     "with e, the ellipsoids of the selected FAP's whole group instead (on / off)"},
    {"w",
     {{"w", A::ToggleWeights}},
     "weight heatmap W*W'k of the selected FAP",
     "weight heatmap W·W'k of the selected FAP (jaw FAPs: the jaw's blend weights), with a colour "
     "bar"},
    {"a",
     {{"a", A::ToggleAreas}},
     "specific areas (legend)",
     "specific areas in distinct colours, with a legend of their names"},
    {"f",
     {{"f", A::ToggleFeaturePoints}},
     "feature points with codes",
     "the 84 feature points with their codes (FAP-driven ones orange)"},
    {"click",
     {},
     "pick: area and influencing FAPs; on a FP selects its FAP",
     "pick: the vertex's specific area and the FAPs that influence it with their weights; "
     "clicking a feature point selects its FAP"},
    {"space",
     {{"space", A::PlayPause}},
     "play / pause",
     "play / pause the `--fap` sequence (which also gets a timeline slider)"},
    {"Left/Right",
     {{"Left", A::StepBack}, {"Right", A::StepForward}},
     "step a frame",
     "step a frame back / forward (pauses playback; wraps around when looping)",
     HelpPlace::BesidePrevious},
    {"l", {{"l", A::ToggleLoop}}, "loop on/off", "loop on / off"},
    {"Home", {{"Home", A::FirstFrame}}, "first frame", "first frame", HelpPlace::BesidePrevious},
    {"1 2 3 4",
     {{"1", A::CameraFront},
      {"2", A::CameraSide},
      {"3", A::CameraThreeQuarter},
      {"4", A::CameraCloseup}},
     "camera front / side / three-quarter / close-up",
     "camera front / side / three-quarter / close-up"},
    {"r",
     {{"r", A::ResetCamera}},
     "reset camera",
     "reset the camera to its preset (the last of 1 2 3 4, else `--camera`)"},
    {"0",
     {{"0", A::ResetFaps}},
     "reset FAPs to neutral",
     "all FAPs back to neutral (pauses playback)",
     HelpPlace::BesidePrevious},
    {"m",
     {{"m", A::CycleShading}},
     "shading: gouraud / phong / flat",
     "shading: Gouraud → Phong → flat"},
    {"x",
     {{"x", A::ExportMesh}},
     "export mesh (.vtp .vtk .ply)",
     "export the current mesh as `<prefix>_<n>.vtp`, `.vtk` and `.ply` (`--export-prefix`, default "
     "`sfae_export`)"},
    {"s",
     {{"s", A::SaveFap}},
     "save values as .fap",
     "save the slider values as a one-frame `<prefix>_pose_<n>.fap`",
     HelpPlace::BesidePrevious},
    {"h", {{"h", A::ToggleHelp}}, "this help", "help overlay (on / off)"},
    {"q, Esc", {{"q", A::Quit}, {"Escape", A::Quit}}, "quit", "quit", HelpPlace::BesidePrevious},
};

constexpr std::size_t kRows = sizeof kBindings / sizeof kBindings[0];

// A keysym bound twice would do only what its first row says.
constexpr bool eachKeysymOnce()
{
  constexpr std::size_t perRow = sizeof kBindings[0].keys / sizeof kBindings[0].keys[0];
  for (std::size_t r = 0; r < kRows; ++r)
    for (std::size_t i = 0; i < perRow; ++i)
    {
      const std::string_view keysym = kBindings[r].keys[i].keysym;
      if (keysym.empty()) continue;
      for (std::size_t r2 = r; r2 < kRows; ++r2)
        for (std::size_t i2 = r2 == r ? i + 1 : 0; i2 < perRow; ++i2)
          if (kBindings[r2].keys[i2].keysym == keysym) return false;
    }
  return true;
}
static_assert(eachKeysymOnce(), "a keysym is bound twice");

// A pair needs a row to sit beside, and a row beside another has no partner of its own.
constexpr bool pairsAreWellFormed()
{
  for (std::size_t r = 0; r < kRows; ++r)
    if (kBindings[r].place == HelpPlace::BesidePrevious &&
        (r == 0 || kBindings[r - 1].place == HelpPlace::BesidePrevious))
      return false;
  return true;
}
static_assert(pairsAreWellFormed(), "a help pair starts the table or makes a triple");

// The help overlay's columns: the labels start at 2, the help text at 14; the right-hand row of
// a pair starts at least 19 characters into its left-hand row's text, 3 spaces past it.
constexpr std::size_t kLabelWidth = 12;
constexpr std::size_t kPairColumn = 19;
constexpr std::size_t kPairGap = 3;

std::string padded(std::string_view text, std::size_t width)
{
  std::string s(text);
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

/// A description as a Markdown table cell: '|' escaped.
std::string markdownCell(std::string_view text)
{
  std::string out;
  for (char ch : text)
    out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

} // namespace

KeyBindingTable viewerKeyBindings()
{
  return {kBindings, kRows};
}

ViewerAction viewerActionOfKey(std::string_view keysym)
{
  if (keysym.empty()) return ViewerAction::Unbound;
  for (const KeyBinding& row : kBindings)
    for (const BoundKey& k : row.keys)
      if (k.keysym == keysym) return k.action;
  return ViewerAction::Unbound;
}

std::string_view viewerKeyLabel(ViewerAction action)
{
  if (action == ViewerAction::Unbound) return {};
  for (const KeyBinding& row : kBindings)
    for (const BoundKey& k : row.keys)
      if (k.action == action) return row.label;
  return {};
}

std::string viewerKeyHelpText()
{
  std::string text = "Keys";
  for (std::size_t r = 0; r < kRows; ++r)
  {
    const KeyBinding& row = kBindings[r];
    if (row.place == HelpPlace::BesidePrevious) continue; // written with the row before
    text += "\n  " + padded(row.label, kLabelWidth);
    if (r + 1 < kRows && kBindings[r + 1].place == HelpPlace::BesidePrevious)
    {
      const KeyBinding& right = kBindings[r + 1];
      text += padded(row.help, std::max(kPairColumn, row.help.size() + kPairGap));
      text += std::string(right.label) + "  " + std::string(right.help);
    }
    else
      text += row.help;
  }
  return text;
}

std::string viewerKeyMarkdownTable()
{
  std::string table = "| key | action |\n|---|---|\n";
  for (const KeyBinding& row : kBindings)
    table += "| " + markdownCell(row.label) + " | " + markdownCell(row.description) + " |\n";
  return table;
}

} // namespace sfae
