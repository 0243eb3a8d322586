#pragma once
// The evaluate tool's outputs: a readable table, one JSON object (keys documented in
// kJsonKeysHelp, shown by --help) and the plot.
#include <string>

#include "evaluation.hpp"
#include "viz/image.hpp"

namespace umbra::evaluate {

std::string format_table(const Evaluation& evaluation);
std::string format_json(const Evaluation& evaluation);

extern const char* const kJsonKeysHelp;

struct PlotOptions {
  bool aligned = false;  ///< draw estimates after their rigid fit, and the aligned error
  std::string title;     ///< empty: made up from the labels
  int width_px = 1200;
};
viz::Image render_plot(const Evaluation& evaluation, const PlotOptions& options);

}  // namespace umbra::evaluate
