// Hand-built GSMs whose maps are known exactly: success wherever the base stands within
// `radius` of the cup plus the arm's offset (edge frame), the left arm's to the cup's right
// (+x), the right arm's to its left, and an interpreter with the plan layer and ARPLACE whose
// *arplace-models* are those GSMs and whose *supporting-planes* is the kitchen's table.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "embedding/interpreter.hpp"
#include "learning/arplace_lisp.hpp"
#include "learning/gsm.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "synthetic_gsm.hpp"

namespace arplan::testing {

inline learning::Gsm circle_model(learning::Arm arm, double radius = 0.3) {
  learning::Gsm g = learning::testing::circle_gsm(
      radius, {arm == learning::Arm::Left ? 0.15 : -0.15, -0.55}, arm);
  g.training_table.name = "table-1";
  g.t_min = {-0.7, 0.05};
  g.t_max = {0.7, 0.6};
  g.stats = {};
  g.stats.world = "hand-built";
  return g;
}

// A scratch directory holding circle-left.gsm.json, circle-right.gsm.json and, 5 cm in radius,
// small-left.gsm.json.
struct CircleModels {
  std::filesystem::path dir;
  CircleModels() {
    dir = std::filesystem::temp_directory_path() /
          ("arplace-lisp-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    learning::write_gsm(circle_model(learning::Arm::Left), (dir / "circle-left.gsm.json").string());
    learning::write_gsm(circle_model(learning::Arm::Right),
                        (dir / "circle-right.gsm.json").string());
    learning::write_gsm(circle_model(learning::Arm::Left, 0.05),
                        (dir / "small-left.gsm.json").string());
  }
  ~CircleModels() { std::filesystem::remove_all(dir); }
  std::string file(const char* name) const { return (dir / name).string(); }
};

inline constexpr const char* kKitchenTable =
    "((:name table-1 :centre (0.0 0.4) :yaw 0.0 :length 1.6 :width 0.8 :height 0.75))";

// (perceived NAME X Y &optional COVARIANCE): an object designator as perception leaves it.
inline constexpr const char* kPerceived =
    "(defun perceived (name x y &optional (covariance '(0.0 0.0 0.0)))"
    "  (make-effective-designator (make-designator 'object (list (list 'name name)))"
    "    :data (list :name name :position (list x y 0.77) :covariance covariance)))";

inline std::unique_ptr<Interpreter> arplace_interpreter(const CircleModels& models) {
  auto lisp = std::make_unique<Interpreter>();
  install_prolog(lisp->runtime());
  install_plans(lisp->runtime());
  learning::install_arplace_lisp(lisp->runtime());
  lisp->eval(std::string("(setq *supporting-planes* '") + kKitchenTable + ")");
  lisp->eval("(setq *arplace-models* (list :left \"" + models.file("circle-left.gsm.json") +
             "\" :right \"" + models.file("circle-right.gsm.json") + "\"))");
  lisp->eval(kPerceived);
  return lisp;
}

}  // namespace arplan::testing
