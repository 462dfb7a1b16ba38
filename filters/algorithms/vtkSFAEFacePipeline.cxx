#include "vtkSFAEFacePipeline.h"

#include "sfaeFacePipeline.h"
#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEHeadPoseFilter.h"
#include "vtkSFAEPointNormals.h"
#include "vtkSFAEWrinkleFilter.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkTrivialProducer.h"

#include <algorithm>
#include <array>
#include <exception>

vtkStandardNewMacro(vtkSFAEFacePipeline);

// The stages run on a trivial producer that holds the model: the connected input or the
// built-in face. The model is copied in (shallow) only when it changed, because the stages redo
// their per-model work when their input's data change.
struct vtkSFAEFacePipeline::Internals
{
  vtkNew<vtkSFAEFaceSource> Face;
  vtkNew<vtkPolyData> Model;
  vtkNew<vtkTrivialProducer> Producer;
  std::unique_ptr<sfae::FacePipeline> Stages;
  vtkPolyData* ModelFrom = nullptr;
  vtkMTimeType ModelTime = 0;

  Internals()
  {
    this->Producer->SetOutput(this->Model);
    this->Stages = std::make_unique<sfae::FacePipeline>(this->Producer->GetOutputPort());
  }
  std::array<vtkAlgorithm*, 7> stages() const
  {
    return {this->Face.Get(),
            this->Stages->deformFilter(),
            this->Stages->auxiliaryFilter(),
            this->Stages->furrowFilter(),
            this->Stages->normalsFilter(),
            this->Stages->wrinkleFilter(),
            this->Stages->headPoseFilter()};
  }
};

vtkSFAEFacePipeline::vtkSFAEFacePipeline() : Impl(std::make_unique<Internals>())
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkSFAEFacePipeline::~vtkSFAEFacePipeline() = default;

int vtkSFAEFacePipeline::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info)) return 0;
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkMTimeType vtkSFAEFacePipeline::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkAlgorithm* a : this->Impl->stages())
    t = std::max(t, a->GetMTime());
  return t;
}

int vtkSFAEFacePipeline::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  Internals& in = *this->Impl;
  vtkPolyData* model = vtkPolyData::GetData(inputVector[0], 0);
  if (!model)
  {
    in.Face->Update();
    model = in.Face->GetOutput();
    if (model->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro(<< "the built-in face could not be built (see the face source's error)");
      output->Initialize();
      return 0;
    }
  }
  if (model != in.ModelFrom || model->GetMTime() != in.ModelTime)
  {
    in.Model->ShallowCopy(model);
    in.ModelFrom = model;
    in.ModelTime = model->GetMTime();
  }
  try
  {
    output->ShallowCopy(in.Stages->update());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize(); // never a partial result
    return 0;
  }
  return 1;
}

void vtkSFAEFacePipeline::SetFap(int n, double value)
{
  this->GetDeformFilter()->SetFap(n, value);
}
double vtkSFAEFacePipeline::GetFap(int n)
{
  return this->GetDeformFilter()->GetFap(n);
}
void vtkSFAEFacePipeline::SetViseme(int viseme1, int viseme2, int blend)
{
  this->GetDeformFilter()->SetViseme(viseme1, viseme2, blend);
}
void vtkSFAEFacePipeline::SetExpression(int expression1, int intensity1, int expression2,
                                        int intensity2)
{
  this->GetDeformFilter()->SetExpression(expression1, intensity1, expression2, intensity2);
}
void vtkSFAEFacePipeline::ResetFaps()
{
  this->GetDeformFilter()->ResetFaps();
}

void vtkSFAEFacePipeline::SetAuxiliaryEnabled(bool on)
{
  if (on == this->AuxiliaryEnabled) return;
  this->AuxiliaryEnabled = on;
  this->Impl->Stages->setAuxiliaryEnabled(on);
  this->Modified();
}
void vtkSFAEFacePipeline::SetFurrowsEnabled(bool on)
{
  if (on == this->FurrowsEnabled) return;
  this->FurrowsEnabled = on;
  this->Impl->Stages->setFurrowsEnabled(on);
  this->Modified();
}
void vtkSFAEFacePipeline::SetWrinklesEnabled(bool on)
{
  if (on == this->WrinklesEnabled) return;
  this->WrinklesEnabled = on;
  this->Impl->Stages->setWrinklesEnabled(on);
  this->Modified();
}

vtkSFAEFaceSource* vtkSFAEFacePipeline::GetFaceSource()
{
  return this->Impl->Face;
}
vtkSFAEFapDeformFilter* vtkSFAEFacePipeline::GetDeformFilter()
{
  return this->Impl->Stages->deformFilter();
}
vtkSFAEAuxiliaryDeformFilter* vtkSFAEFacePipeline::GetAuxiliaryFilter()
{
  return this->Impl->Stages->auxiliaryFilter();
}
vtkSFAEFurrowFilter* vtkSFAEFacePipeline::GetFurrowFilter()
{
  return this->Impl->Stages->furrowFilter();
}
vtkSFAEPointNormals* vtkSFAEFacePipeline::GetNormalsFilter()
{
  return this->Impl->Stages->normalsFilter();
}
vtkSFAEWrinkleFilter* vtkSFAEFacePipeline::GetWrinkleFilter()
{
  return this->Impl->Stages->wrinkleFilter();
}
vtkSFAEHeadPoseFilter* vtkSFAEFacePipeline::GetHeadPoseFilter()
{
  return this->Impl->Stages->headPoseFilter();
}

void vtkSFAEFacePipeline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AuxiliaryEnabled: " << this->AuxiliaryEnabled << "\n";
  os << indent << "FurrowsEnabled: " << this->FurrowsEnabled << "\n";
  os << indent << "WrinklesEnabled: " << this->WrinklesEnabled << "\n";
  os << indent << "Model: "
     << (this->GetNumberOfInputConnections(0) > 0 ? "the connected input" : "the built-in face")
     << "\n";
  os << indent << "DeformFilter:\n";
  this->GetDeformFilter()->PrintSelf(os, indent.GetNextIndent());
}
