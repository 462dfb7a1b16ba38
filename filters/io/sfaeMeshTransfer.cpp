#include "sfaeMeshTransfer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cstdint>
#include <cstring>

namespace sfae
{
namespace
{

bool isPlainNumericType(int type)
{
  switch (type)
  {
  case VTK_FLOAT:
  case VTK_DOUBLE:
  case VTK_CHAR:
  case VTK_SIGNED_CHAR:
  case VTK_UNSIGNED_CHAR:
  case VTK_SHORT:
  case VTK_UNSIGNED_SHORT:
  case VTK_INT:
  case VTK_UNSIGNED_INT:
  case VTK_LONG:
  case VTK_UNSIGNED_LONG:
  case VTK_LONG_LONG:
  case VTK_UNSIGNED_LONG_LONG:
  case VTK_ID_TYPE:
    return true;
  default:
    return false;
  }
}

class Writer
{
public:
  void u64(std::uint64_t v) { Out.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void bytes(const void* p, std::size_t n)
  {
    u64(n);
    if (n) Out.append(static_cast<const char*>(p), n);
  }
  void text(const std::string& s) { bytes(s.data(), s.size()); }

  /// kind: 'A' numeric array, 'S' string array; role: attribute type or -1.
  void array(vtkAbstractArray* a, int role)
  {
    if (!a || !a->GetName()) return;
    if (auto* s = vtkStringArray::SafeDownCast(a))
    {
      Out += 'S';
      text(s->GetName());
      u64(static_cast<std::uint64_t>(s->GetNumberOfValues()));
      for (vtkIdType i = 0; i < s->GetNumberOfValues(); ++i)
        text(s->GetValue(i));
      return;
    }
    auto* d = vtkDataArray::SafeDownCast(a);
    if (!d || !isPlainNumericType(d->GetDataType()) || !d->HasStandardMemoryLayout()) return;
    Out += 'A';
    text(d->GetName());
    u64(static_cast<std::uint64_t>(d->GetDataType()));
    u64(static_cast<std::uint64_t>(role + 1));
    u64(static_cast<std::uint64_t>(d->GetNumberOfComponents()));
    u64(static_cast<std::uint64_t>(d->GetNumberOfTuples()));
    bytes(d->GetVoidPointer(0),
          std::size_t(d->GetNumberOfValues()) * std::size_t(d->GetDataTypeSize()));
  }

  void attributes(vtkFieldData* fd, vtkDataSetAttributes* roles)
  {
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
      array(fd->GetAbstractArray(i), roles ? roles->IsArrayAnAttribute(i) : -1);
    Out += 'E'; // end of this group
  }

  std::string Out;
};

class Reader
{
public:
  explicit Reader(const std::string& in) : In(in) {}
  bool ok() const { return Ok; }

  std::uint64_t u64()
  {
    std::uint64_t v = 0;
    if (!take(sizeof v)) return 0;
    std::memcpy(&v, In.data() + Pos - sizeof v, sizeof v);
    return v;
  }
  /// A length-prefixed run of bytes; points into the input.
  const char* bytes(std::size_t& n)
  {
    n = static_cast<std::size_t>(u64());
    if (!take(n)) return nullptr;
    return In.data() + Pos - n;
  }
  std::string text()
  {
    std::size_t n = 0;
    const char* p = bytes(n);
    return p ? std::string(p, n) : std::string();
  }
  char tag() { return take(1) ? In[Pos - 1] : '\0'; }

  /// Reads arrays into `fd` until the group ends.
  void attributes(vtkFieldData* fd, vtkDataSetAttributes* roles, vtkIdType tuples)
  {
    for (char t; Ok && (t = tag()) != 'E';)
    {
      if (t == 'S')
      {
        vtkNew<vtkStringArray> s;
        s->SetName(text().c_str());
        const std::uint64_t n = u64();
        if (n > In.size()) return fail(); // every string takes at least 8 bytes
        for (std::uint64_t i = 0; Ok && i < n; ++i)
          s->InsertNextValue(text());
        fd->AddArray(s);
      }
      else if (t == 'A')
      {
        const std::string name = text();
        const int type = static_cast<int>(u64());
        const int role = static_cast<int>(u64()) - 1;
        const std::uint64_t comps = u64(), count = u64();
        std::size_t n = 0;
        const char* p = bytes(n);
        if (!Ok || !isPlainNumericType(type) || comps == 0 || comps > 1024) return fail();
        vtkSmartPointer<vtkDataArray> a =
            vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(type));
        if (!a || n != comps * count * std::uint64_t(a->GetDataTypeSize())) return fail();
        if (roles && vtkIdType(count) != tuples) continue; // attribute data must fit the mesh
        a->SetName(name.c_str());
        a->SetNumberOfComponents(int(comps));
        a->SetNumberOfTuples(vtkIdType(count));
        if (n) std::memcpy(a->GetVoidPointer(0), p, n); // (memcpy of null, 0 is undefined)
        fd->AddArray(a);
        if (roles && role >= 0 && role < vtkDataSetAttributes::NUM_ATTRIBUTES)
          roles->SetActiveAttribute(name.c_str(), role);
      }
      else
        return fail();
    }
  }

