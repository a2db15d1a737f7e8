#pragma once

namespace reachgraph::detail {

/// Lambdas as one visitor for std::visit over a shape variant.
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace reachgraph::detail
