// The scene every SFAE picture is made in: the face actor coloured by its BaseColor albedo with
// a skin-like material, a three-point light rig, a soft background and camera presets. The viewer
// and the headless renderer share it, so a frame rendered in batch looks like the window.
#pragma once

#include "SFAEWidgetsModule.h"
#include "sfaeShading.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>

class vtkActor;
class vtkAlgorithmOutput;
class vtkPolyDataMapper;
class vtkRenderWindow;
class vtkRenderer;

namespace sfae
{
class BackgroundCache;

enum class CameraPreset
{
  Front,
  Side,         ///< the face's left profile (camera on +x)
  ThreeQuarter, ///< 35 degrees towards the face's left, slightly from above
  Closeup,      ///< front, framed on eyes to chin
  Forehead      ///< front, framed on the brows and the forehead (wrinkles, frown)
};

/// "front", "side", "three-quarter" (or "3/4"), "closeup", "forehead"; nullopt for anything else.
std::optional<CameraPreset> parseCameraPreset(const std::string& name);
const char* cameraPresetName(CameraPreset preset);

class SFAEWIDGETS_EXPORT FaceScene
{
public:
  FaceScene();
  ~FaceScene();
  FaceScene(const FaceScene&) = delete;
  FaceScene& operator=(const FaceScene&) = delete;

  /// The face geometry (any polydata; coloured by its BaseColor point array when present).
  void setInputConnection(vtkAlgorithmOutput* port);
  /// Puts the renderer into a window (the window keeps its own size and settings).
  void attach(vtkRenderWindow* window);

  /// Places the camera for a preset around the face's bounds (call after the input updated).
  void setCamera(CameraPreset preset);
  CameraPreset camera() const { return Preset; }
  /// Colour by BaseColor (default) or by a scalar array through a lookup table set by the caller.
  void useBaseColor();
  /// Shading of the face (sfaeShading.h); the overlays follow it. Gouraud by default.
  void setShading(ShadingMode mode);
  ShadingMode shading() const { return Shading; }

  vtkRenderer* renderer() const;
  vtkActor* faceActor() const;
  vtkPolyDataMapper* faceMapper() const;

  /// Culls back faces when the model says none can be seen from outside (field array
  /// FrontFacesOutward = 1: the built-in face, wound outward by construction) and no triangle of
  /// the frame has turned over from its neutral orientation (culled, a fold would open a hole),
  /// so llvmpipe rasterises about half the triangles; any other model (a loaded head of unknown
  /// winding, the one-sided lattice) and any frame that folds is drawn two-sided. Runs before
  /// every render.
  void updateCulling();

private:
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<BackgroundCache> Background; // drawn once, copied in every frame
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPolyDataMapper> Mapper;
  CameraPreset Preset = CameraPreset::Front;
  // Whether RasteriserWindow draws on the CPU (updateCulling runs the pipeline on one thread).
  vtkRenderWindow* RasteriserWindow = nullptr;
  bool SoftwareRasteriser = false;
  ShadingMode Shading = ShadingMode::Gouraud;
};

} // namespace sfae
