// acs-sweep: the closed loop of acs-trials over many targets on SO(3), the plant's truth
// dispersed as asked, on every core and, under mpirun or srun, on every rank.
#include <iostream>
#include <optional>

#include "exit_codes.hpp"
#include "sweep_options.hpp"
#include "sweep_run.hpp"
#include "sweep_world.hpp"

using namespace acs;

int main(int argc, char** argv) {
  tools::SweepWorld world(argc, argv);
  if (!world.error().empty()) {
    std::cerr << "acs-sweep: " << world.error() << '\n';
    return world.finish(tools::exit_code::kFailure);
  }
  tools::SweepRequest request;
  const std::optional<int> parsed = tools::parseSweep(argc, argv, world.root(), request);
  if (const std::optional<int> rc = world.agree(parsed)) {
    if (!parsed && world.root()) {  // another rank failed, silently: rank 0 says so
      std::cerr << "acs-sweep: another rank rejected the input (is --dispersions on every node?)\n";
    }
    return world.finish(*rc);
  }
  // Each rank parsed its own arguments (and dispersion file): all must be rank 0's plan.
  if (const std::optional<int> other = world.differingRank(request.planText())) {
    if (world.root()) {
      std::cerr << "acs-sweep: rank " << *other
                << " was given other arguments or another --dispersions file than rank 0 (every "
                   "rank runs rank 0's plan: "
                << request.planText() << "); no sweep.csv written\n";
    }
    return world.finish(tools::exit_code::kUsage);
  }
  const tools::SweepOutcome outcome = tools::runSweep(request, world);
  return tools::reportSweep(request, outcome, world);
}
