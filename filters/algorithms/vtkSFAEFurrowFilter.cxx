#include "vtkSFAEFurrowFilter.h"

#include "sfaeArrayRecycler.h"
#include "sfaeFxCalibration.h"
#include "sfaeFxFoldGuard.h"
#include "sfaeFxFurrowLine.h"
#include "sfaeFxModel.h"
#include "sfaeMath.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <optional>

vtkStandardNewMacro(vtkSFAEFurrowFilter);

namespace
{
// One furrow as it applies to one model: the zone-B vertices with their static factor
// K1 * areaWeight * 0.5 (1 + cos(pi d)) * (1 - exp(-d'/K2)) and their neutral normal.
struct FurrowVertices
{
  const sfae::fx::FurrowSpec* spec = nullptr;
  std::vector<vtkIdType> ids;
  std::vector<float> factor;
  std::vector<float> normal; // 3 per vertex
  int guarded = -1;          // the fold guard's handle of ids
};
} // namespace

struct vtkSFAEFurrowFilter::Cache
{
  sfae::ArrayRecycler arrays; // output points and arrays, reused once no one holds them
  sfae::fx::FoldGuard guard;  // the model's triangles, so no bulge turns skin over
  std::optional<sfae::fx::FurrowCalibration> calibration;
  int smoothing = -1; // LineSmoothingIterations the cache was built with
  std::vector<FurrowVertices> furrows;
};

vtkSFAEFurrowFilter::vtkSFAEFurrowFilter()
    : vtkSFAEEffectFilter("furrows.json"), State(std::make_unique<Cache>())
{
  this->PassThroughWithout("Displacement", 3);
  this->RequirePointArray("SpecificArea");
  this->RequireFieldArray("FAPU");
}

vtkSFAEFurrowFilter::~vtkSFAEFurrowFilter() = default;

void vtkSFAEFurrowFilter::ReadCalibration(const std::string& file)
{
  this->State->calibration = sfae::fx::loadFurrowCalibration(file);
}

bool vtkSFAEFurrowFilter::PrecomputeSettingsChanged()
{
  return this->State->smoothing != this->LineSmoothingIterations;
}

namespace
{

// The line vertices of `fieldName`, when the model has that field array.
std::vector<vtkIdType> lineFromField(vtkPolyData* model, const std::string& fieldName)
{
  std::vector<vtkIdType> ids;
  if (fieldName.empty()) return ids;
  vtkDataArray* a = model->GetFieldData()->GetArray(fieldName.c_str());
  if (!a) return ids;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    // Compared before the cast: a NaN or huge value from a model file is not a vertex id (and
    // casting it would be undefined behaviour).
    const double id = a->GetComponent(i, 0);
    if (id >= 0 && id < double(model->GetNumberOfPoints()))
      ids.push_back(static_cast<vtkIdType>(id));
  }
  return ids;
}

// What the per-model precomputation reads.
struct ModelGeometry
{
  vtkPolyData* model;
  const std::vector<int>& area;
  const std::vector<std::array<double, 3>>& neutral;
  const std::vector<std::array<double, 3>>& normals;
  const sfae::Fapu& fapu;
  int lineSmoothing;
};

// The zone-B vertices of one furrow with their static factor; `problem` tells why the furrow
// was skipped (spec left null) or what the model lacks.
FurrowVertices precomputeFurrow(const sfae::fx::FurrowSpec& spec, const ModelGeometry& g,
                                std::string& problem)
{
  FurrowVertices fv;
  const auto inner = sfae::fx::areaId(g.model, spec.innerArea);
  const auto outer = sfae::fx::areaId(g.model, spec.outerArea);
  const auto fp = sfae::fx::neutralFeaturePoint(g.model, spec.featurePoint, g.neutral);
  if (!inner || !outer || !fp)
  {
    problem = "skipped: the model has no " +
              (!inner   ? "area " + spec.innerArea
               : !outer ? "area " + spec.outerArea
                        : "feature point " + sfae::featurePointName(spec.featurePoint));
    return fv;
  }
  std::vector<sfae::fx::Segment> line;
  const auto lineIds = lineFromField(g.model, spec.lineField);
  if (lineIds.size() >= 2)
    line = sfae::fx::polylineSegments(lineIds, g.neutral);
  else
    line = sfae::fx::areaBoundarySegments(g.model->GetPolys(), g.area, *inner, *outer, g.neutral,
                                          g.lineSmoothing);
  if (line.empty())
  {
    problem = "skipped: areas " + spec.innerArea + " and " + spec.outerArea + " do not touch";
    return fv;
  }
  std::vector<std::pair<int, double>> zone; // zone-B weight by area id
  for (const auto& [name, weight] : spec.bulgeAreas)
  {
    if (auto id = sfae::fx::areaId(g.model, name))
      zone.emplace_back(*id, weight);
    else
      problem += (problem.empty() ? "" : "; ") + ("the model has no area " + name);
  }

  const double radius = spec.radius.cm(g.fapu);
  const double k2 = spec.K2.cm(g.fapu);
  fv.spec = &spec;
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(g.area.size()); ++i)
  {
    double w = 0;
    for (const auto& [id, weight] : zone)
      if (g.area[i] == id) w = weight;
    if (w <= 0) continue;
    const auto& p = g.neutral[i];
    const double d = sfae::vec3::distance(p, *fp) / radius;
    if (d >= 1) continue;
    const double dLine = sfae::fx::distanceToSegments(p, line);
    const double f = spec.K1 * w * sfae::raisedCosine(d) * (1 - std::exp(-dLine / k2));
    if (!(f > 0)) continue;
    fv.ids.push_back(i);
    fv.factor.push_back(static_cast<float>(f));
    for (int k = 0; k < 3; ++k)
      fv.normal.push_back(static_cast<float>(g.normals[i][k]));
  }
  return fv;
}

} // namespace

