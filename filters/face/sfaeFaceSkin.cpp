// The skin: a chart grid over the whole head (columns by azimuth, rows by height, closed over
// the crown with column-halving rows), with ring structures for the mouth, the eyes and the ears
// stitched into rectangular blocks of grid cells.
#include "sfaeFaceBuild.h"
#include "sfaeFaceSkinSteps.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace sfae::face::skin
{
namespace
{
// Sorted knots (duplicates merged) subdivided into equal steps of about spacing(midpoint).
// A head is about 25 cm tall and 60 cm round: a parameter file asking for more grid lines than
// this in one interval is a typo (crown_y 1e6), which would otherwise overflow the counts. The
// whole grid's budget is BuildLimits::maxGridVertices.
constexpr double kMaxGridLines = 20000;

/// How many grid cells of `spacing` fill `len`, at least 1; throws for an absurd count.
int cellCount(double len, double spacing, const char* what)
{
  const double n = std::round(len / spacing);
  if (!std::isfinite(n))
    throw std::runtime_error(std::string("face builder: the ") + what +
                             " cannot be laid out: their length is not a number (a head section "
                             "of zero size?)");
  if (n > kMaxGridLines)
    throw std::runtime_error(std::string("face builder: the ") + what + " ask for " +
                             std::to_string(static_cast<long long>(std::min(n, 1e18))) +
                             " grid lines (at most " + std::to_string(int(kMaxGridLines)) +
                             "): check the head's extent against the mesh spacing");
  return std::max(1, static_cast<int>(n));
}

std::vector<int> intervalCounts(const std::vector<double>& knots,
                                const std::function<double(double)>& spacing, const char* what)
{
  std::vector<int> n;
  for (size_t i = 0; i + 1 < knots.size(); ++i)
    n.push_back(cellCount(knots[i + 1] - knots[i], spacing(0.5 * (knots[i] + knots[i + 1])), what));
  return n;
}

std::vector<double> sortedKnots(std::vector<double> k)
{
  std::sort(k.begin(), k.end());
  std::vector<double> out;
  for (double v : k)
    if (out.empty() || v - out.back() > 1e-6) out.push_back(v);
  return out;
}

std::vector<double> subdivide(const std::vector<double>& knots, const std::vector<int>& n)
{
  std::vector<double> v{knots.front()};
  for (size_t i = 0; i + 1 < knots.size(); ++i)
    for (int k = 1; k <= n[i]; ++k)
      v.push_back(k == n[i] ? knots[i + 1] : knots[i] + (knots[i + 1] - knots[i]) * k / n[i]);
  return v;
}

int indexOf(const std::vector<double>& v, double x, const char* what)
{
  for (size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i] - x) < 1e-6) return static_cast<int>(i);
  throw std::runtime_error(std::string("face builder: no grid line at the ") + what);
}

// Elliptic rings with two changes that keep the triangles at the foci (lip and eye corners, ear
// ends) well shaped: the angle is spread so that ring vertices are evenly spaced near the foci
// instead of bunching there, and each ring is pushed out beyond the focus by about its own
// height, so the rings turn round a corner like a fan.
double spread(double c)
{
  return 2.0 / kPi * std::asin(std::clamp(c, -1.0, 1.0));
}
void ellipse(const EllipticFrame& f, double mu, double c, double sn, double height, double& u,
             double& w)
{
  const double push = 0.7 * height * std::exp(-height / 0.6) * std::pow(1 - std::abs(sn), 2);
  u = f.a * std::cosh(mu) * spread(c) + (c > 0 ? push : c < 0 ? -push : 0.0);
  w = f.a * std::sinh(mu) * sn * (sn >= 0 ? f.kPos : f.kNeg);
}

