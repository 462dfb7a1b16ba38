// Reading and writing face meshes with their SFAE arrays: VTP (XML, appended, zlib), legacy VTK
// (file version 4.2, readable by old tools) and PLY (geometry and BaseColor; VTK 9.1's PLY writer
// drops normals and the integer arrays). Every write is atomic (temporary name, then rename).
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeDiagnostics.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace sfae
{

/// Lower-case extension with the dot (".vtp"), empty when there is none.
SFAEFILTERS_EXPORT std::string meshExtension(const std::string& path);
/// Whether writeMesh knows the extension (.vtp, .vtk, .ply).
SFAEFILTERS_EXPORT bool isWritableMeshExtension(const std::string& ext);

/// Writes `mesh` to `path`, the format chosen by the extension. Throws std::runtime_error naming
/// the path and the reason (unknown extension, missing or read-only directory, write failure such
/// as a full disk); an existing file at `path` is left as it was on failure.
SFAEFILTERS_EXPORT void writeMesh(vtkPolyData* mesh, const std::string& path);

/// Reads a .vtp, .vtk or .ply mesh as it is (no model check: a user's mesh that a feature-point
/// file will turn into a model; sfae::checkMeshGeometry is the check it needs), in a child
/// process so a reader crash or hang is an error, not ours. A PLY whose header declares more
/// than the file holds is refused before VTK's reader sees it (sfaePlyHeader.h).
SFAEFILTERS_EXPORT vtkSmartPointer<vtkPolyData> readMeshFile(const std::string& path);

/// Reads a .vtp or .vtk face model and checks it (sfaeModelCheck.h). Throws sfae::InputError
/// naming the file when it is missing, a directory, unreadable, not polydata, malformed (with
/// VTK's own first complaint in the message; nothing is printed), or fails the model check.
/// Warnings of the check go to `warnings` when given.
SFAEFILTERS_EXPORT vtkSmartPointer<vtkPolyData>
readModelMesh(const std::string& path, std::vector<Warning>* warnings = nullptr);

} // namespace sfae
