#include "vtkSFAEWrinkleFilter.h"

#include "sfaeArrayRecycler.h"
#include "sfaeFxCalibration.h"
#include "sfaeFxModel.h"
#include "sfaeMath.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

vtkStandardNewMacro(vtkSFAEWrinkleFilter);

namespace
{
using sfae::kPi;
using sfae::smoothstep;

// The tilt profile of a row: the calibration's waves summed, divided by the sum of their |weight|
// so it stays within -1..1 (one wave of weight 1 is a plain sine).
double profile(const sfae::fx::WrinkleCalibration& cal, double row)
{
  double sum = 0, total = 0;
  for (const auto& w : cal.waves)
  {
    sum += w.weight * std::sin(2 * kPi * (row / w.periodRows + w.phase));
    total += std::abs(w.weight);
  }
  return sum / total;
}

// A wrinkle patch on this model: its vertices, fade * sin(...) of each, and the axis its
// normals tilt toward (neutral, unit length).
struct PatchOnModel
{
  std::vector<vtkIdType> ids;
  std::vector<float> wave;
  std::array<double, 3> axis{};
};

// The vertices of `patch` on `input`; empty when the model lacks its feature points, FAPU or
// areas (a loaded head without them gets no such wrinkles).
PatchOnModel placePatch(vtkPolyData* input, const sfae::fx::WrinkleCalibration::Patch& patch,
                        const std::vector<std::array<double, 3>>& neutral)
{
  PatchOnModel out;
  const auto fapu = sfae::fx::readFapu(input);
  vtkDataArray* areaArray = input->GetPointData()->GetArray("SpecificArea");
  if (!fapu || !areaArray) return out;
  const auto meanOf = [&](const std::vector<int>& codes) -> std::optional<std::array<double, 3>>
  {
    std::array<double, 3> sum{};
    for (int code : codes)
    {
      const auto p = sfae::fx::neutralFeaturePoint(input, code, neutral);
      if (!p) return std::nullopt;
      for (int j = 0; j < 3; ++j)
        sum[j] += (*p)[j] / codes.size();
    }
    return sum;
  };
  const auto from = meanOf(patch.from), to = meanOf(patch.to);
  if (!from || !to) return out;
  using namespace sfae::vec3;
  const V3 axis = sub(*to, *from);
  const double len = norm(axis);
  // Across: perpendicular to the axis and to the view direction z (the face looks along +z).
  const V3 across{axis[1], -axis[0], 0.0};
  const double acrossLen = std::hypot(across[0], across[1]);
  if (!(len > 1e-9) || !(acrossLen > 1e-9 * len)) return out;
  // Divided, not scaled by the reciprocal, which rounds differently.
  const V3 a{axis[0] / len, axis[1] / len, axis[2] / len};
  const V3 side{across[0] / acrossLen, across[1] / acrossLen, 0.0};
  std::vector<double> areaWeight;
  for (const auto& [name, weight] : patch.areas)
    if (const auto id = sfae::fx::areaId(input, name))
    {
      if (*id >= int(areaWeight.size())) areaWeight.resize(*id + 1, 0.0);
      areaWeight[*id] = weight;
    }
  const double lo = patch.along[0].cm(*fapu), hi = patch.along[1].cm(*fapu);
  const double halfWidth = patch.halfWidth.cm(*fapu), period = patch.period.cm(*fapu);
  if (!(hi > lo) || !(halfWidth > 0) || !(period > 0)) return out;
  const double fadeAlong = patch.fade * (hi - lo), fadeAcross = patch.fade * halfWidth;
  for (vtkIdType i = 0; i < vtkIdType(neutral.size()); ++i)
  {
    const int area = static_cast<int>(areaArray->GetComponent(i, 0));
    const double w = area >= 0 && area < int(areaWeight.size()) ? areaWeight[area] : 0.0;
    if (w == 0) continue;
    const V3 d = sub(neutral[i], *from);
    const double along = dot(d, a);
    const double off = std::abs(dot(d, side));
    // How far behind the axis (the skin of the eye sockets beside the bridge): as across.
    const double behind = std::max(0.0, -(d[2] - along * a[2]));
    const double fade = smoothstep(0.0, fadeAlong, along - lo) *
                        smoothstep(0.0, fadeAlong, hi - along) *
                        smoothstep(0.0, fadeAcross, halfWidth - off) *
                        smoothstep(0.0, fadeAcross, halfWidth - behind);
    const double wave = w * fade * std::sin(2 * kPi * (along / period + patch.phase));
    if (wave == 0) continue;
    out.ids.push_back(i);
    out.wave.push_back(static_cast<float>(wave));
  }
  out.axis = a;
  return out;
}

// Turns the normal at `nrm` by theta toward `dir` projected on its tangent plane.
void tiltToward(float* nrm, const double dir[3], double theta)
{
  const double dn = dir[0] * nrm[0] + dir[1] * nrm[1] + dir[2] * nrm[2];
  const double t[3] = {dir[0] - dn * nrm[0], dir[1] - dn * nrm[1], dir[2] - dn * nrm[2]};
  const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  if (!(tl > 1e-6)) return; // a normal along the direction: no tangent to tilt toward
  const double c = std::cos(theta), sn = std::sin(theta) / tl;
  for (int j = 0; j < 3; ++j)
    nrm[j] = static_cast<float>(c * nrm[j] + sn * t[j]);
}
} // namespace

