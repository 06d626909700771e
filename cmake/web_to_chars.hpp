// Force-included into the browser build's sources that print doubles with std::to_chars (see
// cmake/web.cmake): Debian's emscripten 3.1.6 libc++ has only the integer to_chars. With a
// precision, to_chars is specified as printf's %.*f / %.*e / %.*g in the C locale, which is what
// this is (the page has no other locale). Native builds never see this file.
#pragma once
#include <charconv>
#include <cstdio>
#include <cstring>

#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 170000
namespace std {
inline to_chars_result to_chars(char* first, char* last, double value, chars_format fmt, int precision) {
  const char* spec = fmt == chars_format::fixed ? "%.*f" : fmt == chars_format::scientific ? "%.*e" : "%.*g";
  char buf[400];
  const int n = std::snprintf(buf, sizeof buf, spec, precision, value);
  if (n < 0 || n >= int(sizeof buf) || n > last - first) return {last, errc::value_too_large};
  std::memcpy(first, buf, size_t(n));
  return {first + n, errc{}};
}
}  // namespace std
#endif
