#include "sfaeGltfRig.h"

#include "sfaeDataPath.h"
#include "sfaeFacePipeline.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeRigConfig.h"
#include "sfaeShapeSet.h"

#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEHeadPoseFilter.h"
#include "vtkSFAEPointNormals.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkLandmarkTransform.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>

namespace sfae::gltf
{
namespace
{

using Vec = std::array<double, 3>;

// Displacements below these are numerical noise of the engine, not part of a FAP's area.
constexpr double kPositionEpsilon = 1e-6; // cm
constexpr double kNormalEpsilon = 1e-5;
// A vertex follows the jaw rigidly when its jaw weight is (up to rounding) 1.
constexpr float kRigidJawWeight = 0.999f;
// The test rotation that measures the neck blend: big enough for an exact angle, any size works.
constexpr double kProbeAngle = 0.3; // rad
// Fitting a rigid motion needs no more points than this (spread over the body).
constexpr size_t kMaxFitPoints = 400;

std::vector<float> pointsOf(vtkPolyData* pd)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  std::vector<float> out(3 * static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
      out[3 * i + c] = static_cast<float>(p[c]);
  }
  return out;
}

std::vector<float> unitNormalsOf(vtkPolyData* pd)
{
  vtkDataArray* nrm = pd->GetPointData()->GetNormals();
  if (!nrm) throw std::runtime_error("glTF export: the point normals filter produced no normals");
  const vtkIdType n = pd->GetNumberOfPoints();
  std::vector<float> out(3 * static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v[3];
    nrm->GetTuple(i, v);
    const double len = vtkMath::Norm(v);
    if (len < 1e-12)
      v[0] = 0, v[1] = 1, v[2] = 0; // an isolated vertex: any unit vector
    else
      for (double& c : v)
        c /= len;
    for (int c = 0; c < 3; ++c)
      out[3 * i + c] = static_cast<float>(v[c]);
  }
  return out;
}

void toQuaternion(const double r[3][3], std::array<double, 4>& q)
{
  double wxyz[4];
  double m[3][3];
  std::copy(&r[0][0], &r[0][0] + 9, &m[0][0]);
  vtkMath::Matrix3x3ToQuaternion(m, wxyz);
  const double len =
      std::sqrt(wxyz[0] * wxyz[0] + wxyz[1] * wxyz[1] + wxyz[2] * wxyz[2] + wxyz[3] * wxyz[3]);
  const double s = (wxyz[0] < 0 ? -1.0 : 1.0) / len; // w >= 0: one sign for sampled tracks
  q = {wxyz[1] * s, wxyz[2] * s, wxyz[3] * s, wxyz[0] * s};
}

// The rigid motion x -> R x + t that best maps the bodies' points from `from` to `to`.
void fitRigid(const std::vector<float>& from, const std::vector<float>& to,
              const std::vector<int64_t>& ids, double R[3][3], double t[3])
{
  for (int i = 0; i < 3; ++i)
  {
    t[i] = 0;
    for (int j = 0; j < 3; ++j)
      R[i][j] = i == j;
  }
  if (ids.size() < 3) return;
  vtkNew<vtkPoints> src, dst;
  bool moved = false;
  for (int64_t id : ids)
  {
    src->InsertNextPoint(from[3 * id], from[3 * id + 1], from[3 * id + 2]);
    dst->InsertNextPoint(to[3 * id], to[3 * id + 1], to[3 * id + 2]);
    for (int c = 0; c < 3; ++c)
      moved = moved || from[3 * id + c] != to[3 * id + c];
  }
  if (!moved) return; // exactly at rest: keep the exact identity
  vtkNew<vtkLandmarkTransform> fit;
  fit->SetSourceLandmarks(src);
  fit->SetTargetLandmarks(dst);
  fit->SetModeToRigidBody();
  fit->Update();
  vtkMatrix4x4* m = fit->GetMatrix();
  for (int i = 0; i < 3; ++i)
  {
    t[i] = m->GetElement(i, 3);
    for (int j = 0; j < 3; ++j)
      R[i][j] = m->GetElement(i, j);
  }
}

Pose poseOf(const double R[3][3], const double t[3])
{
  Pose p;
  toQuaternion(R, p.rotation);
  p.translation = {t[0], t[1], t[2]};
  return p;
}

// At most kMaxFitPoints of `ids`, evenly spread.
std::vector<int64_t> thinned(const std::vector<int64_t>& ids)
{
  if (ids.size() <= kMaxFitPoints) return ids;
  std::vector<int64_t> out;
  const double step = double(ids.size()) / kMaxFitPoints;
  for (size_t k = 0; k < kMaxFitPoints; ++k)
    out.push_back(ids[static_cast<size_t>(k * step)]);
  return out;
}

int partIndex(vtkPolyData* model, const std::string& name)
{
  auto* names = vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("PartNames"));
  if (!names) return -1;
  for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k)
    if (names->GetValue(k) == name) return static_cast<int>(k);
  return -1;
}

