#pragma once
// The clock search budgets are spent on (--time-limit, --approx-time-limit, the segmentation's and the flat
// fallback's shares): seconds of counted search work, not of the wall. Tabu charges each iteration and each
// face it places at the rates measured on the reference machine (unfold/tabu.cpp), so a search cut off by a
// budget stops at the same point on any machine under any load, and the same input, options and seed give
// the same bytes. Work that is no search (flows, decimation, layout) costs nothing on it. Reported seconds
// stay wall-clock (core/clock.h). Per thread: the bench unfolds models in parallel.
namespace flowfold {

class WorkClock {
 public:
  /// Seconds of search work counted on this thread so far.
  static double now() { return seconds_; }
  static void charge(double seconds) { seconds_ += seconds; }

 private:
  static inline thread_local double seconds_ = 0.0;
};

/// Seconds of search work counted on this thread since `start` (a WorkClock::now()).
inline double work_seconds_since(double start) { return WorkClock::now() - start; }

}  // namespace flowfold
