// BesideThread: a task on a thread of its own beside a search (astar's one-thread seeds after the
// first, engine/planners/AStar.cpp: with --threads > 1 they run while the search does, so that no
// core waits for them). The owner stops it through the Termination it was given (requestStop, which the
// task's planners poll) and joins it; the destructor does both, however the owner's scope ends.
// The task must not throw (it keeps its own exception for the owner to rethrow after the join).
#pragma once
#include <functional>
#include <thread>
#include <utility>

#include "engine/model/Termination.hpp"

namespace mrcr {

class BesideThread {
 public:
  // Starts `task` on a new thread; an empty task starts none.
  BesideThread(const Termination& stop, std::function<void()> task) : stop_(stop) {
    if (task) thread_ = std::thread(std::move(task));
  }
  BesideThread(const BesideThread&) = delete;
  BesideThread& operator=(const BesideThread&) = delete;
  ~BesideThread() { stopAndJoin(); }

  void stopAndJoin() {
    if (!thread_.joinable()) return;
    stop_.requestStop();
    thread_.join();
  }

 private:
  const Termination& stop_;
  std::thread thread_;
};

}  // namespace mrcr
