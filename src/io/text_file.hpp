#pragma once
// Reading a whole input file, with the reason in the error when it cannot be read.
#include <string>

namespace tss::io {

// The file's contents; throws InputError(path, 0, "cannot read <what>: <reason>") when it is
// missing, a directory, unreadable, or fails while being read.
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace tss::io
