#include "vtkSFAEFapSequence.h"

#include "vtkSFAEFapDeformFilter.h"

#include "sfaeFapFile.h"
#include "sfaeFapSequence.h"

#include "vtkObjectFactory.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkSFAEFapSequence);

struct vtkSFAEFapSequence::WarningList
{
  std::vector<std::string> texts;
};

vtkSFAEFapSequence::vtkSFAEFapSequence()
    : Sequence(std::make_unique<sfae::FapSequence>()), Warnings(std::make_unique<WarningList>())
{
}

vtkSFAEFapSequence::~vtkSFAEFapSequence() = default;

void vtkSFAEFapSequence::Fail(const std::string& message) const
{
  this->ErrorMessage = message;
  // vtkErrorMacro fires an ErrorEvent, which needs a non-const object; the sequence itself is
  // not changed.
  auto* self = const_cast<vtkSFAEFapSequence*>(this);
  vtkErrorWithObjectMacro(self, << message);
}

bool vtkSFAEFapSequence::CheckFrame(vtkIdType index, const char* what) const
{
  if (index >= 0 && static_cast<size_t>(index) < this->Sequence->frames.size()) return true;
  this->Fail(std::string(what) + ": frame index " + std::to_string(index) + " is outside 0.." +
             std::to_string(static_cast<long long>(this->Sequence->frames.size()) - 1));
  return false;
}

int vtkSFAEFapSequence::ReadFile(const char* path)
{
  if (!path || !*path)
  {
    this->Fail("ReadFile: no file name");
    return 0;
  }
  sfae::FapReadOptions options;
  options.unmasked = this->UnmaskedPolicy == UnmaskedHold ? sfae::UnmaskedPolicy::Hold
                                                          : sfae::UnmaskedPolicy::Zero;
  options.interpolateLeftRight = this->InterpolateLeftRight;
  options.interpolateInnerOuterLip = this->InterpolateInnerOuterLip;
  try
  {
    sfae::FapReadResult result = sfae::readFapFile(path, options);
    *this->Sequence = std::move(result.sequence);
    this->Warnings->texts.clear();
    for (const sfae::Warning& w : result.warnings)
      this->Warnings->texts.push_back(w.text());
  }
  catch (const std::exception& e)
  {
    this->Fail(e.what());
    return 0;
  }
  this->ErrorMessage.clear();
  this->Modified();
  return 1;
}

int vtkSFAEFapSequence::WriteFile(const char* path)
{
  if (!path || !*path)
  {
    this->Fail("WriteFile: no file name");
    return 0;
  }
  try
  {
    sfae::writeFapFile(path, *this->Sequence);
  }
  catch (const std::exception& e)
  {
    this->Fail(std::string(path) + ": " + e.what());
    return 0;
  }
  this->ErrorMessage.clear();
  return 1;
}

int vtkSFAEFapSequence::GetNumberOfWarnings() const
{
  return static_cast<int>(this->Warnings->texts.size());
}

const char* vtkSFAEFapSequence::GetWarning(int index) const
{
  if (index < 0 || index >= this->GetNumberOfWarnings()) return "";
  return this->Warnings->texts[index].c_str();
}

void vtkSFAEFapSequence::Initialize(const char* name, double fps)
{
  if (!(std::isfinite(fps) && fps > 0))
  {
    this->Fail("Initialize: the frame rate must be a finite number > 0, not " +
               std::to_string(fps));
    return;
  }
  *this->Sequence = sfae::FapSequence{};
  this->Sequence->name = name ? name : "";
  this->Sequence->fps = fps;
  this->Warnings->texts.clear();
  this->Modified();
}

const char* vtkSFAEFapSequence::GetName() const
{
  return this->Sequence->name.c_str();
}

void vtkSFAEFapSequence::SetFps(double fps)
{
  if (!(std::isfinite(fps) && fps > 0))
  {
    this->Fail("SetFps: the frame rate must be a finite number > 0, not " + std::to_string(fps));
    return;
  }
  if (fps == this->Sequence->fps) return;
  this->Sequence->fps = fps;
  this->Modified();
}