// A lid ring's offset from the eye's focal axis: ring 0 is the lid margin, an almond through the
// canthi tangent to the iris at the middle; further rings are elliptic plus the margin's
// deviation from its own ellipse, fading out.
void lidRingOffset(const Params& P, const EllipticFrame& f, int r, double mu, double mu0,
                   double cnk, double snk, double& u, double& w)
{
  const double u0 = P.eyeHalfWidth * spread(cnk);
  double w0 = snk >= 0 ? P.irisRadius * std::pow(std::abs(snk), P.upperLidShape) *
                             (1 + P.lidPeakShift * cnk)
                       : -P.irisRadius * std::pow(std::abs(snk), P.lowerLidShape);
  w0 += 0.5 * P.canthalTilt * cnk;
  if (r == 0)
  {
    u = u0;
    w = w0;
  }
  else
  {
    double ue, we, ub, wb;
    ellipse(f, mu, cnk, snk, 0.0, ue, we);
    ellipse(f, mu0, cnk, snk, 0.0, ub, wb);
    const double decay = std::max(0.0, 1.0 - r / 3.0);
    u = ue + decay * (u0 - ub);
    w = we + decay * (w0 - wb);
  }
  // At rest the lids reach over the iris (cover, a fraction of its radius): the margin and every
  // ring of the lid move together, as a lid lowered by a FAP does, and the blend rings beyond
  // take the step to the grid, so the lid grows over the eye instead of bulging at its margin.
  if (snk >= 0)
    w -= P.upperLidCover * P.irisRadius * std::pow(std::abs(snk), P.upperLidShape);
  else
    w += P.lowerLidCover * P.irisRadius * std::pow(std::abs(snk), P.lowerLidShape);
}

// A mouth or ear ring's offset from the focal axis.
void ringOffset(const Params& P, const Shape& S, const EllipticFrame& f, RingKind kind, int region,
                int r, double mu, double height, double cnk, double snk, double& u, double& w)
{
  if (r == 0)
  {
    u = f.a * spread(cnk);
    w = 0;
    if (kind == RingKind::Slit && snk != 0) w = snk > 0 ? 0.5 * P.seamGap : -0.5 * P.seamGap;
    return;
  }
  ellipse(f, mu, cnk, snk, height, u, w);
  // keep every ring outside the open seam, also where the lips taper into the corner
  if (kind == RingKind::Slit && snk != 0) w += snk > 0 ? 0.5 * P.seamGap : -0.5 * P.seamGap;
  if (region == RegionMouth && w > 0)
  {
    // the upper rings follow the Cupid's bow up to the vermilion border, then relax
    const double lambda = std::clamp(1.0 - double(r - P.vermilionRing) / 3.0, 0.0, 1.0);
    w *= 1 + S.bow(u) * lambda;
  }
}
} // namespace

Columns layoutColumns(const Params& P)
{
  const double earHalf = 0.5 * (P.earBlock[1] - P.earBlock[0]);
  const double backS = kPi * P.scaleS;
  const std::vector<double> ck =
      sortedKnots({0, P.eyeBlock[0], P.eyeS, P.eyeBlock[1], P.mouthBlock[1], P.earS - earHalf,
                   P.earS, P.earS + earHalf, backS});
  auto colSpacing = [&](double s)
  {
    if (s < P.faceLimitS) return P.colFace;
    if (s < P.sideLimitS || std::abs(s - P.earS) < earHalf + 1.0) return P.colSide;
    return P.colBack;
  };
  std::vector<int> cn = intervalCounts(ck, colSpacing, "columns (chart_scale, column_spacing)");
  // half the columns a multiple of 4, so the crown rows can halve the count three times
  int half = 0;
  for (int n : cn)
    half += n;
  while (half % 4 != 0)
  {
    ++cn.back();
    ++half;
  }
  const std::vector<double> pos = subdivide(ck, cn);
  Columns c;
  c.half = half;
  const int Nc = 2 * half;
  c.s.resize(Nc);
  for (int i = 0; i < Nc; ++i)
    c.s[i] = i < half ? -pos[half - i] : pos[i - half];
  c.uniformS.resize(Nc);
  for (int i = 0; i < Nc; ++i)
    c.uniformS[i] = (-kPi + 2 * kPi * i / Nc) * P.scaleS;
  return c;
}

std::vector<double> layoutRows(const Params& P)
{
  const std::vector<double> rk = sortedKnots(
      {P.neckBottomY, P.faceBottomY, P.mouthBlock[2], P.mouthY, P.mouthBlock[3], P.eyeBlock[2],
       P.eyeY, P.eyeBlock[3], P.earBlock[2], P.earBlock[3], P.skullStartY});
  auto rowSpacing = [&](double y)
  {
    if (y < P.faceBottomY) return P.rowNeck;
    if (y < P.eyeBlock[3]) return P.rowFace;
    return P.rowForehead;
  };
  return subdivide(rk, intervalCounts(rk, rowSpacing, "rows (neck_bottom_y .. dome_start_y)"));
}

