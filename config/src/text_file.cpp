#include "config/text_file.h"

#include <fstream>
#include <sstream>

#include "config/load_error.h"

namespace config {

std::string read_text_file(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    throw LoadError(file.string(), 0, "", "file does not exist (expected " + what + ")");
  }
  if (std::filesystem::is_directory(file, ec)) {
    throw LoadError(file.string(), 0, "", "is a directory (expected a file with " + what + ")");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(file.string(), 0, "", "cannot be read (expected " + what + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw LoadError(file.string(), 0, "", "file is empty (expected " + what + ")");
  }
  if (text.find('\0') != std::string::npos) {
    throw LoadError(file.string(), 0, "", "file is binary (expected " + what + " as text)");
  }
  return text;
}

}  // namespace config
