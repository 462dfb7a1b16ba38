#include "sfaeGltfWriter.h"

#include "sfaeDiagnostics.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace sfae::gltf
{
namespace
{

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

// Builds buffer views and accessors in one buffer, 4-byte aligned.
class Builder
{
public:
  explicit Builder(tinygltf::Model& model) : M(model) { M.buffers.emplace_back(); }

  int view(const void* data, size_t bytes, int target)
  {
    auto& buf = M.buffers[0].data;
    while (buf.size() % 4)
      buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    M.bufferViews.push_back(v);
    return static_cast<int>(M.bufferViews.size()) - 1;
  }

  /// A float accessor of `components` per element (1, 3, 4 or 16), with min/max when asked.
  int floats(const std::vector<float>& data, int components, int target, bool bounds)
  {
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size() * sizeof(float), target);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = data.size() / components;
    a.type = typeOf(components);
    if (bounds) boundsOf(data, components, a);
    return push(a);
  }

  /// A sparse VEC3 float accessor: `count` elements, zero except `values` at `indices`.
  int sparseVec3(size_t count, const std::vector<uint32_t>& indices,
                 const std::vector<float>& values, bool bounds, int indexView)
  {
    tinygltf::Accessor a;
    a.bufferView = -1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = count;
    a.type = TINYGLTF_TYPE_VEC3;
    a.sparse.isSparse = true;
    a.sparse.count = static_cast<int>(indices.size());
    a.sparse.indices.bufferView = indexView;
    a.sparse.indices.byteOffset = 0;
    a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.sparse.values.bufferView = view(values.data(), values.size() * sizeof(float), 0);
    a.sparse.values.byteOffset = 0;
    if (bounds)
    {
      std::vector<float> withZero(values);
      if (indices.size() < count) withZero.insert(withZero.end(), {0.f, 0.f, 0.f});
      boundsOf(withZero, 3, a);
    }
    return push(a);
  }

  int indices(const std::vector<uint32_t>& data)
  {
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size() * sizeof(uint32_t), kElementArrayBuffer);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.count = data.size();
    a.type = TINYGLTF_TYPE_SCALAR;
    return push(a);
  }

  int joints(const std::vector<uint8_t>& data)
  {
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size(), kArrayBuffer);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    a.count = data.size() / 4;
    a.type = TINYGLTF_TYPE_VEC4;
    return push(a);
  }

private:
  static int typeOf(int components)
  {
    switch (components)
    {
    case 1:
      return TINYGLTF_TYPE_SCALAR;
    case 3:
      return TINYGLTF_TYPE_VEC3;
    case 4:
      return TINYGLTF_TYPE_VEC4;
    case 16:
      return TINYGLTF_TYPE_MAT4;
    }
    throw std::logic_error("glTF writer: unsupported element size");
  }
  static void boundsOf(const std::vector<float>& data, int components, tinygltf::Accessor& a)
  {
    a.minValues.assign(components, std::numeric_limits<double>::max());
    a.maxValues.assign(components, std::numeric_limits<double>::lowest());
    for (size_t i = 0; i < data.size(); ++i)
    {
      const int c = static_cast<int>(i % components);
      a.minValues[c] = std::min<double>(a.minValues[c], data[i]);
      a.maxValues[c] = std::max<double>(a.maxValues[c], data[i]);
    }
  }
  int push(const tinygltf::Accessor& a)
  {
    M.accessors.push_back(a);
    return static_cast<int>(M.accessors.size()) - 1;
  }

  tinygltf::Model& M;
};

std::vector<float> scaled(const std::vector<float>& v)
{
  std::vector<float> out(v.size());
  for (size_t i = 0; i < v.size(); ++i)
    out[i] = static_cast<float>(v[i] * kMetresPerUnit);
  return out;
}

std::vector<double> metres(const std::array<double, 3>& p)
{
  return {p[0] * kMetresPerUnit, p[1] * kMetresPerUnit, p[2] * kMetresPerUnit};
}

// Column-major 4x4 translation (glTF's matrix layout).
void pushTranslation(std::vector<float>& out, const std::array<double, 3>& t)
{
  const float m[16] = {1, 0, 0, 0, 0,           1,           0,           0,
                       0, 0, 1, 0, float(t[0]), float(t[1]), float(t[2]), 1};
  out.insert(out.end(), m, m + 16);
}

// Local translation of a body's node under a parent pivoted at `parentPivot`, for the motion
// x -> R x + t of a node whose mesh is stored relative to `pivot`: t + R pivot - parentPivot.
std::array<double, 3> localTranslation(const Pose& pose, const std::array<double, 3>& pivot,
                                       const std::array<double, 3>& parentPivot)
{
  const double x = pose.rotation[0], y = pose.rotation[1], z = pose.rotation[2],
               w = pose.rotation[3];
  // R * pivot with the quaternion (v' = v + 2 w (q x v) + 2 q x (q x v))
  const double v[3] = {pivot[0], pivot[1], pivot[2]};
  const double c1[3] = {y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]};
  const double c2[3] = {y * c1[2] - z * c1[1], z * c1[0] - x * c1[2], x * c1[1] - y * c1[0]};
  std::array<double, 3> out;
  for (int i = 0; i < 3; ++i)
    out[i] = v[i] + 2 * w * c1[i] + 2 * c2[i] + pose.translation[i] - parentPivot[i];
  return out;
}

