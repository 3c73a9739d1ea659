// The command line's --json output: nlohmann's ordered JSON (keys in the order written), and
// Eigen matrices as JSON values.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace kinelab {

using Json = nlohmann::ordered_json;

/// A matrix as an array of rows; a vector (one column) as a flat array. Numbers print as the
/// shortest text that reads back the same; a NaN or infinite one prints as null (JSON has neither).
Json jsonMatrix(const Eigen::MatrixXd& m);

/// `json` on one line. Text that is not valid UTF-8 (a robot file's name may be anything) is
/// printed with U+FFFD in place of the bad bytes instead of failing.
std::string jsonText(const Json& json);

}  // namespace kinelab
