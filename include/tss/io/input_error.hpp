#pragma once
// The one error type of the I/O layer: bad user input, located in its file.
#include <stdexcept>
#include <string>

namespace tss::io {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 when the problem is the file as a whole.
  InputError(std::string file, int line, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace tss::io
