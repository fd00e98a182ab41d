#pragma once
#include <filesystem>
#include <string>

namespace config::test {

// Writes `text` to a file named `name` in a fresh folder for the running test.
std::filesystem::path scratch_file(const std::string& name, const std::string& text);

}  // namespace config::test
