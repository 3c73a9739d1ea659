// Eigen matrices as JSON values.
#include "json_values.hpp"

namespace kinelab {

Json jsonMatrix(const Eigen::MatrixXd& m) {
  Json out = Json::array();
  if (m.cols() == 1) {
    for (Eigen::Index r = 0; r < m.rows(); ++r) out.push_back(m(r, 0));
    return out;
  }
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

std::string jsonText(const Json& json) { return json.dump(-1, ' ', false, Json::error_handler_t::replace); }

}  // namespace kinelab
