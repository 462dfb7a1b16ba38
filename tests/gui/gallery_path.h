// Where picture tests save their PNGs: $SFAE_GALLERY_DIR when set (scripts/gallery.sh points it
// at examples/gallery), else the build tree, so a test run never rewrites the repository.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sfae::test
{
inline std::string galleryPath(const std::string& name)
{
  const char* env = std::getenv("SFAE_GALLERY_DIR");
  const std::filesystem::path dir = env && *env
    ? std::filesystem::path(env)
    : std::filesystem::path(SFAE_BINARY_DIR) / "Testing" / "gallery";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
} // namespace sfae::test
