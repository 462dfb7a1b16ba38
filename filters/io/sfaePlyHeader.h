// The header of a PLY file, read by SFAE itself before VTK's PLY reader sees the file: VTK 9.1's
// reader believes the element counts of the header, so a file that declares a billion vertices
// and holds three spins for minutes, and a truncated binary file crashes it. The header says how
// long the body must be at least; a shorter file is refused with the counts in the message.
// The writers use the same header to check that a PLY they wrote is complete.
#pragma once

#include "SFAEFiltersModule.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;

namespace sfae
{

struct PlyProperty
{
  std::string name;
  int size = 0;      // bytes of a scalar property (binary)
  bool list = false; // a list: countSize bytes of length, then itemSize bytes per item
  int countSize = 0;
  int itemSize = 0;
};

struct PlyElement
{
  std::string name;
  long long count = 0;
  int line = 0; // the header line declaring it
  std::vector<PlyProperty> properties;
};

struct PlyHeader
{
  bool binary = false;
  std::uintmax_t headerBytes = 0; // up to and including the end_header line
  std::vector<PlyElement> elements;
};

/// Reads the header of the PLY file at `path`. Throws sfae::InputError naming the file and the
/// header line for what is not a PLY header: no "ply" magic, an unknown format, an element
/// without a count or with a negative one, a property of an unknown type, no end_header.
SFAEFILTERS_EXPORT PlyHeader readPlyHeader(const std::string& path);

/// Throws sfae::InputError when the body of the PLY file at `path` is shorter than its header's
/// elements need at the least (binary: their exact sizes with empty lists; ASCII: one character
/// and a separator per value).
SFAEFILTERS_EXPORT void checkPlyBodyLength(const std::string& path);

/// Whether the binary PLY file at `path` is as long as its header says it must be for `mesh`
/// (the one it was written from). VTK 9.1's PLY writer does not check its writes, so a full disk
/// leaves a short file and a success code; the writers check before the temporary replaces the
/// old file.
SFAEFILTERS_EXPORT bool plyFileIsComplete(const std::string& path, vtkPolyData* mesh);

} // namespace sfae