DomeRows layoutDomeRows(const Params& P, const Shape& S, const BuildLimits& L, int Nc, int Js)
{
  DomeRows d;
  const int n = 4000;
  std::vector<double> arc(n + 1, 0.0);
  glm::dvec3 prev = S.dome(0, 0);
  for (int k = 1; k <= n; ++k)
  {
    const glm::dvec3 q = S.dome(0, 0.5 * kPi * k / n);
    arc[k] = arc[k - 1] + glm::distance(q, prev);
    prev = q;
  }
  auto phiAt = [&](double len)
  {
    const size_t k = std::lower_bound(arc.begin(), arc.end(), len) - arc.begin();
    return 0.5 * kPi * std::min<size_t>(k, n) / n;
  };
  double lenHair = 0;
  for (int k = 0; k <= n; ++k)
    if (S.dome(0, 0.5 * kPi * k / n).y <= P.hairlineY) lenHair = arc[k];
  const int n1 = cellCount(lenHair, P.rowForehead, "dome rows (dome_start_y .. hairline_y)");
  const int n2 =
      std::max(2, cellCount(arc[n] - lenHair, P.rowScalp, "dome rows (hairline_y .. crown_y)"));
  const double vertices = double(Nc) * double(Js + n1 + n2);
  if (vertices > L.maxGridVertices)
    throw std::runtime_error("face builder: the parameters ask for a grid of " +
                             std::to_string(Nc) + " columns and " + std::to_string(Js + n1 + n2) +
                             " rows (at most " +
                             std::to_string(static_cast<long long>(L.maxGridVertices)) +
                             " vertices): check the head's extent against the mesh spacing");
  for (int k = 1; k <= n1; ++k)
    d.phi.push_back(phiAt(lenHair * k / n1));
  for (int k = 1; k < n2; ++k)
    d.phi.push_back(phiAt(lenHair + (arc[n] - lenHair) * k / n2));
  d.phiHair = 0.5 * kPi;
  for (double ph : d.phi)
    if (S.dome(0, ph).y <= P.hairlineY + 1e-9) d.phiHair = ph;
  return d;
}

std::vector<int> columnStrides(const Params& P, const DomeRows& dome, int Js, int Nc)
{
  const int J = Js + static_cast<int>(dome.phi.size());
  std::vector<int> stride(J, 1);
  const double r0 = 0.5 * (P.halfWidth(P.skullStartY) +
                           0.5 * (P.frontDepth(P.skullStartY) + P.backDepth(P.skullStartY)));
  for (int j = Js; j < J; ++j)
  {
    stride[j] = stride[j - 1];
    const double circ = 2 * kPi * r0 * std::pow(std::cos(dome.phi[j - Js]), P.domeExponent);
    const double spacing = circ / (Nc / stride[j]);
    if (dome.phi[j - Js] > dome.phiHair && spacing < 0.6 * P.rowScalp &&
        (Nc / stride[j]) % 2 == 0 && Nc / stride[j] / 2 >= 8)
      stride[j] *= 2;
  }
  return stride;
}

GridLayout layoutGrid(const Params& P, const Shape& S, const BuildLimits& L)
{
  GridLayout g;
  g.columns = layoutColumns(P);
  g.rowY = layoutRows(P);
  g.dome = layoutDomeRows(P, S, L, g.columns.count(), g.sectionRows());
  g.stride = columnStrides(P, g.dome, g.sectionRows(), g.columns.count());
  return g;
}

bool Blocks::vertexInside(int j, int i) const
{
  for (const Block& b : all())
    if (i > b.i0 && i < b.i1 && j > b.j0 && j < b.j1) return true;
  return false;
}

bool Blocks::cellInside(int j, int i) const
{
  for (const Block& b : all())
    if (i >= b.i0 && i < b.i1 && j >= b.j0 && j < b.j1) return true;
  return false;
}

