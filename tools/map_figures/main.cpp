// map_figures: the paper's Figs. 11-13 for one map — the same scans placed by the true
// poses, by dead reckoning and by the optimised map frames, side by side.
//   map_figures --map MAP --truth GT.tum --truth-origin ORIGIN [--dead-reckoning CSV] --out PNG
#include <cstdio>
#include <string>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "geo/local_frame.hpp"
#include "io/error.hpp"
#include "io/map_file.hpp"
#include "io/png.hpp"
#include "io/pose_file.hpp"
#include "tools/map_figures/figures.hpp"

namespace {

int run(int argc, char** argv) {
  std::string map_path, truth, truth_origin, dead_reckoning, out, title;
  std::string width_text = "2400";
  umbra::app::Options opt("map_figures", "--map MAP --truth GT.tum --truth-origin ORIGIN --out PNG [options]",
                          "Draws a map's scans placed by the true poses, by dead reckoning and by the optimised\n"
                          "map frames, side by side (Yang et al. 2011, Figs. 11-13).");
  opt.value("map", "MAP", "map built by the mapper", &map_path, true);
  opt.value("truth", "GT.tum", "ground-truth poses (TUM, east/north of --truth-origin)", &truth, true);
  opt.value("truth-origin", "ORIGIN", "origin file of the ground truth (latitude longitude altitude)", &truth_origin, true);
  opt.value("dead-reckoning", "CSV", "the frames' dead-reckoned poses (mapper --dead-reckoning)", &dead_reckoning);
  opt.value("out", "PNG", "picture to write", &out, true);
  opt.value("title", "TEXT", "figure title", &title);
  opt.value("width", "PX", "picture width (default 2400)", &width_text);
  if (!opt.parse(argc, argv)) return 0;

  const umbra::Map map = umbra::io::read_map(map_path);
  if (!map.georeferenced) throw umbra::InputError(map_path, 0, "", "the map is not geo-referenced: no true frame to compare");
  const umbra::tools::FigurePoses poses = umbra::tools::figure_poses(
      map, umbra::io::read_tum(truth), umbra::io::read_origin(truth_origin),
      dead_reckoning.empty() ? umbra::io::PoseTable{} : umbra::io::read_pose_csv(dead_reckoning));
  const int width = umbra::app::parse_int("width", width_text);
  umbra::io::write_png(out, umbra::tools::three_maps(map, poses, title.empty() ? map_path : title, width).render());
  std::fprintf(stderr, "map_figures: wrote %s (%zu of %zu frames have a true pose)\n", out.c_str(), poses.with_truth,
               map.frames.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return umbra::app::run_main("map_figures", [&] { return run(argc, argv); }); }