struct vtkSFAEWrinkleFilter::Cache
{
  sfae::ArrayRecycler arrays; // the output normals, reused once no one holds them
  std::optional<sfae::fx::WrinkleCalibration> calibration;
  // Forehead vertices with a non-zero fade: id, fade * sin(...), and the left-side blend s(u).
  std::vector<vtkIdType> ids;
  std::vector<float> wave;
  std::vector<float> leftBlend;
  std::vector<PatchOnModel> patches; // one per calibration patch
};

vtkSFAEWrinkleFilter::vtkSFAEWrinkleFilter()
    : vtkSFAEEffectFilter("wrinkles.json"), State(std::make_unique<Cache>())
{
  this->RequirePointArray("Normals", 3, "run vtkSFAEPointNormals first");
}

vtkSFAEWrinkleFilter::~vtkSFAEWrinkleFilter() = default;

void vtkSFAEWrinkleFilter::ReadCalibration(const std::string& file)
{
  this->State->calibration = sfae::fx::loadWrinkleCalibration(file);
}

int vtkSFAEWrinkleFilter::Precompute(vtkPolyData* input)
{
  Cache& st = *this->State;
  const sfae::fx::WrinkleCalibration& cal = *st.calibration;
  vtkDataArray* rowArray = input->GetPointData()->GetArray("ForeheadRow");
  vtkDataArray* uArray = input->GetPointData()->GetArray("ForeheadU");
  const bool grid = rowArray && uArray;
  const vtkIdType n = input->GetNumberOfPoints();
  st.ids.clear();
  st.wave.clear();
  st.leftBlend.clear();
  // The grid's extent, and which sign of u is the face's left (+x): the sign of sum(u * x).
  int topRow = -1;
  double ux = 0;
  for (vtkIdType i = 0; i < n && grid; ++i)
  {
    const int r = static_cast<int>(rowArray->GetComponent(i, 0));
    if (r < 0) continue;
    topRow = std::max(topRow, r);
    double p[3];
    input->GetPoint(i, p);
    ux += uArray->GetComponent(i, 0) * p[0];
  }
  const double leftSign = ux < 0 ? -1.0 : 1.0;
  for (vtkIdType i = 0; i < n && topRow > 0; ++i)
  {
    const int r = static_cast<int>(rowArray->GetComponent(i, 0));
    if (r < 0) continue;
    const double u = std::clamp(uArray->GetComponent(i, 0), -1.0, 1.0);
    const double fade = smoothstep(0.0, cal.fadeRowsBottom, r) *
                        smoothstep(0.0, cal.fadeRowsTop, topRow - r) *
                        smoothstep(0.0, cal.fadeSideU, 1.0 - std::abs(u));
    const double wave = fade * profile(cal, r);
    if (wave == 0) continue;
    st.ids.push_back(i);
    st.wave.push_back(static_cast<float>(wave));
    st.leftBlend.push_back(
        static_cast<float>(smoothstep(-cal.midlineBlendU, cal.midlineBlendU, leftSign * u)));
  }
  st.patches.clear();
  if (!cal.patches.empty())
  {
    const auto neutral = sfae::fx::neutralPositions(input);
    for (const auto& patch : cal.patches)
      st.patches.push_back(placePatch(input, patch, neutral));
  }
  return 1;
}

