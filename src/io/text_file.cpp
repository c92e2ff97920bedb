#include "text_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tss/io/input_error.hpp"

namespace tss::io {

std::string read_text_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  // An ifstream opens a directory without complaint and then reads nothing.
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "cannot read " + what + ": is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::string reason = errno != 0 ? std::strerror(errno) : "cannot open";
    throw InputError(path, 0, "cannot read " + what + ": " + reason);
  }
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "cannot read " + what + ": read error");
  return text.str();
}

}  // namespace tss::io
