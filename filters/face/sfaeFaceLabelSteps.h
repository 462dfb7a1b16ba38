// The steps of Builder::label (sfaeFaceLabels.cpp), in its order: the skin's specific areas, the
// albedo, the feature points the construction fixes and those placed by chart targets, the
// forehead rows, the nasolabial lines, the texture chart and the FAPU. Private to the face
// builder: declared here so the unit tests can check each step on its own.
#pragma once

#include "sfaeFaceBuild.h"

#include <map>
#include <vector>

namespace sfae::face::labels
{

/// The specific area of a skin vertex, from where the construction put it (ears, lids, dome)
/// and otherwise from the face's chart; `muNL` is the mouth rings' elliptic radius of the
/// nasolabial fold.
int skinArea(const Params& P, const Shape& S, double muNL, const VertexTag& t, const glm::dvec3& x);
/// The area of a point of the face's front (not ear, lid, dome nor neck) by its chart position.
int faceArea(const Params& P, const Shape& S, double muNL, double s, double y, bool left);
/// M.area of every skin vertex (the inner parts keep theirs).
void labelSkinAreas(const Params& P, const Shape& S, FaceMesh& M,
                    const std::vector<VertexTag>& tags);

/// The albedo of a vertex of area `area`.
Rgb vertexColour(const Params& P, const Shape& S, int area, const VertexTag& t,
                 const glm::dvec3& x);
/// The lids' skin: the lash line along the margins, a little shadow over the orbit.
Rgb lidColour(const Params& P, const VertexTag& t);
/// The ear's leaf, and the hair it takes where it joins the head.
Rgb earColour(const Params& P, const Shape& S, const VertexTag& t);
/// The rest of the skin: blush, nose tint, lips, brows, hair, the parting.
Rgb skinColour(const Params& P, const Shape& S, const VertexTag& t, const glm::dvec3& x);
/// M.colour of every vertex.
void albedo(const Params& P, const Shape& S, FaceMesh& M, const std::vector<VertexTag>& tags);

/// The feature points on the mouth's rings: lip corners, midpoints, contour midpoints and the
/// Cupid's bow peaks.
void mouthFeaturePoints(const Params& P, const FaceMesh& M, const RingBlock& mouth,
                        std::map<int, int>& fpVertex);
/// The feature points on the eyes' and ears' rings.
void eyeAndEarFeaturePoints(const Params& P, const FaceMesh& M, const RingBlock (&eye)[2],
                            const RingBlock (&ear)[2], std::map<int, int>& fpVertex);
/// The crown, the back of the head, the spine's top and the nose tip.
void headFeaturePoints(const Params& P, const FaceMesh& M, const std::vector<VertexTag>& tags,
                       int crownVertex, const std::vector<int>& backColumn,
                       std::map<int, int>& fpVertex, std::map<int, glm::dvec3>& fpPosition);
/// The other feature points (and their mirror twins): the nearest free skin vertex of the
/// chart to each target of the parameters. Throws when two points fall on one vertex.
void chartTargetFeaturePoints(const Params& P, const FaceMesh& M,
                              const std::vector<VertexTag>& tags, std::map<int, int>& fpVertex,
                              const std::map<int, glm::dvec3>& fpPosition);
/// M.featurePoint, M.fpCodes and M.fpPositions; throws naming the points without a place.
void listFeaturePoints(FaceMesh& M, const std::map<int, int>& fpVertex,
                       const std::map<int, glm::dvec3>& fpPosition);

/// M.foreheadRow and M.foreheadU: the grid rows from the brow line up to the hairline.
void foreheadRows(const Params& P, FaceMesh& M, const std::vector<VertexTag>& tags,
                  int foreheadLastRow);
/// M.nasolabial: per side the fold ring's vertices within the furrow's angles, from the nose
/// wing down.
void nasolabialLines(const Params& P, FaceMesh& M, const RingBlock& mouth);
/// M.tcoords: the chart, u round the head, v up from the neck to the crown.
void textureChart(const Params& P, FaceMesh& M, const std::vector<VertexTag>& tags);
/// The FAPU measured from M's feature points; throws when the parameters make one non-positive.
Fapu faceFapu(const FaceMesh& M);

} // namespace sfae::face::labels
