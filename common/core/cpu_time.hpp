#pragma once
// CPU time of the process, for the per-stage costs that programs report (a figure that a
// loaded machine does not inflate as it does wall time).
#include <ctime>

namespace umbra {

/// CPU time the process has used so far, s.
inline double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Adds the CPU time from construction to destruction to `*sum`.
class CpuTimer {
 public:
  explicit CpuTimer(double* sum) : sum_(sum), start_(process_cpu_s()) {}
  ~CpuTimer() { *sum_ += process_cpu_s() - start_; }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;

 private:
  double* sum_;
  double start_;
};

}  // namespace umbra
