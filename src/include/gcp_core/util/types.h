#pragma once
#include <Eigen/Dense>
#include <stdexcept>
#include <string>

namespace gcp::core {

using Matrix = Eigen::MatrixXf;  ///< column-major; one column per sample
using Vector = Eigen::VectorXf;

/// Raised for bad user input (unknown names, malformed files, wrong sizes); tools map it to exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gcp::core
