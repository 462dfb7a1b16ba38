// Building the built-in face for the command line (info --model): runs vtkSFAEFaceSource and
// turns its VTK error into an exception the command line reports.
#pragma once

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace sfae::app
{

struct ModelOptions
{
  std::string parameterFile; ///< empty: data/face.json
};

/// The neutral face with all its arrays. Throws std::runtime_error with the source's message.
vtkSmartPointer<vtkPolyData> buildModel(const ModelOptions& options);

} // namespace sfae::app
