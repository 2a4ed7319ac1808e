// LabelPlacer: see LabelPlacer.hpp.
#include "instances/render/LabelPlacer.hpp"

#include <cmath>
#include <numbers>

namespace mrcr::svg {
namespace {

long long cellKey(long long cx, long long cy) { return cx * 1000003LL + cy; }

}  // namespace

bool LabelPlacer::free(const Box& box) const {
  if (box.x0 < bounds_.x0 || box.y0 < bounds_.y0 || box.x1 > bounds_.x1 || box.y1 > bounds_.y1) return false;
  for (long long cx = std::floor(box.x0 / kCell); cx <= std::floor(box.x1 / kCell); ++cx)
    for (long long cy = std::floor(box.y0 / kCell); cy <= std::floor(box.y1 / kCell); ++cy) {
      const auto it = cells_.find(cellKey(cx, cy));
      if (it == cells_.end()) continue;
      for (int i : it->second)
        if (boxes_[i].overlaps(box)) return false;
    }
  return true;
}

void LabelPlacer::insert(const Box& box) {
  const int index = static_cast<int>(boxes_.size());
  boxes_.push_back(box);
  for (long long cx = std::floor(box.x0 / kCell); cx <= std::floor(box.x1 / kCell); ++cx)
    for (long long cy = std::floor(box.y0 / kCell); cy <= std::floor(box.y1 / kCell); ++cy)
      cells_[cellKey(cx, cy)].push_back(index);
}

void LabelPlacer::block(const Box& box) { insert(box); }

std::optional<PlacedLabel> LabelPlacer::place(double ax, double ay, double width, double height) {
  const auto boxAt = [&](double x, double y) {
    return Box{x - width / 2, y - height / 2, x + width / 2, y + height / 2};
  };
  if (free(boxAt(ax, ay))) {
    insert(boxAt(ax, ay));
    return PlacedLabel{ax, ay, false};
  }
  // Rings of 12 spots, each further out: near spots first, so leader lines stay short.
  for (double radius = height + 4; radius <= 6 * (height + 4); radius += height + 4)
    for (int k = 0; k < 12; ++k) {
      const double a = k * std::numbers::pi / 6;
      const double x = ax + radius * std::cos(a) * (width / height > 1.5 ? 1.5 : 1.0), y = ay - radius * std::sin(a);
      if (free(boxAt(x, y))) {
        insert(boxAt(x, y));
        return PlacedLabel{x, y, true};
      }
    }
  return std::nullopt;
}

}  // namespace mrcr::svg
