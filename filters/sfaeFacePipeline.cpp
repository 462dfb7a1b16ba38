#include "sfaeFacePipeline.h"

#include "sfaeVtkMessages.h"

#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEHeadPoseFilter.h"
#include "vtkSFAEPointNormals.h"
#include "vtkSFAEWrinkleFilter.h"

#include <vtkAlgorithmOutput.h>
#include <vtkPolyData.h>

#include <stdexcept>

namespace sfae
{

FacePipeline::FacePipeline()
{
  this->Source = vtkSmartPointer<vtkSFAEFaceSource>::New();
  this->ModelProducer = this->Source;
  this->connect(this->Source->GetOutputPort());
}

FacePipeline::FacePipeline(vtkAlgorithmOutput* model)
{
  // Hold the producer: an output port does not keep its algorithm alive.
  this->ModelProducer = model->GetProducer();
  this->connect(model);
}

FacePipeline::~FacePipeline() = default;

void FacePipeline::connect(vtkAlgorithmOutput* model)
{
  this->Deform = vtkSmartPointer<vtkSFAEFapDeformFilter>::New();
  this->Auxiliary = vtkSmartPointer<vtkSFAEAuxiliaryDeformFilter>::New();
  this->Furrow = vtkSmartPointer<vtkSFAEFurrowFilter>::New();
  this->Normals = vtkSmartPointer<vtkSFAEPointNormals>::New();
  this->Wrinkle = vtkSmartPointer<vtkSFAEWrinkleFilter>::New();
  this->HeadPose = vtkSmartPointer<vtkSFAEHeadPoseFilter>::New();
  this->Deform->SetInputConnection(model);
  this->rewire();
}

// Switched-off stages are bypassed, not run as pass-throughs, so they cost nothing.
void FacePipeline::rewire()
{
  vtkAlgorithmOutput* port = this->Deform->GetOutputPort();
  if (this->AuxiliaryOn)
  {
    this->Auxiliary->SetInputConnection(port);
    port = this->Auxiliary->GetOutputPort();
  }
  if (this->FurrowsOn)
  {
    this->Furrow->SetInputConnection(port);
    port = this->Furrow->GetOutputPort();
  }
  this->Normals->SetInputConnection(port);
  port = this->Normals->GetOutputPort();
  if (this->WrinklesOn)
  {
    this->Wrinkle->SetInputConnection(port);
    port = this->Wrinkle->GetOutputPort();
  }
  this->HeadPose->SetInputConnection(port);
}

void FacePipeline::setFrame(const FapFrame& frame)
{
  this->Deform->SetFrame(frame);
}
void FacePipeline::setFap(int fapNumber, double value)
{
  this->Deform->SetFap(fapNumber, value);
}
void FacePipeline::reset()
{
  this->Deform->ResetFaps();
}

void FacePipeline::setFurrowsEnabled(bool on)
{
  if (on != this->FurrowsOn)
  {
    this->FurrowsOn = on;
    this->rewire();
  }
}

void FacePipeline::setWrinklesEnabled(bool on)
{
  if (on != this->WrinklesOn)
  {
    this->WrinklesOn = on;
    this->rewire();
  }
}

void FacePipeline::setAuxiliaryEnabled(bool on)
{
  if (on != this->AuxiliaryOn)
  {
    this->AuxiliaryOn = on;
    this->rewire();
  }
}

vtkAlgorithmOutput* FacePipeline::outputPort()
{
  return this->HeadPose->GetOutputPort();
}

vtkPolyData* FacePipeline::update()
{
  this->HeadPose->Update();
  return this->HeadPose->GetOutput();
}

vtkPolyData* FacePipeline::updateChecked()
{
  VtkErrorCapture capture;
  vtkPolyData* out = this->update();
  const std::string error = capture.firstError();
  if (!error.empty()) throw std::runtime_error(error);
  if (!out || out->GetNumberOfPoints() == 0)
    throw std::runtime_error("the face pipeline produced no mesh");
  return out;
}

vtkPolyData* FacePipeline::neutral()
{
  this->ModelProducer->Update();
  return vtkPolyData::SafeDownCast(this->ModelProducer->GetOutputDataObject(0));
}

vtkSFAEFaceSource* FacePipeline::faceSource() const
{
  return this->Source;
}
vtkSFAEFapDeformFilter* FacePipeline::deformFilter() const
{
  return this->Deform;
}
vtkSFAEAuxiliaryDeformFilter* FacePipeline::auxiliaryFilter() const
{
  return this->Auxiliary;
}
vtkSFAEFurrowFilter* FacePipeline::furrowFilter() const
{
  return this->Furrow;
}
vtkSFAEPointNormals* FacePipeline::normalsFilter() const
{
  return this->Normals;
}
vtkSFAEWrinkleFilter* FacePipeline::wrinkleFilter() const
{
  return this->Wrinkle;
}
vtkSFAEHeadPoseFilter* FacePipeline::headPoseFilter() const
{
  return this->HeadPose;
}

} // namespace sfae
