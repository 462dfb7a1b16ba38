// glTF export: the file read back with tinygltf's loader replays the engine. A morph target at a
// weight gives SFAE's deformed mesh for that FAP and value; the animation (morph weights, joint and
// node transforms, skinning evaluated here as a viewer does) gives SFAE's frames; the command line
// refuses bad input without leaving a file.
#include "cli_runner.h"

#include "sfaeFacePipeline.h"
#include "sfaeFapFile.h"
#include "sfaeGltfRig.h"
#include "sfaeGltfWriter.h"
#include "sfaeMpeg4Tables.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEHeadPoseFilter.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using sfae::gltf::kMetresPerUnit;
using namespace sfae::test;

namespace
{

tinygltf::Model load(const fs::path& path)
{
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = path.extension() == ".glb"
                      ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                      : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  return model;
}

// The elements of a float accessor, dense part and sparse substitutions applied.
std::vector<float> floats(const tinygltf::Model& m, int index)
{
  const tinygltf::Accessor& a = m.accessors.at(index);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const int comps = tinygltf::GetNumComponentsInType(a.type);
  std::vector<float> out(a.count * comps, 0.0f);
  auto bytes = [&](int view, size_t offset)
  {
    const tinygltf::BufferView& v = m.bufferViews.at(view);
    return m.buffers.at(v.buffer).data.data() + v.byteOffset + offset;
  };
  if (a.bufferView >= 0)
  {
    const size_t stride = m.bufferViews[a.bufferView].byteStride
                              ? m.bufferViews[a.bufferView].byteStride
                              : comps * sizeof(float);
    const unsigned char* p = bytes(a.bufferView, a.byteOffset);
    for (size_t i = 0; i < a.count; ++i)
      std::memcpy(&out[i * comps], p + i * stride, comps * sizeof(float));
  }
  if (a.sparse.isSparse)
  {
    EXPECT_EQ(a.sparse.indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    const auto* idx = reinterpret_cast<const uint32_t*>(
        bytes(a.sparse.indices.bufferView, a.sparse.indices.byteOffset));
    const auto* val = reinterpret_cast<const float*>(
        bytes(a.sparse.values.bufferView, a.sparse.values.byteOffset));
    for (int k = 0; k < a.sparse.count; ++k)
      std::memcpy(&out[idx[k] * comps], val + k * comps, comps * sizeof(float));
  }
  return out;
}

int nodeNamed(const tinygltf::Model& m, const std::string& name)
{
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no node " << name;
  return -1;
}

std::vector<std::string> targetNames(const tinygltf::Mesh& mesh)
{
  std::vector<std::string> names;
  const tinygltf::Value& list = mesh.extras.Get("targetNames");
  for (size_t i = 0; i < list.ArrayLen(); ++i)
    names.push_back(list.Get(static_cast<int>(i)).Get<std::string>());
  return names;
}

// Model points of each mesh, in vertex order (the exporter's documented order).
std::vector<std::vector<int64_t>> meshPoints(const sfae::gltf::Rig& rig)
{
  std::vector<std::vector<int64_t>> out;
  for (const auto& m : rig.meshes)
    out.push_back(m.modelPoint);
  return out;
}

std::vector<double> enginePoints(vtkSFAEFapDeformFilter* deform, const sfae::FapFrame* frame,
                                 bool headPose)
{
  if (frame) deform->SetFrame(*frame);
  vtkNew<vtkSFAEHeadPoseFilter> head;
  head->SetInputConnection(deform->GetOutputPort());
  vtkPolyData* out;
  if (headPose)
  {
    head->Update();
    out = head->GetOutput();
  }
  else
  {
    deform->Update();
    out = deform->GetOutput();
  }
  std::vector<double> p(3 * out->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    out->GetPoint(i, &p[3 * i]);
  return p;
}

// A viewer's evaluation of the file at animation key `key` (-1: rest pose with the given
// per-mesh weights): morph, then skin (face) or node transform (eyeballs). Model units (cm).
struct Evaluator
{
  const tinygltf::Model& m;
  std::map<std::pair<int, std::string>, std::vector<float>> tracks; // (node, path) -> outputs

  explicit Evaluator(const tinygltf::Model& model) : m(model)
  {
    for (const auto& anim : m.animations)
      for (const auto& ch : anim.channels)
      {
        const auto& s = anim.samplers.at(ch.sampler);
        EXPECT_EQ(s.interpolation, "STEP");
        tracks[{ch.target_node, ch.target_path}] = floats(m, s.output);
      }
  }

  glm::dmat4 local(int node, int key) const
  {
    const tinygltf::Node& n = m.nodes[node];
    glm::dvec3 t(0);
    glm::dquat r(1, 0, 0, 0);
    if (n.translation.size() == 3) t = {n.translation[0], n.translation[1], n.translation[2]};
    if (n.rotation.size() == 4)
      r = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (key >= 0)
    {
      auto it = tracks.find({node, "translation"});
      if (it != tracks.end())
        t = {it->second[3 * key], it->second[3 * key + 1], it->second[3 * key + 2]};
      it = tracks.find({node, "rotation"});
      if (it != tracks.end())
      {
        const float* q = &it->second[4 * key];
        r = glm::dquat(q[3], q[0], q[1], q[2]);
      }
    }
    return glm::translate(glm::dmat4(1), t) * glm::mat4_cast(r);
  }

  glm::dmat4 world(int node, int key) const
  {
    for (size_t p = 0; p < m.nodes.size(); ++p)
      for (int c : m.nodes[p].children)
        if (c == node) return world(static_cast<int>(p), key) * local(node, key);
    return local(node, key);
  }

  std::vector<float> weights(int node, size_t count, int key) const
  {
    auto it = tracks.find({node, "weights"});
    if (key < 0 || it == tracks.end()) return std::vector<float>(count, 0.0f);
    return std::vector<float>(it->second.begin() + key * count,
                              it->second.begin() + (key + 1) * count);
  }

  /// Vertex positions of mesh node `node` (cm) with morph weights `w`.
  std::vector<glm::dvec3> vertices(int node, const std::vector<float>& w, int key) const
  {
    const tinygltf::Node& n = m.nodes[node];
    const tinygltf::Primitive& prim = m.meshes[n.mesh].primitives[0];
    const std::vector<float> base = floats(m, prim.attributes.at("POSITION"));
    std::vector<double> p(base.begin(), base.end());
    for (size_t t = 0; t < prim.targets.size(); ++t)
    {
      if (w[t] == 0) continue;
      const std::vector<float> d = floats(m, prim.targets[t].at("POSITION"));
      for (size_t i = 0; i < p.size(); ++i)
        p[i] += double(w[t]) * d[i];
    }
    std::vector<glm::dvec3> out(p.size() / 3);
    if (n.skin >= 0)
    {
      const tinygltf::Skin& skin = m.skins[n.skin];
      const std::vector<float> ibm = floats(m, skin.inverseBindMatrices);
      std::vector<glm::dmat4> joint;
      for (size_t j = 0; j < skin.joints.size(); ++j)
      {
        glm::dmat4 inv;
        for (int c = 0; c < 16; ++c)
          inv[c / 4][c % 4] = ibm[16 * j + c];
        joint.push_back(world(skin.joints[j], key) * inv);
      }
      const std::vector<float> weights = floats(m, prim.attributes.at("WEIGHTS_0"));
      const tinygltf::Accessor& ja = m.accessors[prim.attributes.at("JOINTS_0")];
      const tinygltf::BufferView& jv = m.bufferViews[ja.bufferView];
      const unsigned char* joints =
          m.buffers[jv.buffer].data.data() + jv.byteOffset + ja.byteOffset;
      for (size_t i = 0; i < out.size(); ++i)
      {
        glm::dmat4 s(0);
        for (int k = 0; k < 4; ++k)
          s += double(weights[4 * i + k]) * joint.at(joints[4 * i + k]);
        out[i] = glm::dvec3(s * glm::dvec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1));
      }
    }
    else
    {
      const glm::dmat4 w4 = world(node, key);
      for (size_t i = 0; i < out.size(); ++i)
        out[i] = glm::dvec3(w4 * glm::dvec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1));
    }
    for (auto& v : out)
      v /= kMetresPerUnit;
    return out;
  }
};

struct ErrorStats
{
  double max = 0, sumSq = 0;
  size_t n = 0;
  void add(double e)
  {
    max = std::max(max, e);
    sumSq += e * e;
    ++n;
  }
  double rms() const { return n ? std::sqrt(sumSq / n) : 0; }
};

class GltfExport : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Pipeline = new sfae::FacePipeline();
    Rig = new sfae::gltf::Rig(sfae::gltf::buildRig(*Pipeline));
  }
  static void TearDownTestSuite()
  {
    delete Rig;
    delete Pipeline;
  }
  static sfae::FacePipeline* Pipeline;
  static sfae::gltf::Rig* Rig;
};
sfae::FacePipeline* GltfExport::Pipeline = nullptr;
sfae::gltf::Rig* GltfExport::Rig = nullptr;

} // namespace

