#include "vtkSFAEHeadPoseFilter.h"

#include "sfaeArrayRecycler.h"
#include "sfaeFilterOutput.h"
#include "sfaeFxModel.h"
#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"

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
#include <array>
#include <cmath>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkSFAEHeadPoseFilter);

namespace
{
void mul(const double a[3][3], const double b[3][3], double r[3][3])
{
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
}

// Axis and angle of a rotation matrix, so the neck can turn by a fraction of the angle.
void axisAngle(const double m[3][3], double axis[3], double& angle)
{
  const double c = 0.5 * (m[0][0] + m[1][1] + m[2][2] - 1.0);
  angle = std::acos(std::max(-1.0, std::min(1.0, c)));
  axis[0] = m[2][1] - m[1][2];
  axis[1] = m[0][2] - m[2][0];
  axis[2] = m[1][0] - m[0][1];
  double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (len < 1e-12)
  {
    if (angle < 1e-9)
    {
      axis[0] = 1, axis[1] = 0, axis[2] = 0, angle = 0;
      return;
    }
    // angle ~ pi: the axis is the column of (m + I) with the largest norm.
    int best = 0;
    double bestLen = -1;
    for (int j = 0; j < 3; ++j)
    {
      const double v[3] = {m[0][j] + (j == 0), m[1][j] + (j == 1), m[2][j] + (j == 2)};
      const double l = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      if (l > bestLen) bestLen = l, best = j;
    }
    axis[0] = m[0][best] + (best == 0);
    axis[1] = m[1][best] + (best == 1);
    axis[2] = m[2][best] + (best == 2);
    len = std::sqrt(bestLen);
  }
  for (int i = 0; i < 3; ++i)
    axis[i] /= len;
}

void rodrigues(const double axis[3], double c, double s, double m[3][3])
{
  const double t = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  m[0][0] = t * x * x + c, m[0][1] = t * x * y - s * z, m[0][2] = t * x * z + s * y;
  m[1][0] = t * x * y + s * z, m[1][1] = t * y * y + c, m[1][2] = t * y * z - s * x;
  m[2][0] = t * x * z - s * y, m[2][1] = t * y * z + s * x, m[2][2] = t * z * z + c;
}
/// cos and sin of w * angle for any w in [0, 1], without a sin/cos call per point: the neck's
/// fade gives each of its points its own w, and a sincos per point was a tenth of a frame on
/// large meshes. A table holds the sines and cosines at steps of angle / kSteps; the remainder
/// (at most a step, |x| <= pi / kSteps) is added by the angle-addition formulas with Taylor
/// series whose truncation error (x^7 / 5040 < 1e-20) is below double rounding.
class FractionalRotation
{
public:
  static constexpr int kSteps = 1024;
  explicit FractionalRotation(double angle) : Angle(angle), Step(angle / kSteps)
  {
    for (int k = 0; k <= kSteps; ++k)
    {
      Cos[k] = std::cos(k * Step);
      Sin[k] = std::sin(k * Step);
    }
  }
  void cosSin(double w, double& c, double& s) const
  {
    const int k = std::clamp(static_cast<int>(w * kSteps), 0, kSteps);
    const double x = w * Angle - k * Step, x2 = x * x;
    const double cx = 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30));
    const double sx = x * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42)));
    c = Cos[k] * cx - Sin[k] * sx;
    s = Sin[k] * cx + Cos[k] * sx;
  }

private:
  double Angle, Step;
  std::array<double, kSteps + 1> Cos, Sin;
};
} // namespace

struct vtkSFAEHeadPoseFilter::Recycler : sfae::ArrayRecycler
{
};

vtkSFAEHeadPoseFilter::vtkSFAEHeadPoseFilter() : Arrays(std::make_unique<Recycler>()) {}

vtkSFAEHeadPoseFilter::~vtkSFAEHeadPoseFilter() = default;

void vtkSFAEHeadPoseFilter::RotationMatrix(double pitch, double yaw, double roll, double m[3][3])
{
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double rx[3][3] = {{1, 0, 0}, {0, cp, -sp}, {0, sp, cp}};
  const double ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
  const double rz[3][3] = {{cr, -sr, 0}, {sr, cr, 0}, {0, 0, 1}};
  double xz[3][3];
  mul(rx, rz, xz);
  mul(ry, xz, m);
}

int vtkSFAEHeadPoseFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  sfae::passInputThrough(input, output);
  const vtkIdType n = input->GetNumberOfPoints();
  std::array<double, sfae::kNumFaps> faps{};
  if (n == 0 || !sfae::fx::readFapValues(input, faps))
  {
    vtkDebugMacro(<< "no points or no FAPValues field: the head stays at rest");
    return 1;
  }
  auto value = [&](const char* name)
  { return faps[*sfae::fapByName(name) - 1] * sfae::kAngleUnit; };
  const double pitch = value("head_pitch"), yaw = value("head_yaw"), roll = value("head_roll");
  if (pitch == 0 && yaw == 0 && roll == 0) return 1;

  auto featurePoint = [&](int code, double p[3])
  {
    const auto at = sfae::fx::featurePointPosition(input, code);
    if (at) std::copy(at->begin(), at->end(), p);
    return at.has_value();
  };
  double pivot[3] = {0, 0, 0};
  const int spine = sfae::fap(*sfae::fapByName("head_pitch")).featurePoint;
  if (!featurePoint(spine, pivot))
  {
    vtkErrorMacro(<< "the model has no feature point " << sfae::featurePointName(spine)
                  << " (FeaturePointCodes/FeaturePointPositions): no centre of head rotation");
    return sfae::failRequest(output);
  }

  double full[3][3];
  RotationMatrix(pitch, yaw, roll, full);
  double axis[3], angle;
  axisAngle(full, axis, angle);
  // Where the head ends and the neck begins: a line in the y-z plane from 7.1 at the back down
  // along the jaw (its corners 2.13/2.14, when they lie between) to the bottom of the chin
  // (2.1) at the front. The whole face above it turns (the chin and the mouth are the head's,
  // five or more centimetres below 7.1); below it the neck fades over NeckFadeLength.
  std::vector<std::array<double, 2>> edge{{pivot[2], pivot[1]}}; // (z, y), z ascending
  {
    double chin[3], gl[3], gr[3];
    const bool hasChin = featurePoint(201, chin);
    if (featurePoint(213, gl) && featurePoint(214, gr))
    {
      const double z = 0.5 * (gl[2] + gr[2]), y = 0.5 * (gl[1] + gr[1]);
      if (z > pivot[2] && (!hasChin || z < chin[2]) && y < pivot[1]) edge.push_back({z, y});
    }
    if (hasChin && chin[2] > edge.back()[0] && chin[1] < edge.back()[1])
      edge.push_back({chin[2], chin[1]});
  }
  auto edgeHeight = [&](double z)
  {
    if (z <= edge.front()[0]) return edge.front()[1];
    for (size_t k = 1; k < edge.size(); ++k)
      if (z < edge[k][0])
      {
        const double t = (z - edge[k - 1][0]) / (edge[k][0] - edge[k - 1][0]);
        return edge[k - 1][1] + t * (edge[k][1] - edge[k - 1][1]);
      }
    return edge.back()[1];
  };
  // Below the edge the turn fades to nothing at NeckFadeLength below 7.1: the nape fades over
  // that whole length, the throat over what is left below the chin.
  const double bottom = pivot[1] - this->NeckFadeLength;
  auto weightAt = [&](double y, double z)
  {
    const double top = edgeHeight(z);
    if (this->NeckFadeLength <= 0 || y >= top) return 1.0;
    if (y <= bottom || top <= bottom) return 0.0;
    return sfae::smoothstep(bottom, top, y);
  };
  // The weights follow the neutral face (an open jaw does not take the chin out of the head).
  vtkDataArray* neutral = input->GetPointData()->GetArray("NeutralPoints");
  if (neutral && (neutral->GetNumberOfComponents() != 3 || neutral->GetNumberOfTuples() != n))
    neutral = nullptr;
  auto* neutralF = neutral ? vtkFloatArray::FastDownCast(neutral) : nullptr;
  const auto fraction = std::make_unique<FractionalRotation>(angle);
  auto rotationFor = [&](double w, double m[3][3])
  {
    if (w >= 1.0)
      std::copy(&full[0][0], &full[0][0] + 9, &m[0][0]);
    else
    {
      double c = 1, s = 0;
      fraction->cosSin(w, c, s);
      rodrigues(axis, c, s, m);
    }
  };

  vtkPoints* inPts = input->GetPoints();
  vtkSmartPointer<vtkPoints> outPts = this->Arrays->points(n);
  vtkDataArray* inNormals = input->GetPointData()->GetNormals();
  vtkSmartPointer<vtkFloatArray> outNormals;
  if (inNormals)
    outNormals =
        this->Arrays->floats(inNormals->GetName() ? inNormals->GetName() : "Normals", 3, n);
  // The rotation of one point (and its normal) with the weight its height gives; points
  // below the fade are copied exactly. Float arrays (the pipeline's) are read and written in
  // place; other types go through the generic tuple interface.
  auto* inF = vtkFloatArray::FastDownCast(inPts->GetData());
  auto* inNF = inNormals ? vtkFloatArray::FastDownCast(inNormals) : nullptr;
  const bool fast = inF && (!inNormals || inNF);
  const float* inP = fast ? inF->GetPointer(0) : nullptr;
  const float* inN = fast && inNF ? inNF->GetPointer(0) : nullptr;
  float* outP = static_cast<vtkFloatArray*>(outPts->GetData())->GetPointer(0);
  float* outN = inNormals ? outNormals->GetPointer(0) : nullptr;
  vtkSMPTools::For(0, n,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     double m[3][3];
                     double lastW = -1;
                     for (vtkIdType i = begin; i < end; ++i)
                     {
                       double p[3], nrm[3] = {0, 0, 0};
                       if (fast)
                       {
                         for (int a = 0; a < 3; ++a)
                           p[a] = inP[3 * i + a];
                         if (inN)
                           for (int a = 0; a < 3; ++a)
                             nrm[a] = inN[3 * i + a];
                       }
                       else
                       {
                         inPts->GetPoint(i, p);
                         if (inNormals) inNormals->GetTuple(i, nrm);
                       }
                       double w;
                       if (neutralF)
                       {
                         const float* q = neutralF->GetPointer(3 * i);
                         w = weightAt(q[1], q[2]);
                       }
                       else if (neutral)
                       {
                         double q[3];
                         neutral->GetTuple(i, q);
                         w = weightAt(q[1], q[2]);
                       }
                       else
                         w = weightAt(p[1], p[2]);
                       if (w <= 0) // below the fade: exactly still
                       {
                         for (int a = 0; a < 3; ++a)
                         {
                           outP[3 * i + a] = static_cast<float>(p[a]);
                           if (outN) outN[3 * i + a] = static_cast<float>(nrm[a]);
                         }
                         continue;
                       }
                       if (w != lastW) rotationFor(w, m), lastW = w;
                       const double r[3] = {p[0] - pivot[0], p[1] - pivot[1], p[2] - pivot[2]};
                       for (int a = 0; a < 3; ++a)
                         outP[3 * i + a] = static_cast<float>(pivot[a] + m[a][0] * r[0] +
                                                              m[a][1] * r[1] + m[a][2] * r[2]);
                       if (outN)
                         for (int a = 0; a < 3; ++a)
                           outN[3 * i + a] = static_cast<float>(
                               m[a][0] * nrm[0] + m[a][1] * nrm[1] + m[a][2] * nrm[2]);
                     }
                   });
  output->SetPoints(outPts);
  if (inNormals) output->GetPointData()->SetNormals(outNormals);

  vtkDataArray* codes = input->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* positions = input->GetFieldData()->GetArray("FeaturePointPositions");
  if (codes && positions)
  {
    vtkNew<vtkFloatArray> fps;
    fps->SetName("FeaturePointPositions");
    fps->SetNumberOfComponents(3);
    fps->SetNumberOfTuples(positions->GetNumberOfTuples());
    for (vtkIdType k = 0; k < positions->GetNumberOfTuples(); ++k)
    {
      double p[3], m[3][3] = {};
      positions->GetTuple(k, p);
      rotationFor(weightAt(p[1], p[2]), m);
      const double r[3] = {p[0] - pivot[0], p[1] - pivot[1], p[2] - pivot[2]};
      for (int a = 0; a < 3; ++a)
        p[a] = pivot[a] + m[a][0] * r[0] + m[a][1] * r[1] + m[a][2] * r[2];
      fps->SetTuple(k, p);
    }
    output->GetFieldData()->AddArray(fps);
  }
  return 1;
}

void vtkSFAEHeadPoseFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NeckFadeLength: " << this->NeckFadeLength << " cm\n";
}
