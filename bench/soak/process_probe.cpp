#include "bench/soak/process_probe.hpp"

#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace arplan::soak {

namespace {

long resident_kb() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(statm >> size >> resident)) throw std::runtime_error("soak: cannot read /proc/self/statm");
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

int open_fds() {
  DIR* dir = opendir("/proc/self/fd");
  if (!dir) throw std::runtime_error("soak: cannot open /proc/self/fd");
  int n = 0;
  while (const dirent* e = readdir(dir))
    if (e->d_name[0] != '.') ++n;
  closedir(dir);
  return n - 1;  // the directory's own descriptor
}

int mappings() {
  std::ifstream maps("/proc/self/maps");
  if (!maps) throw std::runtime_error("soak: cannot open /proc/self/maps");
  int n = 0;
  for (std::string line; std::getline(maps, line);) ++n;
  return n;
}

}  // namespace

ProcessSample sample_process() { return {resident_kb(), open_fds(), mappings()}; }

SoakVerdict check_flat(const SoakSeries& series, double warmed_up, double rss_growth) {
  const SoakPoint* base = nullptr;
  for (const SoakPoint& p : series.points)
    if (p.step >= warmed_up) {
      base = &p;
      break;
    }
  if (!base || base == &series.points.back())
    return {false, series.name + ": no samples after the warm-up to compare"};
  const ProcessSample& a = base->sample;
  const ProcessSample& b = series.points.back().sample;
  const double growth = static_cast<double>(b.rss_kb - a.rss_kb) / static_cast<double>(a.rss_kb);
  const bool ok = growth <= rss_growth && b.fds <= a.fds && b.mappings <= a.mappings;
  char text[512];
  std::snprintf(
      text, sizeof text,
      "%s: %s %.10g -> %.10g: RSS %ld -> %ld KB (%+.2f %%, bound %+.1f %%), fds %d -> %d, "
      "mappings %d -> %d: %s",
      series.name.c_str(), series.unit.c_str(), base->step, series.points.back().step, a.rss_kb,
      b.rss_kb, 100 * growth, 100 * rss_growth, a.fds, b.fds, a.mappings, b.mappings,
      ok ? "flat" : "GROWS");
  return {ok, text};
}

}  // namespace arplan::soak
