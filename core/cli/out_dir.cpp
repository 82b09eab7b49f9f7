// Output folder checks (see out_dir.hpp).
#include "core/cli/out_dir.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/scene/input_error.hpp"

namespace drum {

namespace fs = std::filesystem;

namespace {

// Creates and removes a unique file in dir; the errno text on failure.
std::string probe_write(const fs::path& dir) {
  std::string name = (dir / ".drum_write_probe_XXXXXX").string();
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0) return std::strerror(errno);
  close(fd);
  unlink(buf.data());
  return "";
}

}  // namespace

void check_output_dir(const std::string& dir, const std::string& option) {
  const std::string ctx = option + " " + dir;
  if (dir.empty()) throw InputError(option + " '': the output folder must not be empty");
  const fs::path target = fs::path(dir).lexically_normal();
  fs::path existing = target;
  std::error_code ec;
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (existing.empty()) existing = fs::current_path(ec);
  if (!fs::is_directory(existing, ec)) {
    if (existing == target) throw InputError(ctx + ": exists and is not a folder");
    throw InputError(ctx + ": cannot create it, " + existing.string() + " is not a folder");
  }
  const std::string why = probe_write(existing);
  if (!why.empty()) {
    if (existing == target) throw InputError(ctx + ": cannot write in it (" + why + ")");
    throw InputError(ctx + ": cannot create it in " + existing.string() + " (" + why + ")");
  }
}

void create_output_dir(const std::string& dir, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(option + " " + dir + ": cannot create the folder (" + ec.message() + ")");
}

}  // namespace drum
