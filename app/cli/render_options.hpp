// Parsing `kinelab render`'s options into a RenderRequest.
#pragma once

#include <string>
#include <vector>

#include "command_line.hpp"
#include "render_request.hpp"

namespace kinelab {

/// The options `kinelab render` takes with a value.
const std::vector<std::string>& renderValuedOptions();

/// Throws UsageError naming the option at fault.
RenderRequest parseRenderRequest(const CommandLine& line);

}  // namespace kinelab
