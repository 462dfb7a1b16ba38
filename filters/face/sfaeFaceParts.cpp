// The separate inner parts: eyeballs (pole at the pupil), teeth arches, tongue, oral cavity.
#include "sfaeFaceBuild.h"

#include <glm/geometric.hpp>

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>

namespace sfae::face
{
namespace
{
// Flips the triangles [first, end) when their normals point the wrong way relative to the
// centroid of their vertices (outward for closed parts, inward for the cavity bag).
void orient(FaceMesh& m, size_t first, bool outward)
{
  glm::dvec3 c(0);
  size_t n = 0;
  for (size_t t = first; t < m.triangles.size(); ++t)
    for (int v : m.triangles[t])
    {
      c += m.points[v];
      ++n;
    }
  c /= double(n);
  double s = 0;
  for (size_t t = first; t < m.triangles.size(); ++t)
  {
    const auto& tri = m.triangles[t];
    const glm::dvec3 a = m.points[tri[0]], b = m.points[tri[1]], d = m.points[tri[2]];
    s += glm::dot(glm::cross(b - a, d - a), (a + b + d) / 3.0 - c);
  }
  if ((s < 0) == outward)
    for (size_t t = first; t < m.triangles.size(); ++t)
      std::swap(m.triangles[t][1], m.triangles[t][2]);
}

// Bands between consecutive rings of equal size (closed loops), ring[r] inner.
template <class Q> void bands(const std::vector<std::vector<int>>& ring, Q quad)
{
  for (size_t r = 0; r + 1 < ring.size(); ++r)
  {
    const size_t n = ring[r].size();
    for (size_t k = 0; k < n; ++k)
    {
      const size_t k1 = (k + 1) % n;
      quad(ring[r][k], ring[r + 1][k], ring[r + 1][k1], ring[r][k1]);
    }
  }
}
} // namespace

void Builder::buildEyeballs()
{
  const double R = P.eyeballRadius;
  const double tp = std::asin(P.irisRadius * P.pupilRatio / R), ti = std::asin(P.irisRadius / R);
  std::vector<double> theta{0.5 * tp, tp, 0.5 * (tp + ti), ti, ti + 0.04};
  const double step = (kPi - theta.back()) / 9.0;
  for (int k = 1; k < 9; ++k)
    theta.push_back(ti + 0.04 + step * k);
  const int n = P.eyeballSegments;
  for (int e = 0; e < 2; ++e)
  {
    const int part = e == 0 ? PartEyeballL : PartEyeballR;
    const int aPupil = e == 0 ? PupilL : PupilR, aIris = e == 0 ? IrisL : IrisR,
              aBall = e == 0 ? EyeballL : EyeballR;
    const glm::dvec3 C = M.eyeCentre[e];
    const size_t first = M.triangles.size();
    VertexTag tag;
    tag.region = RegionInner;
    tag.side = e == 0 ? 1 : -1;
    const int front = vertex(C + glm::dvec3(0, 0, R), part, tag);
    M.area[front] = aPupil;
    fpVertex[e == 0 ? 305 : 306] = front;
    std::vector<std::vector<int>> rings;
    for (size_t r = 0; r < theta.size(); ++r)
    {
      std::vector<int> ring;
      for (int k = 0; k < n; ++k)
      {
        const double ph = 2 * kPi * k / n;
        const glm::dvec3 d{std::sin(theta[r]) * std::cos(ph), std::sin(theta[r]) * std::sin(ph),
                           std::cos(theta[r])};
        const int v = vertex(C + R * d, part, tag);
        M.area[v] = theta[r] <= tp + 1e-9 ? aPupil : theta[r] <= ti + 1e-9 ? aIris : aBall;
        ring.push_back(v);
      }
      rings.push_back(ring);
    }
    const int back = vertex(C - glm::dvec3(0, 0, R), part, tag);
    M.area[back] = aBall;
    for (int k = 0; k < n; ++k)
    {
      triangle(front, rings[0][k], rings[0][(k + 1) % n]);
      triangle(back, rings.back()[(k + 1) % n], rings.back()[k]);
    }
    bands(rings, [&](int a, int b, int c, int d) { quad(a, b, c, d); });
    orient(M, first, true);
  }
}

void Builder::buildTeeth()
{
  // Two arches swept along parabolas; each tooth shows as a waist in the sweep.
  const double widths[] = {0.85, 0.68, 0.78, 0.7, 0.68, 1.0, 0.95};
  const int nAlong = 36, nSec = 10;
  const double yOcc = P.mouthY - 0.15;
  for (int jaw = 0; jaw < 2; ++jaw)
  {
    const bool upper = jaw == 0;
    const int part = upper ? PartTeethUpper : PartTeethLower;
    const int area = upper ? TeethUpper : TeethLower;
    const size_t first = M.triangles.size();
    const double H = P.teethHeight * (upper ? 1.0 : 0.9);
    const double yMid = upper ? yOcc + 0.01 + 0.5 * H : yOcc - 0.01 - 0.5 * H;
    const double zFront = P.teethFrontZ - (upper ? 0.0 : 0.12);
    const double hw = P.teethHalfWidth - (upper ? 0.0 : 0.1);
    // arc length of the half arch, to place the teeth
    auto centre = [&](double t)
    { return glm::dvec3(hw * t, yMid, zFront - P.teethArchDepth * t * t); };
    double halfLen = 0;
    for (int k = 0; k < 200; ++k)
      halfLen += glm::distance(centre(k / 200.0), centre((k + 1) / 200.0));
    double total = 0;
    for (double w : widths)
      total += w;
    VertexTag tag;
    tag.region = RegionInner;
    std::vector<std::vector<int>> rings;
    std::vector<int> poles;
    for (int end = 0; end < 2; ++end)
    {
      const double t = end == 0 ? -1.0 : 1.0;
      const int v = vertex(centre(t), part, tag);
      M.area[v] = area;
      poles.push_back(v);
    }
    for (int a = 1; a < nAlong; ++a)
    {
      const double t = -1.0 + 2.0 * a / nAlong;
      const glm::dvec3 c = centre(t);
      const glm::dvec3 tangent = glm::normalize(glm::dvec3(hw, 0, -2 * P.teethArchDepth * t));
      const glm::dvec3 out{-tangent.z, 0, tangent.x};
      const glm::dvec3 out2 = t * out.x < 0 && std::abs(t) > 1e-12 ? -out : out;
      // position along the half arch in tooth widths -> waist between teeth
      double len = 0;
      for (int k = 0; k < 100; ++k)
        len +=
            glm::distance(centre(std::abs(t) * k / 100.0), centre(std::abs(t) * (k + 1) / 100.0));
      double q = len / halfLen * total, acc = 0, phase = 0;
      for (double w : widths)
      {
        if (q <= acc + w)
        {
          phase = (q - acc) / w;
          break;
        }
        acc += w;
        phase = 1;
      }
      const double waist =
          std::exp(-std::pow(phase / 0.1, 2)) + std::exp(-std::pow((1 - phase) / 0.1, 2));
      const double cap =
          std::sqrt(std::max(0.0, 1 - std::pow(std::max(0.0, (std::abs(t) - 0.9) / 0.1), 2)));
      const double th =
          0.5 * P.teethThickness * (std::abs(t) < 0.35 ? 0.75 : 1.0) * (1 - 0.2 * waist) * cap;
      std::vector<int> ring;
      for (int k = 0; k < nSec; ++k)
      {
        const double ang = 2 * kPi * k / nSec;
        const double cx = std::cos(ang), sy = std::sin(ang);
        const double fx = std::copysign(std::pow(std::abs(cx), 0.6), cx);
        const double fy = std::copysign(std::pow(std::abs(sy), 0.6), sy);
        // the biting edge shows the gaps between teeth
        const bool edge = upper ? fy < 0 : fy > 0;
        const double hh = 0.5 * H * cap * (edge ? 1 - 0.12 * waist : 1.0);
        const int v = vertex(c + out2 * (th * fx) + glm::dvec3(0, hh * fy, 0), part, tag);
        M.area[v] = area;
        ring.push_back(v);
      }
      rings.push_back(ring);
    }
    for (int k = 0; k < nSec; ++k)
    {
      triangle(poles[0], rings.front()[k], rings.front()[(k + 1) % nSec]);
      triangle(poles[1], rings.back()[(k + 1) % nSec], rings.back()[k]);
    }
    bands(rings, [&](int a, int b, int c, int d) { quad(a, b, c, d); });
    orient(M, first, true);
    // 9.8 top of the upper teeth, 9.10 their bottom; 9.11 top of the lower teeth, 9.9 bottom
    const auto& mid = rings[nAlong / 2 - 1];
    int top = mid[0], bottom = mid[0];
    for (int v : mid)
    {
      if (M.points[v].y > M.points[top].y ||
          (M.points[v].y == M.points[top].y && M.points[v].z > M.points[top].z))
        top = v;
      if (M.points[v].y < M.points[bottom].y ||
          (M.points[v].y == M.points[bottom].y && M.points[v].z > M.points[bottom].z))
        bottom = v;
    }
    fpVertex[upper ? 908 : 911] = top;
    fpVertex[upper ? 910 : 909] = bottom;
  }
}

void Builder::buildTongue()
{
  const int nTheta = 16, nPhi = 24;
  const double L = P.tongueLength, W = P.tongueHalfWidth, T = P.tongueThickness;
  const double top = P.mouthY - 0.3;
  const double yc = top - 0.35 * T;
  const double zc = P.tongueFrontZ - 0.5 * L;
  const size_t first = M.triangles.size();
  VertexTag tag;
  tag.region = RegionInner;
  auto at = [&](double th, double ph)
  {
    const double st = std::sin(th);
    const double up = std::sin(ph);
    // flat on top, rounder below; a little wider towards the back
    const double hy = up > 0 ? 0.35 * T : 0.65 * T;
    const double wx = W * (0.75 + 0.25 * (1 - std::cos(th)) / 2);
    return glm::dvec3(wx * st * std::cos(ph), yc + hy * st * up, zc + 0.5 * L * std::cos(th));
  };
  // angles around the long axis at equal steps along the flat cross-section, symmetric about
  // the midline (so 6.2 lies on it and 6.3 / 6.4 mirror each other)
  std::vector<double> phis(nPhi);
  {
    const int q = nPhi / 4, fine = 400;
    auto quarter = [&](double sign)
    {
      std::vector<double> arc(fine + 1, 0.0);
      auto cs = [&](double ph)
      { return glm::dvec2(at(0.5 * kPi, sign * ph).x, at(0.5 * kPi, sign * ph).y); };
      for (int k = 1; k <= fine; ++k)
        arc[k] =
            arc[k - 1] + glm::distance(cs(0.5 * kPi * (k - 1) / fine), cs(0.5 * kPi * k / fine));
      std::vector<double> a(q);
      for (int k = 0; k < q; ++k)
      {
        const size_t i = std::lower_bound(arc.begin(), arc.end(), arc[fine] * k / q) - arc.begin();
        a[k] = 0.5 * kPi * std::min<size_t>(i, fine) / fine;
      }
      return a;
    };
    const std::vector<double> up = quarter(1), down = quarter(-1);
    for (int k = 0; k < q; ++k)
    {
      phis[k] = up[k];
      phis[2 * q - k] = kPi - up[k];
      phis[2 * q + k] = kPi + down[k];
      phis[(4 * q - k) % nPhi] = k == 0 ? 0.0 : 2 * kPi - down[k];
    }
    phis[q] = 0.5 * kPi;
    phis[3 * q] = 1.5 * kPi;
  }
  const int tip = vertex(at(0, 0), PartTongue, tag);
  M.area[tip] = Tongue;
  std::vector<std::vector<int>> rings;
  for (int r = 1; r < nTheta; ++r)
  {
    std::vector<int> ring;
    for (int k = 0; k < nPhi; ++k)
    {
      const int v = vertex(at(kPi * r / nTheta, phis[k]), PartTongue, tag);
      M.area[v] = Tongue;
      ring.push_back(v);
    }
    rings.push_back(ring);
  }
  const int back = vertex(at(kPi, 0), PartTongue, tag);
  M.area[back] = Tongue;
  for (int k = 0; k < nPhi; ++k)
  {
    triangle(tip, rings.front()[k], rings.front()[(k + 1) % nPhi]);
    triangle(back, rings.back()[(k + 1) % nPhi], rings.back()[k]);
  }
  bands(rings, [&](int a, int b, int c, int d) { quad(a, b, c, d); });
  orient(M, first, true);
  fpVertex[601] = tip;
  fpVertex[602] = rings[nTheta / 2 - 1][nPhi / 4];
  fpVertex[603] = rings[nTheta / 3 - 1][0];
  fpVertex[604] = rings[nTheta / 3 - 1][nPhi / 2];
}

void Builder::buildCavity()
{
  // A bag open towards the lips: its rim follows the skin a little behind it, its back is a pole.
  const int nPhi = 32, nTau = 10;
  const double W = P.cavityHalfWidth, H = P.cavityHalfHeight, D = P.cavityDepth;
  const size_t first = M.triangles.size();
  VertexTag tag;
  tag.region = RegionInner;
  std::vector<double> rimZ(nPhi);
  for (int k = 0; k < nPhi; ++k)
  {
    const double ph = 2 * kPi * k / nPhi;
    const double x = W * std::cos(ph), y = P.mouthY + H * std::sin(ph);
    rimZ[k] = std::min(P.cavityRimZ, S.section(x, y).z - 0.4);
  }
  std::vector<std::vector<int>> rings;
  for (int r = 0; r < nTau; ++r)
  {
    const double tau = double(r) / nTau;
    const double f = std::pow(1 - tau * tau, 0.35);
    std::vector<int> ring;
    for (int k = 0; k < nPhi; ++k)
    {
      const double ph = 2 * kPi * k / nPhi;
      const glm::dvec3 x{W * f * std::cos(ph), P.mouthY + H * f * std::sin(ph), rimZ[k] - D * tau};
      const int v = vertex(x, PartCavity, tag);
      M.area[v] = x.y >= P.mouthY ? CavityUpper : CavityLower;
      ring.push_back(v);
    }
    rings.push_back(ring);
  }
  double zb = 0;
  for (double z : rimZ)
    zb += z;
  const int back = vertex({0, P.mouthY, zb / nPhi - D}, PartCavity, tag);
  M.area[back] = CavityUpper;
  for (int k = 0; k < nPhi; ++k)
    triangle(back, rings.back()[(k + 1) % nPhi], rings.back()[k]);
  bands(rings, [&](int a, int b, int c, int d) { quad(a, b, c, d); });
  orient(M, first, false);
}

} // namespace sfae::face
