// acs-sweep: the closed loop of acs-trials over many targets on SO(3), the plant's truth
// dispersed as asked, on every core and, under mpirun or srun, on every rank.
#include <iostream>

#include "sweep_options.hpp"
#include "sweep_run.hpp"
#include "sweep_world.hpp"

using namespace acs;

int main(int argc, char** argv) {
  tools::SweepWorld world(argc, argv);
  if (!world.error().empty()) {
    std::cerr << "acs-sweep: " << world.error() << '\n';
    return world.finish(1);
  }
  tools::SweepRequest request;
  if (const auto rc = world.agree(tools::parseSweep(argc, argv, world.root(), request))) {
    return world.finish(*rc);
  }
  const tools::SweepOutcome outcome = tools::runSweep(request, world);
  return tools::reportSweep(request, outcome, world);
}
