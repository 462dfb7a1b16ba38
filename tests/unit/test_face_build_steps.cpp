// The steps of the built-in face's skin and labels (sfaeFaceSkinSteps.h, sfaeFaceLabelSteps.h)
// one by one, on the face of data/face.json: each test checks what its step promises.
#include "sfaeDataPath.h"
#include "sfaeFaceLabelSteps.h"
#include "sfaeFaceParams.h"
#include "sfaeFaceSkinSteps.h"
#include "sfaeMpeg4Tables.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace sfae::face;
namespace sk = sfae::face::skin;
namespace lb = sfae::face::labels;

namespace
{
const Params& params()
{
  static const Params p = loadParams(sfae::dataFile("face.json"));
  return p;
}
const Shape& shape()
{
  static const Shape s(params());
  return s;
}
const sk::GridLayout& layout()
{
  static const sk::GridLayout g = sk::layoutGrid(params(), shape(), BuildLimits{});
  return g;
}

// A builder that has run its steps up to and including the labels.
struct Built
{
  FaceMesh mesh;
  Builder builder;
  Built() : builder(params(), BuildLimits{}, mesh) {}
};
const Built& built()
{
  static const Built* b = []
  {
    auto* out = new Built;
    out->builder.buildSkin();
    out->builder.buildEyeballs();
    out->builder.buildTeeth();
    out->builder.buildTongue();
    out->builder.buildCavity();
    out->builder.label();
    return out;
  }();
  return *b;
}

// Edges of a triangle list, each with how many triangles use it.
std::map<std::pair<int, int>, int> edgeUse(const std::vector<std::array<int, 3>>& tris)
{
  std::map<std::pair<int, int>, int> use;
  for (const auto& t : tris)
    for (int e = 0; e < 3; ++e)
      ++use[std::minmax(t[e], t[(e + 1) % 3])];
  return use;
}
} // namespace

TEST(FaceSkinSteps, ColumnsGoRoundTheHeadSymmetricallyInAMultipleOfEight)
{
  const sk::Columns& c = layout().columns;
  const int Nc = c.count();
  EXPECT_EQ(c.half % 4, 0); // the crown rows halve the count three times
  ASSERT_EQ(static_cast<int>(c.s.size()), Nc);
  EXPECT_TRUE(std::is_sorted(c.s.begin(), c.s.end()));
  EXPECT_DOUBLE_EQ(c.s[0], -M_PI * params().scaleS);
  EXPECT_EQ(c.s[c.half], 0.0);
  for (int i = 1; i < Nc; ++i)
  {
    EXPECT_DOUBLE_EQ(c.s[i], -c.s[Nc - i]);
  }
  for (int i = 1; i < Nc; ++i)
  {
    EXPECT_NEAR(c.uniformS[i] - c.uniformS[i - 1], 2 * M_PI * params().scaleS / Nc, 1e-9);
  }
  // a grid line wherever a block has its edge
  for (double s : {params().eyeBlock[0], params().eyeBlock[1], params().mouthBlock[1]})
  {
    EXPECT_TRUE(
        std::any_of(c.s.begin(), c.s.end(), [s](double x) { return std::abs(x - s) < 1e-6; }));
  }
}

TEST(FaceSkinSteps, RowsRunFromTheNeckToTheDomeThroughTheFeatures)
{
  const std::vector<double>& y = layout().rowY;
  EXPECT_TRUE(std::is_sorted(y.begin(), y.end()));
  EXPECT_DOUBLE_EQ(y.front(), params().neckBottomY);
  EXPECT_DOUBLE_EQ(y.back(), params().skullStartY);
  for (double k : {params().mouthY, params().eyeY, params().faceBottomY})
  {
    EXPECT_TRUE(std::any_of(y.begin(), y.end(), [k](double x) { return std::abs(x - k) < 1e-6; }));
  }
}