Blocks placeBlocks(const Params& P, const GridLayout& grid)
{
  const std::vector<double>& colS = grid.columns.s;
  const std::vector<double>& rowY = grid.rowY;
  const double earHalf = 0.5 * (P.earBlock[1] - P.earBlock[0]);
  Blocks out;
  out.mouth = {indexOf(colS, P.mouthBlock[0], "mouth block"),
               indexOf(colS, P.mouthBlock[1], "mouth block"),
               indexOf(rowY, P.mouthBlock[2], "mouth block"),
               indexOf(rowY, P.mouthBlock[3], "mouth block"), "mouth block (mouth.block)"};
  const int ej0 = indexOf(rowY, P.eyeBlock[2], "eye block"),
            ej1 = indexOf(rowY, P.eyeBlock[3], "eye block");
  out.eye[0] = {indexOf(colS, P.eyeBlock[0], "eye block"),
                indexOf(colS, P.eyeBlock[1], "eye block"), ej0, ej1, "left eye block (eyes.block)"};
  out.eye[1] = {indexOf(colS, -P.eyeBlock[1], "eye block"),
                indexOf(colS, -P.eyeBlock[0], "eye block"), ej0, ej1,
                "right eye block (eyes.block)"};
  const int aj0 = indexOf(rowY, P.earBlock[2], "ear block"),
            aj1 = indexOf(rowY, P.earBlock[3], "ear block");
  out.ear[0] = {indexOf(colS, P.earS - earHalf, "ear block"),
                indexOf(colS, P.earS + earHalf, "ear block"), aj0, aj1,
                "left ear block (ears.block)"};
  out.ear[1] = {indexOf(colS, -P.earS - earHalf, "ear block"),
                indexOf(colS, -P.earS + earHalf, "ear block"), aj0, aj1,
                "right ear block (ears.block)"};
  const std::vector<Block> blocks = out.all();
  for (const Block& b : blocks)
    if (b.i1 - b.i0 < 2 || b.j1 - b.j0 < 2)
      throw std::runtime_error(std::string("face builder: the ") + b.name +
                               " is narrower than two grid cells");
  // A ring block is stitched to the grid vertices round its rectangle; where two rectangles
  // share cells, one's border runs through the other's removed cells (no vertices there).
  for (size_t a = 0; a < blocks.size(); ++a)
    for (size_t b = a + 1; b < blocks.size(); ++b)
      if (blocks[a].i0 < blocks[b].i1 && blocks[b].i0 < blocks[a].i1 &&
          blocks[a].j0 < blocks[b].j1 && blocks[b].j0 < blocks[a].j1)
        throw std::runtime_error(std::string("face builder: the ") + blocks[a].name + " and the " +
                                 blocks[b].name + " overlap: shrink or move one of them");
  return out;
}

std::vector<std::vector<int>> gridVertices(Builder& b, const GridLayout& layout,
                                           const Blocks& blocks)
{
  // Below the face and above the hairline the columns drift to equal azimuth steps, so the neck
  // and the crown get evenly shaped cells.
  const Params& P = b.P;
  const Shape& S = b.S;
  const std::vector<double>& colS = layout.columns.s;
  const std::vector<double>& uniformS = layout.columns.uniformS;
  const int J = layout.rows(), Js = layout.sectionRows(), Nc = layout.columns.count();
  std::vector<std::vector<int>> grid(J, std::vector<int>(Nc, -1));
  auto neckBlend = [&](double y) { return 1 - smoothstep(P.neckBottomY, P.faceBottomY - 0.5, y); };
  for (int j = 0; j < J; ++j)
  {
    for (int i = 0; i < Nc; i += layout.stride[j])
    {
      if (j < Js && blocks.vertexInside(j, i)) continue;
      VertexTag t;
      t.row = j;
      glm::dvec3 x;
      if (j < Js)
      {
        const double w = neckBlend(layout.rowY[j]);
        t.s = colS[i] + w * (uniformS[i] - colS[i]);
        t.y = layout.rowY[j];
        x = S.surface(t.s, t.y);
      }
      else
      {
        const double phi = layout.dome.phi[j - Js];
        const double w = smoothstep(layout.dome.phiHair, 0.5 * kPi, phi);
        t.s = colS[i] + w * (uniformS[i] - colS[i]);
        x = S.dome(t.s, phi);
        t.y = x.y;
        t.dome = true;
      }
      grid[j][i] = b.vertex(x, PartSkin, t);
    }
  }
  return grid;
}

int addCrownVertex(Builder& b)
{
  VertexTag t;
  t.dome = true;
  t.y = b.P.crownY;
  return b.vertex(b.S.dome(0, 0.5 * kPi), PartSkin, t);
}

int lastForeheadRow(const FaceMesh& M, const Params& P, const std::vector<std::vector<int>>& grid,
                    int firstRow)
{
  int last = firstRow;
  for (int j = firstRow; j < static_cast<int>(grid.size()); ++j)
    if (M.points[grid[j][0]].y <= P.hairlineY + 1e-9) last = j;
  return last;
}

