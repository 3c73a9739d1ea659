// libFuzzer target: the ETS entry scanner. It never throws, and answers a factor or a problem.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "ets_text.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const kinelab::EtsParse parse = kinelab::parseEtsFactor(text);
  if (parse.factor.has_value() == !parse.problem.empty())
    kinelab::fuzz::finding("a factor and a problem, or neither", text);
  if (parse.factor && !std::isfinite(parse.factor->value)) kinelab::fuzz::finding("a non-finite value", text);
  return 0;
}
