#include "vtkSFAEFapDeformFilter.h"

#include "sfaeArrayRecycler.h"
#include "sfaeCalibrationSlot.h"
#include "sfaeDataPath.h"
#include "sfaeFilterOutput.h"
#include "sfaeFxModel.h"
#include "sfaeHighLevelFaps.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeRigConfig.h"
#include "sfaeRigModel.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <cmath>
#include <map>
#include <stdexcept>

vtkStandardNewMacro(vtkSFAEFapDeformFilter);

struct vtkSFAEFapDeformFilter::Internals
{
  sfae::ArrayRecycler Arrays; // output points and displacements, reused once no one holds them
  // The four calibration files (influence, rigid, visemes, expressions), read together.
  sfae::CalibrationSlot Calibration;
  sfae::InfluenceConfig InfluenceCfg;
  sfae::RigConfig Rig;
  sfae::HighLevelLibrary HighLevel;

  // The model the rig was built for.
  vtkPolyData* ModelPointer = nullptr;
  vtkMTimeType ModelTime = 0;
  unsigned long ModelCalibration = 0; // the calibration's stamp
  int ModelWeight = -1;
  bool ModelBuilt = false;
  sfae::RigModel Model;
  std::map<int, vtkSFAEFapDeformFilter::Influence> Influences; // filled on request

  sfae::FapVector Effective{};
  // The model's own points, published as "NeutralPoints" so later stages never have to undo
  // the deformation to find them (points - Displacement misses the jaw, eye and tongue motion).
  vtkSmartPointer<vtkFloatArray> Neutral;
};

namespace
{
std::string resolve(const char* name, const char* fallback)
{
  return name && *name ? std::string(name) : sfae::dataFile(fallback);
}

vtkStringArray* stringArray(vtkFieldData* fd, const char* name)
{
  return fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
}

std::vector<std::string> names(vtkStringArray* a)
{
  std::vector<std::string> out;
  if (a)
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      out.push_back(a->GetValue(i));
  return out;
}

std::vector<int> intPointArray(vtkPolyData* pd, const char* name, bool required)
{
  vtkDataArray* a = pd->GetPointData()->GetArray(name);
  const vtkIdType n = pd->GetNumberOfPoints();
  if (!a)
  {
    if (required) throw std::runtime_error(std::string("the model has no point array ") + name);
    return std::vector<int>(n, -1);
  }
  if (a->GetNumberOfTuples() != n)
    throw std::runtime_error(std::string("point array ") + name + " has the wrong length");
  std::vector<int> out(n);
  for (vtkIdType i = 0; i < n; ++i)
    out[i] = static_cast<int>(a->GetComponent(i, 0));
  return out;
}

sfae::RigModelInput extractModel(vtkPolyData* pd)
{
  sfae::RigModelInput in;
  const vtkIdType n = pd->GetNumberOfPoints();
  in.points.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
    pd->GetPoint(i, in.points[i].data());
  if (vtkCellArray* polys = pd->GetPolys())
  {
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
      for (vtkIdType k = 1; k + 1 < npts; ++k)
        in.triangles.push_back({ids[0], ids[k], ids[k + 1]});
  }
  in.specificArea = intPointArray(pd, "SpecificArea", true);
  in.part = intPointArray(pd, "Part", false);
  in.featurePoint = intPointArray(pd, "FeaturePoint", false);
  vtkFieldData* fd = pd->GetFieldData();
  in.areaNames = names(stringArray(fd, "SpecificAreaNames"));
  if (in.areaNames.empty()) throw std::runtime_error("the model has no SpecificAreaNames");
  in.partNames = names(stringArray(fd, "PartNames"));

  vtkDataArray* codes = fd->GetArray("FeaturePointCodes");
  vtkDataArray* positions = fd->GetArray("FeaturePointPositions");
  if (!codes || !positions || positions->GetNumberOfComponents() != 3 ||
      codes->GetNumberOfTuples() != positions->GetNumberOfTuples())
    throw std::runtime_error("the model has no consistent FeaturePointCodes/FeaturePointPositions");
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
  {
    in.fpCodes.push_back(static_cast<int>(codes->GetComponent(k, 0)));
    std::array<double, 3> p;
    positions->GetTuple(k, p.data());
    in.fpPositions.push_back(p);
  }
  // Read as it is: the rig tells invalid distances apart with its own message.
  const std::optional<sfae::Fapu> fapu = sfae::fx::fapuValues(pd);
  if (!fapu) throw std::runtime_error("the model has no FAPU");
  in.fapu = *fapu;
  vtkDataArray* centres = fd->GetArray("EyeballCenters");
  vtkDataArray* radius = fd->GetArray("EyeballRadius");
  if (centres && radius && centres->GetNumberOfComponents() == 3 &&
      centres->GetNumberOfTuples() >= 2 && radius->GetNumberOfValues() >= 1)
  {
    for (vtkIdType k = 0; k < 2; ++k)
    {
      std::array<double, 3> c;
      centres->GetTuple(k, c.data());
      in.eyeballCenters.push_back(c);
    }
    in.eyeballRadius = radius->GetComponent(0, 0);
  }
  return in;
}
} // namespace