Vec featurePointPosition(vtkPolyData* model, int code)
{
  vtkFieldData* fd = model->GetFieldData();
  vtkDataArray* codes = fd->GetArray("FeaturePointCodes");
  vtkDataArray* positions = fd->GetArray("FeaturePointPositions");
  if (codes && positions && positions->GetNumberOfComponents() == 3)
    for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
      if (static_cast<int>(codes->GetComponent(k, 0)) == code)
      {
        Vec p;
        positions->GetTuple(k, p.data());
        return p;
      }
  throw std::runtime_error("glTF export: the model has no feature point " + featurePointName(code) +
                           " (FeaturePointCodes/FeaturePointPositions), the head's pivot");
}

// Per vertex, the fraction of the head rotation the head-pose filter gives it (its neck blend):
// rotate a copy of the model by a known angle and read each vertex's angle back.
std::vector<float> measureHeadWeights(FacePipeline& pipeline, vtkPolyData* rest, const Vec& pivot,
                                      const Rig& rig)
{
  const vtkIdType n = rest->GetNumberOfPoints();
  auto turned = [&](int fap)
  {
    vtkNew<vtkDoubleArray> faps;
    faps->SetName("FAPValues");
    faps->SetNumberOfValues(kNumFaps);
    faps->Fill(0);
    faps->SetValue(fap - 1, kProbeAngle / kAngleUnit);
    vtkNew<vtkPolyData> probe;
    probe->ShallowCopy(rest);
    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(rest->GetFieldData());
    fd->AddArray(faps);
    probe->SetFieldData(fd);
    vtkNew<vtkSFAEHeadPoseFilter> head;
    head->SetNeckFadeLength(pipeline.headPoseFilter()->GetNeckFadeLength());
    head->SetInputData(probe);
    head->Update();
    return pointsOf(head->GetOutput());
  };
  const std::vector<float> base = pointsOf(rest);
  const std::vector<float> pitched = turned(rig.headFaps[0]);
  const std::vector<float> yawed = turned(rig.headFaps[1]);
  std::vector<float> w(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double r[3], a[3], b[3];
    for (int c = 0; c < 3; ++c)
    {
      r[c] = base[3 * i + c] - pivot[c];
      a[c] = pitched[3 * i + c] - pivot[c];
      b[c] = yawed[3 * i + c] - pivot[c];
    }
    // pitch turns about x (the y-z plane), yaw about y (the z-x plane): use the plane in which
    // the vertex is farther from the axis
    const double rx = r[1] * r[1] + r[2] * r[2], ry = r[2] * r[2] + r[0] * r[0];
    double angle;
    if (rx >= ry)
      angle = std::atan2(r[1] * a[2] - r[2] * a[1], r[1] * a[1] + r[2] * a[2]);
    else
      angle = std::atan2(r[2] * b[0] - r[0] * b[2], r[2] * b[2] + r[0] * b[0]);
    if (std::max(rx, ry) < 1e-12) angle = kProbeAngle; // at the pivot: nothing to blend
    w[i] = static_cast<float>(std::clamp(angle / kProbeAngle, 0.0, 1.0));
  }
  return w;
}

