// Looks for the shared TrueType font: an override first, then the Debian packages' paths.
#include "font_file.hpp"

#include <array>
#include <cstdlib>
#include <filesystem>

namespace kinelab {
namespace {

// Debian's paths of the fonts setup.sh installs (fonts-dejavu-core) or that a machine may have.
constexpr std::array<const char*, 3> kFontPaths = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/opentype/inter/Inter-Regular.otf",
    "/usr/share/fonts/truetype/inter/Inter-Regular.ttf",
};

bool isFile(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

}  // namespace

std::optional<std::string> findFontFile() {
  if (const char* chosen = std::getenv("KINELAB_FONT")) {
    if (*chosen == '\0' || !isFile(chosen)) return std::nullopt;
    return std::string(chosen);
  }
  for (const char* path : kFontPaths)
    if (isFile(path)) return std::string(path);
  return std::nullopt;
}

std::string fontFallbackNotice() {
  if (findFontFile()) return {};
  if (const char* chosen = std::getenv("KINELAB_FONT"))
    return *chosen ? std::string("the font KINELAB_FONT names (") + chosen +
                         ") is not a file: using the built-in bitmap font"
                   : "KINELAB_FONT is empty: using the built-in bitmap font";
  return std::string(
      "no TrueType font found (install fonts-dejavu-core, or set KINELAB_FONT): using the built-in bitmap font");
}

}  // namespace kinelab