void gridCells(Builder& b, const std::vector<std::vector<int>>& grid, const GridLayout& layout,
               const Blocks& blocks, int crown)
{
  const int J = layout.rows(), Nc = layout.columns.count(), half = layout.columns.half;
  const std::vector<int>& stride = layout.stride;
  for (int j = 0; j + 1 < J; ++j)
  {
    const int k0 = stride[j], k1 = stride[j + 1];
    if (k0 == k1)
    {
      for (int i = 0; i < Nc; i += k0)
      {
        if (blocks.cellInside(j, i)) continue;
        const int i1 = (i + k0) % Nc;
        const int a = grid[j][i], bb = grid[j][i1], c = grid[j + 1][i1], d = grid[j + 1][i];
        // Beside the two mirror lines (front and back midline) the shorter diagonal is mirrored,
        // so every cell pair would fan from the same end of its midline edge and the area-weighted
        // normals there would tilt (a dark line down the throat). Alternating the fan by row
        // gives every midline vertex as much surface above as below.
        const bool rightOfMirror = i == half || i == 0, leftOfMirror = i1 == half || i1 == 0;
        if (rightOfMirror != leftOfMirror)
        {
          const bool fanBottom = j % 2 == 0; // fan from the midline vertex of row j, else j + 1
          const bool useAC = rightOfMirror == fanBottom;
          if (useAC)
          {
            b.triangle(a, bb, c);
            b.triangle(a, c, d);
          }
          else
          {
            b.triangle(a, bb, d);
            b.triangle(bb, c, d);
          }
        }
        else
          b.quad(a, bb, c, d);
      }
    }
    else
    {
      for (int i = 0; i < Nc; i += k1)
      {
        const int a = grid[j][i], bb = grid[j][(i + k0) % Nc], c = grid[j][(i + k1) % Nc];
        const int A = grid[j + 1][i], C = grid[j + 1][(i + k1) % Nc];
        b.triangle(a, bb, A);
        b.triangle(bb, C, A);
        b.triangle(bb, c, C);
      }
    }
  }
  for (int i = 0; i < Nc; i += stride[J - 1])
    b.triangle(grid[J - 1][i], grid[J - 1][(i + stride[J - 1]) % Nc], crown);
}

std::vector<int> boundaryLoop(const std::vector<std::vector<int>>& grid, const Block& b)
{
  std::vector<int> loop;
  for (int i = b.i0; i < b.i1; ++i)
    loop.push_back(grid[b.j0][i]);
  for (int j = b.j0; j < b.j1; ++j)
    loop.push_back(grid[j][b.i1]);
  for (int i = b.i1; i > b.i0; --i)
    loop.push_back(grid[b.j1][i]);
  for (int j = b.j1; j > b.j0; --j)
    loop.push_back(grid[j][b.i0]);
  return loop;
}

RingChart ellipticRings(const Params& P, const Shape& S, const EllipticFrame& f,
                        const std::vector<double>& bs, const std::vector<double>& by,
                        const std::vector<double>& heights, RingKind kind, int region)
{
  const int N = static_cast<int>(bs.size());
  RingChart rc;
  rc.cn.resize(N);
  rc.sn.resize(N);
  rc.boundaryS = bs;
  rc.boundaryY = by;
  for (int k = 0; k < N; ++k)
  {
    double mu;
    f.coords(bs[k], by[k], mu, rc.cn[k], rc.sn[k]);
  }
  const int E = static_cast<int>(heights.size());
  rc.s.assign(E, std::vector<double>(N));
  rc.y = rc.s;
  const double mu0 = std::asinh(P.irisRadius / f.a);
  for (int r = 0; r < E; ++r)
  {
    const double mu = std::asinh(heights[r] / f.a);
    for (int k = 0; k < N; ++k)
    {
      double u, w;
      if (kind == RingKind::Lids)
        lidRingOffset(P, f, r, mu, mu0, rc.cn[k], rc.sn[k], u, w);
      else
        ringOffset(P, S, f, kind, region, r, mu, heights[r], rc.cn[k], rc.sn[k], u, w);
      f.chart(u, w, rc.s[r][k], rc.y[r][k]);
    }
  }
  return rc;
}

void addBlendRings(RingChart& rc, const Params& P)
{
  const std::vector<double>&bs = rc.boundaryS, &by = rc.boundaryY;
  const int N = static_cast<int>(bs.size());
  const int E = rc.rings();
  double gap = 0;
  for (int k = 0; k < N; ++k)
    gap += std::hypot(bs[k] - rc.s[E - 1][k], by[k] - rc.y[E - 1][k]);
  gap /= N;
  const int B = std::clamp(static_cast<int>(std::lround(gap / (1.1 * P.rowFace))) - 1, 0, 8);
  for (int q = 1; q <= B; ++q)
  {
    const double t = double(q) / (B + 1);
    std::vector<double> s2(N), y2(N);
    for (int k = 0; k < N; ++k)
    {
      s2[k] = rc.s[E - 1][k] + t * (bs[k] - rc.s[E - 1][k]);
      y2[k] = rc.y[E - 1][k] + t * (by[k] - rc.y[E - 1][k]);
    }
    rc.s.push_back(s2);
    rc.y.push_back(y2);
  }
}

