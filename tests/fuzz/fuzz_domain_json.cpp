// libFuzzer target: the domain reader (io/domain_json.hpp) on arbitrary JSON text. Text that is
// not JSON is dropped (the reader's JSON syntax errors are the parser's); every document must be
// read into a Domain or refused with a one-line InputError. Any other exception, a crash, a leak
// or undefined behaviour is a finding. Run: build-hard-fuzz/fuzz_domain_json tests/fuzz/corpus/domain_json
#include "io/domain_json.hpp"
#include "io/input_error.hpp"
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr, false);
  if (doc.is_discarded()) return 0;
  try {
    // A base directory with no files in it: "file" airfoils are refused, not read from the disk.
    hymesh::Domain d = hymesh::parse_domain(doc, "fuzz.json", "/nonexistent-fuzz-dir");
    (void)domain_area(d);
  } catch (const hymesh::InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();  // one line, always
  }
  return 0;
}
