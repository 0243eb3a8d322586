#pragma once
// The localizer's config structs (filter/ukf.hpp, localization/) bound into a
// ParamSet under a key prefix, with units, ranges and help; see bindings.hpp for the
// modules shared with the mapper (preprocessing, ICP, correlative search, odometry).
#include <string>

#include "config/param_set.hpp"
#include "filter/odometry_calibration.hpp"
#include "filter/ukf.hpp"
#include "localization/comparison.hpp"
#include "localization/heading_search.hpp"
#include "localization/initialization.hpp"
#include "localization/localizer.hpp"
#include "localization/map_matcher.hpp"
#include "localization/map_wide_search.hpp"
#include "localization/recovery.hpp"

namespace umbra::config {

void bind(ParamSet& p, const std::string& prefix, filter::UkfConfig& c);
/// The odometry errors the localizer's UKF estimates (filter/odometry_calibration.hpp).
void bind(ParamSet& p, const std::string& prefix, filter::OdometryCalibrationConfig& c);
/// Frame selection and verification; the ICP itself is bound on its own (bindings.hpp).
void bind(ParamSet& p, const std::string& prefix, localization::MapMatcherConfig& c);
/// The widening search, including its correlative matcher under PREFIX.correlative.
void bind(ParamSet& p, const std::string& prefix, localization::RecoveryConfig& c);
/// The recovery over the whole map once lost for long (localization/map_wide_search.hpp).
void bind(ParamSet& p, const std::string& prefix, localization::MapWideConfig& c);
/// The search where tracking ICP fails (localization/tracking_search.hpp).
void bind(ParamSet& p, const std::string& prefix, localization::TrackingSearchConfig& c);
/// The heading search of a start without heading (localization/heading_search.hpp).
void bind(ParamSet& p, const std::string& prefix, localization::HeadingSearchConfig& c);
void bind(ParamSet& p, const std::string& prefix, localization::GpsInitConfig& c);
void bind(ParamSet& p, const std::string& prefix, localization::InitialPoseConfig& c);
void bind(ParamSet& p, const std::string& prefix, localization::MapMatchingOnlyConfig& c);
/// The localizer's own fields (measurement noise, status rules, scan usability),
/// without its nested modules.
void bind_fusion(ParamSet& p, const std::string& prefix, localization::LocalizerConfig& c);

}  // namespace umbra::config