TEST(FaceSkinSteps, DomeRowsClimbToTheCrownAndMarkTheHairline)
{
  const sk::DomeRows& d = layout().dome;
  ASSERT_GT(d.phi.size(), 2u);
  EXPECT_GT(d.phi.front(), 0);
  EXPECT_LT(d.phi.back(), 0.5 * M_PI);
  EXPECT_TRUE(std::is_sorted(d.phi.begin(), d.phi.end()));
  EXPECT_NE(std::find(d.phi.begin(), d.phi.end(), d.phiHair), d.phi.end());
  EXPECT_LE(shape().dome(0, d.phiHair).y, params().hairlineY + 1e-9);
  // A budget too small for the grid is refused.
  BuildLimits tiny;
  tiny.maxGridVertices = 100;
  EXPECT_THROW(
      sk::layoutDomeRows(params(), shape(), tiny, layout().columns.count(), layout().sectionRows()),
      std::runtime_error);
}

TEST(FaceSkinSteps, StridesDoubleOnlyOnTheDome)
{
  const sk::GridLayout& g = layout();
  const int Nc = g.columns.count();
  ASSERT_EQ(g.rows(), g.sectionRows() + static_cast<int>(g.dome.phi.size()));
  for (int j = 0; j < g.rows(); ++j)
  {
    if (j < g.sectionRows())
    {
      EXPECT_EQ(g.stride[j], 1);
    }
    if (j > 0)
    {
      EXPECT_TRUE(g.stride[j] == g.stride[j - 1] || g.stride[j] == 2 * g.stride[j - 1]);
    }
    EXPECT_EQ(Nc % g.stride[j], 0);
    EXPECT_GE(Nc / g.stride[j], 8);
  }
  EXPECT_GT(g.stride.back(), 1); // the rows near the crown are short
}

TEST(FaceSkinSteps, BlocksAreWideEnoughApartAndMirrored)
{
  const sk::Blocks b = sk::placeBlocks(params(), layout());
  const int Nc = layout().columns.count();
  const auto all = b.all();
  for (const auto& x : all)
  {
    EXPECT_GE(x.i1 - x.i0, 2) << x.name;
    EXPECT_GE(x.j1 - x.j0, 2) << x.name;
  }
  for (size_t p = 0; p < all.size(); ++p)
    for (size_t q = p + 1; q < all.size(); ++q)
    {
      EXPECT_FALSE(all[p].i0 < all[q].i1 && all[q].i0 < all[p].i1 && all[p].j0 < all[q].j1 &&
                   all[q].j0 < all[p].j1)
          << all[p].name << " / " << all[q].name;
    }
  for (const sk::Block* pair : {b.eye, b.ear})
  {
    EXPECT_EQ(pair[1].i0, Nc - pair[0].i1);
    EXPECT_EQ(pair[1].i1, Nc - pair[0].i0);
    EXPECT_EQ(pair[1].j0, pair[0].j0);
  }
  EXPECT_EQ(b.mouth.i0 + b.mouth.i1, Nc); // on the front midline
  EXPECT_TRUE(b.cellInside(b.mouth.j0, b.mouth.i0));
  EXPECT_FALSE(b.vertexInside(b.mouth.j0, b.mouth.i0)); // its border keeps its vertices
  // Blocks that overlap are refused.
  Params p = params();
  p.eyeBlock[2] = p.mouthBlock[2];
  EXPECT_ANY_THROW(sk::placeBlocks(p, sk::layoutGrid(p, Shape(p), BuildLimits{})));
}

TEST(FaceSkinSteps, GridHasAVertexAtEveryLineOutsideTheBlocks)
{
  FaceMesh m;
  Builder b(params(), BuildLimits{}, m);
  const sk::GridLayout& g = layout();
  const sk::Blocks blocks = sk::placeBlocks(params(), g);
  const auto grid = sk::gridVertices(b, g, blocks);
  ASSERT_EQ(static_cast<int>(grid.size()), g.rows());
  size_t count = 0;
  for (int j = 0; j < g.rows(); ++j)
    for (int i = 0; i < g.columns.count(); ++i)
    {
      const bool expected =
          i % g.stride[j] == 0 && !(j < g.sectionRows() && blocks.vertexInside(j, i));
      ASSERT_EQ(grid[j][i] >= 0, expected) << j << ", " << i;
      if (grid[j][i] < 0) continue;
      ++count;
      EXPECT_EQ(b.tags[grid[j][i]].row, j);
      EXPECT_EQ(b.tags[grid[j][i]].dome, j >= g.sectionRows());
    }
  EXPECT_EQ(m.points.size(), count);
  EXPECT_TRUE(std::all_of(m.part.begin(), m.part.end(), [](int p) { return p == PartSkin; }));
}

