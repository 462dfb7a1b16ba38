// The steps of Builder::buildSkin (sfaeFaceSkin.cpp), in its order: lay out the chart grid's
// columns and rows (the section rows, then the dome's), place the feature blocks, make the grid's
// vertices and cells, then the ring blocks of mouth, eyes and ears, then raise the hair. Private
// to the face builder: declared here so the unit tests can check each step on its own.
#pragma once

#include "sfaeFaceBuild.h"

#include <vector>

namespace sfae::face::skin
{

/// The grid's columns: chart s of each (from -pi to pi round the head), the equal-azimuth s the
/// neck and crown drift to, and half their count (a multiple of 4).
struct Columns
{
  std::vector<double> s;
  std::vector<double> uniformS;
  int half = 0;
  int count() const { return 2 * half; }
};
/// Grid lines wherever a block needs one, dense at the front.
Columns layoutColumns(const Params& P);

/// The section rows' heights, from the bottom of the neck to the dome's start.
std::vector<double> layoutRows(const Params& P);

/// The dome's rows: polar angle phi of each, by equal arc length along the front midline (fine
/// up to the hairline), and the angle of the last row at or below the hairline.
struct DomeRows
{
  std::vector<double> phi;
  double phiHair = 0;
};
/// Throws when the whole grid would exceed the vertex budget.
DomeRows layoutDomeRows(const Params& P, const Shape& S, const BuildLimits& L, int columns,
                        int sectionRows);

/// Each row's column stride: 1, doubled near the crown where the rows get short.
std::vector<int> columnStrides(const Params& P, const DomeRows& dome, int sectionRows, int columns);

/// Everything the grid is laid out by.
struct GridLayout
{
  Columns columns;
  std::vector<double> rowY; ///< section rows
  DomeRows dome;
  std::vector<int> stride; ///< per row, section and dome rows
  int sectionRows() const { return static_cast<int>(rowY.size()); }
  int rows() const { return static_cast<int>(stride.size()); }
};
GridLayout layoutGrid(const Params& P, const Shape& S, const BuildLimits& L);

/// A rectangle of removed grid cells, [i0, i1] x [j0, j1] grid lines, where a ring block goes;
/// the name says which keys place it.
struct Block
{
  int i0, i1, j0, j1;
  const char* name;
};
struct Blocks
{
  Block mouth;
  Block eye[2], ear[2]; ///< [0] left, [1] right
  std::vector<Block> all() const { return {mouth, eye[0], eye[1], ear[0], ear[1]}; }
  /// A grid vertex strictly inside a block (none there).
  bool vertexInside(int j, int i) const;
  /// A grid cell (its lower-left corner) inside a block.
  bool cellInside(int j, int i) const;
};
/// Throws when a block is narrower than two cells or two blocks overlap.
Blocks placeBlocks(const Params& P, const GridLayout& grid);

/// The grid's vertices, grid[row][column] (-1 inside the blocks and between strided columns).
std::vector<std::vector<int>> gridVertices(Builder& b, const GridLayout& layout,
                                           const Blocks& blocks);
/// The crown's vertex, on top of the dome.
int addCrownVertex(Builder& b);
/// The last grid row at or below the hairline, from `firstRow` (the eye block's top) up.
int lastForeheadRow(const FaceMesh& M, const Params& P, const std::vector<std::vector<int>>& grid,
                    int firstRow);
/// The grid's triangles: its cells outside the blocks, the rows where the stride doubles, and
/// the fan round the crown.
void gridCells(Builder& b, const std::vector<std::vector<int>>& grid, const GridLayout& layout,
               const Blocks& blocks, int crown);

/// How ring 0 of a block is made: a mouth slit (open seam), welded shut (ear rim), lid margins.
enum class RingKind
{
  Slit,
  Welded,
  Lids
};
/// The grid vertices round a block's rectangle, counter-clockwise in the chart.
std::vector<int> boundaryLoop(const std::vector<std::vector<int>>& grid, const Block& block);
/// The rings of a block in the chart, from ring 0 out to the blend rings before its boundary.
struct RingChart
{
  std::vector<double> cn, sn;               ///< per ring position: elliptic angle cos, sin
  std::vector<double> boundaryS, boundaryY; ///< the boundary loop's chart positions
  std::vector<std::vector<double>> s, y;    ///< [ring][position]
  int rings() const { return static_cast<int>(s.size()); }
};
/// The elliptic rings of `heights` (ring 0 shaped by `kind`), through the boundary's angles.
RingChart ellipticRings(const Params& P, const Shape& S, const EllipticFrame& f,
                        const std::vector<double>& boundaryS, const std::vector<double>& boundaryY,
                        const std::vector<double>& heights, RingKind kind, int region);
/// Blend rings from the last ellipse to the boundary, so the cells grow to the grid's size.
void addBlendRings(RingChart& chart, const Params& P);
/// Each boundary position's partner mirrored across the focal axis.
std::vector<int> mirrorPartners(const EllipticFrame& f, const std::vector<double>& boundaryS,
                                const std::vector<double>& boundaryY);
/// An eye-block vertex pulled onto the lids' sphere round the eyeball centre C.
glm::dvec3 lidVertex(const Params& P, const Shape& S, glm::dvec3 x, const VertexTag& t, int r,
                     const glm::dvec3& C);
/// An ear-block vertex pulled out of the head into the ear's leaf.
glm::dvec3 earVertex(const Params& P, const Shape& S, const EllipticFrame& f, glm::dvec3 x,
                     const VertexTag& t, int r, int rings);
/// A ring block: its ring vertices and the triangles between them and to the grid.
RingBlock ringBlock(Builder& b, const std::vector<std::vector<int>>& grid, const Block& block,
                    const EllipticFrame& f, const std::vector<double>& heights, RingKind kind,
                    int region);

/// The hair's volume: the scalp's vertices rise where the hair is.
void raiseHair(const Params& P, const Shape& S, FaceMesh& M, const std::vector<VertexTag>& tags);

} // namespace sfae::face::skin
