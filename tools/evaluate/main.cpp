// evaluate: scores trajectories against ground truth (absolute, aligned, relative)
// and draws them. See --help.
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "evaluation.hpp"
#include "io/png.hpp"
#include "report.hpp"

namespace {

using namespace umbra;

struct Arguments {
  std::string gt, origin, poses, label, plot, title, max_gap = "0.5", tolerance = "0.001";
  std::vector<std::string> compare;
  bool json = false, plot_aligned = false;
};

app::Options make_options(Arguments* a) {
  app::Options o("evaluate", "GT.tum ORIGIN [POSES] [options]",
                 "Scores trajectories against ground truth: position and heading errors in the origin's\n"
                 "east/north frame with no alignment, the same after the best 2D rigid fit (labelled\n"
                 "\"aligned\"), and the relative error of the motion between consecutive poses.\n"
                 "A pose CSV with latitude/longitude is converted to east/north of ORIGIN; one without\n"
                 "(or TUM) has its x,y taken as east/north of ORIGIN, and the output says so; rows of\n"
                 "a CSV that has latitude/longitude elsewhere but not on that row are left out.\n"
                 "Headings are used as written, except on rows whose status column reads initializing (a localizer\n"
                 "that has not found its heading yet): those count for position only. The rigid fit uses positions only.");
  o.positional("GT.tum", "ground truth, TUM, metres east/north of ORIGIN", &a->gt);
  o.positional("ORIGIN", "origin file 'latitude longitude altitude' (e.g. intel.origin)", &a->origin);
  o.positional("POSES", "the estimate: pose CSV or TUM (optional with --compare)", &a->poses, false);
  o.value("label", "NAME", "name of POSES in the output and the plot (default: its file name)", &a->label);
  o.repeated("compare", "LABEL=POSES", "score another estimate in the same table and plot (repeatable)", &a->compare);
  o.flag("json", "print one JSON object instead of the table (keys below)", &a->json);
  o.value("plot", "FILE.png", "draw the paths and the position error over time", &a->plot);
  o.flag("plot-aligned", "in the plot, show estimates after their rigid fit", &a->plot_aligned);
  o.value("title", "TEXT", "plot title", &a->title);
  o.value("max-gap", "SECONDS", "never interpolate ground truth across a longer gap (default 0.5)", &a->max_gap);
  o.value("time-tolerance", "SECONDS", "an exact match lies within this of a ground truth time (default 0.001)",
          &a->tolerance);
  o.epilog(std::string("Examples:\n"
                       "  evaluate intel-map.gt.tum intel.origin mapper.csv --label mapper --plot mapper.png\n"
                       "  evaluate GT.tum O.origin --compare odometry=dr.csv --compare mapper=map.csv --json\n\n") +
           evaluate::kJsonKeysHelp);
  return o;
}

std::string file_label(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  const auto dot = name.find('.');
  return dot == 0 || dot == std::string::npos ? name : name.substr(0, dot);
}

/// (label, path) of every estimate, in command-line order.
std::vector<std::pair<std::string, std::string>> estimates(const Arguments& a) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!a.poses.empty()) out.emplace_back(a.label.empty() ? file_label(a.poses) : a.label, a.poses);
  else if (!a.label.empty()) throw app::UsageError("--label names POSES, which is missing");
  for (const std::string& c : a.compare) {
    const auto eq = c.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == c.size())
      throw app::UsageError("option --compare: expected LABEL=POSES, got '" + c + "'");
    out.emplace_back(c.substr(0, eq), c.substr(eq + 1));
  }
  if (out.empty()) throw app::UsageError("nothing to evaluate: give POSES or --compare LABEL=POSES (see --help)");
  std::set<std::string> seen;
  for (const auto& e : out)
    if (!seen.insert(e.first).second) throw app::UsageError("label '" + e.first + "' is used twice");
  return out;
}

eval::AssociationConfig association(const Arguments& a) {
  eval::AssociationConfig c;
  c.max_gap_s = app::parse_number("max-gap", a.max_gap);
  c.time_tolerance_s = app::parse_number("time-tolerance", a.tolerance);
  if (c.max_gap_s < 0.0) throw app::UsageError("option --max-gap: must be >= 0");
  if (c.time_tolerance_s < 0.0) throw app::UsageError("option --time-tolerance: must be >= 0");
  return c;
}

int run(int argc, char** argv) {
  Arguments a;
  app::Options options = make_options(&a);
  if (!options.parse(argc, argv)) return 0;
  evaluate::Evaluation e;
  e.association = association(a);
  const auto inputs = estimates(a);
  e.ground_truth = evaluate::load_ground_truth(a.gt, a.origin);
  for (const auto& [label, path] : inputs)
    e.results.push_back(evaluate::score_estimate(e.ground_truth,
                                                 evaluate::load_estimate(label, path, e.ground_truth.origin),
                                                 e.association));
  if (!a.plot.empty()) {
    evaluate::PlotOptions p;
    p.aligned = a.plot_aligned;
    p.title = a.title;
    io::write_png(a.plot, evaluate::render_plot(e, p));
  }
  std::cout << (a.json ? evaluate::format_json(e) : evaluate::format_table(e)) << std::flush;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return umbra::app::run_main("evaluate", [&] { return run(argc, argv); });
}