TEST(FaceSkinSteps, GridCellsCloseTheHeadRoundTheBlocks)
{
  FaceMesh m;
  Builder b(params(), BuildLimits{}, m);
  const sk::GridLayout& g = layout();
  const sk::Blocks blocks = sk::placeBlocks(params(), g);
  const auto grid = sk::gridVertices(b, g, blocks);
  const int crown = sk::addCrownVertex(b);
  EXPECT_DOUBLE_EQ(m.points[crown].y, shape().dome(0, 0.5 * M_PI).y);
  sk::gridCells(b, grid, g, blocks, crown);
  // Every edge is shared by two triangles, except those round the blocks' holes and along the
  // bottom of the neck.
  int open = 0;
  for (const auto& [edge, use] : edgeUse(m.triangles))
  {
    EXPECT_LE(use, 2);
    open += use == 1;
  }
  int perimeter = 0;
  for (const auto& x : blocks.all())
    perimeter += 2 * ((x.i1 - x.i0) + (x.j1 - x.j0));
  EXPECT_EQ(open, perimeter + g.columns.count());
  EXPECT_EQ(sk::lastForeheadRow(m, params(), grid, blocks.eye[0].j1) >= blocks.eye[0].j1, true);
}

TEST(FaceSkinSteps, BoundaryLoopGoesOnceRoundTheBlock)
{
  const sk::GridLayout& g = layout();
  std::vector<std::vector<int>> grid(g.rows(), std::vector<int>(g.columns.count()));
  for (int j = 0; j < g.rows(); ++j)
    for (int i = 0; i < g.columns.count(); ++i)
      grid[j][i] = j * 10000 + i;
  const sk::Block block{3, 7, 2, 5, "test"};
  const auto loop = sk::boundaryLoop(grid, block);
  ASSERT_EQ(loop.size(), 2u * (4 + 3));
  EXPECT_EQ(std::set<int>(loop.begin(), loop.end()).size(), loop.size());
  for (size_t k = 0; k < loop.size(); ++k)
  {
    const int a = loop[k], c = loop[(k + 1) % loop.size()];
    EXPECT_EQ(std::abs(a / 10000 - c / 10000) + std::abs(a % 10000 - c % 10000), 1); // neighbours
  }
}

TEST(FaceSkinSteps, MouthRingsNestAndBlendIntoTheBoundary)
{
  const Built& b = built();
  const RingBlock& mouth = b.builder.mouth;
  const EllipticFrame& f = shape().mouthFrame();
  const std::vector<int>& loop = mouth.ring.back();
  std::vector<double> bs, by;
  for (int v : loop)
    bs.push_back(b.builder.tags[v].s), by.push_back(b.builder.tags[v].y);
  sk::RingChart rc = sk::ellipticRings(params(), shape(), f, bs, by, params().mouthRings,
                                       sk::RingKind::Slit, RegionMouth);
  ASSERT_EQ(rc.rings(), static_cast<int>(params().mouthRings.size()));
  EXPECT_EQ(rc.cn, mouth.cn);
  // On the vertical axis the rings grow outward ring by ring, both lips.
  for (size_t k = 0; k < rc.cn.size(); ++k)
    if (rc.cn[k] == 0)
      for (int r = 1; r < rc.rings(); ++r)
      {
        EXPECT_GT(std::abs(rc.y[r][k] - params().mouthY),
                  std::abs(rc.y[r - 1][k] - params().mouthY));
      }
  const int E = rc.rings();
  sk::addBlendRings(rc, params());
  EXPECT_LE(rc.rings() - E, 8);
  EXPECT_EQ(rc.rings() + 1, static_cast<int>(mouth.ring.size()));
  for (int r = E; r < rc.rings(); ++r)
    for (size_t k = 0; k < bs.size(); ++k)
    {
      // on the segment from the last ring to the boundary
      const double ax = rc.s[E - 1][k], ay = rc.y[E - 1][k];
      const double cross = (bs[k] - ax) * (rc.y[r][k] - ay) - (by[k] - ay) * (rc.s[r][k] - ax);
      EXPECT_NEAR(cross, 0, 1e-9);
    }
}

