#include "sfaeShading.h"

#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>

#include <algorithm>
#include <vector>

namespace sfae
{

std::optional<ShadingMode> parseShadingMode(const std::string& name)
{
  if (name == "gouraud") return ShadingMode::Gouraud;
  if (name == "phong") return ShadingMode::Phong;
  if (name == "flat") return ShadingMode::Flat;
  return std::nullopt;
}

const char* shadingModeName(ShadingMode mode)
{
  switch (mode)
  {
  case ShadingMode::Gouraud:
    return "gouraud";
  case ShadingMode::Phong:
    return "phong";
  case ShadingMode::Flat:
    return "flat";
  }
  return "gouraud";
}

ShadingMode nextShadingMode(ShadingMode mode)
{
  switch (mode)
  {
  case ShadingMode::Gouraud:
    return ShadingMode::Phong;
  case ShadingMode::Phong:
    return ShadingMode::Flat;
  case ShadingMode::Flat:
    return ShadingMode::Gouraud;
  }
  return ShadingMode::Gouraud;
}

namespace
{
// How the replacements fit VTK 9.1's generated shaders (dumped from the shader cache on this
// machine; vtkPolyDataVS.glsl / vtkPolyDataFS.glsl after the mapper's own replacements):
// - The material and light uniforms are program-wide, so the vertex shader declares the ones the
//   fragment shader has (same names and types) and the mapper's values reach both stages.
// - VTK declares lightColorK, lightDirectionVCK (and for positional lights lightPositionVCK ...)
//   for its K lights only. The vertex shader declares kMaxLights of each: unset uniforms are zero
//   after linking, and a light of colour zero adds nothing. A single headlight (VTK's lighting
//   complexity 1) has no direction uniform; a zero direction selects VTK's headlight formula.
// - What a program has depends on the mesh (point normals, point colours) and the lights, and
//   is only known when the mapper builds it; the replacements are fixed text. So the first ones
//   below mark what VTK put in with #defines, and the shading code is compiled on those.
constexpr int kMaxLights = 8;

// The lights a vertex shader is written for: one flag per light VTK will number (positional or
// not), or unknown (kMaxLights lights of any kind, tested at run time).
struct LightSet
{
  bool Known = false;
  std::vector<bool> Positional;
};

LightSet lightSetOf(vtkLightCollection* lights)
{
  LightSet set;
  if (!lights) return set;
  set.Known = true;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
    if (light->GetSwitch()) set.Positional.push_back(light->GetPositional() != 0);
  return set;
}

// llvmpipe runs a shader's branches under execution masks, uniform conditions included, so
// every light of the generic shader costs its positional code and two pow() per vertex, twice
// (front and back). With two or more lights VTK's lighting complexity is at least 2 (every light
// has a direction uniform), and a directional light needs only the lines below.
bool allDirectional(const LightSet& set)
{
  return set.Known && set.Positional.size() >= 2 &&
         std::none_of(set.Positional.begin(), set.Positional.end(), [](bool p) { return p; });
}

// `text` with every '@' replaced by the number of light `k` (VTK's uniforms are lightColor0,
// lightColor1, ...).
std::string forLight(const char* text, std::size_t k)
{
  std::string s;
  for (const char* c = text; *c; ++c)
    s += *c == '@' ? std::to_string(k) : std::string(1, *c);
  return s;
}

// sfaeShade's light calls for lights of any kind (generic or known).
std::string lightCalls(const LightSet& set)
{
  std::string s;
  if (set.Known && set.Positional.size() >= 2)
  {
    for (std::size_t k = 0; k < set.Positional.size(); ++k)
      s += forLight(set.Positional[k]
                        ? "  sfaeAddLight(n, v, lightColor@, lightDirectionVC@, lightPositionVC@,\n"
                          "    lightAttenuation@, lightConeAngle@, lightExponent@, 1, power,\n"
                          "    diffuse, specular);\n"
                        : "  sfaeAddLight(n, v, lightColor@, lightDirectionVC@, lightPositionVC@,\n"
                          "    lightAttenuation@, lightConeAngle@, lightExponent@, 0, power,\n"
                          "    diffuse, specular);\n",
                    k);
    return s;
  }
  const std::size_t count =
      set.Known ? std::max<std::size_t>(1, set.Positional.size()) : kMaxLights;
  s += "  if (lightDirectionVC0 == vec3(0.0) && lightPositional0 == 0)\n"
       "  {\n"
       "    float df = max(0.0, n.z);\n"
       "    diffuse = df * lightColor0;\n"
       "    specular = pow(df, power) * lightColor0;\n"
       "  }\n"
       "  else\n"
       "  {\n";
  for (std::size_t k = 0; k < count; ++k)
    s += forLight("    sfaeAddLight(n, v, lightColor@, lightDirectionVC@, lightPositionVC@,\n"
                  "      lightAttenuation@, lightConeAngle@, lightExponent@, lightPositional@,\n"
                  "      power, diffuse, specular);\n",
                  k);
  return s + "  }\n";
}

// Both faces at once for directional lights: the back face's normal is -n, so its diffuse term
// is max(0, -dot(n, -l)) and its reflection, reflect(l, -n) = reflect(l, n), the same: one dot,
// one reflect and one pow() per light serve both (the same bits as two sfaeShade calls).
std::string shadeBothDirectional(const LightSet& set)
{
  std::string s =
      "void sfaeShadeBoth(vec3 n, vec3 v, vec3 ambientColor, vec3 diffuseColor,\n"
      "  vec3 specularColor, float power, float opacity, out vec4 front, out vec4 back)\n"
      "{\n"
      "  vec3 dF = vec3(0.0), sF = vec3(0.0), dB = vec3(0.0), sB = vec3(0.0);\n"
      "  vec3 toEye = normalize(-v);\n";
  for (std::size_t k = 0; k < set.Positional.size(); ++k)
    s += forLight("  {\n"
                  "    vec3 l = lightDirectionVC@;\n"
                  "    float c = dot(n, -l);\n"
                  "    float dfF = max(0.0, c);\n"
                  "    float dfB = max(0.0, -c);\n"
                  "    float p = pow(max(0.0, dot(reflect(l, n), toEye)), power);\n"
                  "    dF += dfF * lightColor@;\n"
                  "    dB += dfB * lightColor@;\n"
                  "    sF += sign(dfF) * p * lightColor@;\n"
                  "    sB += sign(dfB) * p * lightColor@;\n"
                  "  }\n",
                  k);
  return s + "  front = vec4(ambientColor + dF * diffuseColor + sF * specularColor, opacity);\n"
             "  back = vec4(ambientColor + dB * diffuseColor + sB * specularColor, opacity);\n"
             "}\n";
}

std::string vertexDeclarations(const LightSet& set)
{
  std::string s = "//VTK::Light::Dec\n"
                  "uniform float ambientIntensity;\n"
                  "uniform float diffuseIntensity;\n"
                  "uniform float opacityUniform;\n"
                  "uniform vec3 ambientColorUniform;\n"
                  "uniform vec3 diffuseColorUniform;\n"
                  "uniform float specularIntensity;\n"
                  "uniform vec3 specularColorUniform;\n"
                  "uniform float specularPowerUniform;\n";
  const std::size_t declared =
      set.Known ? std::max<std::size_t>(1, set.Positional.size()) : kMaxLights;
  for (std::size_t k = 0; k < declared; ++k)
    s += forLight("uniform vec3 lightColor@;\nuniform vec3 lightDirectionVC@;\n"
                  "uniform vec3 lightPositionVC@;\nuniform vec3 lightAttenuation@;\n"
                  "uniform float lightConeAngle@;\nuniform float lightExponent@;\n"
                  "uniform int lightPositional@;\n",
                  k);
  s += "out vec4 sfaeFrontColorVSOutput;\nout vec4 sfaeBackColorVSOutput;\n";
  // VTK's per-fragment formulas (vtkOpenGLPolyDataMapper::ReplaceShaderLight), per vertex.
  s += "void sfaeAddLight(vec3 n, vec3 v, vec3 color, vec3 dir, vec3 pos, vec3 att, float cone,\n"
       "  float ex, int positional, float power, inout vec3 diffuse, inout vec3 specular)\n"
       "{\n"
       "  float attenuation = 1.0;\n"
       "  vec3 l = dir;\n"
       "  if (positional != 0)\n"
       "  {\n"
       "    l = v - pos;\n"
       "    float d = length(l);\n"
       "    l = normalize(l);\n"
       "    attenuation = 1.0 / (att.x + att.y * d + att.z * d * d);\n"
       "    if (cone < 90.0)\n"
       "      attenuation *= dot(l, dir) >= cos(radians(cone)) ? pow(dot(l, dir), ex) : 0.0;\n"
       "  }\n"
       "  float df = max(0.0, attenuation * dot(n, -l));\n"
       "  diffuse += df * color;\n"
       "  float sf = sign(df) * attenuation *\n"
       "    pow(max(0.0, dot(reflect(l, n), normalize(-v))), power);\n"
       "  specular += sf * color;\n"
       "}\n"
       "vec4 sfaeShade(vec3 n, vec3 v, vec3 ambientColor, vec3 diffuseColor,\n"
       "  vec3 specularColor, float power, float opacity)\n"
       "{\n"
       "  vec3 diffuse = vec3(0.0);\n"
       "  vec3 specular = vec3(0.0);\n";
  s += lightCalls(set);
  s += "  return vec4(ambientColor + diffuse * diffuseColor + specular * specularColor, opacity);\n"
       "}\n";
  if (allDirectional(set)) return s + shadeBothDirectional(set);
  return s +
         "void sfaeShadeBoth(vec3 n, vec3 v, vec3 ambientColor, vec3 diffuseColor,\n"
         "  vec3 specularColor, float power, float opacity, out vec4 front, out vec4 back)\n"
         "{\n"
         "  front = sfaeShade(n, v, ambientColor, diffuseColor, specularColor, power, opacity);\n"
         "  back = sfaeShade(-n, v, ambientColor, diffuseColor, specularColor, power, opacity);\n"
         "}\n";
}

// At the end of VTK's vertex main: normalVCVSOutput and vertexVCVSOutput are set by then. Both
// faces are lit (VTK lights a back face with the flipped normal); the fragment picks one.
const char* kVertexLighting =
    "//VTK::Light::Impl\n"
    "#if defined(SFAE_VERTEX_NORMALS) && defined(SFAE_VERTEX_POSITION)\n"
    "  {\n"
    "    vec3 n = normalize(normalVCVSOutput);\n"
    "    vec3 v = vertexVCVSOutput.xyz;\n"
    "#ifdef SFAE_VERTEX_COLORS\n"
    "    vec3 ambientColor = ambientIntensity * vertexColorVSOutput.rgb;\n"
    "    vec3 diffuseColor = diffuseIntensity * vertexColorVSOutput.rgb;\n"
    "    float opacity = opacityUniform * vertexColorVSOutput.a;\n"
    "#else\n"
    "    vec3 ambientColor = ambientIntensity * ambientColorUniform;\n"
    "    vec3 diffuseColor = diffuseIntensity * diffuseColorUniform;\n"
    "    float opacity = opacityUniform;\n"
    "#endif\n"
    "    vec3 specularColor = specularIntensity * specularColorUniform;\n"
    "    sfaeShadeBoth(n, v, ambientColor, diffuseColor, specularColor, specularPowerUniform,\n"
    "      opacity, sfaeFrontColorVSOutput, sfaeBackColorVSOutput);\n"
    "  }\n"
    "#endif\n";

const char* kFragmentDeclarations = "//VTK::Light::Dec\n"
                                    "in vec4 sfaeFrontColorVSOutput;\n"
                                    "in vec4 sfaeBackColorVSOutput;\n";

// After VTK's lighting: its per-fragment result is dropped (and compiled away).
const char* kFragmentWrite =
    "//VTK::Light::Impl\n"
    "#if defined(SFAE_VERTEX_NORMALS) && defined(SFAE_VERTEX_POSITION)\n"
    "  fragOutput0 = gl_FrontFacing ? sfaeFrontColorVSOutput : sfaeBackColorVSOutput;\n"
    "#endif\n";

void markWhatVtkGenerated(vtkShaderProperty* sp)
{
  // Each literal is VTK's own line, present only when the program has that input.
  sp->AddVertexShaderReplacement("in vec3 normalMC;", false,
                                 "in vec3 normalMC;\n#define SFAE_VERTEX_NORMALS\n", false);
  sp->AddVertexShaderReplacement("out vec4 vertexVCVSOutput;", false,
                                 "out vec4 vertexVCVSOutput;\n#define SFAE_VERTEX_POSITION\n",
                                 false);
  sp->AddVertexShaderReplacement("vertexColorVSOutput = scalarColor;", false,
                                 "vertexColorVSOutput = scalarColor;\n#define SFAE_VERTEX_COLORS\n",
                                 false);
  sp->AddFragmentShaderReplacement("in vec3 normalVCVSOutput;", false,
                                   "in vec3 normalVCVSOutput;\n#define SFAE_VERTEX_NORMALS\n",
                                   false);
  sp->AddFragmentShaderReplacement("in vec4 vertexVCVSOutput;", false,
                                   "in vec4 vertexVCVSOutput;\n#define SFAE_VERTEX_POSITION\n",
                                   false);
}

void addGouraud(vtkShaderProperty* sp, const LightSet& lights)
{
  markWhatVtkGenerated(sp);
  sp->AddVertexShaderReplacement("//VTK::Light::Dec", false, vertexDeclarations(lights), false);
  sp->AddVertexShaderReplacement("//VTK::Light::Impl", false, kVertexLighting, false);
  // VTK replaces the fragment shader's Light::Dec tag, so this one goes in before it does.
  sp->AddFragmentShaderReplacement("//VTK::Light::Dec", true, kFragmentDeclarations, false);
  sp->AddFragmentShaderReplacement("//VTK::Light::Impl", false, kFragmentWrite, false);
}

// VTK's flat interpolation lights each fragment with the triangle's normal (from derivatives of
// the position), but still interpolates the vertex colours and takes the view direction per
// fragment. Flat colour and a flat view position (the triangle's last vertex, OpenGL's
// provoking vertex) make the whole triangle one colour.
void addFlat(vtkShaderProperty* sp)
{
  markWhatVtkGenerated(sp);
  sp->AddVertexShaderReplacement("out vec4 vertexColorVSOutput;", false,
                                 "flat out vec4 vertexColorVSOutput;", false);
  sp->AddFragmentShaderReplacement("in vec4 vertexColorVSOutput;", false,
                                   "flat in vec4 vertexColorVSOutput;", false);
  sp->AddVertexShaderReplacement("//VTK::Light::Dec", false,
                                 "//VTK::Light::Dec\nflat out vec3 sfaeFlatPositionVSOutput;\n",
                                 false);
  sp->AddVertexShaderReplacement("//VTK::Light::Impl", false,
                                 "//VTK::Light::Impl\n"
                                 "#ifdef SFAE_VERTEX_POSITION\n"
                                 "  sfaeFlatPositionVSOutput = vertexVCVSOutput.xyz;\n"
                                 "#endif\n",
                                 false);
  sp->AddFragmentShaderReplacement("//VTK::Light::Dec", true,
                                   "//VTK::Light::Dec\nflat in vec3 sfaeFlatPositionVSOutput;\n",
                                   false);
  // After the colours, before the normal and the lights; the derivatives were taken earlier. The
  // normal's orientation test is unchanged: the provoking vertex lies in the triangle's plane.
  sp->AddFragmentShaderReplacement("//VTK::Edges::Impl", false,
                                   "//VTK::Edges::Impl\n"
                                   "#ifdef SFAE_VERTEX_POSITION\n"
                                   "  vertexVC = vec4(sfaeFlatPositionVSOutput, 1.0);\n"
                                   "#endif\n",
                                   false);
}
} // namespace

void applyShading(vtkActor* actor, ShadingMode mode, vtkLightCollection* lights)
{
  vtkShaderProperty* sp = actor->GetShaderProperty();
  sp->ClearAllShaderReplacements();
  switch (mode)
  {
  case ShadingMode::Gouraud:
    // Interpolated normals upload the point normals the vertex shader lights with.
    actor->GetProperty()->SetInterpolationToGouraud();
    addGouraud(sp, lightSetOf(lights));
    break;
  case ShadingMode::Phong:
    actor->GetProperty()->SetInterpolationToPhong();
    break;
  case ShadingMode::Flat:
    actor->GetProperty()->SetInterpolationToFlat();
    addFlat(sp);
    break;
  }
}

} // namespace sfae