int vtkSFAEFurrowFilter::Precompute(vtkPolyData* input)
{
  Cache& st = *this->State;
  st.furrows.clear();
  vtkDataArray* areaArray = input->GetPointData()->GetArray("SpecificArea");
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<int> area(n);
  for (vtkIdType i = 0; i < n; ++i)
    area[i] = static_cast<int>(areaArray->GetComponent(i, 0));
  const sfae::Fapu fapu = *sfae::fx::readFapu(input);
  const auto neutral = sfae::fx::neutralPositions(input);
  const auto normals = sfae::fx::neutralNormals(input, neutral);

  const ModelGeometry geometry{input, area, neutral, normals, fapu, this->LineSmoothingIterations};
  for (const sfae::fx::FurrowSpec& spec : st.calibration->furrows)
  {
    std::string problem;
    FurrowVertices fv = precomputeFurrow(spec, geometry, problem);
    if (!problem.empty())
      vtkWarningMacro(<< spec.source << ": furrow '" << spec.name << "' " << problem);
    if (fv.spec) st.furrows.push_back(std::move(fv));
  }
  st.guard.build(input, neutral);
  for (FurrowVertices& fv : st.furrows)
    fv.guarded = st.guard.watch(fv.ids);
  st.smoothing = this->LineSmoothingIterations;
  return 1;
}

int vtkSFAEFurrowFilter::Execute(vtkPolyData* input, const double* faps, vtkPolyData* output)
{
  Cache& st = *this->State;
  vtkDataArray* inDisp = sfae::fx::vectorArray(input, "Displacement");
  // Per frame: h = |dx| * factor * gate along the neutral normal.
  vtkSmartPointer<vtkPoints> points = st.arrays.pointsCopyOf(input->GetPoints());
  vtkSmartPointer<vtkFloatArray> disp = st.arrays.copyOf(inDisp);
  vtkSmartPointer<vtkFloatArray> bulge =
      st.arrays.floats("FurrowBulge", 1, input->GetNumberOfPoints());
  bulge->Fill(0);
  float* p = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);

  for (const FurrowVertices& fv : st.furrows)
  {
    const double drive = fv.spec->drive.evaluate(faps);
    const double gate = std::min(1.0, std::max(0.0, drive / fv.spec->driveFull));
    const double scale = gate * this->BulgeScale;
    if (scale <= 0) continue;
    // The heights in parallel: reading the displacement is the hot part.
    std::vector<double> height(fv.ids.size(), 0.0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(fv.ids.size()),
                     [&](vtkIdType begin, vtkIdType end)
                     {
                       for (vtkIdType k = begin; k < end; ++k)
                       {
                         double dx[3];
                         inDisp->GetTuple(fv.ids[k], dx);
                         const double mag =
                             std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
                         const double h = mag * fv.factor[k] * scale;
                         height[k] = std::isfinite(h) ? h : 0.0;
                       }
                     });
    // Where the bulge would turn skin over, it gives way there (sfaeFxFoldGuard.h).
    std::vector<double> delta(3 * fv.ids.size());
    for (size_t k = 0; k < fv.ids.size(); ++k)
      for (int c = 0; c < 3; ++c)
        delta[3 * k + c] = height[k] * fv.normal[3 * k + c];
    const std::vector<double> kept = st.guard.keep(fv.guarded, p, delta);
    for (size_t k = 0; k < fv.ids.size(); ++k)
    {
      height[k] *= kept[k];
      for (int c = 0; c < 3; ++c)
        delta[3 * k + c] = height[k] * fv.normal[3 * k + c];
    }
    sfae::fx::addDisplacement(fv.ids, delta.data(), p, disp->GetPointer(0));
    for (size_t k = 0; k < fv.ids.size(); ++k)
      bulge->SetValue(fv.ids[k], bulge->GetValue(fv.ids[k]) + static_cast<float>(height[k]));
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(disp);
  output->GetPointData()->AddArray(bulge);
  return 1;
}

void vtkSFAEFurrowFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BulgeScale: " << this->BulgeScale << "\n";
  os << indent << "LineSmoothingIterations: " << this->LineSmoothingIterations << "\n";
  if (this->State->calibration)
    os << indent << "Furrows: " << this->State->calibration->furrows.size() << " loaded, "
       << this->State->furrows.size() << " on the current model\n";
}
