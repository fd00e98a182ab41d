#pragma once
#include <filesystem>
#include <string>

namespace apps {

// Writes through a temporary file and a rename, so a reader never sees half
// a file and an earlier complete output survives a crash mid-write.
void write_file(const std::filesystem::path& path, const std::string& content);

// Escapes text for an XML attribute or element.
std::string xml_escape(const std::string& text);

}  // namespace apps
