// What the app shows, as one line of JSON, and where it drew its items: for the tests that drive
// the window or the page from outside.
#pragma once

#include <ostream>

#include "app_state.hpp"

namespace kinelab {

/// The view (subject, time, playing, jogging, q), the document's D-H table and waypoints, the run's
/// gain and error, the camera, the plots' zoom, and the status line, on one line.
void writeStateDump(const AppState& state, std::ostream& out);

/// The items' places (TestHooks::places), "NAME<tab>x0 y0 x1 y1" a line, in whole window pixels:
/// easy to read from a shell test.
void writePlaces(const AppState& state, std::ostream& out);

}  // namespace kinelab
