#include "sfaeFxFoldGuard.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <cmath>
#include <map>

namespace sfae
{
namespace fx
{
namespace
{
using V3 = std::array<double, 3>;

V3 triangleNormal(const V3& a, const V3& b, const V3& c)
{
  const V3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const V3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}
} // namespace

void FoldGuard::build(vtkPolyData* model, const std::vector<std::array<double, 3>>& neutral)
{
  Triangles.clear();
  Normal0.clear();
  const vtkIdType n = static_cast<vtkIdType>(neutral.size());
  vtkCellArray* polys = model->GetPolys();
  if (polys)
  {
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, cell);
      if (cell->GetNumberOfIds() != 3) continue;
      const std::array<vtkIdType, 3> t{cell->GetId(0), cell->GetId(1), cell->GetId(2)};
      if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
      Triangles.push_back(t);
      Normal0.push_back(triangleNormal(neutral[t[0]], neutral[t[1]], neutral[t[2]]));
    }
  }
  TriStart.assign(n + 1, 0);
  for (const auto& t : Triangles)
    for (vtkIdType v : t)
      ++TriStart[v + 1];
  for (vtkIdType i = 0; i < n; ++i)
    TriStart[i + 1] += TriStart[i];
  Tri.assign(TriStart[n], 0);
  std::vector<int> fill(TriStart.begin(), TriStart.end() - 1);
  for (size_t t = 0; t < Triangles.size(); ++t)
    for (vtkIdType v : Triangles[t])
      Tri[fill[v]++] = static_cast<int>(t);
  SlotOf.assign(n, -1);
  Sets.clear();
  std::map<V3, int> groups;
  GroupOf.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
    GroupOf[i] = groups.emplace(neutral[i], static_cast<int>(groups.size())).first->second;
  GroupKept.assign(groups.size(), 1.0);
  GroupHalvings.assign(groups.size(), 0);
}

int FoldGuard::watch(const std::vector<vtkIdType>& ids)
{
  Watched w;
  w.ids = ids;
  const vtkIdType n = static_cast<vtkIdType>(SlotOf.size());
  std::vector<char> seen(Triangles.size(), 0);
  for (vtkIdType v : ids)
    if (v >= 0 && v < n)
      for (int j = TriStart[v]; j < TriStart[v + 1]; ++j)
        if (!seen[Tri[j]]) seen[Tri[j]] = 1, w.triangles.push_back(Tri[j]);
  Sets.push_back(std::move(w));
  return static_cast<int>(Sets.size()) - 1;
}

std::vector<double> FoldGuard::keep(int handle, const float* base,
                                    const std::vector<double>& delta) const
{
  if (handle < 0 || handle >= static_cast<int>(Sets.size())) return {};
  const Watched& set = Sets[handle];
  const std::vector<vtkIdType>& ids = set.ids;
  std::vector<double> kept(ids.size(), 1.0);
  if (set.triangles.empty()) return kept;
  const vtkIdType n = static_cast<vtkIdType>(SlotOf.size());
  for (size_t k = 0; k < ids.size(); ++k)
    if (ids[k] >= 0 && ids[k] < n) SlotOf[ids[k]] = static_cast<int>(k);
  auto at = [&](vtkIdType v, bool withDelta)
  {
    V3 p{base[3 * v], base[3 * v + 1], base[3 * v + 2]};
    const int s = SlotOf[v];
    if (withDelta && s >= 0)
      for (int c = 0; c < 3; ++c)
        p[c] += GroupKept[GroupOf[v]] * delta[3 * s + c];
    return p;
  };
  auto facing = [&](int t, bool withDelta)
  {
    const auto& tri = Triangles[t];
    const V3 nrm =
        triangleNormal(at(tri[0], withDelta), at(tri[1], withDelta), at(tri[2], withDelta));
    return nrm[0] * Normal0[t][0] + nrm[1] * Normal0[t][1] + nrm[2] * Normal0[t][2];
  };
  // The triangles this effect turns over (not those turned before it): one parallel pass over
  // the watched triangles, which in most frames finds none.
  std::vector<char> turnedHere(set.triangles.size(), 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(set.triangles.size()),
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType k = begin; k < end; ++k)
                     {
                       const int t = set.triangles[k];
                       turnedHere[k] = facing(t, true) < 0 && facing(t, false) >= 0;
                     }
                   });
  std::vector<int> mine;
  for (size_t k = 0; k < turnedHere.size(); ++k)
    if (turnedHere[k]) mine.push_back(set.triangles[k]);
  // Halving the delta at some corners can turn a neighbour over: the triangles around them
  // are watched too from then on.
  std::vector<char> watched;
  if (!mine.empty()) watched.assign(Triangles.size(), 0);
  for (int t : mine)
    watched[t] = 1;
  std::vector<int> touchedGroups;
  for (int round = 0; round <= kMaxHalvings && !mine.empty(); ++round)
  {
    std::vector<int> turned;
    for (int t : mine)
      if (facing(t, true) < 0) turned.push_back(t);
    if (turned.empty()) break;
    for (int t : turned)
      for (vtkIdType v : Triangles[t])
      {
        if (SlotOf[v] < 0) continue;
        const int g = GroupOf[v];
        if (GroupHalvings[g] != round) continue; // once per vertex and round
        if (GroupHalvings[g] == 0) touchedGroups.push_back(g);
        GroupKept[g] = ++GroupHalvings[g] > kMaxHalvings ? 0.0 : GroupKept[g] * 0.5;
        for (int j = TriStart[v]; j < TriStart[v + 1]; ++j)
          if (!watched[Tri[j]] && facing(Tri[j], false) >= 0)
            watched[Tri[j]] = 1, mine.push_back(Tri[j]);
      }
  }
  for (size_t k = 0; k < ids.size(); ++k)
  {
    const vtkIdType v = ids[k];
    if (v < 0 || v >= n) continue;
    kept[k] = GroupKept[GroupOf[v]];
    SlotOf[v] = -1;
  }
  for (int g : touchedGroups) // the scratch back to rest for the next frame
    GroupKept[g] = 1.0, GroupHalvings[g] = 0;
  return kept;
}

} // namespace fx
} // namespace sfae
