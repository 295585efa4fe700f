// The libc entry points through which a native could reach a file by name. Each records its
// path while the tripwire is armed and then calls the next definition (libc's) found by dlsym.
#include "file_system_tripwire.hpp"

#include <dirent.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace arplan::testing {
namespace {

std::atomic<bool> g_armed{false};
std::mutex g_mutex;
std::vector<std::string> g_touched;

void note(const char* path) {
  if (!g_armed.load(std::memory_order_relaxed)) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  g_touched.emplace_back(path ? path : "(null)");
}

template <class Fn>
Fn next(const char* name) {
  return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}

// open's third argument is there only when the flags create a file.
mode_t mode_of(int flags, va_list ap) {
  return (flags & (O_CREAT | O_TMPFILE)) != 0 ? static_cast<mode_t>(va_arg(ap, int)) : 0;
}

}  // namespace

void arm_file_system_tripwire() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_touched.clear();
  g_armed = true;
}

std::vector<std::string> disarm_file_system_tripwire() {
  g_armed = false;
  std::lock_guard<std::mutex> lock(g_mutex);
  return std::move(g_touched);
}

}  // namespace arplan::testing

using arplan::testing::mode_of;
using arplan::testing::next;
using arplan::testing::note;

extern "C" {

int open(const char* path, int flags, ...) {
  va_list ap;
  va_start(ap, flags);
  const mode_t mode = mode_of(flags, ap);
  va_end(ap);
  note(path);
  static auto real = next<int (*)(const char*, int, ...)>("open");
  return real(path, flags, mode);
}

int open64(const char* path, int flags, ...) {
  va_list ap;
  va_start(ap, flags);
  const mode_t mode = mode_of(flags, ap);
  va_end(ap);
  note(path);
  static auto real = next<int (*)(const char*, int, ...)>("open64");
  return real(path, flags, mode);
}

int openat(int dir, const char* path, int flags, ...) {
  va_list ap;
  va_start(ap, flags);
  const mode_t mode = mode_of(flags, ap);
  va_end(ap);
  note(path);
  static auto real = next<int (*)(int, const char*, int, ...)>("openat");
  return real(dir, path, flags, mode);
}

int openat64(int dir, const char* path, int flags, ...) {
  va_list ap;
  va_start(ap, flags);
  const mode_t mode = mode_of(flags, ap);
  va_end(ap);
  note(path);
  static auto real = next<int (*)(int, const char*, int, ...)>("openat64");
  return real(dir, path, flags, mode);
}

int creat(const char* path, mode_t mode) {
  note(path);
  static auto real = next<int (*)(const char*, mode_t)>("creat");
  return real(path, mode);
}

FILE* fopen(const char* path, const char* mode) {
  note(path);
  static auto real = next<FILE* (*)(const char*, const char*)>("fopen");
  return real(path, mode);
}

FILE* fopen64(const char* path, const char* mode) {
  note(path);
  static auto real = next<FILE* (*)(const char*, const char*)>("fopen64");
  return real(path, mode);
}

int stat(const char* path, struct stat* buf) noexcept {
  note(path);
  static auto real = next<int (*)(const char*, struct stat*)>("stat");
  return real(path, buf);
}

int lstat(const char* path, struct stat* buf) noexcept {
  note(path);
  static auto real = next<int (*)(const char*, struct stat*)>("lstat");
  return real(path, buf);
}

int access(const char* path, int how) noexcept {
  note(path);
  static auto real = next<int (*)(const char*, int)>("access");
  return real(path, how);
}

DIR* opendir(const char* path) {
  note(path);
  static auto real = next<DIR* (*)(const char*)>("opendir");
  return real(path);
}

}  // extern "C"
