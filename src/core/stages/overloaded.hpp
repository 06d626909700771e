// The overload set for std::visit over a variant (the StepEvent of step_events.hpp): one lambda
// per alternative, `std::visit(Overloaded{[](const A&) {...}, [](const B&) {...}}, v)`.
#pragma once

namespace hymesh {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace hymesh
