// What the filters read from a face model (the model contract of the deformation pipeline),
// read one way everywhere: areas by name, the frame's FAP values, the FAPU, neutral positions and
// feature points, and a key that tells when the model (not just the frame) changed, so the
// effects' precomputed vertex lists are rebuilt only then.
#pragma once

#include "sfaeFapu.h"
#include "sfaeMpeg4Tables.h"

#include "vtkType.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

class vtkPolyData;
class vtkDataArray;

namespace sfae
{
namespace fx
{

/// The SpecificArea id of `name` (its index in the SpecificAreaNames field array), or nullopt.
std::optional<int> areaId(vtkPolyData* model, const std::string& name);

/// The frame's effective FAP values (field array FAPValues, 68 tuples, index n-1 for FAP n).
/// False when the model has none (no FAP deform filter upstream).
bool readFapValues(vtkPolyData* model, std::array<double, kNumFaps>& values);

/// The five neutral face distances of the FAPU field array (5 tuples of one component, or one
/// tuple of five), as they are; nullopt when the array is absent or shorter.
std::optional<Fapu> fapuValues(vtkPolyData* model);
/// fapuValues() when they are valid (finite and > 0), else nullopt.
std::optional<Fapu> readFapu(vtkPolyData* model);

/// Neutral positions: the points minus the Displacement array (the points themselves when there
/// is none). The rigid motions (jaw, eyes, head) are not in Displacement; the effects act on the
/// upper and middle face, where only the local FAP displacement reaches.
std::vector<std::array<double, 3>> neutralPositions(vtkPolyData* model);

/// The position of feature point `code` in the FeaturePointCodes/FeaturePointPositions field
/// arrays (the current one: the deformation filter writes the moved positions), or nullopt.
std::optional<std::array<double, 3>> featurePointPosition(vtkPolyData* model, int code);

/// The neutral position of a feature point: the neutral position of the vertex whose FeaturePoint
/// value is `code` when there is one, else the FeaturePointPositions field entry.
std::optional<std::array<double, 3>>
neutralFeaturePoint(vtkPolyData* model, int code,
                    const std::vector<std::array<double, 3>>& neutral);

/// Identity of the model's structure: changes when the source rebuilds the face (new area array,
/// different point count or cells), not when a frame moves the points.
struct ModelKey
{
  vtkIdType points = -1;
  const void* areas = nullptr;
  vtkMTimeType areasTime = 0;
  const void* polys = nullptr;
  vtkMTimeType polysTime = 0;
  vtkMTimeType calibrationTime = 0; ///< the filter's own parameters
  static ModelKey of(vtkPolyData* model, vtkMTimeType calibrationTime);
  bool operator==(const ModelKey& o) const;
  bool operator!=(const ModelKey& o) const { return !(*this == o); }
};

/// The point array `name` as 3-component data, or nullptr.
vtkDataArray* vectorArray(vtkPolyData* model, const char* name);

/// Neutral normals: the model's Normals array when it has one (the face source's normals pass
/// down the pipeline untouched until vtkSFAEPointNormals), else area-weighted normals of the
/// neutral positions.
std::vector<std::array<double, 3>>
neutralNormals(vtkPolyData* model, const std::vector<std::array<double, 3>>& neutral);

/// Adds `delta` (3 per vertex of `ids`, in their order) to those vertices in `points` and in
/// `displacement` alike (3 floats per point each): an effect's motion is part of the frame's
/// local displacement, which the furrows downstream bulge and neutralPositions() takes off.
/// `ids` names each vertex once, so the vertices are written in parallel.
void addDisplacement(const std::vector<vtkIdType>& ids, const double* delta, float* points,
                     float* displacement);

} // namespace fx
} // namespace sfae
