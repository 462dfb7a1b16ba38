// Area-weighted point normals for triangle meshes, built for the per-frame path.
//
// vtkPolyDataNormals re-derives the topology (edges, orientation, splitting) every time it runs;
// a face that moves but keeps its triangles does not need that. This filter caches the
// point-to-triangle incidence (rebuilt only when the cells change) and computes each normal as
// the sum of the adjacent triangles' area vectors, in parallel with vtkSMPTools, writing the
// result as the active point normals named "Normals".
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

class SFAEFILTERS_EXPORT vtkSFAEPointNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkSFAEPointNormals* New();
  vtkTypeMacro(vtkSFAEPointNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Flip every normal (for meshes wound clockwise). Default off.
  vtkSetMacro(FlipNormals, bool);
  vtkGetMacro(FlipNormals, bool);
  vtkBooleanMacro(FlipNormals, bool);

protected:
  vtkSFAEPointNormals();
  ~vtkSFAEPointNormals() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool FlipNormals = false;

private:
  struct Topology;
  std::unique_ptr<Topology> Cache;

  vtkSFAEPointNormals(const vtkSFAEPointNormals&) = delete;
  void operator=(const vtkSFAEPointNormals&) = delete;
};
