// simulate: writes a mapping drive and a localization drive of a simulated world
// (Yang et al. 2011, section 5.1) in the layout of ../shared/datasets. See --help.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "io/carmen_writer.hpp"
#include "io/error.hpp"
#include "io/pose_file.hpp"
#include "io/world_file.hpp"
#include "sim/drive.hpp"

namespace {

using namespace umbra;

struct Arguments {
  std::string world, out, seed = "1";
};

app::Options make_options(Arguments* a) {
  app::Options o("simulate", "--world FILE --out DIR [--seed N]",
                 "Simulates the world file's mapping drive and localization drive and writes them like\n"
                 "the benchmark drives: DIR/NAME-map.log.gz and DIR/NAME-loc.log.gz (gzip CARMEN:\n"
                 "PARAM, ODOM, ROBOTLASER1, NMEAGGA), DIR/NAME-map.gt.tum and DIR/NAME-loc.gt.tum\n"
                 "(ground truth at every scan, robot frame, metres east/north of the origin) and\n"
                 "DIR/NAME.origin. NAME is the world's name. The same seed gives the same files.\n"
                 "Movers (pedestrians, cars) appear in the scans only; GPS faults (float fixes,\n"
                 "multipath jumps, dropouts) in the NMEAGGA lines only. Worlds: config/worlds/.");
  o.value("world", "FILE", "world file (YAML; see config/worlds/street.yaml)", &a->world, true);
  o.value("out", "DIR", "output folder, created if missing; existing files are overwritten", &a->out, true);
  o.value("seed", "N", "seed of every noise source, a non-negative integer (default 1)", &a->seed);
  o.epilog("Example:\n  simulate --world config/worlds/street.yaml --out /tmp/street --seed 7");
  return o;
}

void make_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw FileError(dir, 0, "", "cannot create the output folder");
}

std::string header(const sim::SimulationSpec& spec, const sim::DriveScenario& d, const std::string& world_path,
                   std::uint64_t seed) {
  return "CARMEN log written by umbra simulate. " + spec.world.name + " " + d.name + " drive, world " + world_path +
         ", seed " + std::to_string(seed) + "\nmessage formats: PARAM ODOM ROBOTLASER1 NMEAGGA";
}

std::string percent(std::uint64_t part, std::uint64_t whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * static_cast<double>(part) / static_cast<double>(whole));
  return text;
}

std::string gps_summary(const sim::DriveStats& s) {
  std::string line = "GPS " + std::to_string(s.gps_fixes) + " fixes: " + std::to_string(s.gps_good) + " good, ";
  if (s.gps_float + s.gps_multipath + s.gps_dropout > 0)
    line += std::to_string(s.gps_float) + " float, " + std::to_string(s.gps_multipath) + " multipath, " +
            std::to_string(s.gps_dropout) + " dropout, ";
  return line + std::to_string(s.gps_blocked) + " blocked";
}

void report(const std::string& log, const std::string& gt, const sim::DriveStats& s, bool has_movers) {
  char head[160], tail[64];
  std::snprintf(head, sizeof head, "    %zu scans, path %.1f m, %.1f s; ", s.scans, s.path_length_m, s.duration_s);
  std::snprintf(tail, sizeof tail, "; dead reckoning off by %.2f m at the end\n", s.dead_reckoning_end_error_m);
  const sim::ScanStats& b = s.beams;
  std::cerr << "  " << log << "\n  " << gt << "\n"
            << head << gps_summary(s) << ";\n    beams: " << percent(b.surface_returns, b.beams) << " walls/trunks, "
            << percent(b.foliage_returns, b.beams) << " foliage, "
            << (has_movers ? percent(b.mover_returns, b.beams) + " movers, " : "") << percent(b.no_returns, b.beams)
            << " no return" << tail;
}

int run(int argc, char** argv) {
  Arguments a;
  app::Options options = make_options(&a);
  if (!options.parse(argc, argv)) return 0;
  const std::uint64_t seed = app::parse_unsigned("seed", a.seed);
  const sim::SimulationSpec spec = io::read_world_file(a.world);
  make_folder(a.out);
  const std::string base = (std::filesystem::path(a.out) / spec.world.name).string();
  std::cerr << "simulate: world " << spec.world.name << " (" << a.world << "), seed " << seed;
  if (!spec.world.movers.empty()) std::cerr << ", " << spec.world.movers.size() << " movers";
  std::cerr << "\n";
  for (const sim::DriveScenario* d : {&spec.map_drive, &spec.loc_drive}) {
    const sim::SimulatedDrive drive = sim::simulate_drive(spec.world, *d, seed);
    const std::string log = base + "-" + d->name + ".log.gz", gt = base + "-" + d->name + ".gt.tum";
    io::write_drive(log, drive.drive, header(spec, *d, a.world, seed), d->gps.minute_decimals);
    io::write_tum(gt, drive.ground_truth);
    report(log, gt, drive.stats, !spec.world.movers.empty());
  }
  io::write_origin(base + ".origin", spec.world.origin);
  std::cerr << "  " << base << ".origin\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return umbra::app::run_main("simulate", [&] { return run(argc, argv); });
}
