// vtkSFAEEffectFilter, the skeleton of the effect filters, and the rules every filter that reads
// calibration follows: when a calibration file is read again (its name, its modification time on
// disk, ReloadCalibration()), and what a failure leaves (an empty output, an error naming the
// file and line or the missing array, and a later good file that recovers). The skeleton is
// probed with a filter of its own (ProbeEffect); the rules are then checked on the real ones.
#include "test_fx_model.h"

#include "sfaeDataPath.h"
#include "sfaeJsonDocument.h"
#include "sfaeVtkMessages.h"
#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEEffectFilter.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEWrinkleFilter.h"

#include <vtkExecutive.h>
#include <vtkObjectFactory.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace
{
using namespace fxtest;

// The smallest effect filter: its calibration {"offset": x} moves every point by x along +x
// (plus FAP 3 / 1000, so a frame shows too). It needs SpecificArea and FAPU, has nothing to do
// without Displacement, and can be told to fail in Precompute() or Execute().
class ProbeEffect : public vtkSFAEEffectFilter
{
public:
  static ProbeEffect* New();
  vtkTypeMacro(ProbeEffect, vtkSFAEEffectFilter);

  int Reads = 0;
  bool FailPrecompute = false, FailExecute = false;

protected:
  ProbeEffect() : vtkSFAEEffectFilter("probe-default.json")
  {
    this->RequirePointArray("SpecificArea");
    this->RequireFieldArray("FAPU");
    this->PassThroughWithout("Displacement", 3);
  }
  void ReadCalibration(const std::string& file) override
  {
    const auto json = sfae::JsonDocument::load(file);
    this->Offset = json->root()["offset"].number(-10.0, 10.0);
    ++this->Reads;
  }
  int Precompute(vtkPolyData*) override
  {
    if (!this->FailPrecompute) return 1;
    vtkErrorMacro(<< "the probe refuses the model");
    return 0;
  }
  int Execute(vtkPolyData* input, const double* faps, vtkPolyData* output) override
  {
    vtkNew<vtkPoints> points;
    points->DeepCopy(input->GetPoints());
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      p[0] += this->Offset + faps[2] / 1000;
      points->SetPoint(i, p);
    }
    // Written before the failure on purpose: what a failed update leaves is the base's rule.
    output->SetPoints(points);
    if (!this->FailExecute) return 1;
    vtkErrorMacro(<< "the probe refuses the frame");
    return 0;
  }

private:
  double Offset = 0;
};
vtkStandardNewMacro(ProbeEffect);

std::string probeCalibration(double offset)
{
  std::ostringstream s;
  s << "{\n  \"offset\": " << offset << "\n}\n";
  return s.str();
}

// Rewrites `path` and moves its modification time a second past the one it had: a file
// system's clock is coarse (milliseconds), and two writes in a row may carry the same time.
void rewrite(const std::string& path, const std::string& text)
{
  const auto before = std::filesystem::last_write_time(path);
  std::ofstream(path) << text;
  std::filesystem::last_write_time(path, before + std::chrono::seconds(1));
}

// Rewrites `path` keeping the modification time it had, so only ReloadCalibration() can tell.
void rewriteKeepingTime(const std::string& path, const std::string& text)
{
  const auto before = std::filesystem::last_write_time(path);
  std::ofstream(path) << text;
  std::filesystem::last_write_time(path, before);
}

// One update with VTK's errors recorded: whether it succeeded, and the first error.
struct Update
{
  bool ok = false;
  std::string error;
};
Update update(vtkAlgorithm* filter)
{
  sfae::VtkErrorCapture errors;
  Update u;
  u.ok = filter->GetExecutive()->Update() != 0;
  u.error = errors.firstError();
  return u;
}

bool isEmpty(vtkPolyData* pd)
{
  return pd->GetNumberOfPoints() == 0 && pd->GetNumberOfCells() == 0 &&
         pd->GetPointData()->GetNumberOfArrays() == 0 &&
         pd->GetFieldData()->GetNumberOfArrays() == 0;
}

