#include "vtkSFAEEffectFilter.h"

#include "sfaeCalibrationSlot.h"
#include "sfaeDataPath.h"
#include "sfaeFilterOutput.h"
#include "sfaeFxModel.h"
#include "sfaeMpeg4Tables.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <array>
#include <vector>

namespace
{
// An array a subclass declared: what RequestData looks for before any work.
struct ArrayNeed
{
  std::string name;
  bool point = true;    // a point array (with a value per point), else a field array
  int components = 0;   // 0: any number
  bool required = true; // missing: an error; else the input passes through
  std::string hint;     // ends the error message
};

bool present(vtkPolyData* input, const ArrayNeed& need)
{
  if (!need.point)
    return need.name == "FAPU" ? sfae::fx::readFapu(input).has_value()
                               : input->GetFieldData()->GetArray(need.name.c_str()) != nullptr;
  vtkDataArray* a = input->GetPointData()->GetArray(need.name.c_str());
  return a && a->GetNumberOfTuples() == input->GetNumberOfPoints() &&
         (need.components == 0 || a->GetNumberOfComponents() == need.components);
}
} // namespace

struct vtkSFAEEffectFilter::Internals
{
  std::string DefaultCalibration;
  std::vector<ArrayNeed> Needs;
  sfae::CalibrationSlot Calibration;
  sfae::fx::ModelKey Key; // the model and calibration Precompute() last ran for
  std::array<double, sfae::kNumFaps> Faps{};
};

vtkSFAEEffectFilter::vtkSFAEEffectFilter(const char* defaultCalibration)
    : Impl(std::make_unique<Internals>())
{
  this->Impl->DefaultCalibration = sfae::dataFile(defaultCalibration);
  this->SetCalibrationFile(this->Impl->DefaultCalibration.c_str());
}

vtkSFAEEffectFilter::~vtkSFAEEffectFilter()
{
  this->SetCalibrationFile(nullptr);
}

void vtkSFAEEffectFilter::ReloadCalibration()
{
  this->Impl->Calibration.reload();
  this->Modified();
}

void vtkSFAEEffectFilter::RequirePointArray(const char* name, int components, const char* hint)
{
  this->Impl->Needs.push_back({name, true, components, true, hint ? hint : ""});
}

void vtkSFAEEffectFilter::RequireFieldArray(const char* name)
{
  this->Impl->Needs.push_back({name, false, 0, true, ""});
}

void vtkSFAEEffectFilter::PassThroughWithout(const char* name, int components)
{
  this->Impl->Needs.push_back({name, true, components, false, ""});
}

int vtkSFAEEffectFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  sfae::passInputThrough(input, output);
  Internals& I = *this->Impl;

  if (input->GetNumberOfPoints() == 0 || !sfae::fx::readFapValues(input, I.Faps))
  {
    vtkDebugMacro(<< "no points or no FAPValues: input passed through");
    return 1;
  }
  for (const ArrayNeed& need : I.Needs)
    if (!need.required && !present(input, need))
    {
      vtkDebugMacro(<< "no point array " << need.name << ": input passed through");
      return 1;
    }
  for (const ArrayNeed& need : I.Needs)
    if (need.required && !present(input, need))
    {
      vtkErrorMacro(<< "the input lacks the " << (need.point ? "point" : "field") << " array "
                    << need.name
                    << (need.components > 0 ? " (" + std::to_string(need.components) +
                                                  " components, one tuple per point)"
                                            : std::string())
                    << " that " << this->GetClassName() << " needs"
                    << (need.hint.empty() ? std::string() : " (" + need.hint + ")"));
      return sfae::failRequest(output);
    }

  const std::string file = this->CalibrationFile && *this->CalibrationFile
                               ? std::string(this->CalibrationFile)
                               : I.DefaultCalibration;
  if (const auto error = I.Calibration.ensure({file}, [&] { this->ReadCalibration(file); }))
  {
    vtkErrorMacro(<< *error);
    return sfae::failRequest(output);
  }

  const sfae::fx::ModelKey key = sfae::fx::ModelKey::of(input, I.Calibration.stamp());
  if (key != I.Key || this->PrecomputeSettingsChanged())
  {
    I.Key = sfae::fx::ModelKey(); // until Precompute() succeeds, it runs again on every update
    if (!this->Precompute(input)) return sfae::failRequest(output);
    I.Key = key;
    ++this->PrecomputeCount;
  }
  if (!this->Execute(input, I.Faps.data(), output)) return sfae::failRequest(output);
  return 1;
}

void vtkSFAEEffectFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  if (this->CalibrationFile && *this->CalibrationFile)
    os << indent << "CalibrationFile: " << this->CalibrationFile << "\n";
  else
    os << indent << "CalibrationFile: (default) " << this->Impl->DefaultCalibration << "\n";
  os << indent << "PrecomputeCount: " << this->PrecomputeCount << "\n";
}
