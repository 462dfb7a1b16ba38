#include "sfaeOverlays.h"

#include "sfaeFacePipeline.h"
#include "sfaeFaceScene.h"
#include "sfaeMpeg4Tables.h"
#include "vtkSFAEFapDeformFilter.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkLabeledDataMapper.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

namespace sfae
{
namespace
{
using Influence = vtkSFAEFapDeformFilter::Influence;

// The area of influence of FAP n on the current face, or null for FAPs without one.
const Influence* influenceOf(FacePipeline& pipeline, int n)
{
  pipeline.update();
  return pipeline.deformFilter()->GetInfluence(n);
}

// Distinct colours for categories (specific areas, ellipsoids of a group): a golden-ratio walk
// around the hue circle keeps neighbours apart.
void categoryColor(int i, double rgb[3])
{
  const double h = std::fmod(0.11 + i * 0.618033988749895, 1.0) * 6.0;
  const double s = (i % 3 == 0) ? 0.55 : 0.75, v = (i % 2 == 0) ? 0.95 : 0.78;
  const int k = int(h);
  const double f = h - k, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double table[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  for (int c = 0; c < 3; ++c)
    rgb[c] = table[k % 6][c];
}
} // namespace

struct Overlays::Internals
{
  FacePipeline& Pipeline;
  FaceScene& Scene;
  std::vector<vtkSmartPointer<vtkActor>> Ellipsoids;
  vtkNew<vtkSphereSource> UnitSphere;
  // Heatmap and areas colour a shallow copy of the current face.
  vtkNew<vtkPolyData> Colored;
  vtkNew<vtkPolyDataMapper> ColoredMapper;
  vtkNew<vtkActor> ColoredActor;
  vtkNew<vtkLookupTable> WeightLut;
  vtkNew<vtkLookupTable> AreaLut;
  vtkNew<vtkScalarBarActor> WeightBar;
  vtkNew<vtkLegendBoxActor> AreaLegend;
  vtkNew<vtkPolyData> Swatch;
  // Feature points.
  vtkNew<vtkPolyData> FpPoints;
  vtkNew<vtkGlyph3D> FpGlyphs;
  vtkNew<vtkSphereSource> FpSphere;
  vtkNew<vtkPolyDataMapper> FpMapper;
  vtkNew<vtkActor> FpActor;
  vtkNew<vtkLabeledDataMapper> FpLabelMapper;
  vtkNew<vtkActor2D> FpLabels;
  vtkNew<vtkCellPicker> Picker;
  // vertex -> (FAP, weight), built on the first pick.
  std::vector<std::vector<std::pair<int, float>>> VertexFaps;
  // The shading the overlay actors have: the scene's, applied when it changes.
  ShadingMode Shading = ShadingMode::Gouraud;