double firstX(vtkPolyData* pd)
{
  return pd->GetPoint(0)[0];
}

struct Probe
{
  vtkSmartPointer<ProbeEffect> filter = vtkSmartPointer<ProbeEffect>::New();
  vtkSmartPointer<vtkPolyData> model = makeModel();
  std::string file;
  explicit Probe(const std::string& name, double offset = 1)
  {
    file = writeTemp(name, probeCalibration(offset));
    filter->SetCalibrationFile(file.c_str());
    filter->SetInputData(model);
  }
  /// How far the first point moved.
  double moved() const { return firstX(filter->GetOutput()) - firstX(model); }
};

} // namespace

TEST(EffectFilter, IsAnAbstractVtkAlgorithmWhoseSubclassesShareIt)
{
  vtkNew<vtkSFAEFurrowFilter> furrow;
  vtkNew<vtkSFAEWrinkleFilter> wrinkle;
  vtkNew<vtkSFAEAuxiliaryDeformFilter> aux;
  for (vtkSFAEEffectFilter* f :
       std::initializer_list<vtkSFAEEffectFilter*>{furrow.Get(), wrinkle.Get(), aux.Get()})
  {
    EXPECT_TRUE(f->IsA("vtkSFAEEffectFilter")) << f->GetClassName();
    EXPECT_TRUE(f->IsA("vtkPolyDataAlgorithm")) << f->GetClassName();
    EXPECT_EQ(f->GetPrecomputeCount(), 0);
  }
  EXPECT_EQ(std::string(furrow->GetCalibrationFile()), sfae::dataFile("furrows.json"));
  EXPECT_EQ(std::string(wrinkle->GetCalibrationFile()), sfae::dataFile("wrinkles.json"));
  EXPECT_EQ(std::string(aux->GetCalibrationFile()), sfae::dataFile("auxiliary.json"));
}

TEST(EffectFilter, WithoutFapValuesOrADeclaredArrayTheInputPassesThrough)
{
  Probe probe("probe_pass.json");
  // Neither case reads the calibration: a bad file is no error there.
  std::ofstream(probe.file) << "not json";

  auto noFaps = frameOf(probe.model);
  noFaps->GetFieldData()->RemoveArray("FAPValues");
  probe.filter->SetInputData(noFaps);
  Update u = update(probe.filter);
  EXPECT_TRUE(u.ok) << u.error;
  EXPECT_EQ(probe.filter->GetOutput()->GetPoints(), noFaps->GetPoints()) << "shared, not copied";
  EXPECT_NE(probe.filter->GetOutput()->GetPointData()->GetArray("SpecificArea"), nullptr);

  auto noDisplacement = frameOf(probe.model);
  noDisplacement->GetPointData()->RemoveArray("Displacement");
  probe.filter->SetInputData(noDisplacement);
  u = update(probe.filter);
  EXPECT_TRUE(u.ok) << u.error;
  EXPECT_EQ(probe.filter->GetOutput()->GetPoints(), noDisplacement->GetPoints());
  EXPECT_NE(probe.filter->GetOutput()->GetFieldData()->GetArray("FAPValues"), nullptr);
  EXPECT_EQ(probe.filter->Reads, 0);
  EXPECT_EQ(probe.filter->GetPrecomputeCount(), 0);
}