// The FAP value a target is sampled at: the top of the typical range for distances, but for
// angles (AU) the ranges are the quantiser's limits (3.16 rad for the head), far beyond
// any pose; there a target is sampled at kAngleReference, where the linear approximation of a
// rotation is still close.
constexpr double kAngleReference = 0.2; // rad
double referenceValue(int f)
{
  const FapInfo& info = fap(f);
  if (info.unit == FapUnit::AU) return std::min(info.maxValue, kAngleReference / kAngleUnit);
  return info.maxValue;
}
// Within the range the engine applies linearly (below the anatomical limit's knee, one flow
// step of eq. 3), so the morph target is exact there and a linear extrapolation beyond it.
double referenceValue(int f, vtkSFAEFapDeformFilter* deform)
{
  return std::min(referenceValue(f), deform->GetLinearRange(f, +1));
}

// The change of a mesh's vertices from (points, normals) `from` to `to` (per model point), as a
// sparse target: vertices that move less than the engine's noise are left out.
MorphTarget difference(const Mesh& mesh, const std::vector<float>& fromPoints,
                       const std::vector<float>& fromNormals, const std::vector<float>& toPoints,
                       const std::vector<float>& toNormals)
{
  MorphTarget target;
  for (size_t v = 0; v < mesh.modelPoint.size(); ++v)
  {
    const int64_t id = mesh.modelPoint[v];
    float dp[3], dn[3];
    double lp = 0, ln = 0;
    for (int c = 0; c < 3; ++c)
    {
      dp[c] = toPoints[3 * id + c] - fromPoints[3 * id + c];
      dn[c] = toNormals[3 * id + c] - fromNormals[3 * id + c];
      lp += double(dp[c]) * dp[c];
      ln += double(dn[c]) * dn[c];
    }
    if (lp <= kPositionEpsilon * kPositionEpsilon && ln <= kNormalEpsilon * kNormalEpsilon)
      continue;
    target.vertices.push_back(static_cast<uint32_t>(v));
    target.dPosition.insert(target.dPosition.end(), dp, dp + 3);
    target.dNormal.insert(target.dNormal.end(), dn, dn + 3);
  }
  return target;
}

struct Measured
{
  Rig rig;
  RigConfig config;
  vtkSFAEFapDeformFilter* deform = nullptr;
  vtkSmartPointer<vtkSFAEPointNormals> normals; ///< on the deformation, for the rest normals
  std::vector<float> restPoints, restNormals;
};

