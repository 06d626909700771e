// The building blocks of a stage's state (see pipeline_state.hpp): the cursor every stage state
// starts with, the hasher its fingerprint() writes to, and the type-erased box PipelineState keeps
// it in. A stage state is a plain copyable struct S with
//   StageCursor cursor;                          set up yet? done?
//   void fingerprint(StateHasher&) const;        every field, bit for bit
//   std::size_t bytes() const;                   heap memory of a copy (checkpoint budget)
// written next to its fields, and a static_assert on sizeof(S) below it, so that a field added
// without being hashed and counted breaks the build at the place to fix.
#pragma once
#include "geometry/vec.hpp"
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hymesh {

// Where a stage is: before its set-up step, working, or done. Owned by the stage's state, read
// and written by the Stage base class (a stage's own code only sets done).
struct StageCursor {
  bool set_up = false;
  bool done = false;
};

// Builds a fingerprint: the exact bits of every value (doubles as hex of their bit pattern), so
// two states with equal fingerprints hold bit-identical results.
class StateHasher {
 public:
  void tag(char c) { out_ += c; }
  void put(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    put_hex(bits);
  }
  void put(float v) { put(double(v)); }
  void put(Vec2 p) { put(p.x), put(p.y); }
  template <class I, std::enable_if_t<std::is_integral_v<I> || std::is_enum_v<I>, int> = 0>
  void put(I v) {
    put_hex(static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
  }
  void put(const std::string& s) {
    put(s.size());
    out_ += s;
  }
  template <class T, std::size_t N>
  void put(const std::array<T, N>& a) {
    for (const T& v : a) put(v);
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put(v.size());
    for (const T& x : v) put(x);
  }
  void put(const std::vector<bool>& v) {
    put(v.size());
    for (bool b : v) out_ += b ? '1' : '0';
  }
  template <class T>
  void put(const std::optional<T>& v) {
    out_ += v ? '+' : '-';
    if (v) put(*v);
  }
  template <class A, class B>
  void put(const std::pair<A, B>& p) {
    put(p.first), put(p.second);
  }
  void put(const StageCursor& c) { out_ += c.set_up ? 'S' : 's', out_ += c.done ? 'D' : 'd'; }
  // Anything else with a fingerprint() of its own.
  template <class T, std::enable_if_t<!std::is_arithmetic_v<T> && !std::is_enum_v<T>, int> = 0,
            class = decltype(std::declval<const T&>().fingerprint(std::declval<StateHasher&>()))>
  void put(const T& v) {
    v.fingerprint(*this);
  }
  std::string take() { return std::move(out_); }

 private:
  void put_hex(std::uint64_t v) {
    static const char* digits = "0123456789abcdef";
    char buf[17];
    for (int k = 15; k >= 0; --k) buf[15 - k] = digits[(v >> (4 * k)) & 15];
    buf[16] = ',';
    out_.append(buf, 17);
  }
  std::string out_;
};

// Heap bytes of a vector's storage (its capacity: what a copy allocates is its size, but the
// original keeps its capacity while it lives).
template <class T>
std::size_t heap_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
inline std::size_t heap_bytes(const std::vector<bool>& v) { return v.capacity() / 8; }
template <class T>
std::size_t heap_bytes(const std::vector<std::vector<T>>& v) {
  std::size_t b = v.capacity() * sizeof(std::vector<T>);
  for (const auto& x : v) b += heap_bytes(x);
  return b;
}

// A stage state of any type, with value semantics and copy-on-write: copying a box shares its
// state, and the first non-const access to a shared box copies the state for that box alone.
// So a checkpoint (a copy of the PipelineState) stores only the stage states that change after
// it: the finished stages' states, read-only from then on, and those not started yet stay shared
// with the live state and with the other checkpoints. A state must therefore be changed only
// through a non-const get() (never through a pointer kept from a const one).
class StageStateBox {
 public:
  template <class S>
  explicit StageStateBox(S state) : model_(std::make_shared<Model<S>>(std::move(state))) {}
  StageStateBox(const StageStateBox&) = default;
  StageStateBox(StageStateBox&&) noexcept = default;
  StageStateBox& operator=(const StageStateBox&) = default;
  StageStateBox& operator=(StageStateBox&&) noexcept = default;

  template <class S>
  S* get() {
    if (model_->type() != type_id<S>()) return nullptr;
    if (model_.use_count() > 1) model_ = model_->clone();
    return &static_cast<Model<S>*>(model_.get())->value;
  }
  template <class S>
  const S* get() const {
    return model_->type() == type_id<S>() ? &static_cast<const Model<S>*>(model_.get())->value : nullptr;
  }
  void fingerprint(StateHasher& h) const { model_->fingerprint(h); }
  std::size_t bytes() const { return model_->bytes(); }
  // Puts `state` in place of the box's state without copying the old one (which stays with the
  // copies that share it).
  template <class S>
  void replace(S state) {
    model_ = std::make_shared<Model<S>>(std::move(state));
  }
  bool shared() const { return model_.use_count() > 1; }
  // The same stored state (shared by copies until one of them is changed).
  bool shares_state_with(const StageStateBox& o) const { return model_ == o.model_; }
  const void* identity() const { return model_.get(); }

 private:
  using TypeId = const void*;
  template <class S>
  static TypeId type_id() {
    static const char tag = 0;
    return &tag;
  }
  struct Concept {
    virtual ~Concept() = default;
    virtual std::shared_ptr<Concept> clone() const = 0;
    virtual TypeId type() const = 0;
    virtual void fingerprint(StateHasher& h) const = 0;
    virtual std::size_t bytes() const = 0;
  };
  template <class S>
  struct Model final : Concept {
    explicit Model(S v) : value(std::move(v)) {}
    std::shared_ptr<Concept> clone() const override { return std::make_shared<Model>(value); }
    TypeId type() const override { return type_id<S>(); }
    void fingerprint(StateHasher& h) const override { value.fingerprint(h); }
    std::size_t bytes() const override { return sizeof(S) + value.bytes(); }
    S value;
  };
  std::shared_ptr<Concept> model_;
};

}  // namespace hymesh