TEST_F(GltfExport, MorphTargetsAreTheFapsAndReproduceTheEngine)
{
  const fs::path path = scratchDir("gltf") / "targets.glb";
  sfae::gltf::writeGltf(path.string(), *Rig, nullptr);
  const tinygltf::Model m = load(path);
  ASSERT_EQ(m.meshes.size(), Rig->meshes.size());
  const int faceNode = nodeNamed(m, "face");
  ASSERT_GE(faceNode, 0);
  const tinygltf::Mesh& face = m.meshes[m.nodes[faceNode].mesh];
  const std::vector<std::string> names = targetNames(face);
  ASSERT_EQ(names.size(), face.primitives[0].targets.size());
  ASSERT_EQ(face.weights.size(), names.size());

  // which FAPs are targets: every low-level FAP but the jaw, eyeball and head motions
  std::vector<int> faps;
  for (const std::string& n : names)
  {
    const auto number = sfae::fapByName(n);
    ASSERT_TRUE(number.has_value()) << n << " is a FAP name";
    faps.push_back(*number);
    EXPECT_NE(n, "open_jaw");
    EXPECT_NE(n, "head_yaw");
  }
  int translational = 0;
  for (int f : faps)
    translational += sfae::fap(f).kind == sfae::FapKind::Translation;
  EXPECT_GE(translational, 45) << "the eq.-3 FAPs (56 translational less the jaw's)";
  EXPECT_NE(std::find(names.begin(), names.end(), "tongue_roll"), names.end());

  vtkSFAEFapDeformFilter* deform = Pipeline->deformFilter();
  deform->ResetFaps();
  // The targets are each FAP's own field, without the lip contact rule (not linear, not in the
  // rig): compared with the engine likewise.
  deform->LipContactOff();
  Evaluator eval(m);
  const auto points = meshPoints(*Rig);
  // Where the engine is eq. 3 alone (points = neutral + Displacement) it is linear in the value
  // and a target must reproduce it exactly at every weight. Where the collision rules add a
  // correction c (lips against the teeth, lids outside the eyeballs) the target, sampled at the
  // reference value, may be off by at most what those corrections are: |c(w ref)| + |w| |c(ref)|.
  const std::vector<double> rest = enginePoints(deform, nullptr, false);
  auto correction = [&](const std::vector<double>& p)
  {
    vtkDataArray* d = deform->GetOutput()->GetPointData()->GetArray("Displacement");
    double c = 0;
    for (int64_t id : points[0])
    {
      double x[3];
      d->GetTuple(id, x);
      c = std::max(c, std::sqrt(std::pow(p[3 * id] - rest[3 * id] - x[0], 2) +
                                std::pow(p[3 * id + 1] - rest[3 * id + 1] - x[1], 2) +
                                std::pow(p[3 * id + 2] - rest[3 * id + 2] - x[2], 2)));
    }
    return c;
  };
  double worstLinear = 0, worstSampled = 0;
  int linearChecks = 0;
  for (size_t t = 0; t < faps.size(); ++t)
  {
    const sfae::FapInfo& info = sfae::fap(faps[t]);
    const double ref = face.extras.Get("sfaeReferenceValues").Get(names[t]).GetNumberAsDouble();
    if (info.unit == sfae::FapUnit::AU)
      EXPECT_NEAR(ref * sfae::kAngleUnit, std::min(0.2, info.maxValue * sfae::kAngleUnit), 1e-12);
    else
      EXPECT_EQ(ref, std::min(info.maxValue, deform->GetLinearRange(faps[t], +1))) << names[t];
    // Past the linear range of the negative side the engine saturates (anatomical limits).
    const bool contact = false;
    const bool negativeLinear = 0.6 * ref <= deform->GetLinearRange(faps[t], -1);
    deform->ResetFaps();
    deform->SetFap(faps[t], ref);
    const double cRef = correction(enginePoints(deform, nullptr, false));
    std::vector<double> tried = {1.0, 0.37};
    if (info.bidirectional) tried.push_back(-0.6);
    for (double w : tried)
    {
      deform->ResetFaps();
      deform->SetFap(faps[t], w * ref);
      const std::vector<double> engine = enginePoints(deform, nullptr, false);
      const double c = correction(engine);
      std::vector<float> weights(faps.size(), 0.0f);
      weights[t] = static_cast<float>(w);
      const std::vector<glm::dvec3> file = eval.vertices(faceNode, weights, -1);
      ASSERT_EQ(file.size(), points[0].size());
      double e = 0;
      for (size_t i = 0; i < file.size(); ++i)
        e = std::max(e, glm::distance(file[i], glm::make_vec3(&engine[3 * points[0][i]])));
      const bool rigidPart =
          info.kind == sfae::FapKind::Rotation || info.kind == sfae::FapKind::TongueRoll;
      if (w == 1.0)
      {
        EXPECT_LT(e, 2e-5) << names[t] << ": at the reference value the target is the engine's";
      }
      else if (c < 1e-6 && cRef < 1e-6 && !rigidPart && !contact && (w > 0 || negativeLinear))
      {
        EXPECT_LT(e, 2e-5) << names[t] << " at weight " << w << ": eq. 3 is linear";
        worstLinear = std::max(worstLinear, e);
        ++linearChecks;
      }
      else if (w < 0 && !negativeLinear)
      {
        // The engine saturates there (anatomical limit); the file extrapolates linearly.
        continue;
      }
      else
      {
        const double lips = contact ? 0.03 : 0.0;
        const double bound = rigidPart ? 0.05 : c + std::abs(w) * cRef + lips + 2e-5;
        EXPECT_LE(e, bound) << names[t] << " at weight " << w;
        worstSampled = std::max(worstSampled, e);
      }
    }
  }
  EXPECT_GT(linearChecks, 60);
  RecordProperty("worst_linear_target_error_cm", std::to_string(worstLinear));
  std::cout << "glTF morph targets: " << faps.size() << " on the face; " << linearChecks
            << " linear checks, worst " << worstLinear << " cm; worst where a collision rule acts "
            << worstSampled << " cm\n";
  deform->ResetFaps();
}

