// PolygonIndex: the R-tree of inflated-polygon bounding boxes (PolygonIndex.hpp; paper Sec. V).
#include "engine/motion/PolygonIndex.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <iterator>
#include <numeric>

namespace mrcr {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using Point = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<Point>;
using Segment = bg::model::segment<Point>;
using Entry = std::pair<Box, int>;

Point point(const Vec2& p) { return {p.x(), p.y()}; }

}  // namespace

struct PolygonIndex::Impl {
  bool exhaustive = false;
  int count = 0;
  bgi::rtree<Entry, bgi::rstar<16>> tree;

  template <class Geometry>
  void query(const Geometry& g, std::vector<int>& out) const {
    out.clear();
    if (exhaustive) {
      out.resize(count);
      std::iota(out.begin(), out.end(), 0);
      return;
    }
    for (auto it = tree.qbegin(bgi::intersects(g)); it != tree.qend(); ++it) out.push_back(it->second);
  }
};

PolygonIndex::PolygonIndex(const std::vector<ConvexPolygon>& polygons, bool exhaustive)
    : impl_(std::make_unique<Impl>()) {
  impl_->exhaustive = exhaustive;
  impl_->count = static_cast<int>(polygons.size());
  std::vector<Entry> entries;
  entries.reserve(polygons.size());
  for (int j = 0; j < impl_->count; ++j) {
    const auto& v = polygons[j].vertices();
    Box box(point(v.front()), point(v.front()));
    for (const Vec2& p : v) bg::expand(box, point(p));
    entries.emplace_back(box, j);
  }
  impl_->tree = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());  // bulk-loaded
}

PolygonIndex::~PolygonIndex() = default;

void PolygonIndex::nearPoint(const Vec2& p, std::vector<int>& out) const { impl_->query(point(p), out); }

void PolygonIndex::nearSegment(const Vec2& a, const Vec2& b, std::vector<int>& out) const {
  impl_->query(Segment(point(a), point(b)), out);
}

bool PolygonIndex::anyNearSegmentImpl(const Vec2& a, const Vec2& b, bool (*call)(void*, int), void* hit) const {
  if (impl_->exhaustive) {
    for (int j = 0; j < impl_->count; ++j)
      if (call(hit, j)) return true;
    return false;
  }
  const Segment s(point(a), point(b));
  for (auto it = impl_->tree.qbegin(bgi::intersects(s)); it != impl_->tree.qend(); ++it)
    if (call(hit, it->second)) return true;
  return false;
}

void PolygonIndex::nearBox(const Vec2& lo, const Vec2& hi, std::vector<int>& out) const {
  impl_->query(Box(point(lo), point(hi)), out);
}

}  // namespace mrcr