std::vector<int> mirrorPartners(const EllipticFrame& f, const std::vector<double>& bs,
                                const std::vector<double>& by)
{
  const int N = static_cast<int>(bs.size());
  std::vector<int> mirror(N);
  for (int k = 0; k < N; ++k)
  {
    double u, w;
    f.local(bs[k], by[k], u, w);
    double best = 1e30;
    for (int q = 0; q < N; ++q)
    {
      double u2, w2;
      f.local(bs[q], by[q], u2, w2);
      const double d = std::hypot(u2 - u, w2 + w);
      if (d < best)
      {
        best = d;
        mirror[k] = q;
      }
    }
  }
  return mirror;
}

glm::dvec3 lidVertex(const Params& P, const Shape& S, glm::dvec3 x, const VertexTag& t, int r,
                     const glm::dvec3& C)
{
  // Pulled onto a sphere just outside the eyeball (fully at the margin, less on each further
  // ring), keeping the chart's x, y where the sphere is seen face on; every eye-block vertex
  // stays outside that sphere, so the lids never cut the eyeball.
  const double Rl = P.eyeballRadius + P.lidGap;
  const double thick = P.lidThickness[std::min<size_t>(r, P.lidThickness.size() - 1)];
  const double Rr = Rl + thick;
  if (r < P.lidRings)
  {
    const glm::dvec3 q = S.section(t.s, t.y);
    double dx = q.x - C.x, dy = q.y - C.y;
    const double d = std::hypot(dx, dy), dmax = 0.97 * Rr;
    if (d > dmax)
    {
      // beyond the sphere's outline (eye corners, outer lid rings): stay on the outline
      dx *= dmax / d;
      dy *= dmax / d;
    }
    const glm::dvec3 onSphere{C.x + dx, C.y + dy, C.z + std::sqrt(Rr * Rr - dx * dx - dy * dy)};
    const double pull = 1.0 - double(r) / P.lidRings;
    x += pull * (onSphere - x);
  }
  // the upper lid crease: the first ring beyond the lid sinks towards the eyeball, so the
  // orbital skin above folds over the lid
  if (r == P.lidRings && t.sn > 0) x -= P.lidCrease * std::pow(t.sn, 0.7) * glm::normalize(x - C);
  const double minR = Rl + (r < P.lidRings ? thick : P.lidThickness.back());
  if (glm::distance(x, C) < minR) x = C + minR * glm::normalize(x - C);
  return x;
}

glm::dvec3 earVertex(const Params& P, const Shape& S, const EllipticFrame& f, glm::dvec3 x,
                     const VertexTag& t, int r, int T)
{
  // The ear: a leaf pulled out of the head and leaning back; ring 0 is its rim. The front half
  // of the slit (sn < 0) becomes the outer face: a rolled helix along the rim, the scapha inside
  // it and the concha bowl in front of the ear canal. The lower end is the lobe: it stands off
  // nearly as far as the helix and stays flat.
  const double q = double(r) / T; // 0 at the rim, 1 where the leaf joins the head
  const double fall = std::pow(1.0 - q, 1.3);
  const double lobe = 1 - smoothstep(-0.95, -0.55, t.cn);
  const double rimEnd = t.cn > 0 ? 0.45 : 0.15 + P.earLobe * lobe;
  // the lift tapers slowly towards the lobe end, so the lobe slopes into the cheek instead of
  // standing on a shelf whose underside shades as a dark notch
  const double rim =
      rimEnd + (1 - rimEnd) * std::pow(std::max(0.0, 1 - t.cn * t.cn), t.cn > 0 ? 0.35 : 0.5);
  const double a = S.azimuth(t.s);
  const glm::dvec3 n{std::sin(a), 0, std::cos(a)};
  const glm::dvec3 back = f.side * glm::dvec3{std::cos(a), 0, -std::sin(a)};
  double outer = 0;
  if (t.sn < 0)
  {
    const double bowl = bell((t.cn + 0.15) / 0.8) * (1 - lobe);
    const double helix =
        P.earHelix * bell((q - P.earHelixAt) / P.earHelixAt) * (1 - 0.6 * lobe) * std::sqrt(rim);
    const double scapha = 0.35 * P.earConcha * bell((q - 0.38) / 0.2) * (1 - lobe) *
                          (1 - smoothstep(0.5, 0.85, t.cn));
    const double concha = P.earConcha * bell((q - 0.62) / 0.26) * bowl;
    // the antihelix: a ridge between the scapha and the concha, from above the concha down to
    // the antitragus; the tragus: a flap at the front attachment, over the canal
    const double antihelix = P.earAntihelix * bell((q - P.earAntihelixAt) / 0.16) * (1 - lobe) *
                             (1 - smoothstep(0.55, 0.9, t.cn));
    const double tragus = P.earTragus * bell((q - 0.88) / 0.14) * bell((t.cn + 0.2) / 0.3);
    outer = helix + antihelix + tragus - scapha - concha;
  }
  // the hollows never sink the outer face back to the head (nor through the back face)
  const double lift = P.earProtrusion * fall * rim;
  x += n * (lift + std::max(outer, -0.6 * lift)) + back * (P.earBack * fall * rim);
  return x;
}

