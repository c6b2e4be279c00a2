// A user's program: configure the component, command a target and step it a few times
// the way an executive would. Exit status 0 when every torque is finite.
#include <cstdint>

#include <acs/component.hpp>
#include <acs/so3.hpp>

namespace {
acs::AttitudeControlComponent component;  // static storage, as on a target
}

int main() {
  if (component.configure(acs::ComponentConfig{}) != acs::Status::Ok) {
    return 1;
  }
  acs::TargetIn target;
  target.seq = 1;
  target.q_ND = acs::fromEuler321({0.1, -0.1, 0.2});  // trial 1

  bool finite = true;
  for (std::uint64_t k = 0; k < 10; ++k) {
    acs::StateIn state;
    state.run = 1;
    state.step = k;
    state.t_s = static_cast<double>(k) * 0.02;
    state.omega_BN_B = acs::Vec3(0.001, 0.0, -0.002);
    const acs::AttitudeControlComponent::Out out =
        component.step(&state, k == 0 ? &target : nullptr);
    finite = finite && out.answered && out.command.torque_B.allFinite();
  }
  return finite && component.mode() == acs::Mode::Track ? 0 : 1;
}