double vtkSFAEFapSequence::GetFps() const
{
  return this->Sequence->fps;
}

vtkIdType vtkSFAEFapSequence::GetNumberOfFrames() const
{
  return static_cast<vtkIdType>(this->Sequence->frames.size());
}

double vtkSFAEFapSequence::GetDuration() const
{
  return this->Sequence->duration();
}

double vtkSFAEFapSequence::GetFrameTime(vtkIdType index) const
{
  if (!this->CheckFrame(index, "GetFrameTime")) return 0;
  return this->Sequence->timeOf(static_cast<size_t>(index));
}

int vtkSFAEFapSequence::GetFrameNumber(vtkIdType index) const
{
  if (!this->CheckFrame(index, "GetFrameNumber")) return -1;
  return this->Sequence->frames[index].frameNumber;
}

vtkIdType vtkSFAEFapSequence::GetFrameAtTime(double t) const
{
  if (this->Sequence->empty()) return -1;
  return static_cast<vtkIdType>(this->Sequence->frameAtTime(t));
}

double vtkSFAEFapSequence::GetValue(vtkIdType index, int fap) const
{
  if (!this->CheckFrame(index, "GetValue")) return 0;
  try
  {
    return this->Sequence->value(static_cast<size_t>(index), fap);
  }
  catch (const std::out_of_range& e)
  {
    this->Fail(std::string("GetValue: ") + e.what());
    return 0;
  }
}

bool vtkSFAEFapSequence::IsSent(vtkIdType index, int fap) const
{
  if (!this->CheckFrame(index, "IsSent")) return false;
  if (fap < 1 || fap > sfae::kNumFaps)
  {
    this->Fail("IsSent: FAP " + std::to_string(fap) + " is not one of 1..68");
    return false;
  }
  return this->Sequence->frames[index].mask[fap - 1];
}

bool vtkSFAEFapSequence::IsDefined(vtkIdType index, int fap) const
{
  if (!this->CheckFrame(index, "IsDefined")) return false;
  if (fap < 1 || fap > sfae::kNumFaps)
  {
    this->Fail("IsDefined: FAP " + std::to_string(fap) + " is not one of 1..68");
    return false;
  }
  return this->Sequence->frames[index].defined[fap - 1];
}

void vtkSFAEFapSequence::GetViseme(vtkIdType index, int record[4]) const
{
  record[0] = record[1] = record[2] = record[3] = 0;
  if (!this->CheckFrame(index, "GetViseme")) return;
  const sfae::VisemeRecord& v = this->Sequence->frames[index].viseme;
  record[0] = v.select1, record[1] = v.select2, record[2] = v.blend, record[3] = v.def;
}

void vtkSFAEFapSequence::GetExpression(vtkIdType index, int record[6]) const
{
  for (int i = 0; i < 6; ++i)
    record[i] = 0;
  if (!this->CheckFrame(index, "GetExpression")) return;
  const sfae::ExpressionRecord& e = this->Sequence->frames[index].expression;
  record[0] = e.select1, record[1] = e.intensity1, record[2] = e.select2;
  record[3] = e.intensity2, record[4] = e.initFace, record[5] = e.def;
}

vtkIdType vtkSFAEFapSequence::AddFrame(int frameNumber)
{
  auto& frames = this->Sequence->frames;
  const long long last = frames.empty() ? -1 : frames.back().frameNumber;
  const long long number = frameNumber < 0 ? last + 1 : frameNumber;
  if (number <= last || number > std::numeric_limits<int>::max())
  {
    this->Fail("AddFrame: frame number " + std::to_string(frameNumber) +
               " must be above the last one (" + std::to_string(last) + ")");
    return -1;
  }
  sfae::FapFrame frame;
  frame.frameNumber = static_cast<int>(number);
  frames.push_back(frame);
  this->Sequence->declaredFrames = static_cast<long long>(frames.size());
  this->Modified();
  return static_cast<vtkIdType>(frames.size()) - 1;
}

