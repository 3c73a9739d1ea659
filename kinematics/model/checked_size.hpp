// Sizes that come from input, multiplied without overflow: a product past a limit is reported as
// such instead of wrapping round to a small number that passes the check.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>

namespace kinelab {

/// a * b when it is at most `limit`; nothing when it is larger (or overflows std::size_t).
inline std::optional<std::size_t> productWithin(std::size_t a, std::size_t b, std::size_t limit) {
  std::size_t product = 0;
  if (__builtin_mul_overflow(a, b, &product) || product > limit) return std::nullopt;
  return product;
}

/// The product of `factors` when it is at most `limit`; nothing otherwise. Stops at the first step
/// past the limit, so no intermediate product can wrap.
template <typename Range>
std::optional<std::size_t> productWithin(const Range& factors, std::size_t limit) {
  std::size_t product = 1;
  for (const auto factor : factors) {
    if (factor < 0) return std::nullopt;
    const std::optional<std::size_t> next = productWithin(product, static_cast<std::size_t>(factor), limit);
    if (!next) return std::nullopt;
    product = *next;
  }
  return product;
}

}  // namespace kinelab