TEST_F(GltfExport, PupilDilationIsATargetOfItsEyeball)
{
  const fs::path path = scratchDir("gltf") / "eyes.glb";
  sfae::gltf::writeGltf(path.string(), *Rig, nullptr);
  const tinygltf::Model m = load(path);
  for (const char* eye : {"eyeball_l", "eyeball_r"})
  {
    const int node = nodeNamed(m, eye);
    ASSERT_GE(node, 0);
    const auto names = targetNames(m.meshes[m.nodes[node].mesh]);
    ASSERT_EQ(names.size(), 1u) << eye;
    EXPECT_EQ(names[0], std::string(eye) == "eyeball_l" ? "dilate_l_pupil" : "dilate_r_pupil");
    EXPECT_EQ(m.nodes[node].skin, -1) << "an eyeball is a rigid node";
  }
}

TEST_F(GltfExport, AnimationReplaysTheEngineFrames)
{
  vtkSFAEFapDeformFilter* deform = Pipeline->deformFilter();
  // a synthetic sequence: one motion per frame, then all of them together
  sfae::FapSequence synthetic;
  {
    const std::vector<std::map<std::string, double>> poses = {
        {{"open_jaw", 500}},
        {{"thrust_jaw", 200}, {"shift_jaw", -150}},
        {{"head_yaw", 20000}},
        {{"head_pitch", -15000}, {"head_roll", 8000}},
        {{"yaw_l_eyeball", 15000}, {"pitch_r_eyeball", -10000}, {"thrust_l_eyeball", 100}},
        {{"yaw_l_eyeball", 30000}},
        {{"raise_l_i_eyebrow", 200}, {"stretch_r_cornerlip", 200}},
        {{"open_jaw", 400}, {"lower_b_midlip", 300}, {"head_yaw", -10000}},
    };
    for (size_t k = 0; k < poses.size(); ++k)
    {
      sfae::FapFrame f;
      f.frameNumber = static_cast<int>(k);
      for (const auto& [name, v] : poses[k])
        f.set(*sfae::fapByName(name), v);
      synthetic.frames.push_back(f);
    }
  }
  for (const char* file : {"synthetic", "talk.fap", "look_around.fap"})
  {
    const fs::path fap = fs::path(SFAE_TEST_DATA) / ".." / ".." / "examples" / "fap" / file;
    const sfae::FapSequence seq =
        std::string(file) == "synthetic" ? synthetic : sfae::readFapFile(fap.string()).sequence;
    const sfae::gltf::Animation anim = sfae::gltf::sampleAnimation(*Pipeline, *Rig, seq, file);
    ASSERT_EQ(anim.frames.size(), seq.size());
    const fs::path path = scratchDir("gltf") / (std::string(file) + ".glb");
    sfae::gltf::writeGltf(path.string(), *Rig, &anim);
    const tinygltf::Model m = load(path);
    ASSERT_EQ(m.animations.size(), 1u);
    const std::vector<float> times = floats(m, m.animations[0].samplers[0].input);
    ASSERT_EQ(times.size(), seq.size());
    EXPECT_NEAR(times.back(), seq.timeOf(seq.size() - 1), 1e-5);

    Evaluator eval(m);
    const auto points = meshPoints(*Rig);
    ErrorStats all, rigid;
    const std::vector<float> jaw = deform->GetJawWeights();
    // the lids: the engine pushes them out of a thrust eyeball by a rule no target holds
    std::vector<bool> lid(jaw.size(), false);
    {
      vtkPolyData* neutral = Pipeline->neutral();
      vtkDataArray* area = neutral->GetPointData()->GetArray("SpecificArea");
      auto* areaNames = vtkStringArray::SafeDownCast(
          neutral->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
      ASSERT_TRUE(area && areaNames);
      for (size_t i = 0; i < lid.size(); ++i)
      {
        const int a = static_cast<int>(area->GetComponent(static_cast<vtkIdType>(i), 0));
        lid[i] = a >= 0 && areaNames->GetValue(a).find("lid") != std::string::npos;
      }
    }
    ErrorStats lids;
    auto headWeight = [&](size_t v)
    { return Rig->meshes[0].skinWeights[v][1] + Rig->meshes[0].skinWeights[v][2]; };
    for (size_t k = 0; k < seq.size(); k += std::max<size_t>(1, seq.size() / 12))
    {
      ErrorStats frame;
      deform->ResetFaps();
      const std::vector<double> engine = enginePoints(deform, &seq.frames[k], true);
      for (size_t mesh = 0; mesh < Rig->meshes.size(); ++mesh)
      {
        const int node = nodeNamed(m, Rig->meshes[mesh].name);
        const auto verts = eval.vertices(
            node, eval.weights(node, Rig->meshes[mesh].targets.size(), static_cast<int>(k)),
            static_cast<int>(k));
        for (size_t i = 0; i < verts.size(); ++i)
        {
          const int64_t id = points[mesh][i];
          const double e = glm::distance(verts[i], glm::make_vec3(&engine[3 * id]));
          all.add(e);
          frame.add(e);
          // where skinning and SFAE's angle blend agree: rigid parts and weights 0 or 1
          const bool blended = mesh == 0 && ((jaw[id] > 1e-6 && jaw[id] < 0.999) ||
                                             (headWeight(i) > 1e-6 && headWeight(i) < 0.999));
          if (lid[id])
            lids.add(e);
          else if (!blended)
            rigid.add(e);
        }
      }
      if (std::getenv("SFAE_GLTF_DEBUG"))
        std::cout << "  frame " << k << ": max " << frame.max << " rms " << frame.rms() << "\n";
    }
    std::cout << file << ": glTF vs engine over " << all.n << " vertex samples: max " << all.max
              << " cm, rms " << all.rms() << " cm; outside the blend zones max " << rigid.max
              << " cm, on the lids max " << lids.max << " cm\n";
    // Large lip values are a flow of eq.-3 steps in the engine (influence.json "flow"), which a
    // sum of morph targets approximates (0.12 cm measured on talk.fap's open vowels), and the
    // engine mends folds (rigid.json "relaxation"), which no morph target holds: 0.22 cm
    // measured on the synthetic frames.
    EXPECT_LT(rigid.max, 0.25) << file << ": outside the lids and the blend zones";
    EXPECT_LT(all.rms(), 0.03) << file;
    // Blend zones (skinning blends matrices, SFAE angles) and the lids a thrust eyeball pushes
    // away, which the file does not carry (examples/docs/gltf.md): 0.61 cm measured.
    EXPECT_LT(all.max, 0.7) << file;
  }
  deform->ResetFaps();
}

TEST(GltfExportCli, WritesValidBinaryAndRefusesBadInput)
{
  const fs::path dir = scratchDir("gltf_cli");
  const fs::path good = dir / "smile.glb";
  const fs::path fap = fs::path(SFAE_TEST_DATA) / ".." / ".." / "examples" / "fap" / "smile.fap";
  CliRun run =
      runSfae("export --gltf " + shellQuote(good.string()) + " --fap " + shellQuote(fap.string()));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("morph targets"), std::string::npos) << run.out;
  const tinygltf::Model m = load(good);
  EXPECT_EQ(m.animations.size(), 1u);
  EXPECT_EQ(m.skins.size(), 1u);

  const fs::path bad = dir / "bad.glb";
  run = runSfae("export --gltf " + shellQuote(bad.string()) + " --fap " +
                shellQuote((fs::path(SFAE_TEST_DATA) / "bad_value_text.fap").string()));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("bad_value_text.fap:"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(bad)) << "no partial output";

  run = runSfae("export --gltf " + shellQuote((dir / "face.obj").string()));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(".glb"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "face.obj"));
}

