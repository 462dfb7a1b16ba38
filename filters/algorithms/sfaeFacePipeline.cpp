#include "sfaeFacePipeline.h"

#include "sfaeVtkMessages.h"

#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEHeadPoseFilter.h"
#include "vtkSFAELatticeSource.h"
#include "vtkSFAEPointNormals.h"
#include "vtkSFAEWrinkleFilter.h"

#include <vtkAlgorithmOutput.h>
#include <vtkExecutive.h>
#include <vtkPolyData.h>

#include <initializer_list>
#include <stdexcept>

namespace sfae
{

void FacePipeline::throwIfFailed()
{
  const std::string message = this->Errors->takeFirstError();
  if (!message.empty()) throw std::runtime_error(message);
}

FacePipeline::FacePipeline()
{
  this->Source = vtkSmartPointer<vtkSFAEFaceSource>::New();
  this->ModelProducer = this->Source;
  this->connect(this->Source->GetOutputPort());
}

std::unique_ptr<FacePipeline> FacePipeline::onLattice(const std::string& parameterFile)
{
  vtkNew<vtkSFAELatticeSource> source;
  source->SetParameterFile(parameterFile.c_str());
  {
    VtkErrorCapture errors;
    if (!source->GetExecutive()->Update()) throw std::runtime_error(errors.firstError());
  }
  auto p = std::make_unique<FacePipeline>(source->GetOutputPort());
  const auto file = [&](const char* kind) { return source->GetCalibrationFile(kind); };
  p->deformFilter()->SetCalibrationFile(file("influence").c_str());
  p->deformFilter()->SetRigidFile(file("rigid").c_str());
  p->auxiliaryFilter()->SetCalibrationFile(file("auxiliary").c_str());
  p->furrowFilter()->SetCalibrationFile(file("furrows").c_str());
  p->wrinkleFilter()->SetCalibrationFile(file("wrinkles").c_str());
  return p;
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
  this->Errors = std::make_unique<VtkErrorCapture>(VtkErrorCapture::WatchedOnly);
  for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{
           this->ModelProducer, this->Deform, this->Auxiliary, this->Furrow, this->Normals,
           this->Wrinkle, this->HeadPose})
    if (a) this->Errors->watch(a);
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
  this->throwIfFailed();
  return this->HeadPose->GetOutput();
}

vtkPolyData* FacePipeline::neutral()
{
  this->ModelProducer->Update();
  this->throwIfFailed();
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
