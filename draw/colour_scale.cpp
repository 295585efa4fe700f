// The colour scales every picture shares, so a probability reads the same on every map.
#include <algorithm>
#include <array>
#include <cmath>

#include "draw/plot.hpp"

namespace arplan::draw {

namespace {

// Red through orange, yellow and light green to green, evenly spaced over [0, 1].
constexpr std::array<Colour, 5> kProbabilityAnchors{{{0.843, 0.188, 0.153},
                                                     {0.988, 0.553, 0.349},
                                                     {0.996, 0.878, 0.345},
                                                     {0.569, 0.812, 0.376},
                                                     {0.102, 0.596, 0.314}}};

constexpr std::array<Colour, 10> kSeries{{{0.12, 0.47, 0.71},
                                          {1.00, 0.50, 0.05},
                                          {0.17, 0.63, 0.17},
                                          {0.84, 0.15, 0.16},
                                          {0.58, 0.40, 0.74},
                                          {0.55, 0.34, 0.29},
                                          {0.89, 0.47, 0.76},
                                          {0.50, 0.50, 0.50},
                                          {0.74, 0.74, 0.13},
                                          {0.09, 0.75, 0.81}}};

}  // namespace

Colour probability_colour(double v) {
  if (!(v > 0)) v = 0;  // NaN too
  if (v > 1) v = 1;
  const double at = v * (kProbabilityAnchors.size() - 1);
  const size_t i = std::min(static_cast<size_t>(at), kProbabilityAnchors.size() - 2);
  const double f = at - static_cast<double>(i);
  const Colour& a = kProbabilityAnchors[i];
  const Colour& b = kProbabilityAnchors[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1};
}

Colour series_colour(int n) {
  const int size = static_cast<int>(kSeries.size());
  return kSeries[static_cast<size_t>(((n % size) + size) % size)];
}

}  // namespace arplan::draw
