// libFuzzer targets for the data files of data/ (one target per format). CMake compiles this
// source once per format with SFAE_FUZZ_FORMAT set to the format's name ("influence", ...).
//
// Each input is written to a scratch file and handed to the loader the pipeline uses. A loader
// may refuse the input only with sfae::InputError (any other exception reaches main as a message
// naming no file, so the run aborts and the fuzzer reports it); what it accepts must hold only
// finite numbers where the filters compute with them.
#include "fuzz_support.h"

#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeFaceParams.h"
#include "sfaeFxCalibration.h"
#include "sfaeHighLevelFaps.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeRigConfig.h"
#include "sfaeShapeSet.h"
#include "sfaeCoarticulation.h"
#include "sfaeNonVerbal.h"
#include "sfaePhonemeTable.h"
#include "sfaeSpeechModel.h"
#include "sfaeVtkMessages.h"
#include "vtkSFAELatticeSource.h"

#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

#ifndef SFAE_FUZZ_FORMAT
#error "compile with -DSFAE_FUZZ_FORMAT=\"<format>\""
#endif

namespace
{

void expectFinite(double v, const char* what)
{
  if (!std::isfinite(v))
  {
    std::fprintf(stderr, "fuzz_%s: accepted a non-finite %s\n", SFAE_FUZZ_FORMAT, what);
    std::abort();
  }
}

void loadFace(const std::string& path)
{
  const sfae::face::Params p = sfae::face::loadParams(path);
  for (double v :
       {p.colFace, p.colSide, p.colBack, p.rowFace, p.rowNeck, p.rowForehead, p.rowScalp})
  {
    expectFinite(v, "mesh spacing");
    if (!(v > 0)) std::abort();
  }
}

void loadInfluence(const std::string& path)
{
  // The rigid FAPs come from the project's own rigid.json, as in the deformation filter.
  static const std::array<bool, 68> rigid =
      sfae::loadRigConfig(sfae::dataFile("rigid.json")).rigidFaps;
  const sfae::InfluenceConfig cfg = sfae::loadInfluenceConfig(path, rigid);
  for (const auto& [fap, spec] : cfg.faps)
    for (double r : spec.radii)
      expectFinite(r, "ellipsoid radius");
}

void loadRigid(const std::string& path)
{
  const sfae::RigConfig cfg = sfae::loadRigConfig(path);
  for (double v : cfg.jaw.axis)
    expectFinite(v, "jaw axis");
}

void loadHighLevel(const std::string& path, bool visemes)
{
  sfae::HighLevelLibrary lib;
  if (visemes)
    sfae::loadVisemes(path, lib);
  else
    sfae::loadExpressions(path, lib);
  for (const sfae::FapVector& vector : lib.visemes)
    for (double v : vector)
      expectFinite(v, "viseme FAP value");
  for (const sfae::FapVector& vector : lib.expressions)
    for (double v : vector)
      expectFinite(v, "expression FAP value");
}

void loadFurrows(const std::string& path)
{
  for (const auto& f : sfae::fx::loadFurrowCalibration(path).furrows)
  {
    expectFinite(f.K1, "K1");
    expectFinite(f.radius.value, "radius");
  }
}

void loadWrinkles(const std::string& path)
{
  const sfae::fx::WrinkleCalibration w = sfae::fx::loadWrinkleCalibration(path);
  for (const auto& wave : w.waves)
  {
    expectFinite(wave.periodRows, "period");
    expectFinite(wave.phase, "phase");
    expectFinite(wave.weight, "weight");
  }
  expectFinite(w.maxTilt, "maximum tilt");
  for (const auto& patch : w.patches)
  {
    expectFinite(patch.along[0].value, "patch extent");
    expectFinite(patch.along[1].value, "patch extent");
    expectFinite(patch.period.value, "patch period");
    expectFinite(patch.maxTilt, "patch maximum tilt");
    if (patch.from.empty() || patch.to.empty()) std::abort(); // the loader promises both
  }
}

void loadAuxiliary(const std::string& path)
{
  for (const auto& d : sfae::fx::loadAuxiliaryCalibration(path).deformations)
    for (double v : d.direction)
      expectFinite(v, "direction");
}

// The lattice source reports a refused file as a VTK error; as a loader it throws InputError.
void loadLattice(const std::string& path)
{
  vtkNew<vtkSFAELatticeSource> source;
  source->SetParameterFile(path.c_str());
  sfae::VtkErrorCapture errors;
  if (!source->GetExecutive()->Update()) throw sfae::InputError(path, 0, errors.firstError());
  vtkPolyData* out = source->GetOutput();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    for (double v : p)
      expectFinite(v, "lattice point");
  }
}

