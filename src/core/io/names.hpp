// User text in output files: the rules for loop and domain names, and the escaping each writer
// applies. A name is at most kMaxNameBytes bytes of UTF-8 without control characters or '"', so
// it fits a quoted MSH $PhysicalNames entry and any XML/HTML attribute; the domain reader rejects
// other names (check_name), and the writers refuse them again (msh_quoted_name) or escape them
// (append_xml_escaped), so a name never injects a line or markup whatever the caller passes.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace hymesh {

// gmsh keeps the first 127 bytes of a physical name.
inline constexpr std::size_t kMaxNameBytes = 127;

// Empty when the name follows the rules, else the reason ("holds the control character \x0a at
// byte 4", "is 1000 bytes long, more than 127").
std::string name_problem(std::string_view name);

// "\"NAME\"" for MSH; throws std::invalid_argument for a name that breaks the rules.
std::string msh_quoted_name(std::string_view name);

// Appends text with & < > " ' escaped, for XML (SVG, VTU) and HTML text and attributes. Control
// characters XML 1.0 forbids (all below 0x20 except tab, newline and carriage return) and a
// malformed UTF-8 byte become U+FFFD, so the output stays well-formed.
void append_xml_escaped(std::string& out, std::string_view text);
std::string xml_escaped(std::string_view text);

}  // namespace hymesh
