// LabelPlacer: text labels in a picture that never overlap each other nor the shapes they must
// not hide (robots, say). Each label tries its anchor first, then spots on growing rings around
// it (drawn with a leader line back to the anchor); a label that finds no free spot is left for
// a legend table. Greedy, in the order given, so callers put the important labels first.
// Written by hand: Boost.Geometry's rtree would index the boxes, but at a few thousand labels a
// linear scan over a uniform grid of buckets is simpler and fast enough.
#pragma once
#include <optional>
#include <unordered_map>
#include <vector>

namespace mrcr::svg {

struct Box {
  double x0, y0, x1, y1;  // pixels, x0 < x1, y0 < y1
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

struct PlacedLabel {
  double x, y;  // centre of the text box
  bool leader;  // true when moved off its anchor: draw a line from the anchor
};

class LabelPlacer {
 public:
  // `bounds` is the area labels must stay inside.
  explicit LabelPlacer(Box bounds) : bounds_(bounds) {}
  // A shape no label may cover.
  void block(const Box& box);
  // A `width` x `height` label for the point (ax, ay); nothing when no spot is free.
  std::optional<PlacedLabel> place(double ax, double ay, double width, double height);

 private:
  bool free(const Box& box) const;
  void insert(const Box& box);
  static constexpr double kCell = 40;  // bucket side in px
  Box bounds_;
  std::vector<Box> boxes_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace mrcr::svg
