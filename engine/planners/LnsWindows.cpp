// LnsWindows: the window kinds and the seeded rule that picks them (LnsWindows.hpp).
#include "engine/planners/LnsWindows.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace mrcr {
namespace {

// Draws per window slot before the picker gives up on it (each may meet a tried window).
constexpr int kDrawsPerSlot = 8;

std::vector<int> windowKey(const LnsWindow& w) {
  std::vector<int> key;
  for (const LnsSegment& s : w.segments) key.insert(key.end(), {s.robot, s.begin, s.end});
  return key;
}

}  // namespace

const char* toString(LnsWindowKind kind) {
  switch (kind) {
    case LnsWindowKind::Robot: return "robot";
    case LnsWindowKind::Pair: return "pair";
    case LnsWindowKind::Region: return "region";
  }
  return "?";
}

std::vector<LnsWindowKind> parseLnsWindowKinds(const std::string& names, std::string& problem) {
  std::vector<LnsWindowKind> kinds;
  std::stringstream list(names);
  for (std::string name; std::getline(list, name, ',');) {
    std::optional<LnsWindowKind> kind;
    for (LnsWindowKind k : {LnsWindowKind::Robot, LnsWindowKind::Pair, LnsWindowKind::Region})
      if (name == toString(k)) kind = k;
    if (!kind) {
      problem = "--option windows: unknown window kind '" + name.substr(0, 40) + "' (known: robot, pair, region)";
      return {};
    }
    if (std::find(kinds.begin(), kinds.end(), *kind) != kinds.end()) {
      problem = "--option windows: '" + name + "' is named twice";
      return {};
    }
    kinds.push_back(*kind);
  }
  if (kinds.empty()) problem = "--option windows: name at least one of robot, pair, region";
  return kinds;
}

int LnsWindow::objects() const {
  int n = 0;
  for (const LnsSegment& s : segments) n += s.end - s.begin;
  return n;
}

LnsWindowPicker::LnsWindowPicker(const Instance& instance, int size, std::vector<LnsWindowKind> kinds,
                                 std::uint64_t seed)
    : instance_(instance), size_(std::max(1, size)), kinds_(std::move(kinds)), rng_(seed) {}

std::vector<LnsWindow> LnsWindowPicker::pick(const LnsSchedule& schedule, int count) {
  std::vector<LnsWindow> out;
  std::vector<bool> used(schedule.robots(), false);
  for (int slot = 0; slot < count; ++slot) {
    for (int draw = 0; draw < kDrawsPerSlot; ++draw) {
      const auto w = this->draw(kinds_[below(kinds_.size())], schedule, used);
      if (!w || w->objects() == 0 || !tried_.insert(windowKey(*w)).second) continue;
      for (const LnsSegment& s : w->segments) used[s.robot] = true;
      out.push_back(*w);
      break;
    }
  }
  return out;
}

std::optional<LnsWindow> LnsWindowPicker::draw(LnsWindowKind kind, const LnsSchedule& schedule,
                                               const std::vector<bool>& used) {
  if (kind == LnsWindowKind::Robot) return robotWindow(schedule, used);
  if (auto w = suffixWindow(kind, schedule, used)) return w;
  return robotWindow(schedule, used);  // one robot left (k = 1): its own window
}

namespace {
// The unused robot that finishes last (ties: the lower index), -1 if none.
int latestUnused(const LnsSchedule& s, const std::vector<bool>& used) {
  int best = -1;
  for (int r = 0; r < s.robots(); ++r)
    if (!used[r] && (best < 0 || s.finish[r] > s.finish[best])) best = r;
  return best;
}
}  // namespace

std::optional<LnsWindow> LnsWindowPicker::robotWindow(const LnsSchedule& schedule, const std::vector<bool>& used) {
  // With one exit a single visit has nothing to change; with several its exit may.
  const std::size_t least = instance_.exitCount() > 1 ? 1 : 2;
  std::vector<int> open;
  for (int r = 0; r < schedule.robots(); ++r)
    if (!used[r] && schedule.tripOf[r].size() >= least) open.push_back(r);
  if (open.empty()) return std::nullopt;
  int robot = open[below(open.size())];
  if (below(2) == 0) {
    const int latest = latestUnused(schedule, used);
    if (latest >= 0 && schedule.tripOf[latest].size() >= least) robot = latest;
  }
  const int len = static_cast<int>(schedule.tripOf[robot].size());
  const int w = std::min(size_, len);
  const int starts = len - w + 1;  // where a window of w consecutive visits can begin
  const int begin = static_cast<int>(below(static_cast<std::uint64_t>(starts)));
  return LnsWindow{LnsWindowKind::Robot, {{robot, begin, begin + w}}};
}

std::optional<LnsWindow> LnsWindowPicker::suffixWindow(LnsWindowKind kind, const LnsSchedule& schedule,
                                                       const std::vector<bool>& used) {
  const int a = latestUnused(schedule, used);
  if (a < 0 || schedule.tripOf[a].empty()) return std::nullopt;
  std::vector<int> others;
  for (int r = 0; r < schedule.robots(); ++r)
    if (!used[r] && r != a) others.push_back(r);
  if (others.empty()) return std::nullopt;
  int b = others[below(others.size())];
  if (kind == LnsWindowKind::Pair) {
    if (below(2) == 0)
      for (int r : others)
        if (schedule.finish[r] < schedule.finish[b]) b = r;
  } else {
    const Vec2 seed =
        instance_.objects[schedule.visit(a, static_cast<int>(schedule.tripOf[a].size()) - 1).object].center;
    double nearest = std::numeric_limits<double>::infinity();
    for (int r : others) {
      const int len = static_cast<int>(schedule.tripOf[r].size());
      for (int i = std::max(0, len - size_); i < len; ++i) {
        const double d = (instance_.objects[schedule.visit(r, i).object].center - seed).norm();
        if (d < nearest) {
          nearest = d;
          b = r;
        }
      }
    }
  }
  return suffixes(kind, schedule, a, b);
}

LnsWindow LnsWindowPicker::suffixes(LnsWindowKind kind, const LnsSchedule& schedule, int a, int b) const {
  int ia = static_cast<int>(schedule.tripOf[a].size());
  int ib = static_cast<int>(schedule.tripOf[b].size());
  const int endA = ia, endB = ib;
  for (int taken = 0; taken < size_ && (ia > 0 || ib > 0); ++taken) {
    const bool fromA = ib == 0 || (ia > 0 && schedule.visit(a, ia - 1).depart >= schedule.visit(b, ib - 1).depart);
    (fromA ? ia : ib) -= 1;
  }
  LnsWindow w{kind, {{a, ia, endA}, {b, ib, endB}}};
  std::sort(w.segments.begin(), w.segments.end(), [](auto& x, auto& y) { return x.robot < y.robot; });
  return w;
}

}  // namespace mrcr