void addMeshData(Builder& b, tinygltf::Model& model, const Mesh& m, int material)
{
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.material = material;
  const size_t nv = m.modelPoint.size();
  prim.attributes["POSITION"] = b.floats(scaled(m.positions), 3, kArrayBuffer, true);
  prim.attributes["NORMAL"] = b.floats(m.normals, 3, kArrayBuffer, false);
  prim.attributes["COLOR_0"] = b.floats(m.colors, 3, kArrayBuffer, false);
  if (m.skinned)
  {
    std::vector<uint8_t> joints;
    std::vector<float> weights;
    for (const auto& w : m.skinWeights)
    {
      // the joints with a weight first, then unused slots as joint 0 with weight 0 (glTF wants
      // an unused slot to name joint 0)
      int used = 0;
      for (int j = 0; j < 4; ++j)
        if (w[j] > 0)
        {
          joints.push_back(static_cast<uint8_t>(j));
          weights.push_back(w[j]);
          ++used;
        }
      for (; used < 4; ++used)
      {
        joints.push_back(0);
        weights.push_back(0.0f);
      }
    }
    prim.attributes["JOINTS_0"] = b.joints(joints);
    prim.attributes["WEIGHTS_0"] = b.floats(weights, 4, kArrayBuffer, false);
  }
  prim.indices = b.indices(m.triangles);
  tinygltf::Mesh mesh;
  mesh.name = m.name;
  tinygltf::Value::Array names;
  tinygltf::Value::Object references;
  for (const MorphTarget& t : m.targets)
  {
    const int indexView = b.view(t.vertices.data(), t.vertices.size() * sizeof(uint32_t), 0);
    std::map<std::string, int> target;
    target["POSITION"] = b.sparseVec3(nv, t.vertices, scaled(t.dPosition), true, indexView);
    target["NORMAL"] = b.sparseVec3(nv, t.vertices, t.dNormal, false, indexView);
    prim.targets.push_back(target);
    mesh.weights.push_back(0.0);
    names.emplace_back(t.name);
    references[t.name] = tinygltf::Value(t.reference);
  }
  mesh.primitives.push_back(prim);
  if (!m.targets.empty())
  {
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(names);
    extras["sfaeReferenceValues"] = tinygltf::Value(references);
    mesh.extras = tinygltf::Value(extras);
  }
  model.meshes.push_back(mesh);
}

} // namespace

void checkGltfPath(const std::string& path)
{
  const std::string ext = lowercaseExtension(path);
  if (ext != ".glb" && ext != ".gltf")
    throw std::runtime_error(path + ": the glTF file must end in .glb (binary) or .gltf (JSON)");
}

