#include "cli/text_diff.hpp"

#include <algorithm>
#include <vector>

namespace arplan::cli {

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

struct Edit {
  char kind;             // ' ', '-' or '+'
  size_t before, after;  // the line's index in each text (the one it is not in: where it would be)
};

// The shortest edit script through the longest common subsequence. Plan files are short, so the
// quadratic table is small.
std::vector<Edit> edit_script(const std::vector<std::string>& a,
                              const std::vector<std::string>& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<uint32_t>> common(n + 1, std::vector<uint32_t>(m + 1, 0));
  for (size_t i = n; i-- > 0;)
    for (size_t j = m; j-- > 0;)
      common[i][j] =
          a[i] == b[j] ? common[i + 1][j + 1] + 1 : std::max(common[i + 1][j], common[i][j + 1]);
  std::vector<Edit> edits;
  size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      edits.push_back({' ', i++, j++});
    } else if (j < m && (i == n || common[i][j + 1] >= common[i + 1][j])) {
      edits.push_back({'+', i, j++});
    } else {
      edits.push_back({'-', i++, j});
    }
  }
  return edits;
}

std::string range(size_t first, size_t count) {
  return std::to_string(count == 0 ? first : first + 1) + "," + std::to_string(count);
}

}  // namespace

std::string unified_diff(const std::string& before, const std::string& after,
                         const std::string& before_name, const std::string& after_name,
                         int context) {
  const std::vector<std::string> a = split_lines(before), b = split_lines(after);
  const std::vector<Edit> edits = edit_script(a, b);
  std::string out;
  const size_t c = static_cast<size_t>(std::max(context, 0));
  size_t k = 0;
  while (k < edits.size()) {
    if (edits[k].kind == ' ') {
      ++k;
      continue;
    }
    // A hunk: `context` lines before this change, every change after it that is no more than
    // 2 * context unchanged lines from the one before, and `context` lines after the last.
    const size_t start = k >= c ? k - c : 0;
    size_t last_change = k;
    for (size_t t = k + 1; t < edits.size() && t - last_change <= 2 * c + 1; ++t)
      if (edits[t].kind != ' ') last_change = t;
    const size_t end = std::min(edits.size(), last_change + 1 + c);
    size_t before_count = 0, after_count = 0;
    for (size_t t = start; t < end; ++t) {
      if (edits[t].kind != '+') ++before_count;
      if (edits[t].kind != '-') ++after_count;
    }
    if (out.empty()) out += "--- " + before_name + "\n+++ " + after_name + "\n";
    out += "@@ -" + range(edits[start].before, before_count) + " +" +
           range(edits[start].after, after_count) + " @@\n";
    for (size_t t = start; t < end; ++t) {
      const Edit& e = edits[t];
      out += e.kind;
      out += e.kind == '+' ? b[e.after] : a[e.before];
      out += "\n";
    }
    k = end;
  }
  return out;
}

}  // namespace arplan::cli