vtkSFAEFapDeformFilter::vtkSFAEFapDeformFilter() : Impl(std::make_unique<Internals>()) {}

vtkSFAEFapDeformFilter::~vtkSFAEFapDeformFilter()
{
  this->SetCalibrationFile(nullptr);
  this->SetRigidFile(nullptr);
  this->SetVisemeFile(nullptr);
  this->SetExpressionFile(nullptr);
}

void vtkSFAEFapDeformFilter::ReloadCalibration()
{
  this->Impl->Calibration.reload();
  this->Modified();
}

void vtkSFAEFapDeformFilter::SetFap(int n, double value)
{
  if (n < 3 || n > sfae::kNumFaps)
  {
    vtkErrorMacro(<< "SetFap: FAP " << n
                  << " is not a low-level FAP (3..68); use SetViseme / "
                     "SetExpression for FAPs 1 and 2");
    return;
  }
  if (this->Frame.value[n - 1] == value && this->Frame.mask[n - 1] && this->Frame.defined[n - 1])
    return;
  this->Frame.set(n, value);
  this->Modified();
}

double vtkSFAEFapDeformFilter::GetFap(int n) const
{
  return n >= 1 && n <= sfae::kNumFaps ? this->Frame.value[n - 1] : 0.0;
}

double vtkSFAEFapDeformFilter::GetLinearRange(int n, int sign)
{
  if (n < 3 || n > sfae::kNumFaps) return 0.0;
  this->Update();
  this->Impl->Model.setApplyLimits(this->ApplyLimits != 0);
  return this->Impl->Model.linearRange(n, sign);
}

double vtkSFAEFapDeformFilter::GetAppliedAmplitude(int n) const
{
  return n >= 3 && n <= sfae::kNumFaps ? this->Impl->Model.appliedAmplitudes()[n - 1] : 0.0;
}

double vtkSFAEFapDeformFilter::GetEffectiveFap(int n) const
{
  return n >= 1 && n <= sfae::kNumFaps ? this->Impl->Effective[n - 1] : 0.0;
}

void vtkSFAEFapDeformFilter::SetViseme(int select1, int select2, int blend)
{
  sfae::VisemeRecord& r = this->Frame.viseme;
  if (this->Frame.mask[0] && this->Frame.defined[0] && r.select1 == select1 &&
      r.select2 == select2 && r.blend == blend)
    return;
  r.select1 = select1;
  r.select2 = select2;
  r.blend = blend;
  this->Frame.markSent(1);
  this->Modified();
}

void vtkSFAEFapDeformFilter::SetExpression(int select1, int intensity1, int select2, int intensity2)
{
  sfae::ExpressionRecord& r = this->Frame.expression;
  if (this->Frame.mask[1] && this->Frame.defined[1] && r.select1 == select1 &&
      r.intensity1 == intensity1 && r.select2 == select2 && r.intensity2 == intensity2)
    return;
  r.select1 = select1;
  r.intensity1 = intensity1;
  r.select2 = select2;
  r.intensity2 = intensity2;
  this->Frame.markSent(2);
  this->Modified();
}

