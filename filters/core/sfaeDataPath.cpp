#include "sfaeDataPath.h"

#include <cstdlib>
#include <filesystem>

namespace sfae
{

std::string dataDirectory()
{
  if (const char* env = std::getenv("SFAE_DATA_DIR"); env && *env) return env;
#if defined(SFAE_SOURCE_DATA_DIR) && defined(SFAE_INSTALL_DATA_DIR)
  std::error_code ec;
  if (std::filesystem::is_directory(SFAE_SOURCE_DATA_DIR, ec)) return SFAE_SOURCE_DATA_DIR;
  return SFAE_INSTALL_DATA_DIR;
#else
  return "data";
#endif
}

std::string dataFile(const std::string& name)
{
  return dataDirectory() + "/" + name;
}

} // namespace sfae
