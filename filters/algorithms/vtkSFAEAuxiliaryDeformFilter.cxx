#include "vtkSFAEAuxiliaryDeformFilter.h"

#include "sfaeArrayRecycler.h"
#include "sfaeFxCalibration.h"
#include "sfaeFxFoldGuard.h"
#include "sfaeFxModel.h"
#include "sfaeMath.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <optional>

vtkStandardNewMacro(vtkSFAEAuxiliaryDeformFilter);

namespace
{
// One entry applied to one model: the vertices it reaches, each with its static weight
// (falloff * area weight) and direction.
struct EntryVertices
{
  const sfae::fx::AuxiliarySpec* spec = nullptr;
  std::vector<vtkIdType> ids;
  std::vector<float> weight;
  std::vector<float> direction; // 3 per vertex
  std::vector<int> slot;        // per vertex: its place in Cache::touched
};
} // namespace

struct vtkSFAEAuxiliaryDeformFilter::Cache
{
  std::optional<sfae::fx::AuxiliaryCalibration> calibration;
  sfae::Fapu fapu;
  std::vector<EntryVertices> entries;
  std::vector<vtkIdType> touched; // every vertex some entry moves, ascending
  sfae::fx::FoldGuard guard;      // the model's triangles, so no sum turns skin over
  int guarded = -1;               // the guard's handle of `touched`
  sfae::ArrayRecycler arrays;     // output points and displacements, reused once no one holds them
};

vtkSFAEAuxiliaryDeformFilter::vtkSFAEAuxiliaryDeformFilter()
    : vtkSFAEEffectFilter("auxiliary.json"), State(std::make_unique<Cache>())
{
  this->RequirePointArray("SpecificArea");
  this->RequireFieldArray("FAPU");
}

vtkSFAEAuxiliaryDeformFilter::~vtkSFAEAuxiliaryDeformFilter() = default;

void vtkSFAEAuxiliaryDeformFilter::ReadCalibration(const std::string& file)
{
  this->State->calibration = sfae::fx::loadAuxiliaryCalibration(file);
}

int vtkSFAEAuxiliaryDeformFilter::Precompute(vtkPolyData* input)
{
  Cache& st = *this->State;
  st.entries.clear();
  const vtkIdType n = input->GetNumberOfPoints();
  vtkDataArray* areaArray = input->GetPointData()->GetArray("SpecificArea");
  const sfae::Fapu fapu = *sfae::fx::readFapu(input);
  st.fapu = fapu;
  const auto neutral = sfae::fx::neutralPositions(input);
  const auto normals = sfae::fx::neutralNormals(input, neutral);
  for (const sfae::fx::AuxiliarySpec& spec : st.calibration->deformations)
  {
    std::array<double, 3> centre = spec.centrePosition;
    if (!spec.centreFeaturePoints.empty())
    {
      centre = {0, 0, 0};
      bool ok = true;
      for (int code : spec.centreFeaturePoints)
      {
        const auto p = sfae::fx::neutralFeaturePoint(input, code, neutral);
        if (!p)
        {
          vtkWarningMacro(<< spec.source << ": deformation '" << spec.name
                          << "' skipped: the model has no feature point "
                          << sfae::featurePointName(code));
          ok = false;
          break;
        }
        for (int k = 0; k < 3; ++k)
          centre[k] += (*p)[k] / spec.centreFeaturePoints.size();
      }
      if (!ok) continue;
    }
    for (int k = 0; k < 3; ++k)
      centre[k] += spec.centreOffset[k];
    const double fade = spec.midlineFade.cm(fapu);
    const double radii[3] = {spec.radii[0].cm(fapu), spec.radii[1].cm(fapu),
                             spec.radii[2].cm(fapu)};
    std::vector<std::pair<int, double>> areas;
    for (const auto& [name, weight] : spec.areas)
      if (auto id = sfae::fx::areaId(input, name))
        areas.emplace_back(*id, weight);
      else
        vtkWarningMacro(<< spec.source << ": deformation '" << spec.name
                        << "': the model has no area " << name);

    // The feature points this entry must leave where their FAPs put them.
    std::vector<std::array<double, 3>> pins;
    const double pinRadius = st.calibration->featurePointPin.cm(fapu);
    if (pinRadius > 0)
      for (const auto& term : spec.intensity.terms)
      {
        const sfae::FapInfo& info = sfae::fap(term.fap);
        if (info.kind != sfae::FapKind::Translation) continue;
        if (const auto p = sfae::fx::neutralFeaturePoint(input, info.featurePoint, neutral))
          pins.push_back(*p);
      }

    EntryVertices ev;
    ev.spec = &spec;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const int a = static_cast<int>(areaArray->GetComponent(i, 0));
      double w = 0;
      for (const auto& [id, weight] : areas)
        if (a == id) w = weight;
      if (w <= 0) continue;
      double r2 = 0;
      for (int k = 0; k < 3; ++k)
      {
        const double q = (neutral[i][k] - centre[k]) / radii[k];
        r2 += q * q;
      }
      if (r2 >= 1) continue;
      double falloff = sfae::raisedCosine(std::sqrt(r2));
      if (spec.side != 0)
      {
        const double x = spec.side * neutral[i][0]; // > 0 on the entry's side
        if (x <= 0) continue;
        if (fade > 0) falloff *= sfae::smoothstep(0.0, fade, x);
      }
      for (const auto& pin : pins)
        falloff *= sfae::smoothstep(0.0, pinRadius, sfae::vec3::distance(neutral[i], pin));
      if (falloff <= 0) continue;
      ev.ids.push_back(i);
      ev.weight.push_back(static_cast<float>(w * falloff));
      for (int k = 0; k < 3; ++k)
        ev.direction.push_back(
            static_cast<float>(spec.alongNormal ? normals[i][k] : spec.direction[k]));
    }
    st.entries.push_back(std::move(ev));
  }
  // The frame sums displacements over the vertices some entry reaches only, not over the
  // whole mesh (at 1M triangles a mesh-sized buffer was most of this filter's time).
  st.touched.clear();
  for (const EntryVertices& ev : st.entries)
    st.touched.insert(st.touched.end(), ev.ids.begin(), ev.ids.end());
  std::sort(st.touched.begin(), st.touched.end());
  st.touched.erase(std::unique(st.touched.begin(), st.touched.end()), st.touched.end());
  for (EntryVertices& ev : st.entries)
  {
    ev.slot.resize(ev.ids.size());
    for (std::size_t k = 0; k < ev.ids.size(); ++k)
      ev.slot[k] = static_cast<int>(
          std::lower_bound(st.touched.begin(), st.touched.end(), ev.ids[k]) - st.touched.begin());
  }
  st.guard.build(input, neutral);
  st.guarded = st.guard.watch(st.touched);
  return 1;
}

