// ORCA half-planes, following RVO2's Agent::computeNewVelocity (ISRR 2009, Sec. 4 and 6) in
// double precision. Every obstacle vertex here is convex (rectangles), which removes RVO2's
// non-convex branches.
#include "engine/execution/OrcaLines.hpp"

#include <cmath>
#include <limits>

namespace mrcr {
namespace {

constexpr double kOrcaEpsilon = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 perp(const Vec2& d) { return {-d.y(), d.x()}; }

// The left and right tangents from the origin-centred relative position `rel` to a disc of `radius`.
Vec2 leftLeg(const Vec2& rel, double radius) {
  const double dist_sq = rel.squaredNorm();
  const double leg = std::sqrt(std::max(dist_sq - radius * radius, 0.0));
  return Vec2(rel.x() * leg - rel.y() * radius, rel.x() * radius + rel.y() * leg) / dist_sq;
}
Vec2 rightLeg(const Vec2& rel, double radius) {
  const double dist_sq = rel.squaredNorm();
  const double leg = std::sqrt(std::max(dist_sq - radius * radius, 0.0));
  return Vec2(rel.x() * leg + rel.y() * radius, -rel.x() * radius + rel.y() * leg) / dist_sq;
}

}  // namespace

void addObstacleLines(const OrcaAgent& agent, const std::vector<ObstacleEdge>& edges, double time_horizon,
                      std::vector<OrcaLine>& lines) {
  const double inv_tau = 1.0 / time_horizon;
  for (const ObstacleEdge& edge : edges) {
    const double radius = edge.radius;
    const Vec2 rel1 = edge.point - agent.position;
    const Vec2 rel2 = edge.next_point - agent.position;
    // Already covered by the line of a nearer edge?
    bool covered = false;
    for (const OrcaLine& line : lines)
      if (det(inv_tau * rel1 - line.point, line.direction) - inv_tau * radius >= -kOrcaEpsilon &&
          det(inv_tau * rel2 - line.point, line.direction) - inv_tau * radius >= -kOrcaEpsilon) {
        covered = true;
        break;
      }
    if (covered) continue;

    const double dist_sq1 = rel1.squaredNorm(), dist_sq2 = rel2.squaredNorm();
    const double radius_sq = radius * radius;
    const Vec2 edge_vector = edge.next_point - edge.point;
    const double s = (-rel1).dot(edge_vector) / edge_vector.squaredNorm();
    const double dist_sq_line = (-rel1 - s * edge_vector).squaredNorm();

    // Already touching: the line through the origin that leads straight out.
    if (s < 0 && dist_sq1 <= radius_sq) {
      lines.push_back({Vec2(0, 0), Vec2(-rel1.y(), rel1.x()).normalized()});
      continue;
    }
    if (s > 1 && dist_sq2 <= radius_sq) {
      if (det(rel2, edge.next_direction) >= 0) lines.push_back({Vec2(0, 0), Vec2(-rel2.y(), rel2.x()).normalized()});
      continue;
    }
    if (s >= 0 && s < 1 && dist_sq_line <= radius_sq) {
      lines.push_back({Vec2(0, 0), -edge.direction});
      continue;
    }

    // No collision: the legs of the truncated velocity obstacle. Seen obliquely, one vertex
    // defines both.
    Vec2 left_leg, right_leg;
    Vec2 p1 = edge.point, p2 = edge.next_point;
    Vec2 dir1 = edge.direction, prev1 = edge.prev_direction, dir2 = edge.next_direction;
    bool single_vertex = false;
    if (s < 0 && dist_sq_line <= radius_sq) {
      p2 = p1;
      dir2 = edge.direction;
      single_vertex = true;
      left_leg = leftLeg(rel1, radius);
      right_leg = rightLeg(rel1, radius);
    } else if (s > 1 && dist_sq_line <= radius_sq) {
      p1 = p2;
      dir1 = edge.next_direction;
      prev1 = edge.direction;
      single_vertex = true;
      left_leg = leftLeg(rel2, radius);
      right_leg = rightLeg(rel2, radius);
    } else {
      left_leg = leftLeg(rel1, radius);
      right_leg = rightLeg(rel2, radius);
    }
    // A leg never points into the neighbouring edge: it takes that edge's cut-off instead, and a
    // velocity projected onto such a "foreign" leg adds no line.
    bool left_foreign = false, right_foreign = false;
    if (det(left_leg, -prev1) >= 0) {
      left_leg = -prev1;
      left_foreign = true;
    }
    if (det(right_leg, dir2) <= 0) {
      right_leg = dir2;
      right_foreign = true;
    }
    const Vec2 left_cutoff = inv_tau * (p1 - agent.position);
    const Vec2 right_cutoff = inv_tau * (p2 - agent.position);
    const Vec2 cutoff_vec = right_cutoff - left_cutoff;
    const Vec2& vel = agent.velocity;
    const double t = single_vertex ? 0.5 : (vel - left_cutoff).dot(cutoff_vec) / cutoff_vec.squaredNorm();
    const double t_left = (vel - left_cutoff).dot(left_leg);
    const double t_right = (vel - right_cutoff).dot(right_leg);

    if ((t < 0 && t_left < 0) || (single_vertex && t_left < 0 && t_right < 0)) {
      const Vec2 w = (vel - left_cutoff).normalized();
      lines.push_back({left_cutoff + radius * inv_tau * w, Vec2(w.y(), -w.x())});
      continue;
    }
    if (t > 1 && t_right < 0) {
      const Vec2 w = (vel - right_cutoff).normalized();
      lines.push_back({right_cutoff + radius * inv_tau * w, Vec2(w.y(), -w.x())});
      continue;
    }
    const double d_cutoff =
        (t < 0 || t > 1 || single_vertex) ? kInf : (vel - (left_cutoff + t * cutoff_vec)).squaredNorm();
    const double d_left = t_left < 0 ? kInf : (vel - (left_cutoff + t_left * left_leg)).squaredNorm();
    const double d_right = t_right < 0 ? kInf : (vel - (right_cutoff + t_right * right_leg)).squaredNorm();
    if (d_cutoff <= d_left && d_cutoff <= d_right) {
      const Vec2 direction = -dir1;
      lines.push_back({left_cutoff + radius * inv_tau * perp(direction), direction});
    } else if (d_left <= d_right) {
      if (left_foreign) continue;
      lines.push_back({left_cutoff + radius * inv_tau * perp(left_leg), left_leg});
    } else {
      if (right_foreign) continue;
      const Vec2 direction = -right_leg;
      lines.push_back({right_cutoff + radius * inv_tau * perp(direction), direction});
    }
  }
}

void addRobotLine(const OrcaAgent& agent, const OrcaNeighbour& other, double time_horizon, double time_step,
                  std::vector<OrcaLine>& lines) {
  const double inv_tau = 1.0 / time_horizon;
  const Vec2 rel_pos = other.position - agent.position;
  const Vec2 rel_vel = agent.velocity - other.velocity;
  const double dist_sq = rel_pos.squaredNorm();
  const double combined = agent.radius + other.radius;
  const double combined_sq = combined * combined;
  OrcaLine line;
  Vec2 u;
  if (dist_sq > combined_sq) {
    const Vec2 w = rel_vel - inv_tau * rel_pos;  // from the cut-off centre to the relative velocity
    const double w_len_sq = w.squaredNorm();
    const double dot1 = w.dot(rel_pos);
    if (dot1 < 0 && dot1 * dot1 > combined_sq * w_len_sq) {
      // Project on the cut-off circle.
      const double w_len = std::sqrt(w_len_sq);
      const Vec2 unit_w = w / w_len;
      line.direction = Vec2(unit_w.y(), -unit_w.x());
      u = (combined * inv_tau - w_len) * unit_w;
    } else {
      // Project on a leg.
      const double leg = std::sqrt(dist_sq - combined_sq);
      if (det(rel_pos, w) > 0)
        line.direction =
            Vec2(rel_pos.x() * leg - rel_pos.y() * combined, rel_pos.x() * combined + rel_pos.y() * leg) / dist_sq;
      else
        line.direction =
            -Vec2(rel_pos.x() * leg + rel_pos.y() * combined, -rel_pos.x() * combined + rel_pos.y() * leg) / dist_sq;
      u = rel_vel.dot(line.direction) * line.direction - rel_vel;
    }
  } else {
    // Overlapping (with the inflated ORCA radii): resolve within one step.
    const double inv_step = 1.0 / time_step;
    const Vec2 w = rel_vel - inv_step * rel_pos;
    const double w_len = w.norm();
    const Vec2 unit_w = w_len > 0 ? Vec2(w / w_len) : Vec2(-rel_pos.normalized());
    line.direction = Vec2(unit_w.y(), -unit_w.x());
    u = (combined * inv_step - w_len) * unit_w;
  }
  line.point = agent.velocity + other.responsibility * u;
  lines.push_back(line);
}

}  // namespace mrcr