TEST(EffectFilter, AMissingRequiredArrayIsAnErrorNamingItWithAnEmptyOutput)
{
  Probe probe("probe_missing.json");
  auto noAreas = frameOf(probe.model);
  noAreas->GetPointData()->RemoveArray("SpecificArea");
  probe.filter->SetInputData(noAreas);
  Update u = update(probe.filter);
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(isEmpty(probe.filter->GetOutput()));
  EXPECT_NE(u.error.find("point array SpecificArea"), std::string::npos) << u.error;

  // A FAPU array whose distances are not valid counts as missing.
  auto badFapu = frameOf(probe.model);
  vtkNew<vtkDoubleArray> zeros;
  zeros->SetName("FAPU");
  for (int k = 0; k < 5; ++k)
    zeros->InsertNextValue(0.0);
  badFapu->GetFieldData()->AddArray(zeros);
  probe.filter->SetInputData(badFapu);
  u = update(probe.filter);
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(isEmpty(probe.filter->GetOutput()));
  EXPECT_NE(u.error.find("field array FAPU"), std::string::npos) << u.error;

  // The model mended: the same filter works.
  probe.filter->SetInputData(probe.model);
  u = update(probe.filter);
  EXPECT_TRUE(u.ok) << u.error;
  EXPECT_NEAR(probe.moved(), 1.0, 1e-5);
}

TEST(EffectFilter, AFailedPrecomputeOrFrameLeavesNothingAndIsTriedAgain)
{
  Probe probe("probe_fail.json");
  probe.filter->FailPrecompute = true;
  Update u = update(probe.filter);
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(isEmpty(probe.filter->GetOutput()));
  EXPECT_NE(u.error.find("refuses the model"), std::string::npos) << u.error;
  EXPECT_EQ(probe.filter->GetPrecomputeCount(), 0);

  probe.filter->FailPrecompute = false;
  probe.filter->FailExecute = true;
  probe.filter->Modified();
  u = update(probe.filter);
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(isEmpty(probe.filter->GetOutput())) << "the points Execute() set are gone";
  EXPECT_NE(u.error.find("refuses the frame"), std::string::npos) << u.error;
  EXPECT_EQ(probe.filter->GetPrecomputeCount(), 1);

  probe.filter->FailExecute = false;
  probe.filter->Modified();
  u = update(probe.filter);
  EXPECT_TRUE(u.ok) << u.error;
  EXPECT_NEAR(probe.moved(), 1.0, 1e-5);
  EXPECT_EQ(probe.filter->GetPrecomputeCount(), 1) << "the model did not change";
}

TEST(EffectFilter, PrecomputesOncePerModelAndCalibration)
{
  Probe probe("probe_count.json");
  for (double fap : {0.0, 100.0, 200.0})
  {
    auto frame = frameOf(probe.model);
    setFap(frame, 3, fap);
    probe.filter->SetInputData(frame);
    ASSERT_TRUE(update(probe.filter).ok);
    EXPECT_NEAR(firstX(probe.filter->GetOutput()) - firstX(frame), 1.0 + fap / 1000, 1e-6);
  }
  EXPECT_EQ(probe.filter->GetPrecomputeCount(), 1) << "frames of one model";
  EXPECT_EQ(probe.filter->Reads, 1);

  probe.filter->SetInputData(makeModel()); // another model: new cells and areas
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_EQ(probe.filter->GetPrecomputeCount(), 2);

  probe.filter->ReloadCalibration(); // a calibration read again is a new one
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_EQ(probe.filter->Reads, 2);
  EXPECT_EQ(probe.filter->GetPrecomputeCount(), 3);
}

TEST(EffectFilter, TheCalibrationIsReadAgainWhenItsNameItsTimeOrReloadSaysSo)
{
  Probe probe("probe_rule.json", 1);
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_NEAR(probe.moved(), 1.0, 1e-5);

  // Updates that change nothing else do not read the file again.
  probe.filter->Modified();
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_EQ(probe.filter->Reads, 1);

  // Its modification time changed: read again (once the pipeline runs: Modified()).
  rewrite(probe.file, probeCalibration(2));
  probe.filter->Modified();
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_NEAR(probe.moved(), 2.0, 1e-5);
  EXPECT_EQ(probe.filter->Reads, 2);

  // New text under the old time: not seen, until ReloadCalibration().
  rewriteKeepingTime(probe.file, probeCalibration(3));
  probe.filter->Modified();
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_NEAR(probe.moved(), 2.0, 1e-5);
  probe.filter->ReloadCalibration();
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_NEAR(probe.moved(), 3.0, 1e-5);

  // Another name: read (SetCalibrationFile modifies the filter).
  probe.filter->SetCalibrationFile(writeTemp("probe_rule_other.json", probeCalibration(4)).c_str());
  ASSERT_TRUE(update(probe.filter).ok);
  EXPECT_NEAR(probe.moved(), 4.0, 1e-5);
  EXPECT_EQ(probe.filter->Reads, 4);
}