int vtkSFAEWrinkleFilter::Execute(vtkPolyData* input, const double* faps, vtkPolyData* output)
{
  // The output's points stay the input's: the wrinkles never move a vertex.
  Cache& st = *this->State;
  const sfae::fx::WrinkleCalibration& cal = *st.calibration;
  double ampLeft =
      std::min(cal.maxTilt, cal.tiltPerUnit * cal.left.evaluate(faps)) * this->AmplitudeScale;
  double ampRight =
      std::min(cal.maxTilt, cal.tiltPerUnit * cal.right.evaluate(faps)) * this->AmplitudeScale;
  // Brows neutral or lowered: the forehead's normals as they are.
  if (st.ids.empty()) ampLeft = ampRight = 0;
  std::vector<double> patchAmp(st.patches.size(), 0.0);
  bool anyPatch = false;
  for (std::size_t k = 0; k < st.patches.size(); ++k)
  {
    const auto& patch = cal.patches[k];
    patchAmp[k] = std::min(patch.maxTilt, patch.tiltPerUnit * patch.intensity.evaluate(faps)) *
                  this->AmplitudeScale;
    anyPatch = anyPatch || (patchAmp[k] > 0 && !st.patches[k].ids.empty());
  }

  // The mask (wrinkles on a bulge): each vertex's share of the grid's largest mask value.
  vtkDataArray* mask = nullptr;
  double maskMax = 0;
  if (!cal.maskArray.empty() && (ampLeft > 0 || ampRight > 0))
  {
    mask = input->GetPointData()->GetArray(cal.maskArray.c_str());
    if (!mask)
    {
      vtkErrorMacro(<< cal.file << ": mask_array " << cal.maskArray
                    << " is not a point array of the input (the furrow filter writes FurrowBulge)");
      return 0;
    }
    for (vtkIdType id : st.ids)
      maskMax = std::max(maskMax, mask->GetComponent(id, 0));
    if (!(maskMax > 0)) ampLeft = ampRight = 0; // no bulge yet: no wrinkle on it
  }
  if (!(ampLeft > 0) && !(ampRight > 0) && !anyPatch) return 1; // normals as they are, bit for bit

  vtkSmartPointer<vtkFloatArray> normals =
      st.arrays.copyOf(sfae::fx::vectorArray(input, "Normals"), "Normals");
  const double aL = std::max(0.0, ampLeft), aR = std::max(0.0, ampRight);
  if (aL > 0 || aR > 0)
  {
    const double up[3] = {0.0, 1.0, 0.0};
    vtkSMPTools::For(0, static_cast<vtkIdType>(st.ids.size()),
                     [&](vtkIdType begin, vtkIdType end)
                     {
                       for (vtkIdType k = begin; k < end; ++k)
                       {
                         const double s = st.leftBlend[k];
                         double theta = (s * aL + (1 - s) * aR) * st.wave[k];
                         if (mask)
                           theta *= std::max(0.0, mask->GetComponent(st.ids[k], 0)) / maskMax;
                         if (theta == 0) continue;
                         tiltToward(normals->GetPointer(3 * st.ids[k]), up, theta);
                       }
                     });
  }
  // The patches after the forehead: where both reach (the glabella), the tilts add.
  for (std::size_t k = 0; k < st.patches.size(); ++k)
  {
    if (!(patchAmp[k] > 0)) continue;
    const PatchOnModel& patch = st.patches[k];
    const double amp = patchAmp[k];
    vtkSMPTools::For(0, static_cast<vtkIdType>(patch.ids.size()),
                     [&](vtkIdType begin, vtkIdType end)
                     {
                       for (vtkIdType j = begin; j < end; ++j)
                         tiltToward(normals->GetPointer(3 * patch.ids[j]), patch.axis.data(),
                                    amp * patch.wave[j]);
                     });
  }
  output->GetPointData()->SetNormals(normals);
  return 1;
}

void vtkSFAEWrinkleFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AmplitudeScale: " << this->AmplitudeScale << "\n";
  os << indent << "Forehead vertices with wrinkles: " << this->State->ids.size() << "\n";
  for (std::size_t k = 0; k < this->State->patches.size(); ++k)
    os << indent << "Wrinkle patch " << k << ": " << this->State->patches[k].ids.size()
       << " vertices\n";
}
