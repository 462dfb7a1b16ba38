#include "sfaeCalibrationSlot.h"

#include <exception>
#include <system_error>

namespace sfae
{

std::vector<CalibrationSlot::FileState>
CalibrationSlot::stateOf(const std::vector<std::string>& files)
{
  std::vector<FileState> out;
  out.reserve(files.size());
  for (const std::string& f : files)
  {
    FileState s;
    s.name = f;
    std::error_code ec;
    s.time = std::filesystem::last_write_time(f, ec);
    s.exists = !ec;
    if (ec) s.time = {};
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<std::string> CalibrationSlot::ensure(const std::vector<std::string>& files,
                                                   const std::function<void()>& read)
{
  std::vector<FileState> now = stateOf(files);
  if (this->Loaded && now == this->Read) return std::nullopt;
  this->Loaded = false;
  try
  {
    read();
  }
  catch (const std::exception& e)
  {
    return std::string(e.what());
  }
  this->Read = std::move(now);
  this->Loaded = true;
  ++this->Stamp;
  return std::nullopt;
}

} // namespace sfae
