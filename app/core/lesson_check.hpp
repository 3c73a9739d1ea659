// What a lesson file's reader cannot check alone: that each `derivation:` names a step the
// robot's derivation has (the derivation is the app's, computed symbolically), and that each
// branch task's target has a branch the jog takes (the IK is the app's).
#pragma once

#include "lesson_file.hpp"

namespace kinelab {

/// Derives each step's robot (in the description the step asks for) and solves each branch task;
/// throws FileError naming the lesson's file, the step's line and `steps[k].derivation` for a title
/// the derivation has not (with the titles it has), or `steps[k].task` for a target no branch
/// within the limits reaches (and why).
void checkLesson(const Lesson& lesson);

}  // namespace kinelab