TEST(FaceSkinSteps, MirrorPartnersPairTheBoundaryAcrossTheAxis)
{
  const Built& b = built();
  for (int e = 0; e < 2; ++e)
  {
    const std::vector<int>& loop = b.builder.ear[e].ring.back();
    std::vector<double> bs, by;
    for (int v : loop)
      bs.push_back(b.builder.tags[v].s), by.push_back(b.builder.tags[v].y);
    const EllipticFrame f = shape().earFrame(e == 0 ? 1 : -1);
    const std::vector<int> m = sk::mirrorPartners(f, bs, by);
    double maxW = 0;
    for (size_t k = 0; k < bs.size(); ++k)
    {
      double u, w;
      f.local(bs[k], by[k], u, w);
      maxW = std::max(maxW, std::abs(w));
    }
    for (size_t k = 0; k < m.size(); ++k)
    {
      double u, w, u2, w2;
      f.local(bs[k], by[k], u, w);
      f.local(bs[m[k]], by[m[k]], u2, w2);
      if (std::abs(w) > 0.5 * maxW)
      {
        EXPECT_LT(w * w2, 0) << k; // the other side of the axis
      }
    }
  }
}

TEST(FaceSkinSteps, LidsStayOutsideTheEyeball)
{
  const Built& b = built();
  const double minR = params().eyeballRadius + params().lidGap;
  for (int e = 0; e < 2; ++e)
    for (const auto& ring : b.builder.eye[e].ring)
      for (int v : ring)
      {
        EXPECT_GE(glm::distance(b.mesh.points[v], b.mesh.eyeCentre[e]), minR - 1e-9);
      }
  VertexTag t;
  t.s = params().eyeS;
  t.y = params().eyeY;
  t.sn = 1;
  const glm::dvec3 C = b.mesh.eyeCentre[0];
  const glm::dvec3 x = sk::lidVertex(params(), shape(), C + glm::dvec3(0, 0, 0.1), t, 0, C);
  EXPECT_GE(glm::distance(x, C), minR - 1e-9);
}

TEST(FaceSkinSteps, EarLeavesStandOutOfTheHead)
{
  VertexTag t;
  t.s = params().earS;
  t.y = 0.5 * (params().earBlock[2] + params().earBlock[3]);
  const EllipticFrame f = shape().earFrame(1);
  const glm::dvec3 x0 = shape().surface(t.s, t.y);
  const double a = shape().azimuth(t.s);
  const glm::dvec3 n{std::sin(a), 0, std::cos(a)};
  for (double cn : {-0.9, 0.0, 0.9})
    for (double sn : {-0.4, 0.4})
    {
      t.cn = cn;
      t.sn = sn;
      const glm::dvec3 x = sk::earVertex(params(), shape(), f, x0, t, 0, 6);
      EXPECT_GT(glm::dot(x - x0, n), 0) << cn << ", " << sn; // out of the head
    }
}

TEST(FaceSkinSteps, RingBlocksAreStitchedToTheGrid)
{
  const Built& b = built();
  // The skin (grid and ring blocks) is closed: every edge between skin vertices in two
  // triangles.
  std::vector<std::array<int, 3>> skin;
  for (const auto& t : b.mesh.triangles)
    if (b.mesh.part[t[0]] == PartSkin && b.mesh.part[t[1]] == PartSkin &&
        b.mesh.part[t[2]] == PartSkin)
      skin.push_back(t);
  int open = 0;
  for (const auto& [edge, use] : edgeUse(skin))
    open += use != 2;
  // Open only where the face is: the bottom of the neck, the mouth's seam and the eyes' lid
  // margins (ring 0 of each); the ears' rims are welded shut.
  const int neck = layout().columns.count();
  EXPECT_EQ(open, neck + static_cast<int>(b.builder.mouth.cn.size() + b.builder.eye[0].cn.size() +
                                          b.builder.eye[1].cn.size()));
  for (int e = 0; e < 2; ++e)
  {
    EXPECT_GT(b.builder.ear[e].ring.size(), 2u);
    EXPECT_GT(b.builder.eye[e].ring.size(), static_cast<size_t>(params().lidRings));
  }
}