// The decoding options reach the animation: --unmasked hold keeps the jaw of frame 0 open in
// frame 1 and the viseme of frame 2 playing in frame 3 (unmasked_hold.fap); --interpolate-lr
// gives the right lip corner the left one's weight, --interpolate-lips the outer corner the inner
// one's (interpolation.fap).
TEST(GltfExportCli, DecodingOptionsReachTheAnimation)
{
  const fs::path dir = scratchDir("gltf_options");
  auto exportWith = [&](const std::string& fixture, const std::string& options)
  {
    const fs::path out = dir / (fixture + std::to_string(options.size()) + ".glb");
    const CliRun r =
        runSfae("export --gltf " + shellQuote(out.string()) + " --fap " +
                shellQuote(std::string(SFAE_TEST_DATA) + "/" + fixture) + " " + options);
    EXPECT_EQ(r.status, 0) << r.err;
    return load(out);
  };
  auto jawAngle = [](const tinygltf::Model& m, int key)
  {
    const Evaluator eval(m);
    const glm::dmat4 l = eval.local(nodeNamed(m, "jaw"), key);
    return std::acos(std::clamp((l[0][0] + l[1][1] + l[2][2] - 1) / 2, -1.0, 1.0));
  };
  auto faceWeights = [](const tinygltf::Model& m, int key)
  {
    const int node = nodeNamed(m, "face");
    const size_t count = targetNames(m.meshes[m.nodes[node].mesh]).size();
    return Evaluator(m).weights(node, count, key);
  };
  auto anyWeight = [](const std::vector<float>& w)
  { return std::any_of(w.begin(), w.end(), [](float x) { return x != 0; }); };

  const tinygltf::Model zero = exportWith("unmasked_hold.fap", "");
  const tinygltf::Model hold = exportWith("unmasked_hold.fap", "--unmasked hold");
  EXPECT_GT(jawAngle(zero, 0), 1e-3) << "frame 0 sends open_jaw 100";
  EXPECT_LT(jawAngle(zero, 1), 1e-6) << "zero: frame 1 does not send it, the jaw closes";
  EXPECT_NEAR(jawAngle(hold, 1), jawAngle(hold, 0), 1e-6) << "hold: the jaw stays open";
  EXPECT_FALSE(anyWeight(faceWeights(zero, 3))) << "zero: frame 3 sends nothing, neutral";
  EXPECT_TRUE(anyWeight(faceWeights(hold, 3))) << "hold: the viseme of frame 2 goes on";
  EXPECT_EQ(faceWeights(hold, 3), faceWeights(hold, 2));

  const tinygltf::Model plain = exportWith("interpolation.fap", "");
  const tinygltf::Model lr = exportWith("interpolation.fap", "--interpolate-lr");
  const std::vector<std::string> names =
      targetNames(plain.meshes[plain.nodes[nodeNamed(plain, "face")].mesh]);
  auto index = [&](const char* name)
  { return size_t(std::find(names.begin(), names.end(), name) - names.begin()); };
  const size_t left = index("raise_l_cornerlip"), right = index("raise_r_cornerlip");
  ASSERT_LT(right, names.size());
  EXPECT_GT(faceWeights(plain, 0)[left], 0.0f);
  EXPECT_EQ(faceWeights(plain, 0)[right], 0.0f) << "only the left corner is sent";
  EXPECT_EQ(faceWeights(lr, 0)[right], faceWeights(lr, 0)[left]) << "filled in from the left";
  const tinygltf::Model lips = exportWith("interpolation.fap", "--interpolate-lips");
  const size_t outer = index("raise_l_cornerlip_o");
  ASSERT_LT(outer, names.size());
  EXPECT_EQ(faceWeights(plain, 0)[outer], 0.0f) << "only the inner corner is sent";
  // Filled in from 12; the weights are the amplitudes the engine applied, where the inner and
  // outer corners' areas of influence overlap (solved so both corners are exact), not the
  // values themselves.
  EXPECT_GT(faceWeights(lips, 0)[outer], 0.0f) << "filled in from 12";
  EXPECT_NE(faceWeights(lips, 0)[left], faceWeights(plain, 0)[left]) << "the overlap is solved";
}
