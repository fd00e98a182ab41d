#pragma once
#include <filesystem>
#include <string>

namespace config {

// Reads a text file whole, refusing what no loader could use: a missing or
// unreadable file, an empty one, and binary content (NUL bytes). `what` names
// the expected content in the error ("a YAML mapping", "URDF XML").
std::string read_text_file(const std::filesystem::path& file, const std::string& what);

}  // namespace config
