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
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkPolyData.h>

#include <cctype>
#include <initializer_list>
#include <stdexcept>

namespace sfae
{

// The first error any stage reported during an update, without VTK's "vtkX (0x...): " prefix.
struct FacePipeline::ErrorLog
{
  std::string First;
};

void FacePipeline::watch(vtkAlgorithm* algorithm)
{
  if (!this->Errors) this->Errors = std::make_shared<ErrorLog>();
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(this->Errors.get());
  onError->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* call)
      {
        auto* log = static_cast<ErrorLog*>(client);
        if (!log->First.empty()) return;
        std::string msg = call ? static_cast<const char*>(call) : "unknown error";
        if (const auto p = msg.find("): "); p != std::string::npos) msg = msg.substr(p + 3);
        while (!msg.empty() && std::isspace(static_cast<unsigned char>(msg.back())))
          msg.pop_back();
        log->First = msg;
      });
  algorithm->AddObserver(vtkCommand::ErrorEvent, onError);
  // The executive's own "algorithm returned failure" adds nothing to the stage's message.
  vtkNew<vtkCallbackCommand> quiet;
  quiet->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
}

void FacePipeline::throwIfFailed()
{
  if (this->Errors && !this->Errors->First.empty())
  {
    const std::string msg = this->Errors->First;
    this->Errors->First.clear();
    throw std::runtime_error(msg);
  }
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
  for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{
           this->ModelProducer, this->Deform, this->Auxiliary, this->Furrow, this->Normals,
           this->Wrinkle, this->HeadPose})
    if (a) this->watch(a);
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
