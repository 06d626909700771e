// Reading a domain file (JSON; the format is documented in README.md "Domain files").
// Every error is an InputError naming the file, the JSON path and the reason, e.g.
//   "bad.json: loops[1].curves[3].center: expected [x, y], got a string".
#pragma once
#include "domain/domain.hpp"
#include <nlohmann/json.hpp>
#include <cstddef>
#include <string>

namespace hymesh {

// Reads, parses, validates and orients. Relative airfoil file names are resolved against the
// directory of path.
Domain read_domain_file(const std::string& path);
// Every JSON document the program reads (domain and lesson files, --set values) is refused when
// arrays and objects nest deeper than this: "FILE: nesting deeper than 64 levels at byte N".
inline constexpr std::size_t kMaxJsonDepth = 64;
// A regular file of at most kMaxInputBytes (io/input_file.hpp), parsed as JSON.
nlohmann::json read_json_file(const std::string& path);
// base_dir resolves relative file names inside the document.
Domain parse_domain(const nlohmann::json& doc, const std::string& file_name, const std::string& base_dir);

// Applies "PATH=VALUE" (e.g. "zones[0].layers=12", "density.h=0.05") to a document: PATH must name
// an existing scalar; VALUE is parsed as JSON, or taken as a string when it is not JSON.
void apply_override(nlohmann::json& doc, const std::string& assignment, const std::string& file_name);

}  // namespace hymesh
