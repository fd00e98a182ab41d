#pragma once
#include <stdexcept>
#include <string>

namespace config {

// Where a value was read: the error names it when the value is bad.
struct SourceRef {
  std::string file;   // path of the file holding the value
  int line = 0;       // 1-based line; 0 when unknown
  std::string field;  // dotted field path or element description
};

// The one error every loader throws for bad input: it names the file, the
// line (when the format has lines) or the field, and what was expected.
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, int line, std::string field, const std::string& message);
  LoadError(const SourceRef& where, const std::string& message)
      : LoadError(where.file, where.line, where.field, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }  // what was expected, without the place

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string message_;
};

}  // namespace config
