// Parsing `kinelab render`'s options into a RenderRequest.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "command_line.hpp"
#include "render_request.hpp"

namespace kinelab {

/// "a,b,c" as its items (an empty text: none).
std::vector<std::string> splitList(const std::string& text);
/// --size's "WIDTHxHEIGHT", each side within ranges::kImageSide and at most 3840x2160 in all;
/// throws UsageError naming the fault.
std::pair<int, int> imageSize(const std::string& size);
/// A UsageError unless each side lies in ranges::kImageSide and the pixels in kImagePixels;
/// `what` names the size in the message ("--size": "--size width: ...", "--size 5000x4000 is ...").
void checkImageSize(double width, double height, const std::string& what);

/// Throws std::runtime_error when the folder `output` would go in does not exist (before any work).
void checkWritableFolder(const std::string& output);

/// The options `kinelab render` takes with a value.
const std::vector<std::string>& renderValuedOptions();

/// Throws UsageError naming the option at fault.
RenderRequest parseRenderRequest(const CommandLine& line);

/// The options that choose how a subject is shown (time, q, camera, projection, the cloud, view
/// items, presentation mode, the dark theme): a part of `render`'s, and what the page's URL takes.
const std::vector<std::string>& viewOptions();
/// Fills those choices of `r` from `line` (which holds no others); throws UsageError naming the
/// option at fault.
void parseViewChoices(const CommandLine& line, RenderRequest& r);

/// The frames of the request's video of a run `duration` s long (duration / speed x fps, and one
/// more for the end), checked against ranges::kVideoFrames and kVideoPixels; throws UsageError.
int videoFrames(const RenderRequest& request, double duration);

/// The help text of render (`kinelab help COMMAND`), or null for another command.
const char* renderCommandHelp(const std::string& command);

}  // namespace kinelab