// What both kinds of rig share: the meshes, the skeleton and its skin weights, the rest state.
// Without `jawJoint` the jaw and the eyeballs do not move as bodies (the shapes' morph targets
// carry their motion), so the skin gives the jaw no weight.
Measured measureRig(FacePipeline& pipeline, bool jawJoint)
{
  Measured m;
  vtkSFAEFapDeformFilter* deform = pipeline.deformFilter();
  m.deform = deform;
  m.normals = vtkSmartPointer<vtkSFAEPointNormals>::New();
  vtkSFAEPointNormals* normals = m.normals;
  normals->SetInputConnection(deform->GetOutputPort());

  deform->ResetFaps();
  normals->Update();
  vtkNew<vtkPolyData> rest;
  rest->DeepCopy(deform->GetOutput());
  const vtkIdType n = rest->GetNumberOfPoints();
  if (n == 0) throw std::runtime_error("glTF export: the model has no points");
  m.restPoints = pointsOf(rest);
  m.restNormals = unitNormalsOf(normals->GetOutput());
  const std::vector<float>& restPoints = m.restPoints;
  const std::vector<float>& restNormals = m.restNormals;
  const std::vector<float> jawWeights = deform->GetJawWeights();

  Rig& rig = m.rig;
  for (int k = 0; k < 3; ++k)
  {
    static const char* names[3] = {"head_pitch", "head_yaw", "head_roll"};
    rig.headFaps[k] = *fapByName(names[k]);
  }
  rig.headPivot = featurePointPosition(rest, fap(rig.headFaps[0]).featurePoint);

  const char* rigidFile = deform->GetRigidFile();
  m.config =
      loadRigConfig(rigidFile && *rigidFile ? std::string(rigidFile) : dataFile("rigid.json"));
  const RigConfig& config = m.config;
  for (int f = 1; f <= kNumFaps; ++f)
    // rigid.json also owns the pupil dilations and the tongue roll, which deform their part:
    // those become morph targets
    if (jawJoint && config.rigidFaps[f - 1] && fap(f).kind != FapKind::Dilation &&
        fap(f).kind != FapKind::TongueRoll)
      rig.rigidFaps.push_back(f);

  // which mesh each point goes to: 0 = face, 1 + e = eyeball e
  vtkDataArray* part = rest->GetPointData()->GetArray("Part");
  if (!part) throw std::runtime_error("glTF export: the model has no Part point array");
  std::vector<int> meshOf(n, 0);
  rig.meshes.resize(1);
  rig.meshes[0].name = "face";
  rig.meshes[0].skinned = true;
  vtkDataArray* centres = rest->GetFieldData()->GetArray("EyeballCenters");
  for (const RigEye& eye : config.eyes)
  {
    const int id = partIndex(rest, eye.part);
    if (id < 0) continue; // a model without this eyeball
    RigidBody body;
    body.name = eye.part;
    Vec centroid{0, 0, 0};
    for (vtkIdType i = 0; i < n; ++i)
      if (static_cast<int>(part->GetComponent(i, 0)) == id)
      {
        meshOf[i] = static_cast<int>(rig.meshes.size());
        body.fitPoints.push_back(i);
        for (int c = 0; c < 3; ++c)
          centroid[c] += restPoints[3 * i + c];
      }
    if (body.fitPoints.empty()) continue;
    for (double& c : centroid)
      c /= double(body.fitPoints.size());
    body.pivot = centroid;
    if (centres && centres->GetNumberOfComponents() == 3 &&
        eye.centreIndex < centres->GetNumberOfTuples())
      centres->GetTuple(eye.centreIndex, body.pivot.data());
    body.fitPoints = thinned(body.fitPoints);
    Mesh mesh;
    mesh.name = eye.part;
    mesh.eye = static_cast<int>(rig.eyes.size());
    rig.eyes.push_back(body);
    rig.meshes.push_back(mesh);
  }

  // vertices: model points in increasing id per mesh
  std::vector<uint32_t> vertexOf(n);
  vtkDataArray* colour = rest->GetPointData()->GetArray("BaseColor");
  for (vtkIdType i = 0; i < n; ++i)
  {
    Mesh& m = rig.meshes[meshOf[i]];
    const Vec pivot = m.eye >= 0 ? rig.eyes[m.eye].pivot : Vec{0, 0, 0};
    vertexOf[i] = static_cast<uint32_t>(m.modelPoint.size());
    m.modelPoint.push_back(i);
    for (int c = 0; c < 3; ++c)
    {
      m.positions.push_back(static_cast<float>(restPoints[3 * i + c] - pivot[c]));
      m.normals.push_back(restNormals[3 * i + c]);
      const double v = colour ? colour->GetComponent(i, c) : 204.0;
      m.colors.push_back(static_cast<float>(std::clamp(v / 255.0, 0.0, 1.0)));
    }
  }
  vtkCellArray* polys = rest->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    if (ids->GetNumberOfIds() != 3) continue; // the face source makes triangles only
    const int m = meshOf[ids->GetId(0)];
    if (meshOf[ids->GetId(1)] != m || meshOf[ids->GetId(2)] != m)
      throw std::runtime_error("glTF export: a triangle joins an eyeball to another part; the "
                               "eyeballs must be separate parts to turn as rigid nodes");
    for (int k = 0; k < 3; ++k)
      rig.meshes[m].triangles.push_back(vertexOf[ids->GetId(k)]);
  }

  // the jaw: its rigidly moving points, and its hinge found from the engine's open_jaw motion
  rig.jaw.name = "jaw";
  rig.jaw.pivot = rig.headPivot;
  if (!jawWeights.empty())
  {
    std::vector<int64_t> rigidJaw;
    for (vtkIdType i = 0; i < n; ++i)
      if (meshOf[i] == 0 && jawWeights[i] >= kRigidJawWeight) rigidJaw.push_back(i);
    rig.jaw.fitPoints = thinned(rigidJaw);
  }
  // (A shape rig's jaw does not move as a body: no hinge to find.)
  if (jawJoint && rig.jaw.fitPoints.size() >= 3)
  {
    const int open = config.jaw.openFap;
    deform->SetFap(open, referenceValue(open));
    deform->Update();
    double R[3][3], t[3];
    fitRigid(restPoints, pointsOf(deform->GetOutput()), rig.jaw.fitPoints, R, t);
    deform->ResetFaps();
    // hinge c: the fixed point of the rotation, (I - R) c = t; (I - R) is singular along the
    // axis, so the least-squares solution is pulled (weakly) to the jaw's centroid there
    Vec centroid{0, 0, 0};
    for (int64_t id : rig.jaw.fitPoints)
      for (int c = 0; c < 3; ++c)
        centroid[c] += restPoints[3 * id + c] / double(rig.jaw.fitPoints.size());
    const double eps = 1e-6;
    double A[3][3], M[3][3], b[3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        A[i][j] = (i == j) - R[i][j];
    for (int i = 0; i < 3; ++i)
    {
      b[i] = eps * centroid[i];
      for (int j = 0; j < 3; ++j)
      {
        M[i][j] = eps * (i == j);
        for (int k = 0; k < 3; ++k)
          M[i][j] += A[k][i] * A[k][j];
      }
      for (int k = 0; k < 3; ++k)
        b[i] += A[k][i] * t[k];
    }
    int index[3];
    vtkMath::LUFactor3x3(M, index);
    vtkMath::LUSolve3x3(M, index, b);
    rig.jaw.pivot = {b[0], b[1], b[2]};
  }

  // skin weights of the face mesh
  const std::vector<float> head = measureHeadWeights(pipeline, rest, rig.headPivot, rig);
  Mesh& face = rig.meshes[0];
  for (int64_t id : face.modelPoint)
  {
    const float h = std::clamp(head[id], 0.0f, 1.0f);
    const float w = !jawJoint || jawWeights.empty() || rig.jaw.fitPoints.size() < 3
                        ? 0.0f
                        : std::clamp(jawWeights[id], 0.0f, 1.0f);
    // SFAE moves a point by the jaw with weight w, then by the head with weight h; the bilinear
    // blend of the four joints still / head / jaw under the head / jaw under the neck is that,
    // up to blending matrices instead of angles. The largest weight takes the rounding so the
    // sum is exactly 1 and no weight is negative (glTF requires both).
    std::array<float, 4> s = {(1 - h) * (1 - w), h * (1 - w), h * w, (1 - h) * w};
    const size_t big = std::max_element(s.begin(), s.end()) - s.begin();
    float rest = 0;
    for (size_t k = 0; k < 4; ++k)
      if (k != big) rest += s[k];
    s[big] = 1.0f - rest;
    face.skinWeights.push_back(s);
  }
  return m;
}

