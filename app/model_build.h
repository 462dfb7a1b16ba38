// Building the built-in face for the command line (export, info): runs vtkSFAEFaceSource and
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

/// Writes the model by extension: .vtp (XML), .vtk (legacy, file version 4.2), .ply (points,
/// triangles and BaseColor; VTK's PLY writer keeps no normals or other arrays). Goes through
/// sfae::writeFileAtomically. Throws std::runtime_error for an unknown extension.
void writeModel(vtkPolyData* model, const std::string& path);

} // namespace sfae::app
