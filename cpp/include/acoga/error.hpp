// Exception types of the library. Each maps onto one Python exception class in the bindings
// (cpp/bindings/module.cpp): InvalidArgument -> acoga.Error (a ValueError), ParseError ->
// acoga.FileFormatError, FileNotFound -> acoga.MissingFileError (also a FileNotFoundError).
#pragma once

#include <stdexcept>
#include <string>

namespace acoga {

// A request the library cannot serve as asked: a bad parameter, a cell off the map, ...
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Malformed input text. The message starts with "file:line: " so that it can be read the way
// compiler diagnostics are.
class ParseError : public InvalidArgument {
 public:
  ParseError(const std::string& source, long line, const std::string& what)
      : InvalidArgument(source + ":" + std::to_string(line) + ": " + what),
        source_(source),
        line_(line) {}
  const std::string& source() const noexcept { return source_; }
  long line() const noexcept { return line_; }

 private:
  std::string source_;
  long line_;
};

class FileNotFound : public std::runtime_error {
 public:
  explicit FileNotFound(const std::string& path)
      : std::runtime_error("no such file: " + path) {}
};

}  // namespace acoga
