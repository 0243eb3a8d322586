#pragma once
// WGS84 <-> local east/north/up about a geodetic origin (GeographicLib::LocalCartesian).
#include <Eigen/Core>
#include <memory>

#include "core/geodetic.hpp"

namespace umbra::geo {

using umbra::GeodeticPoint;

class LocalFrame {
 public:
  explicit LocalFrame(const GeodeticPoint& origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame& other);
  LocalFrame& operator=(const LocalFrame& other);

  const GeodeticPoint& origin() const { return origin_; }
  /// East, north, up in metres.
  Eigen::Vector3d to_enu(const GeodeticPoint& p) const;
  GeodeticPoint to_geodetic(const Eigen::Vector3d& enu_m) const;
  /// Convenience for 2D: east/north at the origin's altitude.
  GeodeticPoint to_geodetic(const Eigen::Vector2d& en_m) const;
  /// Any Eigen expression of 3 (east, north, up) or 2 (east, north) rows: without
  /// this, an expression such as `a + b` converts equally well to both overloads
  /// above and the call is ambiguous.
  template <typename Derived>
  GeodeticPoint to_geodetic(const Eigen::MatrixBase<Derived>& v) const {
    static_assert(Derived::RowsAtCompileTime == 2 || Derived::RowsAtCompileTime == 3, "2 or 3 rows");
    static_assert(Derived::ColsAtCompileTime == 1, "a column vector");
    if constexpr (Derived::RowsAtCompileTime == 3)
      return to_geodetic(Eigen::Vector3d(v));
    else
      return to_geodetic(Eigen::Vector2d(v));
  }

 private:
  struct Impl;
  GeodeticPoint origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace umbra::geo