  Internals(FacePipeline& p, FaceScene& s) : Pipeline(p), Scene(s)
  {
    UnitSphere->SetThetaResolution(32);
    UnitSphere->SetPhiResolution(20);
    UnitSphere->SetRadius(1.0);

    ColoredMapper->SetInputData(Colored);
    ColoredMapper->SetScalarModeToUsePointFieldData();
    ColoredMapper->ScalarVisibilityOn();
    ColoredMapper->UseLookupTableScalarRangeOn();
    ColoredActor->SetMapper(ColoredMapper);
    ColoredActor->GetProperty()->SetAmbient(0.25);
    ColoredActor->GetProperty()->SetDiffuse(0.8);
    ColoredActor->VisibilityOff();
    Scene.renderer()->AddActor(ColoredActor);

    // Weights: dark blue (0, outside) through to yellow-white (1, at the FP).
    WeightLut->SetNumberOfTableValues(256);
    WeightLut->SetHueRange(0.66, 0.12);
    WeightLut->SetSaturationRange(0.85, 0.6);
    WeightLut->SetValueRange(0.45, 1.0);
    WeightLut->SetTableRange(0, 1);
    WeightLut->Build();
    WeightBar->SetLookupTable(WeightLut);
    WeightBar->SetNumberOfLabels(5);
    WeightBar->UnconstrainedFontSizeOn();
    WeightBar->GetTitleTextProperty()->SetFontSize(14);
    WeightBar->GetLabelTextProperty()->SetFontSize(12);
    WeightBar->SetPosition(0.90, 0.25);
    WeightBar->SetWidth(0.07);
    WeightBar->SetHeight(0.5);
    WeightBar->VisibilityOff();
    Scene.renderer()->AddActor2D(WeightBar);

    AreaLegend->SetPosition(0.855, 0.06);
    AreaLegend->SetPosition2(0.14, 0.72);
    AreaLegend->BorderOff();
    AreaLegend->SetPadding(1);
    AreaLegend->GetEntryTextProperty()->SetFontSize(11);
    AreaLegend->GetEntryTextProperty()->SetColor(0.95, 0.95, 0.95);
    AreaLegend->ScalarVisibilityOff();
    AreaLegend->UseBackgroundOn();
    AreaLegend->SetBackgroundColor(0.08, 0.08, 0.1);
    AreaLegend->SetBackgroundOpacity(0.7);
    // A filled square as every entry's swatch.
    vtkNew<vtkPoints> sq;
    sq->InsertNextPoint(0, 0, 0);
    sq->InsertNextPoint(1, 0, 0);
    sq->InsertNextPoint(1, 1, 0);
    sq->InsertNextPoint(0, 1, 0);
    vtkNew<vtkCellArray> cell;
    const vtkIdType ids[4] = {0, 1, 2, 3};
    cell->InsertNextCell(4, ids);
    Swatch->SetPoints(sq);
    Swatch->SetPolys(cell);
    AreaLegend->VisibilityOff();
    Scene.renderer()->AddActor2D(AreaLegend);

    FpSphere->SetRadius(0.12);
    FpSphere->SetThetaResolution(10);
    FpSphere->SetPhiResolution(8);
    FpGlyphs->SetInputData(FpPoints);
    FpGlyphs->SetSourceConnection(FpSphere->GetOutputPort());
    FpGlyphs->SetScaleModeToDataScalingOff();
    FpGlyphs->SetColorModeToColorByScalar();
    FpMapper->SetInputConnection(FpGlyphs->GetOutputPort());
    FpMapper->SetScalarModeToUsePointFieldData();
    FpMapper->SelectColorArray("Color");
    FpMapper->SetColorModeToDirectScalars();
    FpActor->SetMapper(FpMapper);
    FpActor->VisibilityOff();
    Scene.renderer()->AddActor(FpActor);
    FpLabelMapper->SetInputData(FpPoints);
    FpLabelMapper->SetLabelModeToLabelFieldData();
    FpLabelMapper->SetFieldDataName("Code");
    FpLabelMapper->GetLabelTextProperty()->SetFontSize(11);
    FpLabelMapper->GetLabelTextProperty()->SetColor(1, 1, 0.7);
    FpLabelMapper->GetLabelTextProperty()->ShadowOn();
    FpLabels->SetMapper(FpLabelMapper);
    FpLabels->VisibilityOff();
    Scene.renderer()->AddActor2D(FpLabels);

    Picker->SetTolerance(0.002);
    Picker->PickFromListOn();
    Picker->AddPickList(Scene.faceActor());
    applySceneShading(true);
  }

  // The heatmap and the areas are the face itself and shade like it; the ellipsoids and the
  // feature-point markers follow too (the shaders handle material and point colours alike).
  void applySceneShading(bool force)
  {
    if (!force && Shading == Scene.shading()) return;
    Shading = Scene.shading();
    applyShading(ColoredActor, Shading, Scene.renderer()->GetLights());
    applyShading(FpActor, Shading, Scene.renderer()->GetLights());
    for (auto& a : Ellipsoids)
      applyShading(a, Shading, Scene.renderer()->GetLights());
  }

  void hideEllipsoids()
  {
    for (auto& a : Ellipsoids)
      a->VisibilityOff();
  }

  void showEllipsoids(const std::vector<int>& faps)
  {
    hideEllipsoids();
    int used = 0;
    for (int n : faps)
    {
      const Influence* v = influenceOf(Pipeline, n);
      if (!v) continue;
      if (used >= int(Ellipsoids.size()))
      {
        vtkNew<vtkTransformPolyDataFilter> tf;
        tf->SetInputConnection(UnitSphere->GetOutputPort());
        tf->SetTransform(vtkNew<vtkTransform>());
        vtkNew<vtkPolyDataMapper> m;
        m->SetInputConnection(tf->GetOutputPort());
        m->ScalarVisibilityOff();
        vtkNew<vtkActor> a;
        a->SetMapper(m);
        a->GetProperty()->SetOpacity(0.28);
        a->GetProperty()->SetSpecular(0.3);
        applyShading(a, Shading, Scene.renderer()->GetLights());
        Scene.renderer()->AddActor(a);
        Ellipsoids.push_back(a);
      }
      vtkActor* a = Ellipsoids[used];
      // Orientation and size live in the actor's user matrix: columns are the scaled axes.
      vtkNew<vtkMatrix4x4> m;
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
          m->SetElement(r, c, v->Axes[c][r] * v->Radii[c]);
        m->SetElement(r, 3, v->Centre[r]);
      }
      a->SetUserMatrix(m);
      double rgb[3];
      categoryColor(faps.size() == 1 ? 1 : used, rgb);
      a->GetProperty()->SetColor(rgb);
      a->VisibilityOn();
      ++used;
    }
  }

