#include "learning/pictures_module.hpp"

namespace arplan::learning {

namespace {

bool write_arplace_picture(const std::vector<MapPanel>& panels, const MapPictureOptions& options,
                           const std::string& path, std::string& error) {
  try {
    if (panels.size() == 1) {
      MapPictureOptions one = options;
      one.title = panels[0].title;
      if (!panels[0].map) throw draw::DrawError("an ARPLACE picture needs a map");
      arplace_picture(*panels[0].map, panels[0].scene, one).save(path);
    } else {
      arplace_panels(panels, options).save(path);
    }
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

bool write_two_cups_plot(const std::vector<TwoCupsPlotRow>& rows, const TwoCupsPaperFigures& paper,
                         int seeds, const std::string& path, std::string& error) {
  try {
    two_cups_plot(rows, paper, seeds).save(path);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

}  // namespace

}  // namespace arplan::learning

extern "C" __attribute__((visibility("default"))) const arplan::learning::PicturesModule*
arplan_pictures_module() {
  static const arplan::learning::PicturesModule module{arplan::learning::PicturesModule::kVersion,
                                                       &arplan::learning::write_arplace_picture,
                                                       &arplan::learning::write_two_cups_plot};
  return &module;
}
