#pragma once
// What the benchmarks share: a console reporter that also keeps each benchmark's time, so a
// benchmark binary can print its ratio table after the usual output.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace gfxlab::bench {

/// "cpu/torus100k/1280x720/manual_time" -> "cpu/torus100k/1280x720" (other names as they are).
inline std::string without_suffix(std::string name) {
  const std::string suffix = "/manual_time";
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    name.resize(name.size() - suffix.size());
  return name;
}

/// Keeps each benchmark's real time (in its unit: ms here) while printing as usual.
class Recorder : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration)
        times[without_suffix(run.benchmark_name())] = run.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> times;  ///< by benchmark name, without /manual_time
};

}  // namespace gfxlab::bench