RingBlock ringBlock(Builder& b, const std::vector<std::vector<int>>& grid, const Block& block,
                    const EllipticFrame& f, const std::vector<double>& heights, RingKind kind,
                    int region)
{
  const std::vector<int> loop = boundaryLoop(grid, block);
  const int N = static_cast<int>(loop.size());
  std::vector<double> bs(N), by(N);
  for (int k = 0; k < N; ++k)
  {
    bs[k] = b.tags[loop[k]].s;
    by[k] = b.tags[loop[k]].y;
  }
  RingChart rc = ellipticRings(b.P, b.S, f, bs, by, heights, kind, region);
  addBlendRings(rc, b.P);
  const int T = rc.rings(); // rings inside the boundary
  // the mirror partner welds ring 0 of the ears
  const std::vector<int> mirror = mirrorPartners(f, bs, by);

  const glm::dvec3 C = region == RegionEye ? b.M.eyeCentre[f.side > 0 ? 0 : 1] : glm::dvec3(0);
  RingBlock rb;
  rb.cn = rc.cn;
  rb.sn = rc.sn;
  rb.ring.assign(T + 1, std::vector<int>(N, -1));
  for (int r = 0; r < T; ++r)
  {
    for (int k = 0; k < N; ++k)
    {
      if (kind == RingKind::Welded && r == 0 && mirror[k] < k)
      {
        rb.ring[0][k] = rb.ring[0][mirror[k]];
        continue;
      }
      VertexTag t;
      t.region = region;
      t.s = rc.s[r][k];
      t.y = rc.y[r][k];
      t.side = f.side;
      t.ring = r;
      t.rings = T;
      t.cn = rb.cn[k];
      t.sn = rb.sn[k];
      glm::dvec3 x = b.S.surface(t.s, t.y);
      if (region == RegionEye)
        x = lidVertex(b.P, b.S, x, t, r, C);
      else if (region == RegionEar)
        x = earVertex(b.P, b.S, f, x, t, r, T);
      rb.ring[r][k] = b.vertex(x, PartSkin, t);
    }
  }
  rb.ring[T] = loop;
  for (int r = 0; r < T; ++r)
    for (int k = 0; k < N; ++k)
    {
      const int k1 = (k + 1) % N;
      const int a = rb.ring[r][k], bb = rb.ring[r][k1], c = rb.ring[r + 1][k1],
                d = rb.ring[r + 1][k];
      if (a == bb) // welded rim at a focus: a fan triangle
        b.triangle(a, d, c);
      else
        b.quad(a, d, c, bb);
    }
  return rb;
}