// The FAP rig's morph targets: every low-level FAP that is not a body's motion, measured at its
// reference value.
void addFapTargets(Measured& m)
{
  Rig& rig = m.rig;
  const RigConfig& config = m.config;
  const std::vector<float>& restPoints = m.restPoints;
  const std::vector<float>& restNormals = m.restNormals;
  vtkSFAEPointNormals* normals = m.normals;
  vtkSFAEFapDeformFilter* deform = m.deform;
  std::vector<bool> rigid(kNumFaps + 1, false);
  for (int f : rig.rigidFaps)
    rigid[f] = true;
  for (int f : rig.headFaps)
    rigid[f] = true;
  // The eyeballs turn as nodes, but the engine also pushes the lids to stay outside them: that
  // part of an eye FAP is a morph target of the face mesh.
  std::vector<bool> eyeFap(kNumFaps + 1, false);
  for (const RigEye& eye : config.eyes)
    for (int f : {eye.yawFap, eye.pitchFap, eye.thrustFap})
      if (f >= 1 && f <= kNumFaps) eyeFap[f] = true;
  // A target is one FAP's own field: the lip contact rule (the other lip giving way once the
  // lips meet) is not linear in a value and is not part of the rig (README, glTF export).
  const vtkTypeBool contact = deform->GetLipContact();
  deform->LipContactOff();
  for (int f = 1; f <= kNumFaps; ++f)
  {
    const FapInfo& info = fap(f);
    if (info.kind == FapKind::HighLevel || (rigid[f] && !eyeFap[f]) || !(info.maxValue > 0))
      continue;
    const double reference = referenceValue(f, deform);
    deform->ResetFaps();
    deform->SetFap(f, reference);
    normals->Update();
    const std::vector<float> moved = pointsOf(deform->GetOutput());
    const std::vector<float> movedNormals = unitNormalsOf(normals->GetOutput());
    for (Mesh& mesh : rig.meshes)
    {
      if (eyeFap[f] && mesh.eye >= 0) continue; // the eyeball itself moves as a node
      MorphTarget target = difference(mesh, restPoints, restNormals, moved, movedNormals);
      target.fap = f;
      target.name = std::string(info.name);
      target.reference = reference;
      const bool movesPoints = std::any_of(target.dPosition.begin(), target.dPosition.end(),
                                           [](float d) { return std::abs(d) > kPositionEpsilon; });
      if (movesPoints) mesh.targets.push_back(std::move(target));
    }
  }
  deform->SetLipContact(contact);
  deform->ResetFaps();
  deform->Update();
}