  void fail() { Ok = false; }

private:
  bool take(std::size_t n)
  {
    if (!Ok || n > In.size() - Pos) return Ok = false;
    Pos += n;
    return true;
  }
  const std::string& In;
  std::size_t Pos = 0;
  bool Ok = true;
};

} // namespace

std::string packMesh(vtkPolyData* mesh)
{
  Writer w;
  w.Out = "SFAEMESH1";
  vtkNew<vtkDoubleArray> points;
  points->SetNumberOfComponents(3);
  if (mesh->GetPoints()) points->DeepCopy(mesh->GetPoints()->GetData());
  w.u64(mesh->GetPoints() ? std::uint64_t(mesh->GetPoints()->GetDataType()) : VTK_FLOAT);
  w.u64(std::uint64_t(points->GetNumberOfTuples()));
  w.bytes(points->GetVoidPointer(0), std::size_t(points->GetNumberOfValues()) * sizeof(double));
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  if (vtkCellArray* polys = mesh->GetPolys())
  {
    offsets->DeepCopy(polys->GetOffsetsArray());
    connectivity->DeepCopy(polys->GetConnectivityArray());
  }
  w.bytes(offsets->GetVoidPointer(0),
          std::size_t(offsets->GetNumberOfValues()) * sizeof(vtkIdType));
  w.bytes(connectivity->GetVoidPointer(0),
          std::size_t(connectivity->GetNumberOfValues()) * sizeof(vtkIdType));
  w.attributes(mesh->GetPointData(), mesh->GetPointData());
  w.attributes(mesh->GetCellData(), mesh->GetCellData());
  w.attributes(mesh->GetFieldData(), nullptr);
  return w.Out;
}

vtkSmartPointer<vtkPolyData> unpackMesh(const std::string& bytes)
{
  const std::string magic = "SFAEMESH1";
  if (bytes.compare(0, magic.size(), magic) != 0) return nullptr;
  const std::string body = bytes.substr(magic.size());
  Reader r(body);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();

  const int pointType = static_cast<int>(r.u64());
  const std::uint64_t numPoints = r.u64();
  std::size_t n = 0;
  const char* p = r.bytes(n);
  if (!r.ok() || n != numPoints * 3 * sizeof(double)) return nullptr;
  vtkNew<vtkPoints> points;
  points->SetDataType(pointType == VTK_DOUBLE ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(vtkIdType(numPoints));
  for (std::uint64_t i = 0; i < numPoints; ++i)
  {
    double xyz[3];
    std::memcpy(xyz, p + i * sizeof xyz, sizeof xyz);
    points->SetPoint(vtkIdType(i), xyz);
  }
  mesh->SetPoints(points);

  std::size_t no = 0, nc = 0;
  const char* po = r.bytes(no);
  const char* pc = r.bytes(nc);
  if (!r.ok() || no % sizeof(vtkIdType) || nc % sizeof(vtkIdType)) return nullptr;
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(vtkIdType(no / sizeof(vtkIdType)));
  connectivity->SetNumberOfValues(vtkIdType(nc / sizeof(vtkIdType)));
  if (no) std::memcpy(offsets->GetVoidPointer(0), po, no);
  if (nc) std::memcpy(connectivity->GetVoidPointer(0), pc, nc);
  // vtkCellArray trusts its offsets: they must start at 0, never decrease and end at the
  // connectivity's length (vertex ids are checked later, by checkFaceModel).
  const vtkIdType numOffsets = offsets->GetNumberOfValues();
  if (numOffsets > 0)
  {
    if (offsets->GetValue(0) != 0 ||
        offsets->GetValue(numOffsets - 1) != connectivity->GetNumberOfValues())
      return nullptr;
    for (vtkIdType i = 1; i < numOffsets; ++i)
      if (offsets->GetValue(i) < offsets->GetValue(i - 1)) return nullptr;
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    mesh->SetPolys(polys);
  }
  else if (connectivity->GetNumberOfValues() != 0)
    return nullptr;

  r.attributes(mesh->GetPointData(), mesh->GetPointData(), mesh->GetNumberOfPoints());
  r.attributes(mesh->GetCellData(), mesh->GetCellData(), mesh->GetNumberOfCells());
  r.attributes(mesh->GetFieldData(), nullptr, 0);
  return r.ok() ? mesh : nullptr;
}

} // namespace sfae
