// ExitQueue: the drop slots of one exit (MODEL.md "A trip", step 4): at most `capacity` robots
// drop at the same instant; a robot that arrives home while every slot is busy waits outside
// for the first one to free. Robots are served in order of arrival, which is the order in which
// the simulation asks.
#pragma once
#include <vector>

namespace mrcr {

class ExitQueue {
 public:
  explicit ExitQueue(int capacity) : free_at_(static_cast<std::size_t>(capacity < 1 ? 1 : capacity), 0.0) {}

  struct Slot {
    double start, end;
  };
  // A robot home at `arrival` drops for `drop_time`: its interval [start, end).
  Slot drop(double arrival, double drop_time);

 private:
  std::vector<double> free_at_;  // per slot, when its last drop ends
};

}  // namespace mrcr