TEST(EffectFilter, ABadFileIsAnErrorWithItsLineAndAGoodOneRecovers)
{
  Probe probe("probe_bad.json", 1);
  ASSERT_TRUE(update(probe.filter).ok);
  rewrite(probe.file, "{\n  \"offset\": \"far\"\n}\n");
  probe.filter->Modified();
  Update u = update(probe.filter);
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(isEmpty(probe.filter->GetOutput())) << "not the last good frame";
  EXPECT_NE(u.error.find(probe.file + ":2"), std::string::npos) << u.error;
  EXPECT_NE(u.error.find("offset"), std::string::npos) << u.error;

  // Still bad on the next update (a failed read is tried again, and fails again).
  probe.filter->Modified();
  EXPECT_FALSE(update(probe.filter).ok);

  rewrite(probe.file, probeCalibration(5));
  probe.filter->Modified();
  u = update(probe.filter);
  EXPECT_TRUE(u.ok) << u.error;
  EXPECT_NEAR(probe.moved(), 5.0, 1e-5);
}

TEST(EffectFilter, AnEmptyNameMeansTheDefaultFile)
{
  vtkNew<vtkSFAEFurrowFilter> furrow;
  furrow->SetCalibrationFile("");
  std::ostringstream os;
  furrow->Print(os);
  EXPECT_NE(os.str().find("CalibrationFile: (default) " + sfae::dataFile("furrows.json")),
            std::string::npos)
      << os.str();
  auto frame = frameOf(makeModel());
  applySmile(frame, 0.4, 60);
  furrow->SetInputData(frame);
  const Update u = update(furrow);
  EXPECT_TRUE(u.ok) << u.error;
  EXPECT_NE(furrow->GetOutput()->GetPointData()->GetArray("FurrowBulge"), nullptr);
}

