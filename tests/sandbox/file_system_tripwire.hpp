// A tripwire on the file system for the sandbox tests: while armed, it records every path that
// the process asks libc to open, create, stat or list. It interposes those libc entry points in
// the test executable (which exports them, so calls from libstdc++, libpng and Cairo resolve
// here first) and forwards each call to libc. Direct system calls would escape it; no native
// makes those.
#pragma once

#include <string>
#include <vector>

namespace arplan::testing {

void arm_file_system_tripwire();
// Disarms it and returns the paths touched while it was armed, in order.
std::vector<std::string> disarm_file_system_tripwire();

}  // namespace arplan::testing
