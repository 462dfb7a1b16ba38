// sfae check: runs the fold detector (sfaeFoldCheck.h) over posed frames — a FAP file, or the
// frame of --set/--viseme/--expression — on the built-in face or a loaded head, and reports
// per frame what folds (flipped skin triangles, crossed lips, lips in the teeth, lids in the
// eyeballs). Exit status 0 when nothing folds, 1 when a frame does (usable in scripts and CI).
#include "sfaeCommand.h"
#include "sfaeEffectSwitches.h"
#include "sfaeFacePipeline.h"
#include "sfaeFoldCheck.h"
#include "sfaeFrameOptions.h"
#include "sfaeModelOption.h"
#include "sfaeMpeg4Tables.h"
#include "vtkSFAEFapDeformFilter.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>

namespace sfae::app
{
namespace
{
struct CheckOptions
{
  FrameOptions frame;
  ModelOption model;
  bool verbose = false;
  EffectSwitches effects;
  bool measureLimits = false;
};

// --measure-limits: for each low-level FAP and each sign, the largest value of its typical range
// that folds nothing when the FAP is sent alone (bisection, the limits switched off), as the
// JSON of influence.json's "limits" (FAPs that hold over their whole range are left out).
int measureLimits(FacePipeline& pipeline, vtkPolyData* neutral)
{
  pipeline.deformFilter()->ApplyLimitsOff();
  auto folds = [&](int n, double v)
  {
    FapFrame f;
    f.set(n, v);
    pipeline.setFrame(f);
    return checkFolds(neutral, pipeline.update()).total() > 0;
  };
  std::cout << "{\n";
  bool first = true;
  for (const FapInfo& info : fapTable())
  {
    if (info.kind == FapKind::HighLevel) continue;
    std::array<double, 2> limit{info.minValue, info.maxValue};
    bool limited = false;
    for (int side = 0; side < 2; ++side)
    {
      const double extreme = side == 0 ? info.minValue : info.maxValue;
      if (extreme == 0 || !folds(info.number, extreme)) continue;
      double good = 0, bad = extreme;
      for (int it = 0; it < 10; ++it)
      {
        const double mid = 0.5 * (good + bad);
        (folds(info.number, mid) ? bad : good) = mid;
      }
      limit[side] = std::trunc(good);
      limited = true;
    }
    if (!limited) continue;
    std::cout << (first ? "" : ",\n") << "  \"" << info.name << "\": [" << limit[0] << ", "
              << limit[1] << "]";
    first = false;
  }
  std::cout << "\n}\n";
  return 0;
}

// The specific area most of a triangle's corners lie in, by name (for --verbose).
std::string areaOfCell(vtkPolyData* pd, vtkIdType cell)
{
  vtkDataArray* area = pd->GetPointData()->GetArray("SpecificArea");
  auto* names =
      vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  pd->GetCellPoints(cell, npts, ids);
  if (!area || !names || npts == 0) return "?";
  const int a = static_cast<int>(area->GetComponent(ids[0], 0));
  return a >= 0 && a < names->GetNumberOfValues() ? names->GetValue(a) : "none";
}

int run(const CheckOptions& o)
{
  if (!o.frame.posed() && !o.measureLimits)
    throw std::runtime_error("nothing to check: give --fap FILE, --set, --viseme or --expression");
  std::vector<Warning> warnings;
  std::unique_ptr<FacePipeline> pipeline = o.model.makePipeline();
  o.effects.applyTo(*pipeline);
  auto neutral = vtkSmartPointer<vtkPolyData>::New();
  neutral->DeepCopy(pipeline->neutral());
  if (o.measureLimits) return measureLimits(*pipeline, neutral);
  const FapSequence seq = o.frame.resolve(&warnings);
  for (const auto& w : warnings)
    std::cerr << w.text() << "\n";
  int bad = 0;
  FoldReport worst;
  for (const FapFrame& f : seq.frames)
  {
    pipeline->setFrame(f);
    vtkPolyData* out = pipeline->update();
    const FoldReport r = checkFolds(neutral, out);
    if (r.total() > worst.total()) worst = r;
    if (r.total() == 0) continue;
    ++bad;
    std::cout << "frame " << f.frameNumber << ": " << r.summary() << "\n";
    if (o.verbose)
    {
      std::map<std::string, int> byArea;
      for (long long c : r.flippedIds)
        ++byArea[areaOfCell(neutral, c)];
      for (const auto& [name, count] : byArea)
        std::cout << "  " << count << " flipped in " << name << "\n";
    }
  }
  std::cout << seq.frames.size() << " frames checked, " << bad << " fold"
            << (worst.total() > 0 ? "; worst frame: " + worst.summary() : "") << "\n";
  return bad == 0 ? 0 : 1;
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<CheckOptions>();
      CLI::App* cmd = app.add_subcommand(
          "check", "report the frames whose skin folds, lips cross or pass through the teeth, or "
                   "lids pass through the eyeballs (exit status 1 when any does)");
      opts->frame.addTo(cmd, true);
      opts->model.addTo(cmd);
      cmd->add_flag("--verbose,-v", opts->verbose, "name the areas of the flipped triangles");
      cmd->add_flag("--measure-limits", opts->measureLimits,
                    "print, per FAP, the largest values sent alone that fold nothing (the "
                    "anatomical limits of influence.json are switched off for it)");
      opts->effects.addTo(cmd);
      cmd->callback([opts]() { exitStatus() = run(*opts); });
    });
} // namespace
} // namespace sfae::app
