// Shading modes of the face: real Gouraud (the default), Phong and flat.
//
// Why this exists: VTK 9's OpenGL2 polydata mapper lights every fragment from interpolated
// normals whatever vtkProperty::SetInterpolationToGouraud says, so VTK's "Gouraud" is per-pixel
// (Phong) lighting. The paper's wrinkles rely on Gouraud: the wrinkle filter perturbs vertex
// normals, the lighting at the vertices turns them into light and dark vertex colours, and the
// interpolation of those colours across the triangles draws the bands. Gouraud here lights each
// vertex in the vertex shader (the scene's lights, ambient, diffuse and specular, the vertex or
// material colour) through VTK's shader replacements, and the fragment shader only writes the
// interpolated colour. Flat holds one colour per triangle; Phong is VTK's own path.
#pragma once

#include "SFAEWidgetsModule.h"

#include <optional>
#include <string>

class vtkActor;
class vtkLightCollection;

namespace sfae
{

enum class ShadingMode
{
  Gouraud, ///< lit per vertex, colours interpolated (the default)
  Phong,   ///< lit per fragment from interpolated normals (VTK's own path)
  Flat     ///< one colour per triangle: its face normal, its last vertex's colour
};

/// "gouraud", "phong", "flat"; nullopt for anything else.
SFAEWIDGETS_EXPORT std::optional<ShadingMode> parseShadingMode(const std::string& name);
SFAEWIDGETS_EXPORT const char* shadingModeName(ShadingMode mode);
/// Gouraud -> Phong -> flat -> Gouraud: the viewer's key.
SFAEWIDGETS_EXPORT ShadingMode nextShadingMode(ShadingMode mode);

/// Sets an actor's shading (its property's interpolation and its shader replacements). Works for
/// surfaces coloured by point scalars (direct or through a lookup table) or by the material;
/// Gouraud needs point normals and falls back to VTK's path for a mesh without them. Replaces
/// the actor's other shader replacements. With the renderer's lights (before they change: apply
/// again after) Gouraud's vertex shader is written for exactly those lights, which on a software
/// rasteriser costs a fraction of the generic one for up to 8 lights of any kind.
SFAEWIDGETS_EXPORT void applyShading(vtkActor* actor, ShadingMode mode,
                                     vtkLightCollection* lights = nullptr);

} // namespace sfae
