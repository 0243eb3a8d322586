// localizer: real-time map-matching localization of a drive in a map. See localizer --help.
#include "app/run_main.hpp"
#include "localizer/localizer_app.hpp"

int main(int argc, char** argv) {
  return umbra::app::run_main("localizer", [&] { return umbra::localizer::run(argc, argv); });
}
