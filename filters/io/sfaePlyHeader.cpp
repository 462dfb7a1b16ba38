#include "sfaePlyHeader.h"

#include "sfaeDiagnostics.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sfae
{
namespace
{

// The PLY scalar types, by both their old and their sized names.
int typeSize(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

std::uintmax_t fileSize(const std::string& path)
{
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  return ec ? 0 : size;
}

} // namespace

PlyHeader readPlyHeader(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot be opened");
  PlyHeader h;
  std::string line;
  int lineNo = 0;
  // Header lines are short; a "line" of a megabyte is a binary file, not a PLY header.
  constexpr std::size_t kLongestLine = 4096;
  while (std::getline(in, line))
  {
    ++lineNo;
    h.headerBytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > kLongestLine)
      throw InputError(path, lineNo, "not a PLY header line (over 4096 characters)");
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (lineNo == 1)
    {
      if (key != "ply") throw InputError(path, 1, "not a PLY file (expected 'ply' on line 1)");
      continue;
    }
    if (key == "format")
    {
      std::string format;
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        throw InputError(path, lineNo,
                         "unknown PLY format '" + format +
                             "' (expected ascii, binary_little_endian or binary_big_endian)");
      h.binary = format != "ascii";
    }
    else if (key == "element")
    {
      PlyElement e;
      e.line = lineNo;
      std::string count;
      words >> e.name >> count;
      std::size_t used = 0;
      try
      {
        e.count = std::stoll(count, &used);
      }
      catch (const std::exception&)
      {
        used = 0;
      }
      if (e.name.empty() || used == 0 || used != count.size() || e.count < 0)
        throw InputError(path, lineNo,
                         "element '" + e.name + "' has the count '" + count +
                             "', expected a whole number of 0 or more");
      h.elements.push_back(e);
    }
    else if (key == "property")
    {
      if (h.elements.empty()) throw InputError(path, lineNo, "a property before any element");
      PlyProperty p;
      std::string type;
      words >> type;
      if (type == "list")
      {
        std::string countType, itemType;
        words >> countType >> itemType >> p.name;
        p.list = true;
        p.countSize = typeSize(countType);
        p.itemSize = typeSize(itemType);
        if (!p.countSize || !p.itemSize)
          throw InputError(path, lineNo,
                           "list property with the types '" + countType + "' and '" + itemType +
                               "', expected PLY scalar types (uchar, int, float, ...)");
      }
      else
      {
        words >> p.name;
        p.size = typeSize(type);
        if (!p.size)
          throw InputError(path, lineNo,
                           "property of the type '" + type +
                               "', expected a PLY scalar type (uchar, int, float, ...) or list");
      }
      h.elements.back().properties.push_back(p);
    }
    else if (key == "end_header")
      return h;
    // comment, obj_info and blank lines carry nothing we need.
  }
  throw InputError(path, lineNo, "the PLY header has no end_header line");
}

void checkPlyBodyLength(const std::string& path)
{
  const PlyHeader h = readPlyHeader(path);
  const std::uintmax_t size = fileSize(path);
  const std::uintmax_t body = size > h.headerBytes ? size - h.headerBytes : 0;
  // Accumulated as long double: a count near 2^63 times a stride must not wrap around.
  long double need = 0;
  for (const PlyElement& e : h.elements)
  {
    long double perItem = 0;
    for (const PlyProperty& p : e.properties)
      perItem += h.binary ? (p.list ? p.countSize : p.size) : 2; // ASCII: "0 " at the least
    need += perItem * static_cast<long double>(e.count);
    if (need > static_cast<long double>(body))
      throw InputError(path, e.line,
                       "the header declares " + std::to_string(e.count) + " " + e.name +
                           " elements, but the file holds " + std::to_string(body) +
                           " bytes after its header, too few for them (truncated, or a wrong "
                           "count)");
  }
}

bool plyFileIsComplete(const std::string& path, vtkPolyData* mesh)
{
  PlyHeader h;
  try
  {
    h = readPlyHeader(path);
  }
  catch (const InputError&)
  {
    return false;
  }
  std::uintmax_t expected = 0;
  for (const PlyElement& e : h.elements)
    for (const PlyProperty& p : e.properties)
    {
      if (!p.list)
      {
        expected += std::uintmax_t(p.size) * std::uintmax_t(e.count);
        continue;
      }
      // Lists are per cell: their lengths are the polygon sizes of the mesh written.
      if (e.name != "face") return false;
      vtkIdType npts = 0;
      const vtkIdType* ids = nullptr;
      vtkCellArray* polys = mesh->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
        expected += std::uintmax_t(p.countSize) + std::uintmax_t(npts) * p.itemSize;
    }
  const std::uintmax_t size = fileSize(path);
  if (size == 0) return false;
  return h.binary ? size == h.headerBytes + expected : size > h.headerBytes;
}

} // namespace sfae
