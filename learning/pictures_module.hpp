// The learning layer's pictures as a module that `rpl` loads on demand
// (libarplan_pictures_module.so, beside the simulator's in ../lib/arplan/). It holds Cairo, the
// drawing code and the pictures, and nothing of the simulator, so `rpl arplace --png` loads
// neither Simbody nor FCL, and rpl's start-up loads none of it. C++ hosts link
// arplan_learning_pictures instead.
#pragma once

#include <string>
#include <vector>

#include "learning/arplace_picture.hpp"
#include "learning/two_cups_plot.hpp"

namespace arplan::learning {

// What the module offers its loader; the loader checks `version` before using the rest.
struct PicturesModule {
  static constexpr int kVersion = 2;
  int version;
  // One panel: its map as arplace_picture draws it, titled by the panel; several: side by side
  // as arplace_panels draws them. PNG or SVG by `path`'s extension, whole or not at all. False
  // with `error` saying why (a bad path, a bad map), and nothing written.
  bool (*write_arplace_picture)(const std::vector<MapPanel>& panels,
                                const MapPictureOptions& options, const std::string& path,
                                std::string& error);
  // The two-cup experiment's plot as two_cups_plot draws it; false with `error` saying why,
  // and nothing written.
  bool (*write_two_cups_plot)(const std::vector<TwoCupsPlotRow>& rows,
                              const TwoCupsPaperFigures& paper, int seeds, const std::string& path,
                              std::string& error);
};

}  // namespace arplan::learning

// The module's one exported entry point.
extern "C" const arplan::learning::PicturesModule* arplan_pictures_module();