// The shape rig's morph targets: each shape's apex as the whole pipeline makes it (the auxiliary
// deformations, furrows and wrinkles included: one sample, so nothing needs to be linear),
// relative to its base (the neutral face, or the shape a corrective is measured on).
void addShapeTargets(FacePipeline& pipeline, const ShapeSet& set, Measured& m)
{
  auto pose = [&](const FapVector& faps)
  {
    pipeline.reset();
    for (int f = 1; f <= kNumFaps; ++f)
      if (faps[f - 1] != 0) pipeline.setFap(f, faps[f - 1]);
    vtkPolyData* out = pipeline.update();
    return std::make_pair(pointsOf(out), unitNormalsOf(out));
  };
  const auto neutral = pose(FapVector{});
  for (size_t s = 0; s < set.shapes.size(); ++s)
  {
    const Shape& shape = set.shapes[s];
    FapVector base{}, apex = shape.faps;
    if (shape.on >= 0)
    {
      base = set.shapes[shape.on].faps;
      for (int f = 0; f < kNumFaps; ++f)
        apex[f] += base[f];
    }
    const auto from = shape.on >= 0 ? pose(base) : neutral;
    const auto to = pose(apex);
    for (Mesh& mesh : m.rig.meshes)
    {
      MorphTarget target = difference(mesh, from.first, from.second, to.first, to.second);
      target.shape = static_cast<int>(s);
      target.name = shape.name;
      target.reference = 1;
      // Every shape is in the face's list, moved or not, so a consumer finds each name on the
      // face (three.js and Blender look names up per mesh); one that moves nothing there (an
      // eye's look) gets a single zero entry, since a sparse accessor must hold one.
      if (mesh.eye >= 0 && target.vertices.empty()) continue;
      if (target.vertices.empty())
      {
        target.vertices = {0};
        target.dPosition = {0, 0, 0};
        target.dNormal = {0, 0, 0};
      }
      mesh.targets.push_back(std::move(target));
    }
  }
  pipeline.reset();
  pipeline.update();
}

} // namespace

