// The minimal XML well-formedness check of the fuzz targets (fuzz_writers, fuzz_lesson): what
// the VTU and SVG writers and the lessons' HTML make must parse as XML whatever names or text
// they were given.
#pragma once
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace hymesh::fuzz {

// Well-formedness of the XML the writers make: every '<' opens a tag, a declaration or a
// comment; tags nest; attribute values are quoted; '&' starts one of the five entities or a
// numeric reference; no byte below 0x20 but tab, newline, carriage return.
inline bool well_formed_xml(std::string_view x) {
  std::vector<std::string> open;
  size_t i = 0;
  auto entity_ok = [&](size_t at) {
    const size_t semi = x.find(';', at);
    if (semi == std::string_view::npos || semi - at > 10) return false;
    const std::string_view e = x.substr(at + 1, semi - at - 1);
    if (e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos") return true;
    if (e.size() >= 2 && e[0] == '#') {
      for (size_t k = (e[1] == 'x' ? 2 : 1); k < e.size(); ++k)
        if (!std::isxdigit(static_cast<unsigned char>(e[k]))) return false;
      return true;
    }
    return false;
  };
  while (i < x.size()) {
    const unsigned char c = static_cast<unsigned char>(x[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
    if (c == '&' && !entity_ok(i)) return false;
    if (c == '>') return false;  // the writers escape '>' in text
    if (c != '<') { ++i; continue; }
    if (x.substr(i, 2) == "<?" || x.substr(i, 4) == "<!--") {
      const size_t end = x.find(x[i + 1] == '?' ? "?>" : "-->", i);
      if (end == std::string_view::npos) return false;
      i = end + 2;
      continue;
    }
    const bool closing = i + 1 < x.size() && x[i + 1] == '/';
    size_t j = i + (closing ? 2 : 1);
    const size_t name_start = j;
    while (j < x.size() && (std::isalnum(static_cast<unsigned char>(x[j])) || x[j] == '_' || x[j] == ':' || x[j] == '-')) ++j;
    if (j == name_start) return false;
    const std::string name(x.substr(name_start, j - name_start));
    // Attributes: name="value" with no '<' inside the value.
    while (j < x.size() && x[j] != '>' && !(x[j] == '/' && j + 1 < x.size() && x[j + 1] == '>')) {
      if (x[j] == '"' || x[j] == '\'') {
        const size_t end = x.find(x[j], j + 1);
        if (end == std::string_view::npos) return false;
        const std::string_view value = x.substr(j + 1, end - j - 1);
        if (value.find('<') != std::string_view::npos) return false;
        for (size_t k = value.find('&'); k != std::string_view::npos; k = value.find('&', k + 1))
          if (!entity_ok(j + 1 + k)) return false;
        j = end + 1;
      } else {
        const unsigned char a = static_cast<unsigned char>(x[j]);
        if (a < 0x20 && a != '\t' && a != '\n' && a != '\r') return false;
        ++j;
      }
    }
    if (j >= x.size()) return false;
    const bool self_closing = x[j] == '/';
    i = j + (self_closing ? 2 : 1);
    if (closing) {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    } else if (!self_closing) {
      open.push_back(name);
    }
  }
  return open.empty();
}

}  // namespace hymesh::fuzz
