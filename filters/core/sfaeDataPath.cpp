#include "sfaeDataPath.h"

#include <cstdlib>

namespace sfae
{

std::string dataDirectory()
{
  if (const char* env = std::getenv("SFAE_DATA_DIR"); env && *env) return env;
#ifdef SFAE_SOURCE_DATA_DIR
  return SFAE_SOURCE_DATA_DIR;
#else
  return "data";
#endif
}

std::string dataFile(const std::string& name)
{
  return dataDirectory() + "/" + name;
}

} // namespace sfae