// The same rules on the three effect filters: each with a calibration of one parameter `k` and a
// frame that its parameter shows in.
namespace
{
struct EffectCase
{
  std::string name;
  std::function<vtkSmartPointer<vtkSFAEEffectFilter>()> make;
  std::function<std::string(double k)> calibration;
  std::function<void(vtkPolyData*)> pose;
};

std::vector<EffectCase> effectCases()
{
  std::vector<EffectCase> cases;
  cases.push_back(
      {"auxiliary", [] { return vtkSmartPointer<vtkSFAEAuxiliaryDeformFilter>::New(); },
       [](double k)
       {
         const auto model = makeModel();
         double c[3];
         model->GetPoint(vertexNear(4.0, -2.0), c);
         std::ostringstream s;
         s.precision(9);
         s << "{\"format\": \"sfae-auxiliary\", \"deformations\": [{\n"
           << "  \"name\": \"test\", \"region\": {\"centre\": [" << c[0] << ", " << c[1] << ", "
           << c[2] << "], \"radii\": [2, 2, 2], \"areas\": {\"cheek_l\": 0.5}},\n"
           << "  \"direction\": [0, 1, 0], \"intensity\": {\"terms\": [{\"fap\": 12}]},\n"
           << "  \"unit\": \"MNS\", \"scale\": " << k << "}]}\n";
         return s.str();
       },
       [](vtkPolyData* frame) { setFap(frame, 12, 100); }});
  cases.push_back({"furrow", [] { return vtkSmartPointer<vtkSFAEFurrowFilter>::New(); },
                   [](double k)
                   {
                     std::ostringstream s;
                     s << "{\"format\": \"sfae-furrows\", \"furrows\": [{\n"
                       << "  \"name\": \"test_l\", \"inner_area\": \"nasolabial_inner_l\",\n"
                       << "  \"outer_area\": \"nasolabial_outer_l\", \"bulge_areas\": "
                          "{\"nasolabial_outer_l\": 1.0},\n"
                       << "  \"feature_point\": \"8.3\", \"radius\": 4.0, \"K1\": " << k
                       << ", \"K2\": 0.5,\n"
                       << "  \"drive\": {\"terms\": [{\"fap\": 12}], \"full\": 50}}]}\n";
                     return s.str();
                   },
                   [](vtkPolyData* frame) { applySmile(frame, 0.4, 60); }});
  cases.push_back({"wrinkle", [] { return vtkSmartPointer<vtkSFAEWrinkleFilter>::New(); },
                   [](double k)
                   {
                     std::ostringstream s;
                     s << "{\"format\": \"sfae-wrinkles\",\n"
                       << "  \"period_rows\": 4, \"tilt_per_unit\": " << k / 1000
                       << ", \"max_tilt\": 0.5,\n"
                       << "  \"fade_rows_bottom\": 2, \"fade_rows_top\": 3, \"fade_side_u\": 0.3,\n"
                       << "  \"midline_blend_u\": 0.2,\n"
                       << "  \"left\": {\"terms\": [{\"fap\": 31}]}, \"right\": {\"terms\": "
                          "[{\"fap\": 32}]}}\n";
                     return s.str();
                   },
                   [](vtkPolyData* frame)
                   {
                     setFap(frame, 31, 200);
                     setFap(frame, 32, 200);
                   }});
  return cases;
}

// The points and every point array, value for value.
bool sameOutput(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfPoints() == 0) return false;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
    for (int c = 0; c < 3; ++c)
      if (a->GetPoint(i)[c] != b->GetPoint(i)[c]) return false;
  for (int k = 0; k < a->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(k);
    vtkDataArray* y = x ? b->GetPointData()->GetArray(x->GetName()) : nullptr;
    if (!x) continue;
    if (!y || x->GetNumberOfValues() != y->GetNumberOfValues()) return false;
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
      if (x->GetVariantValue(v) != y->GetVariantValue(v)) return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> copyOf(vtkPolyData* pd)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(pd);
  return out;
}

// What a filter that never saw another file makes of `file` on `frame`.
vtkSmartPointer<vtkPolyData> fresh(const EffectCase& c, const std::string& file, vtkPolyData* frame)
{
  auto filter = c.make();
  filter->SetCalibrationFile(file.c_str());
  filter->SetInputData(frame);
  filter->Update();
  return copyOf(filter->GetOutput());
}
} // namespace

TEST(EffectFilters, AnEditedCalibrationIsReadOnTheNextUpdate)
{
  for (const EffectCase& c : effectCases())
  {
    SCOPED_TRACE(c.name);
    auto frame = frameOf(makeModel());
    c.pose(frame);
    const std::string file = writeTemp("edit_" + c.name + ".json", c.calibration(0.8));
    auto filter = c.make();
    filter->SetCalibrationFile(file.c_str());
    filter->SetInputData(frame);
    Update u = update(filter);
    ASSERT_TRUE(u.ok) << u.error;
    const auto before = copyOf(filter->GetOutput());

    rewrite(file, c.calibration(1.6));
    filter->Modified();
    u = update(filter);
    ASSERT_TRUE(u.ok) << u.error;
    EXPECT_FALSE(sameOutput(filter->GetOutput(), before)) << "the edit shows";
    EXPECT_TRUE(sameOutput(filter->GetOutput(), fresh(c, file, frame)))
        << "as a filter that only ever read the new file";
    EXPECT_EQ(filter->GetPrecomputeCount(), 2) << "a new calibration, a new precomputation";
  }
}

