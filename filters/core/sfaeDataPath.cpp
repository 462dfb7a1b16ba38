#include "sfaeDataPath.h"

#include <cstdlib>
#include <filesystem>

namespace sfae
{

std::string dataDirectory()
{
  if (const char* env = std::getenv("SFAE_DATA_DIR"); env && *env) return env;
#if defined(SFAE_SOURCE_DATA_DIR) && defined(SFAE_INSTALL_DATA_DIR)
  // Decided once per process: the filters ask for their default files on every update, and the
  // source tree does not come or go while a program runs.
  static const std::string compiledIn = []
  {
    std::error_code ec;
    return std::string(std::filesystem::is_directory(SFAE_SOURCE_DATA_DIR, ec)
                           ? SFAE_SOURCE_DATA_DIR
                           : SFAE_INSTALL_DATA_DIR);
  }();
  return compiledIn;
#else
  return "data";
#endif
}

std::string dataFile(const std::string& name)
{
  return dataDirectory() + "/" + name;
}

} // namespace sfae
