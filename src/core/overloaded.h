#pragma once
// The overload set for std::visit over an option's target (private to core).
namespace benthic {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace benthic
