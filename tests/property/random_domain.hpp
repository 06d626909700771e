// Random domain documents for the property test and the pipeline fuzz target: the JSON text a
// user could have written (README "Domain files"), so the whole reader and validator is part of
// what is exercised. A domain is an outer loop (star-shaped polygon whose edges are segments,
// outward arcs or cubic B-splines; a circle; or an arbitrary, often self-crossing polygon), up to
// three holes (circles or small polygons, either orientation, sometimes outside), a constant or
// distance density, and sometimes structured rings offset from circular holes. All lengths are
// scaled and moved by a random factor so that tolerances are tested at many scales.
// Randomness comes from a RandomSource, so a seed (or a fuzzer's bytes) fixes the document.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace hymesh::testing {

class RandomSource {
 public:
  virtual ~RandomSource() = default;
  virtual std::uint64_t next() = 0;
  double uniform();                       // [0, 1)
  double uniform(double lo, double hi);   // [lo, hi)
  int below(int n);                       // 0 .. n-1
  bool chance(double p) { return uniform() < p; }
};

// splitmix64: a seed gives the same sequence on every platform.
class SeededSource : public RandomSource {
 public:
  explicit SeededSource(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() override;

 private:
  std::uint64_t state_;
};

// Reads 8 bytes per number from a buffer; zeros once it runs out.
class ByteSource : public RandomSource {
 public:
  ByteSource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint64_t next() override;

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

struct RandomDomainOptions {
  double max_elements = 2000;  // the density is chosen so that about this many triangles or fewer result
  bool allow_rings = true;
};

nlohmann::json random_domain(RandomSource& r, const RandomDomainOptions& options = {});

}  // namespace hymesh::testing