TEST(EffectFilters, ABadCalibrationEmptiesTheOutputAndAGoodOneRecovers)
{
  for (const EffectCase& c : effectCases())
  {
    SCOPED_TRACE(c.name);
    auto frame = frameOf(makeModel());
    c.pose(frame);
    const std::string file = writeTemp("bad_" + c.name + ".json", c.calibration(0.8));
    auto filter = c.make();
    filter->SetCalibrationFile(file.c_str());
    filter->SetInputData(frame);
    ASSERT_TRUE(update(filter).ok);

    rewrite(file, "{\n\n  \"format\": }\n");
    filter->Modified();
    Update u = update(filter);
    EXPECT_FALSE(u.ok);
    EXPECT_TRUE(isEmpty(filter->GetOutput()));
    EXPECT_NE(u.error.find(file + ":3"), std::string::npos) << u.error;

    rewrite(file, c.calibration(1.6));
    filter->Modified();
    u = update(filter);
    EXPECT_TRUE(u.ok) << u.error;
    EXPECT_TRUE(sameOutput(filter->GetOutput(), fresh(c, file, frame)));
  }
}

TEST(EffectFilters, AnInputWithoutNormalsIsAnErrorOfTheWrinkles)
{
  auto frame = frameOf(makeModel());
  frame->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkSFAEWrinkleFilter> wrinkle;
  wrinkle->SetInputData(frame);
  const Update u = update(wrinkle);
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(isEmpty(wrinkle->GetOutput()));
  EXPECT_NE(u.error.find("point array Normals"), std::string::npos) << u.error;
  EXPECT_NE(u.error.find("vtkSFAEPointNormals"), std::string::npos) << u.error;
}

// The deformation filter reads four files by the same rule.
TEST(FapDeformCalibration, EditedOnDiskIsReadAgainAndABadFileRecovers)
{
  std::ifstream in(sfae::dataFile("influence.json"));
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "\"brow_l\": 1, \"forehead\": 0.9, \"scalp\": 0.3, \"nose\": 0.3";
  ASSERT_NE(good.find(key), std::string::npos);
  std::string edited = good;
  edited.replace(edited.find(key), key.size(),
                 "\"brow_l\": 1, \"forehead\": 0.4, \"scalp\": 0.3, \"nose\": 0.3");
  std::string bad = good;
  bad.replace(bad.find(key), 11, "\"brow_x\": 1");

  vtkNew<vtkSFAEFaceSource> face;
  face->Update();
  const std::string file = writeTemp("influence_rule.json", good);
  vtkNew<vtkSFAEFapDeformFilter> deform;
  deform->SetCalibrationFile(file.c_str());
  deform->SetInputData(face->GetOutput());
  deform->SetFap(31, 200); // raise_l_i_eyebrow: its forehead weight is the edit
  ASSERT_TRUE(update(deform).ok);
  const auto before = copyOf(deform->GetOutput());

  rewrite(file, edited);
  deform->Modified();
  ASSERT_TRUE(update(deform).ok);
  const auto afterEdit = copyOf(deform->GetOutput());
  EXPECT_FALSE(sameOutput(afterEdit, before)) << "the edit shows";

  rewriteKeepingTime(file, good);
  deform->Modified();
  ASSERT_TRUE(update(deform).ok);
  EXPECT_TRUE(sameOutput(deform->GetOutput(), afterEdit)) << "same name, same time: not read";
  deform->ReloadCalibration();
  ASSERT_TRUE(update(deform).ok);
  EXPECT_TRUE(sameOutput(deform->GetOutput(), before)) << "ReloadCalibration() reads it";

  rewrite(file, bad);
  deform->Modified();
  const Update u = update(deform);
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(isEmpty(deform->GetOutput())) << "not even the input's field data";
  EXPECT_NE(u.error.find(file + ":"), std::string::npos) << u.error;
  EXPECT_NE(u.error.find("brow_x"), std::string::npos) << u.error;

  rewrite(file, good);
  deform->Modified();
  ASSERT_TRUE(update(deform).ok);
  EXPECT_TRUE(sameOutput(deform->GetOutput(), before));
}