Rig buildRig(FacePipeline& pipeline)
{
  Measured m = measureRig(pipeline, true);
  addFapTargets(m);
  return std::move(m.rig);
}

Rig buildShapeRig(FacePipeline& pipeline, const ShapeSet& shapes)
{
  Measured m = measureRig(pipeline, false);
  m.rig.shapes = shapes;
  addShapeTargets(pipeline, shapes, m);
  return std::move(m.rig);
}

Animation sampleAnimation(FacePipeline& pipeline, const Rig& rig, const FapSequence& sequence,
                          const std::string& name)
{
  vtkSFAEFapDeformFilter* deform = pipeline.deformFilter();
  deform->ResetFaps();
  deform->Update();
  const std::vector<float> restPoints = pointsOf(deform->GetOutput());

  Animation anim;
  anim.name = name;
  anim.duration = sequence.duration();
  for (size_t i = 0; i < sequence.frames.size(); ++i)
  {
    deform->SetFrame(sequence.frames[i]);
    deform->Update();
    std::array<double, kNumFaps + 1> value{};
    for (int f = 1; f <= kNumFaps; ++f)
    {
      const double v = f <= 2 ? 0.0 : deform->GetEffectiveFap(f);
      value[f] = std::isfinite(v) ? v : 0.0;
    }

    FrameSample s;
    s.time = sequence.timeOf(i);
    double H[3][3];
    vtkSFAEHeadPoseFilter::RotationMatrix(value[rig.headFaps[0]] * kAngleUnit,
                                          value[rig.headFaps[1]] * kAngleUnit,
                                          value[rig.headFaps[2]] * kAngleUnit, H);
    toQuaternion(H, s.head);
    if (rig.shapes)
    {
      FapVector faps{};
      for (int f = 3; f <= kNumFaps; ++f)
        faps[f - 1] = value[f];
      const std::vector<double> w = fitShapeWeights(*rig.shapes, faps);
      for (const Mesh& m : rig.meshes)
      {
        std::vector<float> mw;
        for (const MorphTarget& t : m.targets)
          mw.push_back(static_cast<float>(w[t.shape]));
        s.weights.push_back(std::move(mw));
      }
      s.eyes.assign(rig.eyes.size(), Pose{});
      anim.frames.push_back(std::move(s));
      continue;
    }
    for (const Mesh& m : rig.meshes)
    {
      std::vector<float> w;
      // The amplitudes the engine applied (overlapping lip FAPs solved so each feature point
      // is exact): the targets' linear sum is then the engine's eq. 3.
      for (const MorphTarget& t : m.targets)
      {
        const double a = deform->GetAppliedAmplitude(t.fap);
        w.push_back(static_cast<float>((std::isfinite(a) ? a : value[t.fap]) / t.reference));
      }
      s.weights.push_back(std::move(w));
    }
    // the jaw and eyes alone, so the fit sees only their rigid motion
    deform->ResetFaps();
    for (int f : rig.rigidFaps)
      if (value[f] != 0) deform->SetFap(f, value[f]);
    deform->Update();
    const std::vector<float> moved = pointsOf(deform->GetOutput());
    double R[3][3], t[3];
    fitRigid(restPoints, moved, rig.jaw.fitPoints, R, t);
    s.jaw = poseOf(R, t);
    for (const RigidBody& eye : rig.eyes)
    {
      fitRigid(restPoints, moved, eye.fitPoints, R, t);
      s.eyes.push_back(poseOf(R, t));
    }
    anim.frames.push_back(std::move(s));
  }
  deform->ResetFaps();
  deform->Update();
  return anim;
}

} // namespace sfae::gltf