void raiseHair(const Params& P, const Shape& S, FaceMesh& M, const std::vector<VertexTag>& tags)
{
  // From nothing at the hairline to the thickness for its height over a ramp that depends on the
  // azimuth (long at the forehead, where the hair sweeps back, short at the nape, where a bob
  // ends in an edge), away from the head's vertical axis (from a point below the crown over the
  // dome), so the hair reads as a layer over the skull and not as paint. A side parting is a
  // groove along x = partX. Beside and behind the ear the hair lies close (the leaf stands clear
  // of it); over the ear block's top the volume returns, carried by the rings where the leaf
  // joins the head.
  const double C = P.hairEarClearance, Cb = P.hairEarClearanceBack;
  for (size_t v = 0; v < M.points.size(); ++v)
  {
    const VertexTag& t = tags[v];
    if (M.part[v] != PartSkin || t.region == RegionEye || t.region == RegionMouth) continue;
    glm::dvec3& x = M.points[v];
    const double ey = t.dome ? x.y : t.y;
    const double d = S.hairDistance(t.s, ey);
    if (d <= 0) continue;
    const double overTop = smoothstep(P.earBlock[3] - C, P.earBlock[3], ey);
    double clear;
    if (t.region == RegionEar)
      clear = overTop * smoothstep(0.55, 0.95, double(t.ring) / t.rings);
    else
    {
      const double as = std::abs(t.s);
      const double front = std::max(0.0, P.earBlock[0] - as) / C;
      const double behind = std::max(0.0, as - P.earBlock[1]) / Cb;
      const double below = std::max(0.0, P.earBlock[2] - ey) / C;
      clear = std::max(smoothstep(0.0, 1.0, std::hypot(std::max(front, behind), below)), overTop);
    }
    const double az = std::abs(S.azimuth(t.s)) * 180.0 / kPi;
    // ease-out: the hair rises fastest at the hairline, where its colour is still blending in,
    // and is level where it is fully hair-coloured (a smoothstep put the steepest, darkest part
    // of the rise inside the dark hair and drew a dark ridge along the hairline)
    const double rise = std::min(1.0, d / P.hairRamp(az));
    double w = P.hairThickness(ey) * (1 - (1 - rise) * (1 - rise)) * clear;
    if (x.z > P.partBackZ && ey > P.hairlineY - 2.0)
      w *= 1 - P.partDepth * bell((x.x - P.partX) / P.partWidth) *
                   smoothstep(P.partBackZ, P.partBackZ + 2.0, x.z);
    // horizontal up to the midline hairline (the forehead rows keep their heights), then from
    // the axis point at that height towards the crown
    const glm::dvec3 axis{0, std::min(x.y, P.hairlineY), 0};
    x += w * glm::normalize(x - axis);
  }
}

} // namespace sfae::face::skin

namespace sfae::face
{

int Builder::vertex(const glm::dvec3& x, int part, const VertexTag& tag)
{
  M.points.push_back(x);
  M.part.push_back(part);
  M.area.push_back(-1);
  tags.push_back(tag);
  return static_cast<int>(M.points.size()) - 1;
}

void Builder::triangle(int a, int b, int c)
{
  M.triangles.push_back({a, b, c});
}

void Builder::quad(int a, int b, int c, int d)
{
  const double ac = glm::distance(M.points[a], M.points[c]);
  const double bd = glm::distance(M.points[b], M.points[d]);
  if (ac <= bd)
  {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  else
  {
    triangle(a, b, d);
    triangle(b, c, d);
  }
}

void Builder::buildSkin()
{
  using namespace skin;
  const GridLayout layout = layoutGrid(P, S, L);
  const Blocks blocks = placeBlocks(P, layout);
  const std::vector<std::vector<int>> grid = gridVertices(*this, layout, blocks);
  crownVertex = addCrownVertex(*this);
  foreheadFirstRow = blocks.eye[0].j1;
  foreheadLastRow = lastForeheadRow(M, P, grid, foreheadFirstRow);
  gridCells(*this, grid, layout, blocks, crownVertex);
  // What the labelling and the inner parts need of the grid: its top row and back midline.
  const int J = layout.rows(), Nc = layout.columns.count();
  for (int i = 0; i < Nc; i += layout.stride[J - 1])
    crownRow.push_back(grid[J - 1][i]);
  for (int j = 0; j < J; ++j)
    backColumn.push_back(grid[j][0]);

  // The eyeballs' centres first: the lids are built round them.
  for (int e = 0; e < 2; ++e)
  {
    const double side = e == 0 ? 1 : -1;
    const glm::dvec3 c = S.section(side * P.eyeS, P.eyeY);
    M.eyeCentre[e] = {c.x, P.eyeY, P.eyeballZ};
  }
  M.eyeRadius = P.eyeballRadius;
  mouth = ringBlock(*this, grid, blocks.mouth, S.mouthFrame(), P.mouthRings, RingKind::Slit,
                    RegionMouth);
  std::vector<double> eyeHeights{P.irisRadius};
  for (double h : P.eyeRings)
    eyeHeights.push_back(h);
  for (int e = 0; e < 2; ++e)
  {
    eye[e] = ringBlock(*this, grid, blocks.eye[e], S.eyeFrame(e == 0 ? 1 : -1), eyeHeights,
                       RingKind::Lids, RegionEye);
    ear[e] = ringBlock(*this, grid, blocks.ear[e], S.earFrame(e == 0 ? 1 : -1), P.earRings,
                       RingKind::Welded, RegionEar);
  }
  raiseHair(P, S, M, tags);
}

} // namespace sfae::face
