// What a lesson file's reader cannot check alone: that each `derivation:` names a step the
// robot's derivation has (the derivation is the app's, computed symbolically).
#pragma once

#include "lesson_file.hpp"

namespace kinelab {

/// Derives each step's robot (in the description the step asks for) and throws FileError naming
/// the lesson's file, the step's line and `steps[k].derivation` for a title the derivation has not,
/// with the titles it has.
void checkDerivationTitles(const Lesson& lesson);

}  // namespace kinelab