int vtkSFAEAuxiliaryDeformFilter::Execute(vtkPolyData* input, const double* faps,
                                          vtkPolyData* output)
{
  Cache& st = *this->State;
  // The entries' intensities, then their displacements summed per vertex.
  std::vector<double> delta(3 * st.touched.size(), 0.0);
  bool any = false;
  for (const EntryVertices& ev : st.entries)
  {
    const double intensity = ev.spec->intensity.evaluate(faps) * st.fapu.unitSize(ev.spec->unit) *
                             ev.spec->scale * this->Scale;
    if (intensity == 0 || !std::isfinite(intensity)) continue;
    any = true;
    // Within one entry every vertex appears once, so the writes never collide.
    vtkSMPTools::For(0, static_cast<vtkIdType>(ev.ids.size()),
                     [&](vtkIdType begin, vtkIdType end)
                     {
                       for (vtkIdType k = begin; k < end; ++k)
                         for (int c = 0; c < 3; ++c)
                           delta[3 * ev.slot[k] + c] +=
                               intensity * ev.weight[k] * ev.direction[3 * k + c];
                     });
  }

  vtkDataArray* inDisp = sfae::fx::vectorArray(input, "Displacement");
  if (!any && inDisp) return 1; // nothing to add: the input's points and arrays pass as they are

  vtkSmartPointer<vtkPoints> points = st.arrays.pointsCopyOf(input->GetPoints());
  vtkSmartPointer<vtkFloatArray> disp;
  if (inDisp)
    disp = st.arrays.copyOf(inDisp);
  else
  {
    disp = st.arrays.floats("Displacement", 3, input->GetNumberOfPoints());
    disp->Fill(0);
  }
  if (any)
  {
    float* p = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
    // Where the sum would turn skin over, the deformation gives way there (sfaeFxFoldGuard.h).
    const std::vector<double> kept = st.guard.keep(st.guarded, p, delta);
    for (size_t j = 0; j < kept.size(); ++j)
      if (kept[j] != 1.0)
        for (int c = 0; c < 3; ++c)
          delta[3 * j + c] *= kept[j];
    sfae::fx::addDisplacement(st.touched, delta.data(), p, disp->GetPointer(0));
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(disp);
  return 1;
}

void vtkSFAEAuxiliaryDeformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scale: " << this->Scale << "\n";
  if (this->State->calibration)
    os << indent << "Deformations: " << this->State->calibration->deformations.size() << " loaded, "
       << this->State->entries.size() << " on the current model\n";
}
