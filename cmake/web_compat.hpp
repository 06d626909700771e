// Force-included into every source of the browser build (cmake/web.cmake): Debian's emscripten
// 3.1.6 ships a libc++ older than the C++20 library the native build uses and a libc without
// Linux's renameat2, so what is missing is supplied here. Native builds never see this file.
#pragma once
#include <version>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <memory>
#include <string>
#include <type_traits>

#if !defined(__cpp_lib_bit_cast)
namespace std {
template <class To, class From>
  requires(sizeof(To) == sizeof(From) && is_trivially_copyable_v<To> && is_trivially_copyable_v<From>)
constexpr To bit_cast(const From& from) noexcept {
  return __builtin_bit_cast(To, from);
}
}  // namespace std
#endif

#if !defined(__cpp_lib_smart_ptr_for_overwrite)
namespace std {
// For arrays only (the writers' buffers): new T[n] default-initialises, as the real one does.
template <class T>
  requires is_unbounded_array_v<T>
unique_ptr<T> make_unique_for_overwrite(size_t n) {
  return unique_ptr<T>(new remove_extent_t<T>[n]);
}
}  // namespace std
#endif

#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 170000
namespace std {
// from_chars for double (libc++ has only the integer ones): strtod in the C locale (the page's
// only one) on a copy, refusing what from_chars refuses (leading spaces, a '+', hex without
// chars_format::hex).
inline from_chars_result from_chars(const char* first, const char* last, double& value,
                                    chars_format fmt = chars_format::general) {
  if (first == last || *first == ' ' || *first == '\t' || *first == '\n' || *first == '+') return {first, errc::invalid_argument};
  std::string text(first, last);
  const char* body = text.c_str() + (text[0] == '-' ? 1 : 0);
  if (fmt != chars_format::hex && body[0] == '0' && (body[1] == 'x' || body[1] == 'X')) {
    // "0x1p3" reads as 0 followed by "x1p3", as from_chars does
    value = text[0] == '-' ? -0.0 : 0.0;
    return {first + (body - text.c_str()) + 1, errc{}};
  }
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {first, errc::invalid_argument};
  const char* stop = first + (end - text.c_str());
  if (errno == ERANGE) return {stop, errc::result_out_of_range};
  value = v;
  return {stop, errc{}};
}
}  // namespace std
#endif

#if defined(__EMSCRIPTEN__) && !defined(RENAME_EXCHANGE)
// The page never replaces a folder (AtomicDirectory::commit, `hymesh lesson`), so no exchange.
#define RENAME_EXCHANGE (1 << 1)
inline int renameat2(int, const char*, int, const char*, unsigned) {
  errno = ENOSYS;
  return -1;
}
#endif
