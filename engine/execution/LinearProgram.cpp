// ORCA's linear programs (ISRR 2009 Sec. 5.2), following RVO2's linearProgram1/2/3.
#include "engine/execution/LinearProgram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrcr {
namespace {

constexpr double kEpsilon = 1e-9;  // RVO2's RVO_EPSILON, for (almost) parallel lines

// Optimum on line `line_no` subject to lines [0, line_no) and the speed disc.
bool linearProgram1(const std::vector<OrcaLine>& lines, std::size_t line_no, double radius, const Vec2& opt,
                    bool direction_opt, Vec2& result) {
  const OrcaLine& line = lines[line_no];
  const double dot = line.point.dot(line.direction);
  const double discriminant = dot * dot + radius * radius - line.point.squaredNorm();
  if (discriminant < 0) return false;  // the speed disc misses the line
  const double root = std::sqrt(discriminant);
  double t_left = -dot - root, t_right = -dot + root;
  for (std::size_t i = 0; i < line_no; ++i) {
    const double denominator = det(line.direction, lines[i].direction);
    const double numerator = det(lines[i].direction, line.point - lines[i].point);
    if (std::abs(denominator) <= kEpsilon) {
      if (numerator < 0) return false;  // parallel and on the wrong side
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0)
      t_right = std::min(t_right, t);
    else
      t_left = std::max(t_left, t);
    if (t_left > t_right) return false;
  }
  if (direction_opt) {
    result = line.point + (opt.dot(line.direction) > 0 ? t_right : t_left) * line.direction;
  } else {
    const double t = line.direction.dot(opt - line.point);
    result = line.point + std::clamp(t, t_left, t_right) * line.direction;
  }
  return true;
}

}  // namespace

std::size_t linearProgram2(const std::vector<OrcaLine>& lines, double max_speed, const Vec2& preferred,
                           bool direction_opt, Vec2& result) {
  if (direction_opt)
    result = preferred * max_speed;
  else if (preferred.squaredNorm() > max_speed * max_speed)
    result = preferred.normalized() * max_speed;
  else
    result = preferred;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) > 0) {
      const Vec2 previous = result;
      if (!linearProgram1(lines, i, max_speed, preferred, direction_opt, result)) {
        result = previous;
        return i;
      }
    }
  }
  return lines.size();
}

void linearProgram3(const std::vector<OrcaLine>& lines, std::size_t obstacle_lines, std::size_t begin_line,
                    double max_speed, Vec2& result) {
  double distance = 0;
  for (std::size_t i = begin_line; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) <= distance) continue;
    // Result penetrates line i more than the current worst: optimise on the projected lines.
    std::vector<OrcaLine> projected(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(obstacle_lines));
    for (std::size_t j = obstacle_lines; j < i; ++j) {
      OrcaLine line;
      const double determinant = det(lines[i].direction, lines[j].direction);
      if (std::abs(determinant) <= kEpsilon) {
        if (lines[i].direction.dot(lines[j].direction) > 0) continue;  // same direction
        line.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        line.point = lines[i].point +
                     (det(lines[j].direction, lines[i].point - lines[j].point) / determinant) * lines[i].direction;
      }
      line.direction = (lines[j].direction - lines[i].direction).normalized();
      projected.push_back(line);
    }
    const Vec2 previous = result;
    const Vec2 normal(-lines[i].direction.y(), lines[i].direction.x());
    // Failure here is floating-point error only (the result is feasible by construction): keep it.
    if (linearProgram2(projected, max_speed, normal, true, result) < projected.size()) result = previous;
    distance = det(lines[i].direction, lines[i].point - result);
  }
}

Vec2 solveOrca(const std::vector<OrcaLine>& lines, std::size_t obstacle_lines, double max_speed,
               const Vec2& preferred) {
  Vec2 result;
  const std::size_t failed = linearProgram2(lines, max_speed, preferred, false, result);
  if (failed < lines.size()) linearProgram3(lines, obstacle_lines, failed, max_speed, result);
  return result;
}

}  // namespace mrcr
