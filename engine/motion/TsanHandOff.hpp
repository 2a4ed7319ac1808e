// TsanHandOff: tells ThreadSanitizer about the synchronisation oneTBB performs inside libtbb.so.
// Debian's libtbb is not built with TSan, so TSan does not see that a stolen task happens after
// the code that spawned it, nor that parallel_for returns after every body has finished; it then
// reports the caller's own stack and captured variables as races (google/sanitizers#1004).
// Every TBB algorithm of the engine brackets its work with this: publish() before the
// algorithm, enter() at the start and leave() at the end of each body (a Body guard does both;
// parallel_reduce's join functor is a body too), join() after it. These
// are exactly the edges TBB guarantees, so no real race of ours is hidden; outside TSan builds
// all four are empty and cost nothing. (Races inside oneTBB's own header code are suppressed in
// tools/tsan.supp for the same reason.)
#pragma once

#if defined(__SANITIZE_THREAD__)
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace mrcr {

class TsanHandOff {
 public:
  // enter() now, leave() when the body returns by any path.
  class Body {
   public:
    explicit Body(TsanHandOff& h) : h_(h) { h_.enter(); }
    ~Body() { h_.leave(); }
    Body(const Body&) = delete;
    Body& operator=(const Body&) = delete;

   private:
    TsanHandOff& h_;
  };

#if defined(__SANITIZE_THREAD__)
  void publish() { __tsan_release(&spawn_); }
  void enter() { __tsan_acquire(&spawn_); }
  void leave() { __tsan_release(&done_); }
  void join() { __tsan_acquire(&done_); }

 private:
  char spawn_ = 0, done_ = 0;
#else
  void publish() {}
  void enter() {}
  void leave() {}
  void join() {}
#endif
};

}  // namespace mrcr
