#include <cmath>
#include <cstdio>
#include <memory>

#include "config/bindings.hpp"
#include "core/angles.hpp"
#include "io/error.hpp"

namespace umbra::config {

void add_vector2(ParamSet& p, const std::string& key, Eigen::Vector2d* v, Range range, const std::string& unit,
                 const std::string& help) {
  // Stored as a two-element list so the list parser (brackets, commas, ranges) is reused.
  auto list = std::make_shared<std::vector<double>>(std::vector<double>{v->x(), v->y()});
  auto inner = std::make_shared<ParamSet>();
  inner->add(key, list.get(), 2, range, unit, help);
  p.add_custom(
      key, [inner, list, v, key] {
        *list = {v->x(), v->y()};
        return inner->value_text(key);
      },
      [inner, list, v, key](const std::string& text) -> std::string {
        try {
          inner->set(key, text, "", 0);
        } catch (const ConfigError& e) {
          return e.reason();
        }
        *v = Eigen::Vector2d((*list)[0], (*list)[1]);
        return {};
      },
      "2 numbers [x, y]", unit, help);
}

void bind(ParamSet& p, const std::string& prefix, scan::PreprocessConfig& c) {
  const std::string k = prefix.empty() ? "" : prefix + ".";
  p.add(k + "laser.min_range_m", &c.projection.min_range_m, {0.0, 10.0}, "m",
        "returns closer than this are the vehicle itself or noise");
  p.add(k + "laser.max_range_m", &c.projection.max_range_m, {0.5, 1000.0}, "m",
        "returns at or beyond min(this, the scan's max range) mean no return");
  p.add(k + "clustering.grazing_angle_deg", &c.clustering.grazing_angle_deg, {1.0, 89.0}, "deg",
        "adaptive breakpoint: shallowest incidence angle still seen as one surface");
  p.add(k + "clustering.range_noise_m", &c.clustering.range_noise_m, {0.0, 1.0}, "m",
        "range noise sigma of the laser (breakpoint adds 3 sigma)");
  p.add(k + "clustering.min_break_distance_m", &c.clustering.min_break_distance_m, {0.0, 10.0}, "m",
        "consecutive points closer than this never split a cluster");
  p.add(k + "clustering.max_missing_beams", &c.clustering.max_missing_beams, {0, 100}, "beams",
        "a longer run of beams without return always splits a cluster");
  p.add(k + "clustering.min_points", &c.clustering.min_points, {1, 1000}, "points",
        "clusters with fewer points are removed (paper: 5)");
  p.add(k + "normals.half_window", &c.normals.half_window, {1, 50}, "points",
        "neighbours on each side used for a point's line fit");
  p.add(k + "normals.max_neighbour_distance_m", &c.normals.max_neighbour_distance_m, {0.01, 100.0}, "m",
        "neighbours farther than this from the point are not used");
  p.add(k + "normals.min_neighbours", &c.normals.min_neighbours, {1, 100}, "points",
        "fewer neighbours: the point gets no normal and is dropped");
  p.add(k + "normals.max_fit_error_m", &c.normals.max_fit_error_m, {0.0, 10.0}, "m",
        "points whose line fit error exceeds this are dropped (high curvature, noise)");
  p.add(k + "foliage.enabled", &c.foliage.enabled, "remove clusters that look like foliage");
  p.add(k + "foliage.range_noise_m", &c.foliage.range_noise_m, {0.0, 1.0}, "m",
        "laser range noise sigma: the jitter a smooth surface shows head-on");
  p.add(k + "foliage.bearing_noise_deg", &c.foliage.bearing_noise_deg, {0.0, 5.0}, "deg",
        "laser bearing noise sigma: adds r sin(incidence) sigma to the expected jitter");
  p.add(k + "foliage.max_incidence_deg", &c.foliage.max_incidence_deg, {0.0, 89.9}, "deg",
        "incidence angle at which the expected jitter is capped");
  p.add(k + "foliage.max_noise_ratio", &c.foliage.max_noise_ratio, {1.0, 100.0}, "",
        "a cluster jittering or rough beyond this many times the expected jitter is foliage ...");
  p.add(k + "foliage.min_foliage_jitter_m", &c.foliage.min_foliage_jitter_m, {0.0, 10.0}, "m", "... and beyond this");
  p.add(k + "foliage.spacing_ratio", &c.foliage.spacing_ratio, {0.0, 100.0}, "",
        "... and beyond this share of the cluster's median point spacing");
  p.add(k + "foliage.require_both", &c.foliage.require_both,
        "foliage must be both rough and jittery across its surface (false: either is enough)");
  p.add(k + "foliage.min_blob_minor_spread_m", &c.foliage.min_blob_minor_spread_m, {0.0, 100.0}, "m",
        "a blob: spread across its principal axis above this ...");
  p.add(k + "foliage.min_blob_ratio", &c.foliage.min_blob_ratio, {0.0, 1.0}, "",
        "... and minor / major spread above this ...");
  p.add(k + "foliage.min_blob_roughness_m", &c.foliage.min_blob_roughness_m, {0.0, 10.0}, "m",
        "... and roughness at least this is foliage");
  p.add(k + "scan.min_point_spacing_m", &c.min_point_spacing_m, {0.0, 10.0}, "m",
        "thin clusters so kept points are at least this far apart (0 = keep all)");
}

void bind(ParamSet& p, const std::string& prefix, MountingConfig& c) {
  const std::string k = prefix.empty() ? "" : prefix + ".";
  p.add(k + "laser_x_m", &c.laser_x_m, {-20.0, 20.0}, "m",
        "laser position ahead of the robot origin (a log's own mounting wins unless source is config)");
  p.add(k + "laser_y_m", &c.laser_y_m, {-20.0, 20.0}, "m", "laser position left of the robot origin");
  p.add(k + "laser_heading_rad", &c.laser_heading_rad, {-3.15, 3.15}, "rad", "laser yaw relative to the robot");
  p.add(k + "source", &c.source, {"log", "config"},
        "log: the log's mounting (CARMEN PARAM lines, a bag's /tf_static) when it has one, else these values; "
        "config: these values, whatever the log says");
}

std::string MountingConfig::log_note(const SensorMounting& from_log) const {
  const Pose2 a = from_log.laser_in_robot, b = mounting().laser_in_robot;
  if (std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 && std::abs(wrap_angle(a.heading - b.heading)) < 1e-12)
    return {};
  char buf[320];
  const bool log = source != "config";
  std::snprintf(buf, sizeof(buf),
                "the log places the laser at x %.4g m, y %.4g m, yaw %.6g rad, the configuration at x %.4g m, "
                "y %.4g m, yaw %.6g rad: %s",
                a.x, a.y, a.heading, b.x, b.y, b.heading,
                log ? "the log's is used (--set mounting.source=config uses the configuration's)"
                    : "the configuration's is used (mounting.source=config)");
  return buf;
}

}  // namespace umbra::config
