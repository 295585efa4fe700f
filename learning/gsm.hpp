// A Generalized Success Model (the paper's Section IV): the mean classification boundary H̄,
// the PDM's kept modes P and the map W from task parameters to mode weights, plus what it was
// learned for. Stored as versioned JSON; reading checks every field, so a corrupt, truncated
// or mismatched file is an error that names the file and what is wrong.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "learning/geometry.hpp"

namespace arplan::learning {

inline constexpr int kGsmVersion = 1;
inline constexpr int kBoundaryPoints = 20;  // per boundary; H's rows hold 2 x 20 numbers

struct GsmError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How the model was learned, and how well: printed by `rpl learn` beside the paper's figures.
struct LearningStats {
  std::string world;              // the world file's name
  std::string position_set;       // its cup-positions set
  int positions = 0;              // training cup positions (the paper: 12)
  int episodes_per_position = 0;  // the paper: 350
  uint64_t seed = 0;
  double svm_test_error = 0;             // mean over positions, 66/33 split (the paper: 0.05)
  double svm_training_error = 0;         // mean, tested on the training data (the paper: 0.03)
  double energy_kept = 0;                // fraction of the deformation energy in the kept modes
  std::vector<double> eigenvalues;       // of H's covariance, largest first, all of them
  std::vector<double> mode_correlation;  // per kept mode, with the task parameters
  std::vector<std::string> notes;        // e.g. a position whose success region had two contours
};

struct Gsm {
  int version = kGsmVersion;
  std::string robot = "b21r";  // the robot model the experience came from
  Arm arm = Arm::Left;
  double table_height = 0.75;
  TableGeometry training_table;  // the table the experience came from; its edge frame is the frame
  // The mean boundary: x of its 20 points, then their y, in the table-edge frame (base positions).
  Eigen::VectorXd mean;
  Eigen::MatrixXd modes;    // 40 x k: the kept eigenvectors of H's covariance, by eigenvalue
  Eigen::MatrixXd weights;  // 3 x k: b = ([1 tx ty] W)^T
  Eigen::Vector2d t_min{0, 0}, t_max{0, 0};  // the training range of T (cup, edge frame)
  // The FIXED baseline learned from the same experience: the one base offset from the cup (edge
  // frame) with the best overall success, and that success rate (learning/fixed_offset.hpp).
  // Optional in the file; absent, `has_fixed_offset` is false.
  bool has_fixed_offset = false;
  Eigen::Vector2d fixed_offset{0, 0};
  double fixed_offset_success_rate = 0;
  LearningStats stats;

  int kept_modes() const { return static_cast<int>(modes.cols()); }
  // The boundary for cup position `t` (edge frame): H̄ + P b with b = ([1 t] W)^T, as 20 points.
  std::vector<Eigen::Vector2d> boundary(const Eigen::Vector2d& t) const;
  // Whether `t` lies in the training range, widened by `tolerance` metres on each side.
  bool in_training_range(const Eigen::Vector2d& t, double tolerance = 0) const;
};

// The JSON text of `gsm`, and back; `source` names the text in errors (a path).
std::string gsm_json(const Gsm& gsm);
Gsm parse_gsm(std::string_view json, const std::string& source);

// Reads and checks a file; GsmError names the file and the fault.
Gsm read_gsm(const std::string& path);
// Writes beside `path` and renames, so the file is whole or untouched.
void write_gsm(const Gsm& gsm, const std::string& path);

// The models shipped in learning/models/ for the kitchen's robot and table, compiled in.
const Gsm& shipped_gsm(Arm arm);

}  // namespace arplan::learning