void writeGltf(const std::string& path, const Rig& rig, const Animation* animation)
{
  checkGltfPath(path);
  const bool binary = lowercaseExtension(path) == ".glb";
  if (rig.meshes.empty() || !rig.meshes[0].skinned)
    throw std::logic_error("glTF writer: the rig has no face mesh");

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "SFAE (Simple Facial Animation Engine) sfae export --gltf";
  Builder b(model);

  tinygltf::Material skin;
  skin.name = "sfae_vertex_colour";
  skin.pbrMetallicRoughness.metallicFactor = 0.0;
  skin.pbrMetallicRoughness.roughnessFactor = 0.6;
  // the mouth cavity and the backs of the lids are seen from both sides
  skin.doubleSided = true;
  model.materials.push_back(skin);

  for (const Mesh& m : rig.meshes)
    addMeshData(b, model, m, 0);

  // nodes: 0 face, 1 neck, 2 head, 3 jaw, 4 jaw_neck, 5.. eyeballs
  const int faceNode = 0, neckNode = 1, headNode = 2, jawNode = 3, jawNeckNode = 4;
  model.nodes.resize(5);
  model.nodes[faceNode].name = "face";
  model.nodes[faceNode].mesh = 0;
  model.nodes[faceNode].skin = 0;
  model.nodes[neckNode].name = "neck";
  model.nodes[neckNode].children = {headNode, jawNeckNode};
  model.nodes[headNode].name = "head";
  model.nodes[headNode].translation = metres(rig.headPivot);
  model.nodes[headNode].children = {jawNode};
  model.nodes[jawNode].name = "jaw";
  model.nodes[jawNode].translation =
      metres({rig.jaw.pivot[0] - rig.headPivot[0], rig.jaw.pivot[1] - rig.headPivot[1],
              rig.jaw.pivot[2] - rig.headPivot[2]});
  model.nodes[jawNeckNode].name = "jaw_neck";
  model.nodes[jawNeckNode].translation = metres(rig.jaw.pivot);
  std::vector<int> meshNode(rig.meshes.size(), faceNode);
  for (size_t k = 1; k < rig.meshes.size(); ++k)
  {
    const Mesh& m = rig.meshes[k];
    const RigidBody& eye = rig.eyes.at(m.eye);
    tinygltf::Node node;
    node.name = m.name;
    node.mesh = static_cast<int>(k);
    node.translation = metres({eye.pivot[0] - rig.headPivot[0], eye.pivot[1] - rig.headPivot[1],
                               eye.pivot[2] - rig.headPivot[2]});
    model.nodes.push_back(node);
    meshNode[k] = static_cast<int>(model.nodes.size()) - 1;
    model.nodes[headNode].children.push_back(meshNode[k]);
  }

  tinygltf::Skin skeleton;
  skeleton.name = "sfae_face";
  skeleton.joints = {neckNode, headNode, jawNode, jawNeckNode};
  skeleton.skeleton = neckNode;
  std::vector<float> ibm;
  pushTranslation(ibm, {0, 0, 0});
  pushTranslation(ibm, {-rig.headPivot[0] * kMetresPerUnit, -rig.headPivot[1] * kMetresPerUnit,
                        -rig.headPivot[2] * kMetresPerUnit});
  pushTranslation(ibm, {-rig.jaw.pivot[0] * kMetresPerUnit, -rig.jaw.pivot[1] * kMetresPerUnit,
                        -rig.jaw.pivot[2] * kMetresPerUnit});
  pushTranslation(ibm, {-rig.jaw.pivot[0] * kMetresPerUnit, -rig.jaw.pivot[1] * kMetresPerUnit,
                        -rig.jaw.pivot[2] * kMetresPerUnit});
  skeleton.inverseBindMatrices = b.floats(ibm, 16, 0, false);
  model.skins.push_back(skeleton);

  tinygltf::Scene scene;
  scene.name = "SFAE face";
  scene.nodes = {faceNode, neckNode};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  if (animation && !animation->frames.empty())
  {
    const auto& frames = animation->frames;
    tinygltf::Animation anim;
    anim.name = animation->name.empty() ? "fap" : animation->name;
    std::vector<float> times;
    for (const FrameSample& s : frames)
      times.push_back(static_cast<float>(s.time));
    const int input = b.floats(times, 1, 0, true);
    auto channel = [&](int node, const char* path, const std::vector<float>& values, int comps)
    {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = b.floats(values, comps, 0, false);
      sampler.interpolation = "STEP"; // a frame holds until the next one
      anim.samplers.push_back(sampler);
      tinygltf::AnimationChannel ch;
      ch.sampler = static_cast<int>(anim.samplers.size()) - 1;
      ch.target_node = node;
      ch.target_path = path;
      anim.channels.push_back(ch);
    };
    for (size_t k = 0; k < rig.meshes.size(); ++k)
    {
      if (rig.meshes[k].targets.empty()) continue;
      std::vector<float> w;
      for (const FrameSample& s : frames)
        w.insert(w.end(), s.weights[k].begin(), s.weights[k].end());
      channel(meshNode[k], "weights", w, 1);
    }
    std::vector<float> head, jawR, jawT, jawNeckT;
    for (const FrameSample& s : frames)
    {
      head.insert(head.end(), s.head.begin(), s.head.end());
      jawR.insert(jawR.end(), s.jaw.rotation.begin(), s.jaw.rotation.end());
      for (double v : localTranslation(s.jaw, rig.jaw.pivot, rig.headPivot))
        jawT.push_back(static_cast<float>(v * kMetresPerUnit));
      for (double v : localTranslation(s.jaw, rig.jaw.pivot, {0, 0, 0}))
        jawNeckT.push_back(static_cast<float>(v * kMetresPerUnit));
    }
    channel(headNode, "rotation", head, 4);
    channel(jawNode, "rotation", jawR, 4);
    channel(jawNode, "translation", jawT, 3);
    channel(jawNeckNode, "rotation", jawR, 4);
    channel(jawNeckNode, "translation", jawNeckT, 3);
    for (size_t k = 1; k < rig.meshes.size(); ++k)
    {
      const int e = rig.meshes[k].eye;
      std::vector<float> r, t;
      for (const FrameSample& s : frames)
      {
        r.insert(r.end(), s.eyes[e].rotation.begin(), s.eyes[e].rotation.end());
        for (double v : localTranslation(s.eyes[e], rig.eyes[e].pivot, rig.headPivot))
          t.push_back(static_cast<float>(v * kMetresPerUnit));
      }
      channel(meshNode[k], "rotation", r, 4);
      channel(meshNode[k], "translation", t, 3);
    }
    model.animations.push_back(anim);
  }

  writeFileAtomically(path,
                      [&](const std::string& tmp)
                      {
                        std::ofstream out(tmp, std::ios::binary);
                        if (!out) throw std::runtime_error(tmp + ": cannot open for writing");
                        tinygltf::TinyGLTF gltf;
                        if (!gltf.WriteGltfSceneToStream(&model, out, !binary, binary))
                          throw std::runtime_error(path + ": tinygltf could not write the model");
                        out.close();
                        if (!out) throw std::runtime_error(path + ": write failed");
                      });
}

} // namespace sfae::gltf
