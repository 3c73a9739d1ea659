// A small streaming JSON writer for the command line's --json output (matrices as arrays of rows).
#pragma once

#include <Eigen/Dense>
#include <sstream>
#include <string>
#include <vector>

namespace kinelab {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(const std::string& name);
  JsonWriter& value(const std::string& text);
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& value(double number);  ///< non-finite numbers become null (JSON has no NaN)
  JsonWriter& value(int number) { return value(static_cast<double>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& null();
  /// A matrix as an array of rows; a vector (one column) as a flat array.
  JsonWriter& value(const Eigen::MatrixXd& m);

  std::string str() const { return out_.str(); }

 private:
  void separate();
  std::ostringstream out_;
  std::vector<bool> first_in_scope_;
  bool after_key_ = false;
};

}  // namespace kinelab
