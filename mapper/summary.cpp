#include "mapper/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/text_format.hpp"

namespace umbra::mapper {
namespace {

using app::ull;
using app::format;

std::string cm(double m) { return std::isfinite(m) ? format("%.1f cm", 100.0 * m) : std::string("-"); }

}  // namespace

std::string format_drives(const DriveSet& set, const mapping::MappingResult* r) {
  std::string s = format("  drives     %d, each aligned by its own GPS", set.drives());
  if (set.loaded_drives > 0)
    s += format(" (%zu from the map updated, held by %s)", set.loaded_drives,
                set.stored_network ? "the links it stored" : "their covariances");
  s += "\n";
  for (int d = 0; d < set.drives(); ++d)
    s += format("    drive %d  %zu frames, %zu GPS fixes  %s\n", d, set.frames_per_drive[static_cast<std::size_t>(d)],
                set.fixes_per_drive[static_cast<std::size_t>(d)], set.labels[static_cast<std::size_t>(d)].c_str());
  if (r)
    s += format("    links between drives %zu; %zu connected part%s\n", r->drive_parts.links_between,
                r->drive_parts.parts.size(), r->drive_parts.parts.size() == 1 ? "" : "s");
  return s;
}

std::string format_self_check(const MapSelfCheck& c, const mapping::SelfCheckConfig& config) {
  std::string s = format("  self-check %s: revisits %s median, %s p90 over %.0f pairs (%.1fx the neighbour level, "
                         "%.0f %% of pairs far above it)\n",
                         c.verdict_name(), cm(c.revisit_residual_median_m).c_str(), cm(c.revisit_residual_p90_m).c_str(),
                         c.revisit_pairs, c.revisit_ratio, 100.0 * c.revisit_inconsistent_share);
  s += format("             neighbours %s median, %s p90 over %.0f pairs, %.0f %% degenerate; ",
              cm(c.neighbour_residual_median_m).c_str(), cm(c.neighbour_residual_p90_m).c_str(), c.neighbour_pairs,
              100.0 * c.degenerate_share);
  if (c.gps_fixes > 0)
    s += format("GPS %.3f m RMS (%.1f sigma), worst %.3f m over %.0f fixes\n", c.gps_residual_rms_m,
                c.gps_normalised_rms, c.gps_residual_max_m, c.gps_fixes);
  else
    s += "no GPS fixes to compare\n";
  s += format("             frame sigma %.3f m median, %.3f m largest\n", c.frame_sigma_median_m, c.frame_sigma_max_m);
  if (c.revisit_pairs < config.min_revisit_pairs) s += "             (too few revisits: the map's consistency is not tested)\n";
  for (const auto& why : c.reasons)
    s += "  WARNING    self-check: this map is suspect (written anyway): " + why + "\n";
  return s;
}

std::string format_summary(const CollectedDrive& d, const mapping::MappingResult* r, const MapSelfCheck& check,
                           const mapping::SelfCheckConfig& check_config, double total_s) {
  std::string s = "mapper summary\n";
  if (d.log.laserscan > 0)  // a ROS 1 bag: lines = messages read
    s += format("  log        %llu bag messages: %llu scans (LaserScan), %llu odometry, %llu GPS\n", ull(d.log.lines),
             ull(d.log.scans()), ull(d.log.odometry), ull(d.log.gps));
  else
    s += format("  log        %llu lines: %llu scans (%llu FLASER, %llu ROBOTLASER1), %llu odometry, %llu GPS\n",
             ull(d.log.lines), ull(d.log.scans()), ull(d.log.flaser), ull(d.log.robotlaser), ull(d.log.odometry),
             ull(d.log.gps));
  s += format("  skipped    %llu malformed, %llu unknown type, %llu non-increasing time, %llu invalid ranges, "
           "%llu scans/fixes without odometry\n",
           ull(d.log.malformed), ull(d.log.unknown), ull(d.log.non_increasing), ull(d.log.invalid_ranges),
           ull(d.scans_dropped_no_odometry));
  s += format("  frames     %zu map frames from %llu scans, %llu points (%llu foliage, %llu poorly fitted points removed)\n",
           d.frame_count, ull(d.scans), ull(d.preprocessed_points), ull(d.foliage_points), ull(d.poor_fit_points));
  s += format("  gps        %llu fixes, %llu accepted%s\n", ull(d.fixes), ull(d.fixes_accepted),
           d.has_origin ? "" : "  -> no usable GPS: the map is in the odometry frame, first pose fixed");
  if (!r) return s + format_self_check(check, check_config);
  s += format("  budget     %zu of %zu frames kept as map frames; %zu only revisited a map frame's place (%zu of them "
              "left no link: their places had their share of visits)\n",
              r->map_frames.size(), r->map_frames.size() + r->revisits, r->revisits, r->ghosts);
  const auto& c = r->costs;
  s += format("  costs      registration CPU: front end %.2fs and loop closing %.2fs (%zu frames), following on the map "
              "%.2fs (%zu of %zu frames), solves %.2fs whole (%zu: %zu new places, %zu large corrections, %zu GPS) "
              "+ %.2fs local (%zu large corrections of the drive's own drift among them); no ghosts within %.0f m "
              "before a GPS window (the chain's uncertainty); %zu visitors where the map is thin (marginals of %zu solves %.2fs)\n",
              c.front_end_s, c.loop_closing_s, c.full_steps, c.following_s, r->followed, c.follow_attempts,
              c.global_solves_s, c.whole_for_news + c.whole_for_large + c.whole_for_gps, c.whole_for_news,
              c.whole_for_large, c.whole_for_gps, c.local_solves_s, c.large_made_local, c.gps_lead_m, c.thin_visitors,
              c.marginal_solves, c.marginals_s);
  s += format("  memory     %zu frames that are no map frame freed their scans once registered (%.1f MB), %zu kept "
              "theirs for the self-check\n",
              r->scans_released, static_cast<double>(r->scan_bytes_released) / (1024.0 * 1024.0),
              r->revisit_keyframes.size());
  s += format("  network    sequential %zu/%zu, loops %zu/%zu, dense %zu/%zu (kept/tried); %zu registration constraints "
           "dropped as outliers after the solve\n",
           r->sequential.kept, r->sequential.tried, r->loops.kept, r->loops.tried, r->dense.kept, r->dense.tried,
           r->outliers_dropped);
  if (r->scan_adjustment.rounds > 0 || !r->scan_adjustment.message.empty()) {
    const auto& a = r->scan_adjustment;
    s += a.ok ? format("  scans      adjusted to each other: %d rounds over %d associations%s, %d lines, %ld point residuals, "
                       "RMS %.1f -> %.1f mm, last step %.1f mm; lines %.1f m long on average, %ld returns joined\n",
                       a.rounds, a.associations, a.converged ? " (converged)" : "", a.cells, a.points, 1000.0 * a.rms_first_m,
                       1000.0 * a.rms_last_m, 1000.0 * a.max_step_m, a.mean_line_length_m, a.returns_used)
              : "  scans      not adjusted: " + a.message + "\n";
    const auto &solved = r->agreement_solved, &adjusted = r->agreement_adjusted;
    if (a.ok && adjusted.links > 0)
      s += format("  scans      %s: registrations against it median d2 %.2f, %.1f %% beyond %.2f (against the solve: %.2f, "
                  "%.1f %%) over %zu links\n",
                  r->scan_adjustment_undone ? "adjustment UNDONE, the map keeps the solve's poses" : "adjusted map kept",
                  adjusted.median_d2, 100.0 * adjusted.share_beyond, mapping::kAgreementGate, solved.median_d2,
                  100.0 * solved.share_beyond, adjusted.links);
  }
  s += format("  loop seeds %zu correlative searches, %zu found a match; %zu large closures never confirmed\n",
           r->correlative_searches, r->correlative_found, r->loops_unconfirmed);
  s += format("  front end  %zu sequential matches failed from the odometry guess, %zu recovered by a correlative "
              "search; odometry spread x%.2f its model\n",
              r->fallback_searches, r->fallback_found, r->odometry_inflation);
  s += format("  anchors    %zu GPS fixes used (%zu not near a frame, %zu rejected as multipath), %zu pose priors, "
           "%zu GPS relative constraints\n",
           r->gps.fixes_used, r->gps.fixes_unmatched, r->gps_outliers, r->gps.pose_priors, r->gps.relative);
  s += format("  weights    registration covariances x%.3g, odometry covariances x%.3g (after calibration)\n",
           r->registration_scale, r->odometry_scale);
  const auto& f = r->final_solve;
  if (!f.mahalanobis.positions.empty()) {
    double sum = 0.0, worst = 0.0;
    for (double m : f.mahalanobis.positions) sum += m * m, worst = std::max(worst, m);
    s += format("  gps fit    residuals RMS %.2f sigma, worst %.2f sigma over %zu fixes (solver)\n",
             std::sqrt(sum / static_cast<double>(f.mahalanobis.positions.size())), worst, f.mahalanobis.positions.size());
  }
  if (r->gps_fit.ok) {
    const auto& g = r->gps_fit;
    s += format("  gps fit    map vs its %zu fixes: residual RMS %.3f m, max %.3f m (fixes' own sigma %.3f m)", g.fixes,
                g.rms_m, g.max_m, g.mean_sigma_m);
    for (std::size_t w = 0; w < g.windows.size(); ++w)
      s += format("%s window %zu %.3f m", w == 0 ? ";" : ",", w + 1, g.windows[w].rms_m);
    s += "\n";
    if (g.implied_ok)
      s += format("  gps heading the fixes imply %+.3f deg +- %.3f deg against the map's, shift %.3f m\n",
                  g.implied_heading_rad * 57.29577951308232, g.implied_heading_sigma_rad * 57.29577951308232,
                  g.implied_shift_m);
  }
  s += format("  optimiser  %d Lu-Milios rounds (%s), %zu incremental solves while closing loops (%.2f s) and %zu of the "
              "last frames only (%.2f s); %zu rounds of the whole network before the final solve\n",
              f.rounds, f.converged ? "converged" : "NOT converged", r->incremental_solves, r->incremental_solve_s,
              r->local_solves, r->local_solve_s, r->working_rounds);
  for (std::size_t k = 0; k < f.round_stats.size(); ++k) {
    const auto& rs = f.round_stats[k];
    s += format("    round %zu  chi2 %.6g -> %.6g   largest update %.3g m, %.3g deg   %.3f s\n", k + 1, rs.chi2_before,
             rs.chi2_after, rs.max_update_translation_m, rs.max_update_heading_rad * 57.29577951308232, rs.time_s);
  }
  s += format("  time       read+preprocess %.2fs", d.seconds);
  for (const auto& t : r->times) s += format(", %s %.2fs", t.name.c_str(), t.seconds);
  s += format(", total %.2fs\n", total_s);
  return s + format_self_check(check, check_config);  // last, so that a warning is what the user sees
}

}  // namespace umbra::mapper