// A face-control standard's shapes (ARKit's file; FACS's has the same format and loader): every
// shape named, its FAP values finite, a corrective's base another shape that is not one itself.
void checkShapes(const sfae::ShapeSet& set)
{
  for (const sfae::Shape& shape : set.shapes)
  {
    if (shape.name.empty()) std::abort();
    for (double v : shape.faps)
      expectFinite(v, "shape FAP value");
    if (shape.on >= static_cast<int>(set.shapes.size()) ||
        (shape.on >= 0 && set.shapes[shape.on].on >= 0))
      std::abort();
  }
}

// The phoneme tables: every set's lookups of a few symbols (plain, marked, split) stay inside
// the viseme codes and their shares add up to one.
void loadPhonemes(const std::string& path)
{
  using namespace sfae::speech;
  const PhonemeTable t = PhonemeTable::load(path);
  for (PhonemeSet set : {PhonemeSet::Ipa, PhonemeSet::Sampa, PhonemeSet::Rhubarb, PhonemeSet::Viseme})
    for (const char* symbol : {"p", "a", "aI", "a\xcb\x90", "tS", "A", "10", "", "_", "xyz"})
    {
      double share = 0;
      const auto parts = t.lookup(set, symbol);
      for (const PhonemePart& part : parts)
      {
        if (part.cls.viseme < 0 || part.cls.viseme >= sfae::kNumVisemes) std::abort();
        share += part.share;
      }
      if (!parts.empty() && std::abs(share - 1) > 1e-9) std::abort();
    }
}

// The speech model, then a short track through it: every FAP it writes is finite.
void loadSpeech(const std::string& path)
{
  using namespace sfae::speech;
  const SpeechModel m = SpeechModel::load(path);
  static const sfae::HighLevelLibrary lib = []
  {
    sfae::HighLevelLibrary l;
    sfae::loadVisemes(sfae::dataFile("visemes.json"), l);
    return l;
  }();
  std::vector<Segment> segs(3);
  segs[0] = {0.0, 0.1, 1, false, false, Stress::Unknown, true, "b"};
  segs[1] = {0.1, 0.16, 10, true, false, Stress::Primary, false, "a"};
  segs[2] = {0.16, 0.3, 0, false, true, Stress::Unknown, false, ""};
  sfae::FapSequence seq = lipSync(segs, 0.3, m, lib);
  addNonVerbal(seq, segs, m, {});
  for (const sfae::FapFrame& f : seq.frames)
    for (double v : f.value)
      expectFinite(v, "speech FAP value");
}

struct Format
{
  const char* name;
  std::function<void(const std::string&)> load;
};

const Format& format()
{
  static const Format formats[] = {
      {"face", loadFace},
      {"influence", loadInfluence},
      {"rigid", loadRigid},
      {"visemes", [](const std::string& p) { loadHighLevel(p, true); }},
      {"expressions", [](const std::string& p) { loadHighLevel(p, false); }},
      {"furrows", loadFurrows},
      {"wrinkles", loadWrinkles},
      {"auxiliary", loadAuxiliary},
      {"lattice", loadLattice},
      {"arkit", [](const std::string& p)
       { checkShapes(sfae::loadShapeFile(p, sfae::ShapeStandard::Arkit)); }},
      {"oculus_visemes", [](const std::string& p)
       { checkShapes(sfae::loadVisemeSet(p, sfae::dataFile("visemes.json"))); }},
      {"phonemes", loadPhonemes},
      {"speech", loadSpeech},
  };
  for (const Format& f : formats)
    if (std::strcmp(f.name, SFAE_FUZZ_FORMAT) == 0) return f;
  std::fprintf(stderr, "fuzz: unknown format %s\n", SFAE_FUZZ_FORMAT);
  std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const Format& f = format();
  static const std::string path = sfae::fuzz::scratchFile(".json");
  sfae::fuzz::writeInput(path, data, size);
  try
  {
    f.load(path);
  }
  catch (const sfae::InputError&)
  {
  }
  return 0;
}
