// The point distribution model of a GSM drawn as the paper's Fig. 6: (a) the mean boundary H̄
// with its first two modes of deformation, H̄ ± k·sqrt(λ_i)·P_i; (b) the training boundaries
// reconstructed from the GSM, H̄ + P·(W·[1 t]), over the boundaries they were learned from.
// All in the GSM's frame, the training table's front edge.
#pragma once

#include <string>
#include <vector>

#include "draw/plot.hpp"
#include "learning/boundary_picture.hpp"
#include "learning/gsm.hpp"

namespace arplan::learning {

struct ModePictureOptions {
  std::string title = "mean boundary and its first two modes";
  double k = 2;       // how many standard deviations each mode is pushed either way
  bool table = true;  // the GSM's training table, in its edge frame
  int data_width = 560;
};

// Up to the first two kept modes (fewer when the GSM keeps fewer). DrawError for a GSM whose
// mean, modes or eigenvalues do not fit together, or k not positive and finite.
draw::Plot mode_picture(const Gsm& gsm, const ModePictureOptions& options = {});

struct ReconstructionPictureOptions {
  std::string title = "boundaries reconstructed from the GSM";
  bool table = true;
  int data_width = 560;
};

// Each original (its aligned points, or its contour when it has none) dashed, and the GSM's
// boundary for its cup solid, in the position's colour. DrawError for no originals or a GSM
// whose parts do not fit together.
draw::Plot reconstruction_picture(const Gsm& gsm, const std::vector<TrainingBoundary>& originals,
                                  const ReconstructionPictureOptions& options = {});

}  // namespace arplan::learning