  void showColored(int mode, int fapNumber)
  {
    vtkPolyData* face = Pipeline.update();
    Colored->ShallowCopy(face);
    if (mode == 1)
    {
      const vtkIdType n = face->GetNumberOfPoints();
      vtkNew<vtkFloatArray> w;
      w->SetName("InfluenceWeight");
      w->SetNumberOfTuples(n);
      w->Fill(0);
      if (const Influence* v = influenceOf(Pipeline, fapNumber))
      {
        for (size_t k = 0; k < v->PointIds.size(); ++k)
          if (v->PointIds[k] < n)
            w->SetValue(v->PointIds[k], std::max(w->GetValue(v->PointIds[k]), v->Weights[k]));
      }
      else if (fap(fapNumber).featurePoint == 201)
      {
        // The jaw FAPs move a rigid region with blended weights instead of an ellipsoid.
        const std::vector<float> jaw = Pipeline.deformFilter()->GetJawWeights();
        for (vtkIdType i = 0; i < n && i < vtkIdType(jaw.size()); ++i)
          w->SetValue(i, jaw[i]);
      }
      Colored->GetPointData()->AddArray(w);
      ColoredMapper->SetLookupTable(WeightLut);
      ColoredMapper->SelectColorArray("InfluenceWeight");
      ColoredMapper->SetColorModeToMapScalars();
      char title[96];
      std::snprintf(title, sizeof title, "W*W'k\nFAP %d\n%s", fapNumber,
                    std::string(fap(fapNumber).name).c_str());
      WeightBar->SetTitle(title);
    }
    else
    {
      auto* names =
          vtkStringArray::SafeDownCast(face->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
      const int count = names ? int(names->GetNumberOfValues()) : 1;
      if (AreaLut->GetNumberOfTableValues() != count)
      {
        AreaLut->SetNumberOfTableValues(count);
        AreaLut->IndexedLookupOn();
        AreaLegend->SetNumberOfEntries(count);
        for (int i = 0; i < count; ++i)
        {
          double rgb[3];
          categoryColor(i, rgb);
          AreaLut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
          const std::string name = names ? names->GetValue(i) : "area";
          AreaLut->SetAnnotation(vtkVariant(i), name);
          AreaLegend->SetEntry(i, Swatch.Get(), name.c_str(), rgb);
        }
      }
      ColoredMapper->SetLookupTable(AreaLut);
      ColoredMapper->SelectColorArray("SpecificArea");
      ColoredMapper->SetColorModeToMapScalars();
    }
    ColoredActor->SetVisibility(1);
    Scene.faceActor()->SetVisibility(0);
  }

  void showFeaturePoints()
  {
    vtkPolyData* face = Pipeline.update();
    auto* codes = vtkIntArray::SafeDownCast(face->GetFieldData()->GetArray("FeaturePointCodes"));
    auto* pos = face->GetFieldData()->GetArray("FeaturePointPositions");
    vtkNew<vtkPoints> pts;
    vtkNew<vtkStringArray> labels;
    labels->SetName("Code");
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("Color");
    colors->SetNumberOfComponents(3);
    if (codes && pos)
    {
      for (vtkIdType i = 0; i < codes->GetNumberOfValues(); ++i)
      {
        pts->InsertNextPoint(pos->GetTuple3(i));
        const int code = codes->GetValue(i);
        labels->InsertNextValue(featurePointName(code));
        // FAP-driven points orange, calibration-only points pale blue.
        const bool moved = isMovedByFap(code);
        colors->InsertNextTuple3(moved ? 255 : 120, moved ? 120 : 190, moved ? 40 : 255);
      }
    }
    FpPoints->Initialize();
    FpPoints->SetPoints(pts);
    FpPoints->GetPointData()->AddArray(labels);
    FpPoints->GetPointData()->AddArray(colors);
    FpPoints->Modified();
  }

  void buildVertexFaps()
  {
    vtkPolyData* face = Pipeline.update();
    VertexFaps.assign(face->GetNumberOfPoints(), {});
    for (int n = 3; n <= kNumFaps; ++n)
    {
      const Influence* v = influenceOf(Pipeline, n);
      if (!v) continue;
      for (size_t k = 0; k < v->PointIds.size(); ++k)
        if (v->PointIds[k] < vtkIdType(VertexFaps.size()) && v->Weights[k] > 0)
          VertexFaps[v->PointIds[k]].push_back({n, v->Weights[k]});
    }
  }
};

Overlays::Overlays(FacePipeline& pipeline, FaceScene& scene)
    : Impl(std::make_unique<Internals>(pipeline, scene))
{
}

Overlays::~Overlays() = default;

void Overlays::update(const bool* state, int selectedFap, bool wholeGroup)
{
  Internals& d = *Impl;
  d.applySceneShading(false);
  if (state[0])
  {
    std::vector<int> faps;
    if (wholeGroup)
    {
      const auto& g = fapGroupTable()[fap(selectedFap).group - 1];
      for (int n = g.firstFap; n < g.firstFap + g.count; ++n)
        faps.push_back(n);
    }
    else
      faps.push_back(selectedFap);
    d.showEllipsoids(faps);
  }
  else
    d.hideEllipsoids();

  // The heatmap wins over the areas when both are on: one colouring at a time.
  if (state[1])
    d.showColored(1, selectedFap);
  else if (state[2])
    d.showColored(2, selectedFap);
  else
  {
    d.ColoredActor->SetVisibility(0);
    d.Scene.faceActor()->SetVisibility(1);
  }
  d.WeightBar->SetVisibility(state[1]);
  d.AreaLegend->SetVisibility(state[2] && !state[1]);

  if (state[3]) d.showFeaturePoints();
  d.FpActor->SetVisibility(state[3]);
  d.FpLabels->SetVisibility(state[3]);
}

Overlays::PickResult Overlays::pick(int x, int y)
{
  Internals& d = *Impl;
  PickResult r;
  vtkPolyData* face = d.Pipeline.update();
  if (!d.Picker->Pick(x, y, 0, d.Scene.renderer()) || d.Picker->GetCellId() < 0) return r;
  // The picked cell's vertex nearest to the hit point.
  double hit[3];
  d.Picker->GetPickPosition(hit);
  vtkIdType best = -1;
  double bestD = 1e30;
  vtkNew<vtkIdList> ids;
  face->GetCellPoints(d.Picker->GetCellId(), ids);
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    double p[3];
    face->GetPoint(ids->GetId(i), p);
    const double dd = vtkMath::Distance2BetweenPoints(p, hit);
    if (dd < bestD) bestD = dd, best = ids->GetId(i);
  }
  if (best < 0) return r;
  r.vertex = best;
  std::string area = "?";
  if (auto* a = vtkIntArray::SafeDownCast(face->GetPointData()->GetArray("SpecificArea")))
  {
    const int id = a->GetValue(best);
    auto* names =
        vtkStringArray::SafeDownCast(face->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
    area = names && id >= 0 && id < names->GetNumberOfValues() ? names->GetValue(id)
                                                               : std::to_string(id);
  }
  char head[160];
  std::snprintf(head, sizeof head, "vertex %lld  area %s", static_cast<long long>(best),
                area.c_str());
  r.description = head;
  // A click "on" a feature point lands within a couple of millimetres of it, rarely on the
  // vertex itself: the nearest FP vertex within that radius counts.
  if (auto* fp = vtkIntArray::SafeDownCast(face->GetPointData()->GetArray("FeaturePoint")))
  {
    constexpr double kFeaturePointPickRadius = 0.3; // cm
    int code = -1;
    double nearest = kFeaturePointPickRadius * kFeaturePointPickRadius;
    for (vtkIdType i = 0; i < fp->GetNumberOfTuples(); ++i)
    {
      if (fp->GetValue(i) <= 0) continue;
      double p[3];
      face->GetPoint(i, p);
      const double dd = vtkMath::Distance2BetweenPoints(p, hit);
      if (dd < nearest)
      {
        nearest = dd;
        code = fp->GetValue(i);
      }
    }
    if (code > 0)
    {
      r.description += "  FP " + featurePointName(code);
      for (const auto& f : fapTable())
        if (f.featurePoint == code && f.kind != FapKind::HighLevel)
        {
          r.featurePointFap = f.number;
          break;
        }
    }
  }
  if (d.VertexFaps.size() != size_t(face->GetNumberOfPoints())) d.buildVertexFaps();
  auto list = d.VertexFaps[best];
  std::sort(list.begin(), list.end(), [](auto& a, auto& b) { return a.second > b.second; });
  if (list.empty()) r.description += "\nno FAP influences it";
  int shown = 0;
  for (const auto& [n, w] : list)
  {
    if (shown++ == 8)
    {
      r.description += "\n  ...";
      break;
    }
    char line[96];
    std::snprintf(line, sizeof line, "\n  FAP %d %s  w=%.3f", n, std::string(fap(n).name).c_str(),
                  w);
    r.description += line;
  }
  return r;
}

} // namespace sfae
