#pragma once
// Shared pieces of the *_conversions.cpp files: element copies and the checks from_msg() applies.

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groove/msg/common.h>

#include "groove/runtime/conversions.hpp"

namespace groove::runtime::detail {

// Accepted deviation of |q| from 1 before a quaternion is called corrupt; inside it is normalised.
inline constexpr double kQuaternionNormTolerance = 1e-3;

// Writes into existing message fields: constructing a generated message type registers its
// TypeObjects again, which allocates, so messages are built once and then only assigned.
inline void assign(msg::Vector3& out, const Eigen::Vector3d& v) {
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
}
inline Eigen::Vector3d from_msg(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

inline void assign(msg::Quaternion& out, const Eigen::Quaterniond& q) {
  out.w(q.w());
  out.x(q.x());
  out.y(q.y());
  out.z(q.z());
}

template <int N>
void to_array(const Eigen::Matrix<double, N, 1>& in, std::array<double, static_cast<std::size_t>(N)>& out) {
  Eigen::Map<Eigen::Matrix<double, N, 1>>(out.data()) = in;
}
template <std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), 1> from_array(const std::array<double, N>& in) {
  return Eigen::Map<const Eigen::Matrix<double, static_cast<int>(N), 1>>(in.data());
}

// Accumulates the first failure; later checks are skipped once one failed.
class Checker {
 public:
  bool ok() const { return result_.ok(); }
  ConversionResult result() const { return result_; }

  void fail(ConversionStatus status, const char* field) {
    if (ok()) result_ = {status, field};
  }
  void finite(double value, const char* field) {
    if (ok() && !std::isfinite(value)) fail(ConversionStatus::kNonFinite, field);
  }
  template <std::size_t N>
  void finite(const std::array<double, N>& values, const char* field) {
    for (double v : values) finite(v, field);
  }
  void finite(const msg::Vector3& v, const char* field) {
    finite(v.x(), field);
    finite(v.y(), field);
    finite(v.z(), field);
  }
  template <std::size_t N>
  void finite(const std::array<msg::Vector3, N>& vectors, const char* field) {
    for (const auto& v : vectors) finite(v, field);
  }
  void in_range(double value, double min, double max, const char* field) {
    finite(value, field);
    if (ok() && (value < min || value > max)) fail(ConversionStatus::kOutOfRange, field);
  }
  template <std::size_t N>
  void in_range(const std::array<double, N>& values, double min, double max, const char* field) {
    for (double v : values) in_range(v, min, max, field);
  }
  void enum_value(unsigned value, unsigned count, const char* field) {
    if (ok() && value >= count) fail(ConversionStatus::kUnknownEnum, field);
  }
  // A unit quaternion up to kQuaternionNormTolerance; returns it normalised.
  Eigen::Quaterniond quaternion(const msg::Quaternion& q, const char* field) {
    finite(q.w(), field);
    finite(q.x(), field);
    finite(q.y(), field);
    finite(q.z(), field);
    Eigen::Quaterniond out(q.w(), q.x(), q.y(), q.z());
    if (!ok()) return Eigen::Quaterniond::Identity();
    if (std::abs(out.norm() - 1.0) > kQuaternionNormTolerance) {
      fail(ConversionStatus::kOutOfRange, field);
      return Eigen::Quaterniond::Identity();
    }
    return out.normalized();
  }

 private:
  ConversionResult result_{};
};

}  // namespace groove::runtime::detail
