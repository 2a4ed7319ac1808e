// The 2-D linear programs of ORCA (van den Berg, Guy, Lin, Manocha, "Reciprocal n-body collision
// avoidance", ISRR 2009, Sec. 5.2; the RVO2 library's linearProgram1/2/3): the velocity inside the
// disc of radius max_speed, in every admissible half-plane, closest to the preferred one; when
// the half-planes of other robots leave nothing, the velocity that least penetrates them while
// the obstacle half-planes stay hard. Written here because Debian packages no ORCA library; the
// algorithm follows RVO2 line by line, in double precision.
#pragma once
#include <cstddef>
#include <vector>

#include "engine/model/Instance.hpp"

namespace mrcr {

// A directed line; the admissible half-plane of velocities lies to its left.
struct OrcaLine {
  Vec2 point{0, 0};
  Vec2 direction{1, 0};
};

inline double det(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// linearProgram2: returns lines.size() on success, else the index of the first line it failed on
// (result then holds the best velocity before that line).
std::size_t linearProgram2(const std::vector<OrcaLine>& lines, double max_speed, const Vec2& preferred,
                           bool direction_opt, Vec2& result);

// linearProgram3: lines [0, obstacle_lines) are hard; from begin_line on, minimises the largest
// penetration into the others.
void linearProgram3(const std::vector<OrcaLine>& lines, std::size_t obstacle_lines, std::size_t begin_line,
                    double max_speed, Vec2& result);

// Both, as ORCA calls them.
Vec2 solveOrca(const std::vector<OrcaLine>& lines, std::size_t obstacle_lines, double max_speed, const Vec2& preferred);

}  // namespace mrcr