TEST(FaceSkinSteps, HairRaisesTheScalpOutwardOnly)
{
  FaceMesh m;
  Builder b(params(), BuildLimits{}, m);
  b.buildSkin();
  // buildSkin ends with the hair; raising it again moves the same vertices, and only those.
  FaceMesh flat = m;
  std::vector<glm::dvec3> before = flat.points;
  sk::raiseHair(params(), shape(), flat, b.tags);
  int moved = 0;
  for (size_t v = 0; v < before.size(); ++v)
  {
    const VertexTag& t = b.tags[v];
    const double d = glm::distance(before[v], flat.points[v]);
    if (t.region == RegionEye || t.region == RegionMouth)
    {
      EXPECT_EQ(d, 0);
    }
    if (d == 0) continue;
    ++moved;
    EXPECT_GT(shape().hairDistance(t.s, t.dome ? before[v].y : t.y), 0);
    const glm::dvec3 axis{0, std::min(before[v].y, params().hairlineY), 0};
    EXPECT_GT(glm::dot(flat.points[v] - before[v], before[v] - axis), 0);
  }
  EXPECT_GT(moved, 100);
}

TEST(FaceLabelSteps, LabelsPartitionTheVertices)
{
  const Built& b = built();
  std::vector<int> perArea(NumAreas, 0);
  for (size_t v = 0; v < b.mesh.points.size(); ++v)
  {
    const int a = b.mesh.area[v];
    ASSERT_GE(a, 0) << v;
    ASSERT_LT(a, NumAreas) << v;
    ++perArea[a];
    EXPECT_EQ(a < EyeballL, b.mesh.part[v] == PartSkin) << v << " " << areaName(a);
  }
  for (int a = 0; a < NumAreas; ++a)
  {
    EXPECT_GT(perArea[a], 0) << areaName(a);
  }
}

TEST(FaceLabelSteps, SkinAreaFollowsTheConstruction)
{
  const double muNL = shape().mouthMu(params().mouthRings[params().nasolabialRing]);
  VertexTag ear;
  ear.region = RegionEar;
  ear.side = -1;
  EXPECT_EQ(lb::skinArea(params(), shape(), muNL, ear, {}), EarR);
  VertexTag lid;
  lid.region = RegionEye;
  lid.side = 1;
  lid.ring = 0;
  lid.sn = -0.5;
  EXPECT_EQ(lb::skinArea(params(), shape(), muNL, lid, {}), LowerLidL);
  VertexTag crown;
  crown.dome = true;
  crown.y = params().crownY;
  EXPECT_EQ(lb::skinArea(params(), shape(), muNL, crown, {}), Scalp);
}

TEST(FaceLabelSteps, FaceAreaOfTheChart)
{
  const Params& P = params();
  const double muNL = shape().mouthMu(P.mouthRings[P.nasolabialRing]);
  EXPECT_EQ(lb::faceArea(P, shape(), muNL, P.mouthFocus, P.mouthY, true), LipCornerL);
  EXPECT_EQ(lb::faceArea(P, shape(), muNL, -P.mouthFocus, P.mouthY, false), LipCornerR);
  const double browS = 0.5 * (P.browInnerS + P.browOuterS);
  EXPECT_EQ(lb::faceArea(P, shape(), muNL, browS, P.browY + P.browArch, true), BrowL);
  EXPECT_EQ(lb::faceArea(P, shape(), muNL, 0, P.eyeBlock[3] + 0.5, true), Forehead);
}

