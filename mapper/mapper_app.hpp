#pragma once
// The mapper program: options -> read the drive -> build the map -> write map, poses,
// picture -> summary on stderr.
namespace umbra::mapper {

int run(int argc, char** argv);

}  // namespace umbra::mapper