void vtkSFAEFapSequence::SetValue(vtkIdType index, int fap, double value)
{
  if (!this->CheckFrame(index, "SetValue")) return;
  if (fap < 3 || fap > sfae::kNumFaps)
  {
    this->Fail("SetValue: FAP " + std::to_string(fap) +
               " is not one of 3..68 (FAP 1 and 2: SetViseme, SetExpression)");
    return;
  }
  if (!std::isfinite(value))
  {
    this->Fail("SetValue: the value of FAP " + std::to_string(fap) + " must be finite");
    return;
  }
  this->Sequence->frames[index].set(fap, value);
  this->Modified();
}

namespace
{
bool inRange(int v, int lo, int hi)
{
  return v >= lo && v <= hi;
}
} // namespace

void vtkSFAEFapSequence::SetViseme(vtkIdType index, int select1, int select2, int blend)
{
  if (!this->CheckFrame(index, "SetViseme")) return;
  const int maxViseme = sfae::kNumVisemes - 1;
  if (!inRange(select1, 0, maxViseme) || !inRange(select2, 0, maxViseme) || !inRange(blend, 0, 63))
  {
    this->Fail("SetViseme: visemes must be 0.." + std::to_string(maxViseme) +
               " and the blend 0..63");
    return;
  }
  sfae::FapFrame& f = this->Sequence->frames[index];
  f.viseme.select1 = select1, f.viseme.select2 = select2, f.viseme.blend = blend;
  f.markSent(1);
  this->Modified();
}

void vtkSFAEFapSequence::SetExpression(vtkIdType index, int select1, int intensity1, int select2,
                                       int intensity2)
{
  if (!this->CheckFrame(index, "SetExpression")) return;
  const int maxExpression = sfae::kNumExpressions - 1;
  if (!inRange(select1, 0, maxExpression) || !inRange(select2, 0, maxExpression) ||
      !inRange(intensity1, 0, 63) || !inRange(intensity2, 0, 63))
  {
    this->Fail("SetExpression: expressions must be 0.." + std::to_string(maxExpression) +
               " and the intensities 0..63");
    return;
  }
  sfae::FapFrame& f = this->Sequence->frames[index];
  f.expression.select1 = select1, f.expression.intensity1 = intensity1;
  f.expression.select2 = select2, f.expression.intensity2 = intensity2;
  f.markSent(2);
  this->Modified();
}

bool vtkSFAEFapSequence::ApplyFrame(vtkIdType index, vtkSFAEFapDeformFilter* filter) const
{
  if (!filter)
  {
    this->Fail("ApplyFrame: no deformation filter");
    return false;
  }
  if (!this->CheckFrame(index, "ApplyFrame")) return false;
  filter->SetFrame(this->Sequence->frames[index]);
  return true;
}

const sfae::FapSequence& vtkSFAEFapSequence::GetSequence() const
{
  return *this->Sequence;
}

void vtkSFAEFapSequence::SetSequence(const sfae::FapSequence& sequence)
{
  *this->Sequence = sequence;
  this->Warnings->texts.clear();
  this->Modified();
}

void vtkSFAEFapSequence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Name: " << this->Sequence->name << "\n";
  os << indent << "Fps: " << this->Sequence->fps << "\n";
  os << indent << "NumberOfFrames: " << this->Sequence->frames.size() << "\n";
  os << indent << "Duration: " << this->Sequence->duration() << " s\n";
  os << indent << "UnmaskedPolicy: " << (this->UnmaskedPolicy == UnmaskedHold ? "Hold" : "Zero")
     << "\n";
  os << indent << "InterpolateLeftRight: " << this->InterpolateLeftRight << "\n";
  os << indent << "InterpolateInnerOuterLip: " << this->InterpolateInnerOuterLip << "\n";
}
