// umbra-map render: a picture of the map, its points and the path of its frames.
#include <iostream>
#include <string>

#include "app/options.hpp"
#include "commands.hpp"
#include "frame_selection.hpp"
#include "io/map_file.hpp"
#include "io/png.hpp"
#include "viz/figure.hpp"
#include "viz/palette.hpp"

namespace umbra::map_tool {
namespace {

std::string provenance_value(const Map& map, const std::string& key) {
  for (const auto& [k, v] : map.provenance)
    if (k == key) return v;
  return "";
}

std::string default_title(const std::string& map_path, const std::vector<const MapFrame*>& frames,
                          std::size_t points) {
  const std::size_t slash = map_path.rfind('/');
  const std::string name = slash == std::string::npos ? map_path : map_path.substr(slash + 1);
  return name + ": " + std::to_string(frames.size()) + " frames, " + std::to_string(points) + " points";
}

std::string footer(const Map& map) {
  std::string f = "umbra-map render";
  const std::string tool = provenance_value(map, "tool"), source = provenance_value(map, "source_log");
  if (!tool.empty() && tool.find('\n') == std::string::npos) f += " | made by " + tool;
  if (!source.empty() && source.find('\n') == std::string::npos) f += " | from " + source;
  if (!map.georeferenced) f += " | not georeferenced";
  return f;
}

viz::Image draw(const Map& map, const std::vector<const MapFrame*>& frames, int width_px, const std::string& title) {
  const std::vector<Eigen::Vector2d> points = map_points(frames);
  std::vector<Eigen::Vector2d> path;
  for (const MapFrame* f : frames) path.push_back(f->pose.translation());

  viz::Figure figure(width_px, title);
  viz::Canvas2D& canvas = figure.add_canvas();
  canvas.add_points(points, {viz::palette::kMapPoints, 0.6, 0.35}, "map points");
  canvas.add_polyline(path, {viz::palette::series(0), 2.0, 0.9}, "frame path");
  viz::MarkerStyle start;
  start.fill = viz::palette::kGreen;
  canvas.add_marker(path.front(), start, "first frame");
  viz::MarkerStyle end;
  end.shape = viz::MarkerShape::kSquare;
  end.fill = viz::palette::kRed;
  canvas.add_marker(path.back(), end, "last frame");
  figure.set_footer(footer(map));
  return figure.render();
}

}  // namespace

int render_main(int argc, char** argv) {
  std::string map_path, out_path, frames_option, width_text = "1200", title;
  app::Options opts("umbra-map render", "[--width PX] [--frames A:B] [--title TEXT] MAP OUT.png",
                    "Draws the map in the map frame (x east, y north, metres): every point of the frames\n"
                    "as a faint dot (dense walls show dark), the path through the frame poses on top,\n"
                    "the first and last frame marked, with a metre grid and a scale bar.");
  opts.value("width", "PX", "picture width in pixels (default 1200; the height follows the map's shape)",
             &width_text);
  opts.value("frames", "A:B", kFramesHelp, &frames_option);
  opts.value("title", "TEXT", "title above the map (default: file name, frames and points)", &title);
  opts.positional("MAP", "the map file", &map_path);
  opts.positional("OUT.png", "the PNG file to write", &out_path);
  if (!opts.parse(argc, argv)) return 0;
  const int width_px = app::parse_int("width", width_text);
  if (width_px < 200 || width_px > 16000) throw app::UsageError("option --width: expected 200 .. 16000 pixels");

  const Map map = io::read_map(map_path);
  if (map.frames.empty()) throw app::UsageError(map_path + ": the map has no frames to draw");
  const std::vector<const MapFrame*> frames = frames_of(map, frames_option, map_path);
  std::size_t points = 0;
  for (const MapFrame* f : frames) points += f->scan.size();
  const viz::Image image = draw(map, frames, width_px, title.empty() ? default_title(map_path, frames, points) : title);
  io::write_png(out_path, image);
  std::cerr << "umbra-map: wrote a " << image.width() << " x " << image.height() << " picture of " << frames.size()
            << " frames to " << out_path << "\n";
  return 0;
}

}  // namespace umbra::map_tool
