// A polydata as a flat byte string and back: how the model reader's child process hands the
// mesh it read to the parent (sfaeMeshIO.cpp). VTK's own formats cannot be used for that: a mesh
// VTK's legacy reader builds from a damaged file can be written as XML that VTK's XML reader
// then crashes on (found by fuzzing). This format carries only what a face model needs — the
// points, the polygons, and the numeric and string arrays of point, cell and field data with
// their attribute roles — and its reader checks every length before it copies.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace sfae
{

/// The mesh's points, polygons and arrays as bytes (arrays of other kinds are left out).
std::string packMesh(vtkPolyData* mesh);
/// The mesh back; null when the bytes are not what packMesh writes.
vtkSmartPointer<vtkPolyData> unpackMesh(const std::string& bytes);

} // namespace sfae
