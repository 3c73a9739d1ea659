// Where the TrueType font that the UI and the 3-D view's text share is found at run time.
#pragma once

#include <optional>
#include <string>

namespace kinelab {

/// The font file: $KINELAB_FONT when it is set (an empty value asks for the built-in font),
/// else the first of Debian's DejaVu Sans (fonts-dejavu-core) and Inter (fonts-inter) that exists.
/// None when there is none: the caller falls back to its built-in bitmap font and says so once
/// (`fontFallbackNotice`).
std::optional<std::string> findFontFile();

/// The one line that says the built-in font is in use and why, or empty when a font file is found.
std::string fontFallbackNotice();

}  // namespace kinelab
