// A unified diff of two texts, line by line, for showing what a plan transformation changed.
#pragma once

#include <string>

namespace arplan::cli {

// The lines that differ between `before` and `after`, each hunk with `context` lines around it,
// in the unified format (`--- before_name`, `+++ after_name`, `@@ -a,b +c,d @@`, then lines
// prefixed with ' ', '-' or '+'). Empty when the texts are equal.
std::string unified_diff(const std::string& before, const std::string& after,
                         const std::string& before_name, const std::string& after_name,
                         int context = 3);

}  // namespace arplan::cli
