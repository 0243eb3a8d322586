// mapper: builds a geo-referenced map from a logged drive. See mapper --help.
#include "app/run_main.hpp"
#include "mapper/mapper_app.hpp"

int main(int argc, char** argv) {
  return umbra::app::run_main("mapper", [&] { return umbra::mapper::run(argc, argv); });
}
