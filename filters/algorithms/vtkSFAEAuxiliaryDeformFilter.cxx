#include "vtkSFAEAuxiliaryDeformFilter.h"

#include "sfaeArrayRecycler.h"
#include "sfaeDataPath.h"
#include "sfaeFxCalibration.h"
#include "sfaeFxFoldGuard.h"
#include "sfaeFxModel.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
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
constexpr double kPi = 3.14159265358979323846;
double sq(double x)
{
  return x * x;
}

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
  sfae::fx::CalibrationSlot<sfae::fx::AuxiliaryCalibration> slot;
  sfae::fx::ModelKey key;
  sfae::Fapu fapu;
  std::vector<EntryVertices> entries;
  std::vector<vtkIdType> touched; // every vertex some entry moves, ascending
  sfae::fx::FoldGuard guard;      // the model's triangles, so no sum turns skin over
  int guarded = -1;               // the guard's handle of `touched`
  sfae::ArrayRecycler arrays;     // output points and displacements, reused once no one holds them
};

vtkSFAEAuxiliaryDeformFilter::vtkSFAEAuxiliaryDeformFilter() : State(std::make_unique<Cache>())
{
  this->SetCalibrationFile(sfae::dataFile("auxiliary.json").c_str());
}

vtkSFAEAuxiliaryDeformFilter::~vtkSFAEAuxiliaryDeformFilter()
{
  this->SetCalibrationFile(nullptr);
}

void vtkSFAEAuxiliaryDeformFilter::ReloadCalibration()
{
  this->State->slot.calibration.reset();
  this->Modified();
}

int vtkSFAEAuxiliaryDeformFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                              vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());

  std::array<double, sfae::kNumFaps> faps{};
  if (!sfae::fx::readFapValues(input, faps) || input->GetNumberOfPoints() == 0)
  {
    vtkDebugMacro(<< "no FAPValues: input passed through");
    return 1;
  }

  Cache& st = *this->State;
  if (const auto error = st.slot.ensure(this->CalibrationFile ? this->CalibrationFile : "",
                                        &sfae::fx::loadAuxiliaryCalibration))
  {
    vtkErrorMacro(<< *error);
    output->Initialize(); // never a partial result
    return 0;
  }

  const vtkIdType n = input->GetNumberOfPoints();
  const sfae::fx::ModelKey key = sfae::fx::ModelKey::of(input, st.slot.stamp);
  if (key != st.key)
  {
    st.entries.clear();
    st.key = sfae::fx::ModelKey();
    vtkDataArray* areaArray = input->GetPointData()->GetArray("SpecificArea");
    const auto fapu = sfae::fx::readFapu(input);
    if (!areaArray || !fapu)
    {
      vtkErrorMacro(<< "the input lacks the model arrays the auxiliary deformations need ("
                    << (!areaArray ? "point array SpecificArea" : "field array FAPU") << ")");
      output->Initialize(); // never a partial result
      return 0;
    }
    st.fapu = *fapu;
    const auto neutral = sfae::fx::neutralPositions(input);
    const auto normals = sfae::fx::neutralNormals(input, neutral);
    for (const sfae::fx::AuxiliarySpec& spec : st.slot.calibration->deformations)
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
      const double fade = spec.midlineFade.cm(*fapu);
      const double radii[3] = {spec.radii[0].cm(*fapu), spec.radii[1].cm(*fapu),
                               spec.radii[2].cm(*fapu)};
      std::vector<std::pair<int, double>> areas;
      for (const auto& [name, weight] : spec.areas)
        if (auto id = sfae::fx::areaId(input, name))
          areas.emplace_back(*id, weight);
        else
          vtkWarningMacro(<< spec.source << ": deformation '" << spec.name
                          << "': the model has no area " << name);

      // The feature points this entry must leave where their FAPs put them.
      std::vector<std::array<double, 3>> pins;
      const double pinRadius = st.slot.calibration->featurePointPin.cm(*fapu);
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
        double falloff = 0.5 * (1 + std::cos(kPi * std::sqrt(r2)));
        if (spec.side != 0)
        {
          const double x = spec.side * neutral[i][0]; // > 0 on the entry's side
          if (x <= 0) continue;
          if (fade > 0 && x < fade)
          {
            const double t = x / fade;
            falloff *= t * t * (3 - 2 * t);
          }
        }
        for (const auto& pin : pins)
        {
          const double t =
              std::min(1.0, std::sqrt(sq(neutral[i][0] - pin[0]) + sq(neutral[i][1] - pin[1]) +
                                      sq(neutral[i][2] - pin[2])) /
                                pinRadius);
          falloff *= t * t * (3 - 2 * t);
        }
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
    st.key = key;
    ++this->PrecomputeCount;
  }

  // Per frame: the entries' intensities, then their displacements summed per vertex.
  std::vector<double> delta(3 * st.touched.size(), 0.0);
  bool any = false;
  for (const EntryVertices& ev : st.entries)
  {
    const double intensity = ev.spec->intensity.evaluate(faps.data()) *
                             st.fapu.unitSize(ev.spec->unit) * ev.spec->scale * this->Scale;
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
    disp = st.arrays.floats("Displacement", 3, n);
    disp->Fill(0);
  }
  if (any)
  {
    float* p = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
    float* dp = disp->GetPointer(0);
    // Where the sum would turn skin over, the deformation gives way there (sfaeFxFoldGuard.h).
    const std::vector<double> kept = st.guard.keep(st.guarded, p, delta);
    for (size_t j = 0; j < kept.size(); ++j)
      if (kept[j] != 1.0)
        for (int c = 0; c < 3; ++c)
          delta[3 * j + c] *= kept[j];
    vtkSMPTools::For(0, static_cast<vtkIdType>(st.touched.size()),
                     [&](vtkIdType begin, vtkIdType end)
                     {
                       for (vtkIdType j = begin; j < end; ++j)
                       {
                         const double* d = &delta[3 * j];
                         const vtkIdType i = st.touched[j];
                         for (int c = 0; c < 3; ++c)
                         {
                           p[3 * i + c] = static_cast<float>(p[3 * i + c] + d[c]);
                           dp[3 * i + c] = static_cast<float>(dp[3 * i + c] + d[c]);
                         }
                       }
                     });
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(disp);
  return 1;
}

void vtkSFAEAuxiliaryDeformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CalibrationFile: " << (this->CalibrationFile ? this->CalibrationFile : "(none)")
     << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "PrecomputeCount: " << this->PrecomputeCount << "\n";
  if (this->State->slot.calibration)
    os << indent << "Deformations: " << this->State->slot.calibration->deformations.size()
       << " loaded, " << this->State->entries.size() << " on the current model\n";
}
