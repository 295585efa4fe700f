// The soak's short version (bench/soak/ has the long one), with the same workloads and the
// same bounds: resident memory after the warm-up grows by at most 5 %, and open file
// descriptors and memory mappings do not grow.
#include <gtest/gtest.h>

#include <cstdio>

#include "bench/soak/process_probe.hpp"
#include "bench/soak/soak_workloads.hpp"

using namespace arplan::soak;

namespace {

constexpr double kRssGrowth = 0.05;

SoakSeries series(std::vector<ProcessSample> samples) {
  SoakSeries s{"made up", "runs", {}};
  for (size_t i = 0; i < samples.size(); ++i) s.points.push_back({double(i), samples[i]});
  return s;
}

}  // namespace

TEST(SoakProbe, SamplesThisProcess) {
  const ProcessSample s = sample_process();
  EXPECT_GT(s.rss_kb, 0);
  EXPECT_GE(s.fds, 3);  // stdin, stdout, stderr
  EXPECT_GT(s.mappings, 10);
}

TEST(SoakProbe, SeesADescriptorLeftOpen) {
  const ProcessSample before = sample_process();
  FILE* f = std::fopen("/proc/self/status", "r");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(sample_process().fds, before.fds + 1);
  std::fclose(f);
  EXPECT_EQ(sample_process().fds, before.fds);
}

TEST(SoakProbe, JudgesFromTheFirstSampleAfterTheWarmUp) {
  // Memory that doubles during the warm-up and then grows 4 % is flat; 6 % is not.
  EXPECT_TRUE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2080, 5, 200}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2120, 5, 200}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2000, 6, 200}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2000, 5, 201}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(check_flat(series({{1000, 5, 200}}), 1, kRssGrowth).ok);  // nothing to compare
}

// Resident memory climbs while the heap grows to its working size: over the first 50 or so
// projections, and the first 30,000 or so short tasks in a fresh interpreter. The warm-up is
// the first third of the projections and half of the tasks.
TEST(Soak, ProjectionsLeaveMemoryDescriptorsAndMappingsFlat) {
  SoakHost host(ARPLAN_SOURCE_DIR);
  const Projections p = host.projections(300, 10, true);
  const SoakVerdict v = check_flat(p.series, 100, kRssGrowth);
  std::printf("%s\n", v.message.c_str());
  EXPECT_TRUE(v.ok);
  EXPECT_LT(p.failures, 30) << "most seeds pick both cups";
}

TEST(Soak, ShortTasksLeaveMemoryDescriptorsAndMappingsFlat) {
  SoakHost host(ARPLAN_SOURCE_DIR);
  const SoakSeries s = host.short_tasks(80000, 4000);
  const SoakVerdict v = check_flat(s, 40000, kRssGrowth);
  std::printf("%s\n", v.message.c_str());
  EXPECT_TRUE(v.ok);
}

// The light toggles every simulated second: 3,600 changes, 1,800 of them on.
TEST(Soak, ASimulatedHourFiresTheMonitorOncePerLightOnAndStaysFlat) {
  SoakHost host(ARPLAN_SOURCE_DIR);
  const SimulatedDay hour = host.simulated_day(3600, 1, 360);
  EXPECT_EQ(hour.expected, 1800);
  EXPECT_EQ(hour.fired, hour.expected);
  const SoakVerdict v = check_flat(hour.series, 0.1, kRssGrowth);
  std::printf("%s\n", v.message.c_str());
  EXPECT_TRUE(v.ok);
}
