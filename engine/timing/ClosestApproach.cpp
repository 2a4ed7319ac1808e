// Closed-form closest approach of linearly moving points (see ClosestApproach.hpp).
#include "engine/timing/ClosestApproach.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mrcr {
namespace {

// Real roots of a x^2 + b x + c = 0 (a != 0 required by callers that want two), in any order;
// returns how many were written. Uses the cancellation-free form of the quadratic formula.
int quadraticRoots(double a, double b, double c, std::array<double, 2>& roots) {
  if (a == 0) {
    if (b == 0) return 0;
    roots[0] = -c / b;
    return 1;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return 0;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  if (q == 0) {
    roots[0] = 0;
    return 1;
  }
  roots[0] = q / a;
  roots[1] = c / q;
  return 2;
}

}  // namespace

double closestApproach(const TimedSegment& p, const TimedSegment& q) {
  const double lo = std::max(p.t0, q.t0), hi = std::min(p.t1, q.t1);
  if (lo > hi) return INFINITY;
  // delta(t) = delta(lo) + w (t - lo): minimise a quadratic over [lo, hi].
  const Vec2 w = p.velocity() - q.velocity();
  const Vec2 d0 = p.at(lo) - q.at(lo);
  double t = 0;
  const double ww = w.squaredNorm();
  if (ww > 0) t = std::clamp(-d0.dot(w) / ww, 0.0, hi - lo);
  return (d0 + w * t).norm();
}

std::optional<TimeInterval> closerThan(const Vec2& p, const TimedSegment& q, double d) {
  const Vec2 v = q.velocity();
  const Vec2 r0 = q.a - p;  // q(t) - p = r0 + v (t - t0)
  const double a = v.squaredNorm(), b = 2 * r0.dot(v), c = r0.squaredNorm() - d * d;
  if (a == 0) {
    if (c < 0) return TimeInterval{q.t0, q.t1};
    return std::nullopt;
  }
  std::array<double, 2> x{};
  if (quadraticRoots(a, b, c, x) < 2) return std::nullopt;
  const double lo = std::max(q.t0, q.t0 + std::min(x[0], x[1]));
  const double hi = std::min(q.t1, q.t0 + std::max(x[0], x[1]));
  if (!(lo <= hi)) return std::nullopt;
  return TimeInterval{lo, hi};
}

std::optional<TimeInterval> conflictingStarts(const TimedSegment& p, const TimedSegment& q, double d) {
  // Coordinates (s, t): s the start, t absolute time. delta(s, t) = A + B s + W t.
  const Vec2 vp = p.velocity(), vq = q.velocity();
  const Vec2 A = p.a - vp * p.t0 - q.a + vq * q.t0;
  const Vec2 B = -vp;
  const Vec2 W = vp - vq;
  const double d2 = d * d;
  auto delta = [&](double s, double t) -> Vec2 { return A + B * s + W * t; };

  double lo = INFINITY, hi = -INFINITY;
  auto take = [&](double s) {
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  };
  // The parallelogram t in [q.t0, q.t1], t - s in [p.t0, p.t1], corners in order.
  const std::array<std::array<double, 2>, 4> corner = {
      {{q.t0 - p.t1, q.t0}, {q.t0 - p.t0, q.t0}, {q.t1 - p.t0, q.t1}, {q.t1 - p.t1, q.t1}}};
  std::array<double, 2> x{};
  for (int i = 0; i < 4; ++i) {
    const auto& c0 = corner[i];
    const auto& c1 = corner[(i + 1) % 4];
    const Vec2 e0 = delta(c0[0], c0[1]);
    if (e0.squaredNorm() <= d2) take(c0[0]);
    // Edge c0 -> c1 crossing the ellipse: |e0 + lambda (e1 - e0)| = d, lambda in [0, 1].
    const Vec2 de = delta(c1[0], c1[1]) - e0;
    const double a = de.squaredNorm();
    if (a == 0) continue;
    const int n = quadraticRoots(a, 2 * e0.dot(de), e0.squaredNorm() - d2, x);
    for (int r = 0; r < n; ++r)
      if (x[r] >= 0 && x[r] <= 1) take(c0[0] + x[r] * (c1[0] - c0[0]));
  }
  // Ellipse points with d|delta|^2/dt = 0, i.e. delta . W = 0: there |perp_W(A + B s)| = d.
  const double ww = W.squaredNorm();
  if (ww > 0) {
    const Vec2 Ap = A - W * (A.dot(W) / ww), Bp = B - W * (B.dot(W) / ww);
    const int n = quadraticRoots(Bp.squaredNorm(), 2 * Ap.dot(Bp), Ap.squaredNorm() - d2, x);
    const double scale = 1e-12 * (1 + std::abs(q.t1) + std::abs(p.t1));
    for (int r = 0; r < (Bp.squaredNorm() > 0 ? n : 0); ++r) {
      const double s = x[r];
      const double t = -(A + B * s).dot(W) / ww;
      if (t >= q.t0 - scale && t <= q.t1 + scale && t - s >= p.t0 - scale && t - s <= p.t1 + scale) take(s);
    }
  }
  if (!(lo <= hi)) return std::nullopt;
  return TimeInterval{lo, hi};
}

}  // namespace mrcr
