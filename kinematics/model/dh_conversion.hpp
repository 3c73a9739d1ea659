// The same arm in the other D-H convention: standard (Siciliano) and modified (Craig) tables of one
// arm differ by where the a and alpha of each link sit, so converting moves them one row along and
// lets the base or tool take the end's constant part. The tool pose at every q is unchanged.
#pragma once

#include "robot.hpp"

namespace kinelab {

/// `robot` (described by a D-H table) described in the other convention, with the same tool pose
/// at every q, the same joints, and each mesh re-expressed in its new link frame so that it stays
/// where it was.
///
/// Standard to modified: row i of the new table carries a_{i-1}, alpha_{i-1} of the old one (0 for
/// the first row) with its own d_i, theta_i; the last row's Tx(a_n) Rx(alpha_n) joins the tool.
/// Modified to standard: row i carries a_i, alpha_i of the old row i+1 (0 for the last); the first
/// row's Rx(alpha_0) Tx(a_0) joins the base. The link frames move (standard frame i sits on axis
/// i+1, modified frame i on axis i): frame_standard(i) = frame_modified(i) Tx(a_i) Rx(alpha_i).
/// Throws std::invalid_argument for a robot without a D-H table.
Robot withOtherDhConvention(const Robot& robot);

}  // namespace kinelab
