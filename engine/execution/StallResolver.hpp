// StallResolver: reactive avoidance can deadlock (two robots head-on in a gap between objects,
// robots crowding an exit), so execution watches for robots that stop making progress along
// their route and settles each such stall: of the stalled robot and the nearest robot in its
// way, the one whose planned event (arrival at its grasp point or home) comes later yields. It
// backs off along its own executed trajectory (free of objects, since objects only disappear)
// and holds still; one that backs off to its home leaves the room and departs again later.
// A robot that is picking never yields; one waiting before a lookahead crossing always does.
// Every stall is recorded for stats.execution.stalls.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/execution/ExecutionOptions.hpp"
#include "engine/execution/RobotAgent.hpp"

namespace mrcr {

struct StallRecord {
  std::vector<int> robots;  // the stalled robot first, then the one in its way (if any)
  double time = 0;
  Vec2 place{0, 0};
  int yielder = -1;
  std::string resolution;
  nlohmann::json toJson() const;
};

class StallResolver {
 public:
  StallResolver(const ExecutionOptions& options, double radius, double speed)
      : options_(options), radius_(radius), speed_(speed) {}

  // Checks robot `i` (inside, moving, not yielding) after a step ending at `now`; when it is
  // stalled, starts the yield and appends a record.
  void check(std::vector<RobotAgent>& robots, int i, double now);
  // The yielder backed off to its home and left the room.
  void leftRoom(const RobotAgent& robot);

  // Appends a record made elsewhere (the completion fallback); returns its index.
  int add(StallRecord record);
  // Appends text to a record's resolution.
  void note(int record, const std::string& text) { records_[record].resolution += text; }

  const std::vector<StallRecord>& records() const { return records_; }

 private:
  const ExecutionOptions& options_;
  double radius_, speed_;
  std::vector<StallRecord> records_;
};

}  // namespace mrcr
