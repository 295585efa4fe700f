#include "learning/learning_report.hpp"

#include <cstdio>

namespace arplan::learning {

std::string statistics_report(const LearningStats& s, int kept_modes) {
  std::string r;
  char line[160];
  auto row = [&](const char* what, const std::string& ours, const char* paper) {
    std::snprintf(line, sizeof line, "  %-34s %10s %10s\n", what, ours.c_str(), paper);
    r += line;
  };
  auto percent = [](double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f %%", 100 * v);
    return std::string(t);
  };
  std::snprintf(line, sizeof line, "  %-34s %10s %10s\n", "", "ours", "paper");
  r += line;
  row("training cup positions", std::to_string(s.positions), "12");
  row("episodes per position", std::to_string(s.episodes_per_position), "350");
  row("SVM error, 66/33 split", percent(s.svm_test_error), "5 %");
  row("SVM error, on the training data", percent(s.svm_training_error), "3 %");
  row("PDM modes kept (>= 95 %, >= 2)", std::to_string(kept_modes), "2");
  row("energy in the kept modes", percent(s.energy_kept), "96 %");
  double total = 0;
  for (double e : s.eigenvalues) total += e;
  for (size_t i = 0; i < s.eigenvalues.size() && i < 3; ++i) {
    const std::string what = "energy of mode " + std::to_string(i + 1);
    row(what.c_str(), percent(total > 0 ? s.eigenvalues[i] / total : 0), "");
  }
  static const char* const kPaperCorrelation[] = {"0.99", "0.97"};
  for (size_t i = 0; i < s.mode_correlation.size(); ++i) {
    char ours[32];
    std::snprintf(ours, sizeof ours, "%.3f", s.mode_correlation[i]);
    const std::string what = "mode " + std::to_string(i + 1) + " correlation with T (R)";
    row(what.c_str(), ours, i < 2 ? kPaperCorrelation[i] : "");
  }
  r += "  (R: the multiple correlation coefficient of the mode weight regressed on the cup's\n"
       "   position T in the table-edge frame)\n";
  for (const std::string& n : s.notes) r += "  note: " + n + "\n";
  return r;
}

}  // namespace arplan::learning