TEST(FaceLabelSteps, ColoursOfThePartsAndTheSkin)
{
  const Params& P = params();
  VertexTag t;
  auto same = [](const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
  EXPECT_TRUE(same(lb::vertexColour(P, shape(), EyeballL, t, {}), P.sclera));
  EXPECT_TRUE(same(lb::vertexColour(P, shape(), PupilR, t, {}), P.pupil));
  // the upper lid's margin towards the outer corner carries the lash line: darker than skin
  VertexTag lid;
  lid.region = RegionEye;
  lid.ring = 0;
  lid.cn = 0.8;
  lid.sn = 0.5;
  lid.rings = 6;
  const Rgb l = lb::lidColour(P, lid);
  EXPECT_LT(l.r + l.g + l.b, P.skin.r + P.skin.g + P.skin.b);
  // the brow's stroke is darker than the skin beside it
  VertexTag brow;
  brow.s = P.browInnerS + 0.66 * (P.browOuterS - P.browInnerS);
  brow.y = P.browY + P.browStrokeArch;
  const Rgb c = lb::skinColour(P, shape(), brow, shape().surface(brow.s, brow.y));
  EXPECT_LT(c.r + c.g + c.b, P.skin.r + P.skin.g + P.skin.b);
  VertexTag ear;
  ear.region = RegionEar;
  ear.ring = 0;
  ear.rings = 5;
  EXPECT_FALSE(same(lb::earColour(P, shape(), ear), P.scalp));
  const Built& b = built();
  EXPECT_EQ(b.mesh.colour.size(), b.mesh.points.size());
}

TEST(FaceLabelSteps, MouthFeaturePointsSitOnTheLips)
{
  const Built& b = built();
  std::map<int, int> fp;
  lb::mouthFeaturePoints(params(), b.mesh, b.builder.mouth, fp);
  const auto at = [&](int code) { return b.mesh.points[fp.at(code)]; };
  EXPECT_EQ(fp.size(), 18u);
  EXPECT_GT(at(202).y, at(203).y); // upper inner lip above the lower
  EXPECT_GT(at(204).x, 0);         // left corner at +x
  EXPECT_LT(at(205).x, 0);
  EXPECT_GT(at(801).y, at(202).y); // the vermilion border outside the inner contour
  EXPECT_LT(at(802).y, at(203).y);
  EXPECT_GT(at(810).x, 0); // Cupid's bow peaks, one each side, above the midline's border
  EXPECT_LT(at(809).x, 0);
  EXPECT_GE(at(810).y, at(801).y);
  for (int c : {206, 208, 805, 807})
  {
    EXPECT_GT(at(c).x, 0) << c;
  }
}

TEST(FaceLabelSteps, EyeAndEarFeaturePoints)
{
  const Built& b = built();
  std::map<int, int> fp;
  lb::eyeAndEarFeaturePoints(params(), b.mesh, b.builder.eye, b.builder.ear, fp);
  const auto at = [&](int code) { return b.mesh.points[fp.at(code)]; };
  EXPECT_GT(at(301).y, at(303).y);
  EXPECT_GT(at(307).x, at(311).x); // the left eye's outer corner further out than its inner
  EXPECT_LT(at(312).x, at(308).x);
  EXPECT_GT(at(1001).y, at(1005).y);
  EXPECT_GT(at(1001).x, 0);
  EXPECT_LT(at(1002).x, 0);
}

TEST(FaceLabelSteps, HeadFeaturePoints)
{
  const Built& b = built();
  std::map<int, int> fp;
  std::map<int, glm::dvec3> pos;
  lb::headFeaturePoints(params(), b.mesh, b.builder.tags, b.builder.crownVertex,
                        b.builder.backColumn, fp, pos);
  EXPECT_EQ(fp.at(1104), b.builder.crownVertex);
  EXPECT_GT(pos.at(1105).y, b.mesh.points[b.builder.crownVertex].y);
  EXPECT_TRUE(pos.count(701));
  const glm::dvec3 tip = b.mesh.points[fp.at(903)];
  for (size_t v = 0; v < b.mesh.points.size(); ++v)
    if (b.mesh.part[v] == PartSkin && b.builder.tags[v].s == 0)
    {
      EXPECT_LE(b.mesh.points[v].z, tip.z);
    }
}

TEST(FaceLabelSteps, ChartTargetsGiveEveryPointItsOwnVertex)
{
  const Built& b = built();
  std::map<int, int> fp;
  std::map<int, glm::dvec3> pos;
  lb::mouthFeaturePoints(params(), b.mesh, b.builder.mouth, fp);
  lb::eyeAndEarFeaturePoints(params(), b.mesh, b.builder.eye, b.builder.ear, fp);
  lb::headFeaturePoints(params(), b.mesh, b.builder.tags, b.builder.crownVertex,
                        b.builder.backColumn, fp, pos);
  lb::chartTargetFeaturePoints(params(), b.mesh, b.builder.tags, fp, pos);
  std::set<int> vertices;
  for (const auto& [code, v] : fp)
  {
    EXPECT_TRUE(vertices.insert(v).second) << code;
    EXPECT_EQ(b.mesh.part[v], PartSkin) << code;
  }
  // what label() found; the points it has beyond these are on the inner parts (pupils, teeth,
  // tongue), which the steps above do not place
  for (const auto& [code, v] : b.builder.fpVertex)
    if (fp.count(code))
    {
      EXPECT_EQ(fp.at(code), v) << code;
    }
    else
    {
      EXPECT_NE(b.mesh.part[v], PartSkin) << code;
    }
  std::map<int, int> twice = fp;
  twice[205] = fp.at(204);
  EXPECT_THROW(lb::chartTargetFeaturePoints(params(), b.mesh, b.builder.tags, twice, pos),
               std::runtime_error);
}

TEST(FaceLabelSteps, EveryFeaturePointOfTheTableIsListed)
{
  const Built& b = built();
  EXPECT_EQ(b.mesh.fpCodes.size(), sfae::featurePointTable().size());
  FaceMesh m = b.mesh;
  m.fpCodes.clear();
  m.fpPositions.clear();
  std::map<int, int> fp = b.builder.fpVertex;
  fp.erase(301);
  EXPECT_THROW(lb::listFeaturePoints(m, fp, b.builder.fpPosition), std::runtime_error);
}

TEST(FaceLabelSteps, ForeheadRowsCountUpFromTheBrows)
{
  const Built& b = built();
  std::set<int> rows;
  for (size_t v = 0; v < b.mesh.points.size(); ++v)
  {
    if (b.mesh.foreheadRow[v] < 0) continue;
    rows.insert(b.mesh.foreheadRow[v]);
    EXPECT_LE(std::abs(b.mesh.foreheadU[v]), 1.0f);
    EXPECT_GE(b.mesh.points[v].y, params().browY - params().browHalfHeight - 1e-9);
  }
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(*rows.begin(), 0);
  EXPECT_EQ(*rows.rbegin() + 1, static_cast<int>(rows.size())); // no gaps
}

TEST(FaceLabelSteps, NasolabialLineIsAConnectedPolylineFromTheNoseDown)
{
  const Built& b = built();
  const auto edges = edgeUse(b.mesh.triangles);
  for (int side = 0; side < 2; ++side)
  {
    const std::vector<int>& line = b.mesh.nasolabial[side];
    ASSERT_GT(line.size(), 3u);
    for (size_t k = 0; k + 1 < line.size(); ++k)
    {
      EXPECT_TRUE(edges.count(std::minmax(line[k], line[k + 1]))) << side << ": " << k;
      EXPECT_GT(b.mesh.points[line[k]].y, b.mesh.points[line[k + 1]].y) << side << ": " << k;
    }
    for (int v : line)
    {
      EXPECT_EQ(b.mesh.points[v].x > 0, side == 0);
    }
  }
}

TEST(FaceLabelSteps, TextureChartIsTheUnitSquare)
{
  const Built& b = built();
  ASSERT_EQ(b.mesh.tcoords.size(), b.mesh.points.size());
  for (const auto& t : b.mesh.tcoords)
  {
    EXPECT_GE(t.x, 0.0f);
    EXPECT_LE(t.x, 1.0f);
  }
  EXPECT_NEAR(b.mesh.tcoords[b.builder.backColumn.front()].y, 0.0f, 1e-6); // the neck's bottom
}

TEST(FaceLabelSteps, FapuOfTheBuiltInFaceAreInTheHumanRange)
{
  const Built& b = built();
  const sfae::Fapu f = lb::faceFapu(b.mesh);
  EXPECT_EQ(f.ES0, b.mesh.fapu.ES0);
  EXPECT_GT(f.ES0, 5.0);
  EXPECT_LT(f.ES0, 8.0);
  EXPECT_GT(f.MW0 / f.ES0, 0.6);
  EXPECT_LT(f.MW0 / f.ES0, 1.2);
  EXPECT_GT(f.ENS0 / f.ES0, 0.5);
  EXPECT_LT(f.ENS0 / f.ES0, 1.5);
  FaceMesh none;
  EXPECT_THROW(lb::faceFapu(none), std::runtime_error);
}