void vtkSFAEFapDeformFilter::SetFrame(const sfae::FapFrame& f)
{
  const sfae::FapFrame& c = this->Frame;
  const bool same = c.value == f.value && c.mask == f.mask && c.defined == f.defined &&
                    c.viseme.select1 == f.viseme.select1 && c.viseme.select2 == f.viseme.select2 &&
                    c.viseme.blend == f.viseme.blend && c.viseme.def == f.viseme.def &&
                    c.expression.select1 == f.expression.select1 &&
                    c.expression.intensity1 == f.expression.intensity1 &&
                    c.expression.select2 == f.expression.select2 &&
                    c.expression.intensity2 == f.expression.intensity2 &&
                    c.expression.initFace == f.expression.initFace &&
                    c.expression.def == f.expression.def;
  if (same) return; // frameNumber alone does not change the face
  this->Frame = f;
  this->Modified();
}

void vtkSFAEFapDeformFilter::ResetFaps()
{
  this->SetFrame(sfae::FapFrame{});
}

const vtkSFAEFapDeformFilter::Influence* vtkSFAEFapDeformFilter::GetInfluence(int fap)
{
  Internals& I = *this->Impl;
  if (!I.ModelBuilt) return nullptr;
  auto it = I.Influences.find(fap);
  if (it != I.Influences.end()) return &it->second;
  const sfae::RigInfluence* r = I.Model.influence(fap);
  if (!r) return nullptr;
  Influence& out = I.Influences[fap];
  out.Fap = fap;
  out.PointIds.assign(r->pointIds.begin(), r->pointIds.end());
  out.Weights = r->weights;
  for (int i = 0; i < 3; ++i)
  {
    out.Centre[i] = r->centre[i];
    out.Radii[i] = r->radii[i];
    for (int j = 0; j < 3; ++j)
      out.Axes[i][j] = r->axes[i][j];
  }
  return &out;
}

std::vector<float> vtkSFAEFapDeformFilter::GetJawWeights() const
{
  return this->Impl->ModelBuilt ? this->Impl->Model.jawWeights() : std::vector<float>{};
}

int vtkSFAEFapDeformFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                        vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  Internals& I = *this->Impl;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "no input face model");
    return sfae::failRequest(output);
  }

  // The calibration, read again by the rule of sfaeCalibrationSlot.h.
  const std::string inf = resolve(this->CalibrationFile, "influence.json");
  const std::string rig = resolve(this->RigidFile, "rigid.json");
  const std::string vis = resolve(this->VisemeFile, "visemes.json");
  const std::string exp = resolve(this->ExpressionFile, "expressions.json");
  const auto read = [&]
  {
    I.ModelBuilt = false;
    // Into locals first, so a bad file leaves none of the four half replaced.
    sfae::RigConfig rigid = sfae::loadRigConfig(rig);
    sfae::InfluenceConfig influence = sfae::loadInfluenceConfig(inf, rigid.rigidFaps);
    sfae::HighLevelLibrary highLevel;
    sfae::loadVisemes(vis, highLevel);
    sfae::loadExpressions(exp, highLevel);
    I.Rig = std::move(rigid);
    I.InfluenceCfg = std::move(influence);
    I.HighLevel = std::move(highLevel);
  };
  if (const auto error = I.Calibration.ensure({inf, rig, vis, exp}, read))
  {
    vtkErrorMacro(<< *error);
    return sfae::failRequest(output);
  }

  // The rig: rebuilt when the model, the calibration or the weight function changed.
  if (!I.ModelBuilt || I.ModelPointer != input || I.ModelTime != input->GetMTime() ||
      I.ModelCalibration != I.Calibration.stamp() || I.ModelWeight != this->WeightFunction)
  {
    I.ModelBuilt = false;
    I.Influences.clear();
    try
    {
      I.Model.build(extractModel(input), I.InfluenceCfg, I.Rig,
                    static_cast<sfae::InfluenceWeight>(this->WeightFunction));
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      return sfae::failRequest(output);
    }
    I.Neutral = vtkSmartPointer<vtkFloatArray>::New();
    I.Neutral->SetName("NeutralPoints");
    I.Neutral->SetNumberOfComponents(3);
    I.Neutral->SetNumberOfTuples(input->GetNumberOfPoints());
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
      I.Neutral->SetTuple(i, input->GetPoint(i));
    I.ModelPointer = input;
    I.ModelTime = input->GetMTime();
    I.ModelCalibration = I.Calibration.stamp();
    I.ModelWeight = this->WeightFunction;
    I.ModelBuilt = true;
  }

  I.Effective = sfae::effectiveFaps(this->Frame, I.HighLevel);
  // The anatomical limits apply to every stage downstream too (FAPValues: head pose, furrows,
  // wrinkles, auxiliary deformations see the values the face can do).
  I.Model.setApplyLimits(this->ApplyLimits != 0);
  I.Model.setLipContact(this->LipContact != 0);
  I.Model.applyLimits(I.Effective);
  this->JawAngle = I.Model.jawAngleOf(I.Effective);

  // Output arrays no one else holds (downstream filters may still hold the last ones); the rig
  // writes every value straight into them.
  const vtkIdType n = input->GetNumberOfPoints();
  vtkSmartPointer<vtkPoints> points = I.Arrays.points(n);
  vtkSmartPointer<vtkFloatArray> displacement = I.Arrays.floats("Displacement", 3, n);
  vtkNew<vtkFloatArray> fps;
  fps->SetName("FeaturePointPositions");
  fps->SetNumberOfComponents(3);
  fps->SetNumberOfTuples(I.Model.numberOfFeaturePoints());
  I.Model.deform(I.Effective, static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0),
                 displacement->GetPointer(0), fps->GetPointer(0));

  sfae::passInputThrough(input, output);
  output->SetPoints(points);
  output->GetPointData()->AddArray(displacement);
  output->GetPointData()->AddArray(I.Neutral);

  vtkNew<vtkDoubleArray> values;
  values->SetName("FAPValues");
  values->SetNumberOfTuples(sfae::kNumFaps);
  for (int i = 0; i < sfae::kNumFaps; ++i)
    values->SetValue(i, I.Effective[i]);
  output->GetFieldData()->AddArray(values);
  output->GetFieldData()->AddArray(fps);
  return 1;
}

void vtkSFAEFapDeformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* weightNames[] = {"RaisedCosine", "SmoothStep", "Wendland"};
  os << indent << "WeightFunction: " << weightNames[this->WeightFunction] << "\n";
  os << indent << "ApplyLimits: " << (this->ApplyLimits ? "on" : "off") << "\n";
  os << indent << "LipContact: " << (this->LipContact ? "on" : "off") << "\n";
  os << indent
     << "CalibrationFile: " << (this->CalibrationFile ? this->CalibrationFile : "(default)")
     << "\n";
  os << indent << "RigidFile: " << (this->RigidFile ? this->RigidFile : "(default)") << "\n";
  os << indent << "VisemeFile: " << (this->VisemeFile ? this->VisemeFile : "(default)") << "\n";
  os << indent << "ExpressionFile: " << (this->ExpressionFile ? this->ExpressionFile : "(default)")
     << "\n";
  int sent = 0, defined = 0;
  for (int i = 2; i < sfae::kNumFaps; ++i)
  {
    sent += this->Frame.mask[i] ? 1 : 0;
    defined += this->Frame.defined[i] ? 1 : 0;
  }
  os << indent << "Low-level FAPs sent: " << sent
     << ", defined (sent, held, filled in): " << defined << "\n";
  os << indent << "Viseme: "
     << (this->Frame.defined[0] ? std::to_string(this->Frame.viseme.select1) + "/" +
                                      std::to_string(this->Frame.viseme.select2) + " blend " +
                                      std::to_string(this->Frame.viseme.blend)
                                : std::string("not defined"))
     << "\n";
  os << indent << "Expression: "
     << (this->Frame.defined[1] ? std::to_string(this->Frame.expression.select1) + "@" +
                                      std::to_string(this->Frame.expression.intensity1) + " + " +
                                      std::to_string(this->Frame.expression.select2) + "@" +
                                      std::to_string(this->Frame.expression.intensity2)
                                : std::string("not defined"))
     << "\n";
}
